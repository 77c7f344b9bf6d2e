// Determinism across targets: the same maze, seed, agent and noise give the same state digest
// natively (the rato-wasm `digest` example, run with cargo) and in the browser (WASM).
import { execFileSync } from "node:child_process";
import { expect, test } from "@playwright/test";
import { boot } from "./helpers";

const CYCLES = 400;

for (const seed of [1, 7]) {
  test(`seed ${seed}: native and WASM digests agree after ${CYCLES} cycles`, async ({ page }) => {
    test.setTimeout(600_000); // `cargo run` may have to build the native example first
    const out = execFileSync(
      "cargo",
      ["run", "-q", "-p", "rato-wasm", "--example", "digest", "--", "mazes/default-lab.xml", "mazes/default-grid.xml", String(seed), String(CYCLES), "paper", "1"],
      { encoding: "utf8", timeout: 600_000 },
    );
    const native = [...out.matchAll(/cycle (\d+) digest ([0-9a-f]{16})/g)].map((m) => ({ cycle: Number(m[1]), digest: m[2] }));
    expect(native.length, out).toBe(2);
    await boot(page, `/?maze=default&seed=${seed}&noise=1&agent=paper`);
    const d0 = await page.evaluate(() => ({ cycle: window.__rato!.cycle(), digest: window.__rato!.digest() }));
    expect(d0).toEqual(native[0]);
    await page.getByTestId("step-count").fill(String(CYCLES));
    await page.getByTestId("step-n").click();
    await page.waitForFunction((n) => window.__rato!.cycle() >= n || window.__rato!.mode() === "Finished", native[1]!.cycle);
    const d1 = await page.evaluate(() => ({ cycle: window.__rato!.cycle(), digest: window.__rato!.digest() }));
    console.log(`seed ${seed}: native ${JSON.stringify(native)} wasm ${JSON.stringify([d0, d1])}`);
    expect(d1).toEqual(native[1]);
    // Checkpoints in WASM (issue 14): back to cycle c (a keyframe restored, the rest
    // re-simulated), then k cycles on: the uninterrupted native run's digest at c + k.
    const c = 150;
    await page.getByTestId("timeline").evaluate((el, v) => {
      (el as HTMLInputElement).value = String(v);
      el.dispatchEvent(new Event("input", { bubbles: true }));
    }, c);
    await page.waitForFunction((n) => window.__rato!.cycle() === n, c);
    await page.getByTestId("step-count").fill(String(CYCLES - c));
    await page.getByTestId("step-n").click();
    await page.waitForFunction((n) => window.__rato!.cycle() === n, CYCLES);
    expect(await page.evaluate(() => ({ cycle: window.__rato!.cycle(), digest: window.__rato!.digest() }))).toEqual(native[1]);
  });
}
