// Prints the shipped size of web/dist (JS + WASM, raw and gzip -9) for each WASM build, and
// fails above its guard.
//
// The page loads one WASM build (scripts/build-wasm.sh): the WebGPU one where the browser has
// a WebGPU adapter, else the WebGL2 one, which also holds wgpu-core, wgpu-hal and the naga
// shader compiler. Issue 13's goal is <= 600 KB gzip for what a browser downloads on first
// load: met by the WebGPU build (503 KB when this was written, 522 KB since the simulation
// crates are compiled at opt-level 3 for speed: Cargo.toml); the WebGL2 fallback weighs
// 1.22 MB (1.25 MB since). The guards are regression limits a little above that.
import { readdirSync, readFileSync } from "node:fs";
import { join } from "node:path";
import { gzipSync } from "node:zlib";

const GOAL = 600_000;
/** Bytes, gzipped, per build: the regression guards. */
const LIMIT = { webgpu: 540_000, webgl: 1_280_000 };
const dir = "web/dist/assets";
// Chunks loaded only on demand (the agent panel and its editor, the user-agent runtimes in the
// worker): listed, not counted in what the page ships at start. Pyodide (web/dist/pyodide) is
// fetched only when a Python agent first runs.
const ON_DEMAND = [/^editor-/, /^panel-/, /^run-/];
const files = readdirSync(dir)
  .filter((f) => /\.(js|wasm)$/.test(f))
  .map((f) => {
    const buf = readFileSync(join(dir, f));
    return { f, raw: buf.length, gz: gzipSync(buf, { level: 9 }).length };
  });
for (const { f, raw, gz } of files) {
  const lazy = ON_DEMAND.some((re) => re.test(f));
  console.log(`size: ${f} ${raw} B (${gz} B gzip)${lazy ? " on demand" : ""}`);
}
let failed = false;
for (const build of /** @type {const} */ (["webgpu", "webgl"])) {
  const other = build === "webgpu" ? "webgl" : "webgpu";
  const shipped = files.filter(({ f }) => !ON_DEMAND.some((re) => re.test(f)) && !f.startsWith(`rato_${other}`));
  if (!shipped.some(({ f }) => f.startsWith(`rato_${build}_bg`))) {
    console.error(`size: the ${build} WASM build is missing from ${dir}`);
    failed = true;
    continue;
  }
  const raw = shipped.reduce((a, x) => a + x.raw, 0);
  const gz = shipped.reduce((a, x) => a + x.gz, 0);
  console.log(`size: shipped with the ${build} build: JS+WASM ${raw} B, ${gz} B gzip (guard <= ${LIMIT[build]}; goal <= ${GOAL})`);
  if (gz > LIMIT[build]) {
    console.error(`size: the ${build} build is over its ${LIMIT[build]} B gzip guard`);
    failed = true;
  }
}
if (failed) process.exit(1);
