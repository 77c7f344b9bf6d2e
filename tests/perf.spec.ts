// Sustained top-speed throughput (issue 4's target: ≥ 5 000 cycles/s while drawing ≥ 30 fps):
// the longest built-in runs at speed=max from Play to FINISHED, in each backend project. The
// figures depend on the machine (headless Chromium draws with SwiftShader on the CPU), so they
// are logged and attached, and only sane lower bounds far below the target are asserted. Each
// maze runs twice on one page: cold (right after loading) and warm (after Reset). The
// simulation runs in a Web Worker: "sim" is the worker's simulating time per drawn frame (it
// overlaps drawing), "draw" and "panels" are the main thread's.
import { expect, test } from "@playwright/test";
import { assertNoErrors, boot } from "./helpers";

/** far-target: ~3 750 cycles (there and back); unreachable-target: the full SimTime of 5 000. */
const RUNS = [
  { maze: "far-target", minCycles: 3000 },
  { maze: "unreachable-target", minCycles: 5000 },
];

for (const { maze, minCycles } of RUNS) {
  test(`sustained top speed on ${maze}: logs cycles/s and fps`, async ({ page }, info) => {
    const b = await boot(page, `/?maze=${maze}&seed=1&speed=max&autoplay=1`);
    // "cold": the first run right after loading (the WASM code still tiering up, the GPU
    // pipelines new); "warm": the same run again after Reset on the same page.
    for (const phase of ["cold", "warm"] as const) {
      if (phase === "warm") {
        await page.getByTestId("reset").click();
        await expect(page.getByTestId("cycle")).toHaveText("0");
        await page.getByTestId("play").click();
      }
      await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 80_000 });
      const s = await page.evaluate(() => window.__rato!.stats());
      const r = s.run;
      const per = (ms: number) => (r.frames > 0 ? ms / r.frames : 0).toFixed(1);
      const line = await page.getByTestId("stats").textContent();
      console.log(
        `[${info.project.name}] ${maze} (${phase}): ${r.cycles} cycles in ${r.ms.toFixed(0)} ms = ${r.cps.toFixed(0)} cycles/s at ${r.fps.toFixed(1)} fps ` +
          `(${r.frames} frames; per drawn frame worker sim ${per(r.simMs)} ms, draw ${per(r.drawMs)} ms, panels ${per(r.panelMs)} ms; peak ${s.peakCps.toFixed(0)} cycles/s); stats line "${line}"`,
      );
      info.annotations.push({ type: "throughput", description: JSON.stringify({ maze, phase, ...r, peakCps: s.peakCps }) });
      expect(r.cycles).toBeGreaterThanOrEqual(minCycles);
      expect(line).toMatch(/^\d+ cycles\/s · \d+ fps$/);
      // Sanity only (the target is 5 000 / 30): a broken scheduler or renderer lands far below.
      expect(r.cps).toBeGreaterThan(300);
      expect(r.fps).toBeGreaterThan(3);
    }
    assertNoErrors(b);
  });
}
