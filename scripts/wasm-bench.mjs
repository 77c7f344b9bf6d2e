// The simulation's cost in WebAssembly, without the page: headless Chromium (Debian's, as the
// tests) loads the app's own `sim/client.ts` from a Vite dev server and times, on one thread,
// (1) whole runs stepped one cycle at a time as the worker does at max speed, with the default
// agent and with the `reactive` fixture (≈ the simulator, the timeline and the boundary alone),
// and (2) each part of a snapshot, on far-target at cycle 1 500. Prints medians.
// `user` times the JavaScript wall-follower template as the worker runs it at max speed
// (web/src/user/run.ts UserRun.stepSync in 4 ms slices) on unreachable-target (its 5 000
// cycles), with the run's keyframes and without (budget 0), next to the built-in reactive agent.
// Its figures are per CPU second of the page's thread (what a loaded machine does not stretch)
// and per wall second; `--only K` runs only its case K (0-based). `--cpu-prof FILE` also writes
// a Chrome CPU profile of the whole bench (open it in DevTools) and prints the top self times
// (build with RATO_WASM_OPT=0 to keep the Rust function names).
//
//   node scripts/wasm-bench.mjs [webgpu|webgl] [user [--only K]] [--cpu-prof FILE]   (after `npm run wasm`)
import { writeFileSync } from "node:fs";
import { chromium } from "@playwright/test";
import { createServer } from "vite";

const args = process.argv.slice(2);
const profAt = args.indexOf("--cpu-prof");
const profFile = profAt >= 0 ? args.splice(profAt, 2)[1] : null;
const build = args.find((a) => a === "webgpu" || a === "webgl") ?? "webgpu";
const userOnly = args.includes("user");
/** `--only K`: the user bench runs only its case K (0-based; for a profile of one case). */
const onlyAt = args.indexOf("--only");
const only = onlyAt >= 0 ? Number(args[onlyAt + 1]) : -1;
const server = await createServer({ configFile: "web/vite.config.ts", logLevel: "error", server: { port: 5391, strictPort: false } });
await server.listen();
const url = server.resolvedUrls?.local[0] ?? "http://127.0.0.1:5391/";
const browser = await chromium.launch({ executablePath: process.env.CHROMIUM_PATH ?? "/usr/bin/chromium" });
try {
  const page = await browser.newPage();
  await page.goto(`${url}?backend=${build}`);
  // Vite optimises a dependency seen for the first time (acorn) by reloading the page: import
  // the modules once, and again after such a reload.
  const preload = () => page.evaluate(() => Promise.all(["/src/sim/client.ts", "/src/user/run.ts", "/src/agent/templates.ts"].map((m) => import(m))));
  await preload().catch(async () => {
    await page.waitForLoadState("load");
    await preload();
  });
  const cdp = profFile ? await page.context().newCDPSession(page) : null;
  if (cdp) {
    await cdp.send("Profiler.enable");
    await cdp.send("Profiler.setSamplingInterval", { interval: 100 });
    await cdp.send("Profiler.start");
  }
  const out = await (userOnly ? userBench(page, build, only) : page.evaluate(simBench, build));
  for (const l of out) console.log(`wasm-bench: ${l}`);
  if (cdp && profFile) {
    const { profile } = await cdp.send("Profiler.stop");
    writeFileSync(profFile, JSON.stringify(profile));
    for (const l of topSelf(profile, 25)) console.log(`wasm-bench: profile: ${l}`);
  }
} finally {
  await browser.close();
  await server.close();
}

/** The `n` functions with the most self time in a CPU profile, as lines. */
function topSelf(profile, n) {
  const self = new Map();
  const dt = new Map();
  profile.samples.forEach((id, i) => dt.set(id, (dt.get(id) ?? 0) + (profile.timeDeltas[i] ?? 0)));
  let total = 0;
  for (const node of profile.nodes) {
    const f = node.callFrame;
    const key = `${f.functionName || "(anonymous)"} ${f.url.split("/").pop()}:${f.lineNumber}`;
    const us = dt.get(node.id) ?? 0;
    total += us;
    self.set(key, (self.get(key) ?? 0) + us);
  }
  return [...self.entries()]
    .sort((a, b) => b[1] - a[1])
    .slice(0, n)
    .map(([k, us]) => `${((100 * us) / total).toFixed(1).padStart(5)}% ${(us / 1000).toFixed(0).padStart(6)} ms ${k}`);
}

