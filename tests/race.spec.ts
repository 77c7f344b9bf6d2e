// Races (issue 16 item 4): up to four agents on the same maze and seed, as robots of one lab or
// as ghosts from the same start, with the results table and the winner.
import { expect, test, type Page } from "@playwright/test";
import { assertNoErrors, boot } from "./helpers";

async function openRace(page: Page, url: string): Promise<ReturnType<typeof boot>> {
  const b = boot(page, url);
  await b;
  await page.getByTestId("race-panel").click();
  await expect(page.getByTestId("race-start")).toBeVisible();
  return b;
}

/** The results table's body rows as text cells. */
async function rows(page: Page): Promise<string[][]> {
  return page.getByTestId("race-results").locator("tr").evaluateAll((trs) =>
    trs.slice(1).map((tr) => Array.from(tr.querySelectorAll("td"), (td) => (td.textContent ?? "").trim())),
  );
}

test("a race of paper against the recommended profile in one lab fills the results table and marks the winner", async ({ page }) => {
  const b = await openRace(page, "/?speed=max");
  // The defaults: paper in lane 1, the recommended profile (first in the picker) in lane 2.
  await expect(page.getByTestId("race-agent-1")).toHaveValue("paper");
  await expect(page.getByTestId("race-agent-2")).toHaveValue("swift");
  await page.getByTestId("race-start").click();
  await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 60_000 });
  await expect(page.getByTestId("race-status")).toHaveText(/race over/);
  const r = await rows(page);
  expect(r.map((c) => c[1]?.replace(" 🏆", ""))).toEqual(["paper", "swift"]);
  // Both robots are in the one lab (grid positions 1 and 2) and both arrive and return.
  const summary = await page.evaluate(() => window.__rato!.summary());
  expect(summary.robots.map((x) => x.agent)).toEqual(["paper", "swift"]);
  for (const row of r) {
    expect(Number(row[2]), `arrival of ${row[1]}`).toBeGreaterThan(0);
    expect(Number(row[3]), `return cycles of ${row[1]}`).toBeGreaterThan(0);
    expect(Number(row[4]), `return ratio of ${row[1]}`).toBeGreaterThanOrEqual(1);
    expect(row[7]).toBe("FINISHED");
  }
  // The winner: the lower penalty score (then the earlier finish).
  const scores = r.map((c) => Number(c[6]));
  const best = scores.indexOf(Math.min(...scores));
  await expect(page.getByTestId("race-winner")).toHaveCount(1);
  expect(r[best]![1]).toContain("🏆");
  assertNoErrors(await b);
});

test("a ghost race puts your own agent against a profile from the same start; one lab needs enough start positions", async ({ page }) => {
  const b = await openRace(page, "/?speed=max&maze=far-target");
  // far-target's grid has one start position: one lab cannot hold two robots, and says so.
  await page.getByTestId("race-start").click();
  await expect(page.getByTestId("error")).toContainText("start grid has 1 position");
  await page.getByTestId("race-agent-1").selectOption("swift");
  await page.getByTestId("race-agent-2").selectOption("user"); // the JavaScript wall follower
  await page.getByTestId("race-ghosts").check();
  await page.getByTestId("race-start").click();
  // The ghost (lane 2) is drawn over the view in its colour while the race runs.
  await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 60_000 });
  const r = await rows(page);
  expect(r.map((c) => c[1]?.replace(" 🏆", ""))).toEqual(["swift", "my agent"]);
  expect(Number(r[0]![2])).toBeGreaterThan(0); // swift arrives
  const ghostPixels = await page.getByTestId("ghost-canvas").evaluate((c) => {
    const cv = c as HTMLCanvasElement;
    const d = cv.getContext("2d")!.getImageData(0, 0, cv.width, cv.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i + 3]! > 0 && d[i + 2]! < 120 && d[i]! > 150) n++; // yellowish
    return n;
  });
  expect(ghostPixels, "the lane-2 ghost's trail and disc").toBeGreaterThan(50);
  // Time travel moves both runs: back to cycle 10, the table shows neither arrived.
  await page.getByTestId("timeline").evaluate((el) => {
    (el as HTMLInputElement).value = "10";
    el.dispatchEvent(new Event("input", { bubbles: true }));
  });
  await page.waitForFunction(() => window.__rato!.cycle() === 10);
  await expect.poll(async () => (await rows(page)).map((c) => c[2])).toEqual(["–", "–"]);
  assertNoErrors(await b);
});
