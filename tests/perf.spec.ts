// Top-speed throughput (issue 13's target: ≥ 20 000 cycles/s while drawing ≥ 30 fps with the
// recommended agent): the longest built-in runs at speed=max from Play to FINISHED, in each
// backend project; and far-target with the `reactive` fixture agent (a few µs a cycle), to
// the SimTime of 5 000 cycles: what the simulator, the timeline and the page cost without the
// pathfinder's thinking ("sim only"). Each maze runs on
// one page first "cold" (autoplay right after loading: the WASM code still tiering up, the GPU
// pipelines new), then "sustained": WARM_RUNS more runs after Reset, totalled (cycles, frames
// and wall time summed), which is the figure the target is about. The figures depend on the
// machine (headless Chromium draws with SwiftShader on the CPU), so they are logged, attached
// and written to test-results/perf/ for `npm run perf:report`; only sane lower bounds far below
// the target are asserted. "sim" is the worker's simulating time per drawn frame (it overlaps
// drawing), "snapshots" its time building the snapshots; "draw" and "panels" are the main
// thread's. "displayed" counts the frames the browser's display compositor actually drew
// (Display::DrawAndSwap in a Chrome trace between the app's rato:run-start / rato:run-end
// marks): with the CPU saturated it can drop some of the
// frames the app drew.
import { mkdirSync, writeFileSync } from "node:fs";
import { expect, test, type Page } from "@playwright/test";
import { assertNoErrors, boot } from "./helpers";

/**
 * Cycles each run must at least last (the default agent, `swift`): far-target ~3 300 there and
 * back; unreachable-target until the agent concludes TARGET_UNREACHABLE (~4 000), at most the
 * SimTime of 5 000.
 */
const RUNS = [
  { maze: "far-target", agent: "", minCycles: 3000 },
  { maze: "unreachable-target", agent: "", minCycles: 3500 },
  { maze: "far-target", agent: "reactive", minCycles: 5000 },
];
/** The app's boot marks (`rato:NAME`), in order. */
const BOOT_MARKS = ["wasm-ready", "run-built", "renderer-ready", "app-built", "first-frame"];
/** Runs after the cold one, summed into the sustained figure (~0.5–1 s each). */
const WARM_RUNS = 4;

interface RunTotals {
  ms: number;
  cycles: number;
  frames: number;
  simMs: number;
  snapMs: number;
  drawMs: number;
  panelMs: number;
}

async function runToEnd(page: Page): Promise<RunTotals> {
  await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 80_000 });
  const r = await page.evaluate(() => window.__rato!.stats().run);
  return { ms: r.ms, cycles: r.cycles, frames: r.frames, simMs: r.simMs, snapMs: r.snapMs, drawMs: r.drawMs, panelMs: r.panelMs };
}

function rates(r: RunTotals) {
  const s = r.ms / 1000;
  return { cps: s > 0 ? r.cycles / s : 0, fps: s > 0 ? r.frames / s : 0 };
}

function describe(r: RunTotals): string {
  const { cps, fps } = rates(r);
  const per = (ms: number) => (r.frames > 0 ? ms / r.frames : 0).toFixed(1);
  return (
    `${r.cycles} cycles in ${r.ms.toFixed(0)} ms = ${cps.toFixed(0)} cycles/s at ${fps.toFixed(1)} fps ` +
    `(${r.frames} frames; per drawn frame worker sim ${per(r.simMs)} ms, snapshots ${per(r.snapMs)} ms, draw ${per(r.drawMs)} ms, panels ${per(r.panelMs)} ms)`
  );
}

interface TraceEvent {
  name: string;
  ph: string;
  ts: number;
}

/** Frames the display compositor drew per second in each run window of `trace`, in run order. */
function displayedFps(trace: { traceEvents: TraceEvent[] }): number[] {
  const ev = trace.traceEvents;
  const at = (name: string) => ev.filter((e) => e.name === name).map((e) => e.ts).sort((a, b) => a - b);
  const starts = at("rato:run-start");
  const ends = at("rato:run-end");
  const swaps = ev.filter((e) => e.ph === "X" && e.name === "Display::DrawAndSwap").map((e) => e.ts);
  return starts.map((a, i) => {
    const z = ends.find((t) => t > a) ?? a;
    const n = swaps.filter((t) => t >= a && t <= z).length;
    return z > a ? n / ((z - a) / 1e6) : 0;
  });
}

