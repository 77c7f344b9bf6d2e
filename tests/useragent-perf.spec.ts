// Speed of user agents in the simulation worker (issue 16 item 5): the JavaScript wall follower
// (target ≥ 50 000 cycles/s) and the Python one after loading (≥ 2 000 cycles/s), simulation
// plus agent, no drawing: the worker's own simulating time (`stats().run.simMs`, the ms it spent
// in its cycle loop, which the app's drawing does not enter). Each template runs at speed=max
// on unreachable-target (the wall follower never finds the walled-off target, so every run is
// the maze's 5 000 cycles) RUNS times (Reset between; the first run includes the engine's
// tier-up); the median is logged and written to test-results/perf/useragent-*.json. The figures
// depend on the machine: only sane lower bounds far below the targets are asserted.
import { mkdirSync, writeFileSync } from "node:fs";
import { expect, test, type Page } from "@playwright/test";
import { assertNoErrors, boot } from "./helpers";

const RUNS = 3;
const APP = `http://127.0.0.1:${process.env.RATO_TEST_PORT ?? 4173}`;

function median(v: number[]): number {
  const s = [...v].sort((a, b) => a - b);
  return s[Math.floor(s.length / 2)] ?? 0;
}

async function measure(page: Page, language: "javascript" | "python", floor: number, info: { project: string }): Promise<void> {
  await page.route((u) => !u.href.startsWith(APP) && !u.href.startsWith("blob:") && !u.href.startsWith("data:"), (r) => r.abort());
  const b = boot(page, "/?maze=unreachable-target&speed=max");
  await b;
  await page.getByTestId("agent-panel").click();
  await expect(page.getByTestId("agent-code").locator(".cm-content")).toBeVisible();
  await page.getByTestId("agent-language").selectOption(language);
  await page.getByTestId("agent-template").selectOption({ index: 0 }); // the wall follower
  await page.getByTestId("agent-template-load").click();
  const rates: number[] = [];
  const cycles: number[] = [];
  const totals = () => page.evaluate(() => ({ ...window.__rato!.stats().run }));
  for (let i = 0; i < RUNS; i++) {
    let before = { cycles: 0, simMs: 0 };
    if (i === 0) await page.getByTestId("agent-run").click();
    else {
      await page.getByTestId("reset").click();
      await expect(page.getByTestId("mode")).not.toHaveText("Finished");
      before = await totals();
      await page.getByTestId("play").click();
    }
    await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 120_000 });
    const after = await totals();
    const run = { cycles: after.cycles - before.cycles, simMs: after.simMs - before.simMs };
    expect(run.cycles, "the whole run").toBeGreaterThanOrEqual(4900);
    rates.push(run.cycles / (run.simMs / 1000));
    cycles.push(run.cycles);
  }
  const cps = median(rates);
  const line = `${language} wall follower: ${rates.map((r) => r.toFixed(0)).join(", ")} cycles/s (median ${cps.toFixed(0)}) over ${cycles.join(", ")} cycles`;
  console.log(`[${info.project}] ${line}`);
  mkdirSync("test-results/perf", { recursive: true });
  writeFileSync(`test-results/perf/useragent-${language}-${info.project}.json`, JSON.stringify({ language, project: info.project, rates, median: cps, cycles }, null, 2));
  expect(cps).toBeGreaterThan(floor);
  assertNoErrors(await b);
}

test("the JavaScript wall follower's cycles per second in the worker", async ({ page }, info) => {
  await measure(page, "javascript", 5_000, { project: info.project.name });
});

test("the Python wall follower's cycles per second in the worker, after loading", async ({ page }, info) => {
  test.setTimeout(180_000);
  await measure(page, "python", 200, { project: info.project.name });
});
