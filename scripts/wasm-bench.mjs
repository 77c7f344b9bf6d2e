// The simulation's cost in WebAssembly, without the page: headless Chromium (Debian's, as the
// tests) loads the app's own `sim/client.ts` from a Vite dev server and times, on one thread,
// (1) whole runs stepped one cycle at a time as the worker does at max speed, with the default
// agent and with the `reactive` fixture (≈ the simulator, the timeline and the boundary alone),
// and (2) each part of a snapshot, on far-target at cycle 1 500. Prints medians.
//
//   node scripts/wasm-bench.mjs [webgpu|webgl]     (after `npm run wasm`; about 1 min)
import { chromium } from "@playwright/test";
import { createServer } from "vite";

const build = process.argv[2] ?? "webgpu";
const server = await createServer({ configFile: "web/vite.config.ts", logLevel: "error", server: { port: 5391, strictPort: false } });
await server.listen();
const url = server.resolvedUrls?.local[0] ?? "http://127.0.0.1:5391/";
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM_PATH ?? "/usr/bin/chromium" });
try {
  const page = await browser.newPage();
  await page.goto(`${url}?backend=${build}`);
  const out = await page.evaluate(async (build) => {
    const c = await import("/src/sim/client.ts");
    const { findMaze } = await import("/src/sim/mazes.ts");
    await c.load(build);
    const median = (xs) => {
      const s = [...xs].sort((a, b) => a - b);
      return s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
    };
    const agent = c.agentNames()[0];
    const lines = [`build ${build}, default agent ${agent}`];
    for (const maze of ["far-target", "unreachable-target"]) {
      for (const a of [agent, "reactive"]) {
        const source = findMaze(maze);
        const per = [];
        let cycles = 0;
        for (let i = 0; i < 5; i++) {
          const s = c.SimHandle.create(source, { seed: 1, agent: a, noise: 1 });
          const t0 = performance.now();
          while (s.step(1) === 1);
          per.push(((performance.now() - t0) * 1000) / s.cycle);
          cycles = s.cycle;
          s.free();
        }
        // The first run warms the engine's tiers; the median is over all five.
        lines.push(`${maze} ${a}: ${cycles} cycles, median ${median(per).toFixed(1)} µs/cycle = ${Math.round(1e6 / median(per))} cycles/s (runs: ${per.map((x) => x.toFixed(1)).join(", ")})`);
      }
    }
    const s = c.SimHandle.create(findMaze("far-target"), { seed: 1, agent, noise: 1 });
    s.step(1500);
    const parts = {
      digest: () => s.digest(),
      frameBytes: () => s.frameBytes(),
      summary: () => s.summary(),
      plotHistory: () => s.plotHistory(),
      eventsFrom0: () => s.eventsFrom(0),
      timelineInfo: () => s.timelineInfo(),
      courseReference: () => s.courseReference(),
      raceResults: () => s.raceResults(),
    };
    lines.push(`snapshot parts at cycle 1500 of far-target (frame ${s.frameBytes().length} bytes):`);
    for (const [name, f] of Object.entries(parts)) {
      // Batches of 100 calls (the page's clock is coarse: 0.1 ms), median over 7 batches.
      const t = [];
      for (let k = 0; k < 7; k++) {
        const t0 = performance.now();
        for (let i = 0; i < 100; i++) f();
        t.push(((performance.now() - t0) * 1000) / 100);
      }
      lines.push(`  ${name}: median ${median(t).toFixed(1)} µs`);
    }
    s.free();
    return lines;
  }, build);
  for (const l of out) console.log(`wasm-bench: ${l}`);
} finally {
  await browser.close();
  await server.close();
}
