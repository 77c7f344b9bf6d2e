// Prints the shipped size of web/dist (JS + WASM, raw and gzip -9) and fails above the guard.
//
// The guard is a regression limit, not the goal: issue 13's target is <= 600 KB gzip, which is
// not reached (the WASM alone, with both wgpu backends, the timeline and the course scorers, is
// about 1.12 MB gzip; one WASM per backend and the editor loaded on demand are the planned cuts).
// Raised from 1.2 MB to 1.3 MB when the timeline, course challenges and uPlot landed.
import { readdirSync, readFileSync, statSync } from "node:fs";
import { join } from "node:path";
import { gzipSync } from "node:zlib";

const LIMIT = 1.3e6; // bytes, gzipped: the regression guard
const dir = "web/dist/assets";
// Chunks loaded only on demand (the agent panel and its editor, the user-agent runtimes in the
// worker): listed, not counted in what the page ships at start. Pyodide (web/dist/pyodide) is
// fetched only when a Python agent first runs.
const ON_DEMAND = [/^editor-/, /^panel-/, /^run-/];
let raw = 0;
let gz = 0;
for (const f of readdirSync(dir)) {
  if (!/\.(js|wasm)$/.test(f)) continue;
  const buf = readFileSync(join(dir, f));
  const z = gzipSync(buf, { level: 9 }).length;
  const lazy = ON_DEMAND.some((re) => re.test(f));
  console.log(`size: ${f} ${buf.length} B (${z} B gzip)${lazy ? " on demand" : ""}`);
  if (lazy) continue;
  raw += statSync(join(dir, f)).size;
  gz += z;
}
console.log(`size: shipped JS+WASM ${raw} B, ${gz} B gzip (guard <= ${LIMIT}; goal <= 600000)`);
if (gz > LIMIT) {
  console.error("size: over the 1.3 MB gzip guard");
  process.exit(1);
}
