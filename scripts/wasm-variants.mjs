// Compares WASM builds of the same code (compiler or wasm-opt settings) in one browser: each
// variant in its own page (its own instance of web/pkg/webgpu's glue, which every variant of
// the same Rust code shares), runs interleaved round by round, each timed by its page thread's
// CPU time (DevTools' ThreadTime, which the machine's load does not stretch): the JavaScript
// wall-follower template on unreachable-target (5 000 cycles) and the built-in reactive agent.
// A variant given as `FILE:per-call` runs the user agent through the per-call path instead
// (Sim.userMeasures / answer / step, the loop before the exchange buffer of user_io.rs).
// Every variant must give the same digests (printed).
//
//   RATO_WASM_OPT=0 RATO_BACKENDS=webgpu npm run wasm; cp web/pkg/webgpu/rato_webgpu_bg.wasm a.wasm
//   (change Cargo.toml's profile, build again, copy to b.wasm; wasm-opt them as you like)
//   node scripts/wasm-variants.mjs ROUNDS a.wasm b.wasm b.wasm:per-call …
import { copyFileSync, mkdirSync } from "node:fs";
import { basename } from "node:path";
import { chromium } from "@playwright/test";
import { createServer } from "vite";

const [rounds = "10", ...specs] = process.argv.slice(2);
if (specs.length === 0) throw new Error("usage: node scripts/wasm-variants.mjs ROUNDS a.wasm [b.wasm[:per-call] …]");
mkdirSync("web/pkg/variants", { recursive: true });
const variants = specs.map((spec, i) => {
  const [file, mode = ""] = spec.split(":");
  const name = `${i}-${basename(file)}`;
  copyFileSync(file, `web/pkg/variants/${name}`);
  return { label: `${basename(file)}${mode ? ` (${mode})` : ""}`, name, perCall: mode === "per-call" };
});
const server = await createServer({ configFile: "web/vite.config.ts", logLevel: "error", server: { port: 5392, strictPort: false } });
await server.listen();
const url = server.resolvedUrls?.local[0] ?? "http://127.0.0.1:5392/";
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM_PATH ?? "/usr/bin/chromium" });

/** Loads variant `v` (number `i`) in `page`; `window.__prepare(kind)` then builds a run. */
async function setup(page, i, v) {
  await page.goto(`${url}?backend=webgpu`);
  // Vite reloads the page when it optimises a dependency seen for the first time (acorn).
  const modules = () => page.evaluate(() => Promise.all(["/src/user/js.ts", "/src/user/api.ts", "/src/user/draw.ts", "/src/agent/templates.ts", "/src/sim/mazes.ts"].map((m) => import(m))));
  await modules().catch(async () => {
    await page.waitForLoadState("load");
    await modules();
  });
  await page.evaluate(
    async ([i, name, perCall]) => {
      const { findMaze } = await import("/src/sim/mazes.ts");
      const { starter } = await import("/src/agent/templates.ts");
      const { JsAgent } = await import("/src/user/js.ts");
      const { decodeMeasures, encodeActions } = await import("/src/user/api.ts");
      const { DrawRecorder } = await import("/src/user/draw.ts");
      const src = findMaze("unreachable-target");
      const files = [src.lab.file, src.lab.text, src.grid?.file, src.grid?.text, src.params?.file, src.params?.text];
      const pkg = await import(`/pkg/webgpu/rato_webgpu.js?variant=${i}`);
      await pkg.default({ module_or_path: `/pkg/variants/${name}` });
      const code = starter("javascript").code;
      /** The user agent's loop (as web/src/user/run.ts), exchange buffer or per call. */
      const userLoop = (s, agent, draw) => {
        if (perCall) {
          while (!s.isOver()) {
            const raw = s.userMeasures();
            if (!raw) {
              s.step(1);
              continue;
            }
            const t0 = performance.now();
            const a = agent.step(decodeMeasures(raw), raw);
            if (performance.now() - t0 > 1000) throw new Error("a step over 1 s");
            const d = draw.take();
            s.answer(a.left, a.right, a.visiting, a.returning, a.end, d.length > 0 ? d : undefined);
            s.step(1);
          }
          return;
        }
        let io = null;
        const view = () => (io && io.length > 0 ? io : (io = new Float64Array(pkg.wasmMemory().buffer, s.userIo(), 20)));
        let status = s.userPoll();
        while (!(status & 4)) {
          if (!(status & 2)) {
            status = s.userStep(false);
            continue;
          }
          const t0 = performance.now();
          const a = agent.step(decodeMeasures(view()), view());
          if (performance.now() - t0 > 1000) throw new Error("a step over 1 s");
          const d = draw.take();
          if (d.length > 0) {
            s.answer(a.left, a.right, a.visiting, a.returning, a.end, d);
            status = s.userStep(false);
          } else {
            encodeActions(a, view(), 15);
            status = s.userStep(true);
          }
        }
      };
      window.__prepare = async (kind) => {
        if (kind === "user") {
          const draw = new DrawRecorder();
          const agent = await JsAgent.compile(code, draw.api);
          const s = pkg.Sim.create(...files, 1n, "user", 1);
          agent.init({ irAngles: [0, 60, -60, 180], simTime: 5000, robotId: 1 });
          window.__run = () => {
            userLoop(s, agent, draw);
            const out = [s.cycle(), s.digest()];
            s.free();
            agent.dispose();
            return out;
          };
        } else {
          const s = pkg.Sim.create(...files, 1n, "reactive", 1);
          window.__run = () => {
            while (s.step(1) === 1);
            const out = [s.cycle(), s.digest()];
            s.free();
            return out;
          };
        }
      };
    },
    [i, v.name, v.perCall],
  );
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("Performance.enable", { timeDomain: "threadTicks" });
  return { page, cdp };
}

try {
  const pages = [];
  for (const [i, v] of variants.entries()) pages.push(await setup(await browser.newPage(), i, v));
  const cpu = async (cdp) => (await cdp.send("Performance.getMetrics")).metrics.find((m) => m.name === "ThreadTime").value;
  /** Cycles per CPU second of one run of `kind` in page `p`, and its final digest. */
  const timed = async ({ page, cdp }, kind) => {
    await page.evaluate((k) => window.__prepare(k), kind);
    const a = await cpu(cdp);
    const [cycles, digest] = await page.evaluate(() => window.__run());
    const b = await cpu(cdp);
    return [cycles / (b - a), digest];
  };
  const res = variants.map(() => ({ user: [], reactive: [], digests: new Set() }));
  // Round 0 warms each page's engine tiers and is not counted.
  for (let r = 0; r <= Number(rounds); r++) {
    for (const [i, p] of pages.entries()) {
      const [u, du] = await timed(p, "user");
      const [q, dq] = await timed(p, "reactive");
      res[i].digests.add(`${du}/${dq}`);
      if (r > 0) {
        res[i].user.push(u);
        res[i].reactive.push(q);
      }
    }
  }
  const median = (xs) => {
    const s = [...xs].sort((a, b) => a - b);
    return s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
  };
  for (const [i, v] of variants.entries()) {
    const r = res[i];
    console.log(
      `wasm-variants: ${v.label}: JS wall follower median ${Math.round(median(r.user))}, reactive median ${Math.round(median(r.reactive))} cycles per CPU second (${r.user.length} runs each; digests user/reactive ${[...r.digests].join(" ")})`,
    );
  }
} finally {
  await browser.close();
  await server.close();
}