/**
 * The JavaScript wall follower through UserRun, as the worker runs it at max speed: rounds of
 * one run per case, interleaved (the machine's load changes; the first round warms the
 * engine's tiers and is not counted). Each run is timed by the page's clock and by the page
 * thread's CPU time (DevTools' ThreadTime), which a loaded machine does not stretch.
 */
async function userBench(page, build, only) {
  const cases = ["user JS wall follower", "user JS wall follower, no keyframes", "built-in reactive"];
  const picked = cases.map((name, i) => [name, i]).filter(([, i]) => only < 0 || i === only);
  await page.evaluate(async (build) => {
    const c = await import("/src/sim/client.ts");
    const { findMaze } = await import("/src/sim/mazes.ts");
    const { UserRun } = await import("/src/user/run.ts");
    const { starter } = await import("/src/agent/templates.ts");
    await c.load(build);
    const source = findMaze("unreachable-target");
    const user = { language: "javascript", code: starter("javascript").code };
    const configs = [
      [{ seed: 1, agent: c.USER_AGENT, noise: 1, user }, true],
      [{ seed: 1, agent: c.USER_AGENT, noise: 1, user }, false],
      [{ seed: 1, agent: "reactive", noise: 1 }, true],
    ];
    /** Builds case `i`'s run; `window.__benchRun()` then runs it and returns `[cycles, ms]`. */
    window.__benchPrepare = async (i) => {
      const [config, keyframes] = configs[i];
      const s = c.SimHandle.create(source, config);
      if (!keyframes) s.setKeyframeBudget(0);
      const u = config.user ? await UserRun.create(config.user, s, "", () => {}) : null;
      window.__benchRun = () => {
        const t0 = performance.now();
        // As the worker at max speed: slices of 4 ms (Scheduler.SLICE_MS), the clock read by the loop.
        if (u) while (!s.isOver && u.stepSync(s, Number.MAX_SAFE_INTEGER, performance.now() + 4) > 0);
        else while (s.step(1) === 1);
        const out = [s.cycle, performance.now() - t0];
        u?.dispose();
        s.free();
        return out;
      };
    };
  }, build);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send("Performance.enable", { timeDomain: "threadTicks" });
  const cpu = async () => (await cdp.send("Performance.getMetrics")).metrics.find((m) => m.name === "ThreadTime").value;
  const rates = picked.map(() => ({ wall: [], cpu: [] }));
  for (let round = 0; round < 8; round++) {
    for (const [k, [, i]] of picked.entries()) {
      await page.evaluate((i) => window.__benchPrepare(i), i);
      const c0 = await cpu();
      const [cycles, ms] = await page.evaluate(() => window.__benchRun());
      const c1 = await cpu();
      if (round === 0) continue;
      rates[k].wall.push((cycles * 1000) / ms);
      rates[k].cpu.push(cycles / (c1 - c0));
    }
  }
  const median = (xs) => {
    const s = [...xs].sort((a, b) => a - b);
    return s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
  };
  const lines = [`build ${build}: unreachable-target (5 000 cycles), as the worker at max speed; ${rates[0].wall.length} runs each`];
  for (const [k, [name]] of picked.entries()) {
    const r = rates[k];
    lines.push(`${name}: median ${Math.round(median(r.cpu))} cycles per CPU second, ${Math.round(median(r.wall))} cycles/s wall (wall runs: ${r.wall.map((x) => Math.round(x)).join(", ")})`);
  }
  return lines;
}

/** Whole runs and snapshot parts (the default). */
async function simBench(build) {
  {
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
  }
}