for (const { maze, agent, minCycles } of RUNS) {
  const name = agent ? `${maze} (${agent}, sim only)` : maze;
  test(`top speed on ${name}: logs cycles/s and fps, cold and sustained`, async ({ page, browser }, info) => {
    await browser.startTracing(page, { categories: ["viz", "blink.user_timing"] });
    const b = await boot(page, `/?maze=${maze}&seed=1&speed=max&autoplay=1${agent ? `&agent=${agent}` : ""}`);
    // The boot phases (ms since navigation): the module compiled, the run built in the worker,
    // the renderer bound, the app built, the first frame drawn.
    const phases = await page.evaluate((names) => Object.fromEntries(names.map((n) => [n, performance.getEntriesByName(`rato:${n}`)[0]?.startTime ?? null])), BOOT_MARKS);
    const cold = await runToEnd(page);
    const warm: RunTotals[] = [];
    for (let i = 0; i < WARM_RUNS; i++) {
      await page.getByTestId("reset").click();
      await expect(page.getByTestId("cycle")).toHaveText("0");
      await page.getByTestId("play").click();
      warm.push(await runToEnd(page));
    }
    const line = await page.getByTestId("stats").textContent();
    const shown = displayedFps(JSON.parse((await browser.stopTracing()).toString()));
    expect(shown.length, "one rato:run-start / run-end window per run").toBe(WARM_RUNS + 1);
    // Sustained displayed rate: frames over time, summed like the other totals.
    const sumMs = warm.reduce((a, r) => a + r.ms, 0);
    const shownSustained = warm.reduce((a, r, i) => a + shown[i + 1]! * r.ms, 0) / Math.max(sumMs, 1);
    const sum = warm.reduce<RunTotals>(
      (a, r) => ({
        ms: a.ms + r.ms,
        cycles: a.cycles + r.cycles,
        frames: a.frames + r.frames,
        simMs: a.simMs + r.simMs,
        snapMs: a.snapMs + r.snapMs,
        drawMs: a.drawMs + r.drawMs,
        panelMs: a.panelMs + r.panelMs,
      }),
      { ms: 0, cycles: 0, frames: 0, simMs: 0, snapMs: 0, drawMs: 0, panelMs: 0 },
    );
    const build = await page.evaluate(() => window.__rato!.build());
    const tag = `[${info.project.name}, ${build} build] ${name}`;
    const disp = (f: number | undefined) => `; displayed ${(f ?? 0).toFixed(1)} fps`;
    console.log(`${tag} boot (ms since navigation): ${BOOT_MARKS.map((n) => `${n} ${Math.round(phases[n] ?? NaN)}`).join(", ")}; first drawn frame ${Math.round(b.firstFrameMs)}`);
    console.log(`${tag} cold: ${describe(cold)}${disp(shown[0])}`);
    warm.forEach((r, i) => console.log(`${tag} run ${i + 2}: ${describe(r)}${disp(shown[i + 1])}`));
    console.log(
      `${tag} sustained (runs 2–${WARM_RUNS + 1}): ${describe(sum)}${disp(shownSustained)}; stats line at the end "${line}"`,
    );

    const result = {
      project: info.project.name,
      maze: name,
      build,
      repeat: info.repeatEachIndex,
      firstFrameMs: b.firstFrameMs,
      boot: phases,
      cold: { ...cold, ...rates(cold), displayedFps: shown[0] },
      sustained: { ...sum, ...rates(sum), displayedFps: shownSustained },
      runs: warm.map((r, i) => ({ ...r, ...rates(r), displayedFps: shown[i + 1] })),
    };
    info.annotations.push({ type: "throughput", description: JSON.stringify(result) });
    mkdirSync("test-results/perf", { recursive: true });
    writeFileSync(`test-results/perf/${info.project.name}-${maze}${agent ? `-${agent}` : ""}-${info.repeatEachIndex}.json`, JSON.stringify(result));

    for (const r of [cold, ...warm]) expect(r.cycles).toBeGreaterThanOrEqual(minCycles);
    expect(line).toMatch(/^\d+ cycles\/s · \d+ fps$/);
    // Sanity only (the target is 20 000 / 30): a broken scheduler or renderer lands far below.
    // The cold run of the recommended agent lasts only ~0.4 s, most of it the engine's first
    // optimisation of the simulator, so it may draw a single frame: it must draw one, and the
    // frame rate is bounded on the sustained runs.
    for (const r of [cold, sum]) expect(rates(r).cps).toBeGreaterThan(300);
    expect(cold.frames).toBeGreaterThanOrEqual(1);
    expect(rates(sum).fps).toBeGreaterThan(3);
    assertNoErrors(b);
  });
}
