// Smoke tests of the built app in Debian Chromium, once per backend project (WebGL2, WebGPU).
import { expect, test } from "@playwright/test";
import { assertNoErrors, boot, cycle, expectedBackend, labPixels, near, redrawn } from "./helpers";

/** A point inside the first wall of the lab (its corner average) and a free cell centre. */
async function wallAndFloorPoints(page: import("@playwright/test").Page): Promise<{ wall: [number, number]; floor: [number, number] }> {
  return page.evaluate(() => {
    const w = window.__rato!.walls();
    // [height, n, x0, y0, ...]: the first wall of height > 0 with 4 corners (a bar).
    let i = 0;
    while (i < w.length) {
      const n = w[i + 1]!;
      if (w[i]! > 0 && n === 4) {
        let x = 0;
        let y = 0;
        for (let k = 0; k < n; k++) {
          x += w[i + 2 + 2 * k]!;
          y += w[i + 3 + 2 * k]!;
        }
        return { wall: [x / n, y / n] as [number, number], floor: [1, 13] as [number, number] };
      }
      i += 2 + 2 * n;
    }
    throw new Error("no bar wall in the lab");
  });
}

/** The palette's wall, floor and background colours (RGBA). */
function labColors(page: import("@playwright/test").Page): Promise<{ wall: number[]; floor: number[]; background: number[] }> {
  return page.evaluate(() => ({
    wall: window.__rato!.palette("wall"),
    floor: window.__rato!.palette("floor"),
    background: window.__rato!.palette("background"),
  }));
}

test("loads with no console errors, shows the backend and draws walls and floor", async ({ page }, info) => {
  const b = await boot(page);
  info.annotations.push({ type: "first-frame-ms", description: b.firstFrameMs.toFixed(0) });
  console.log(`[${info.project.name}] first rendered frame ${b.firstFrameMs.toFixed(0)} ms after navigation`);
  await expect(page.getByTestId("backend")).toHaveText(expectedBackend(info));
  await expect(page.getByTestId("maze-select")).toHaveValue("default");
  await expect(page.getByTestId("error")).toBeHidden();
  // A figure, not a pass/fail line (it depends on the machine's load): the perf report keeps
  // it; here only that the mark exists and is sane.
  expect(b.firstFrameMs).toBeGreaterThan(0);
  expect(await page.evaluate(() => performance.getEntriesByName("rato:first-frame").length)).toBe(1);

  const { wall, floor } = await wallAndFloorPoints(page);
  const colors = await labColors(page);
  // The occupancy map (drawn under the true walls) is switched off so the floor is bare.
  await redrawn(page, () => page.getByTestId("layer-occupancy").uncheck());
  const [w, f, outside] = await labPixels(page, [wall, floor, [-0.1, 7]]);
  expect(near(w!, colors.wall), `wall at ${wall}: ${w} vs ${colors.wall}`).toBe(true);
  expect(near(f!, colors.floor), `floor at ${floor}: ${f} vs ${colors.floor}`).toBe(true);
  expect(near(outside!, colors.background), `outside: ${outside}`).toBe(true);
  assertNoErrors(b);
});

test.describe("on a high-DPI screen", () => {
  test.use({ deviceScaleFactor: 2 });

  test("the canvas has twice the device pixels and walls, floor and margin stay where they are", async ({ page }) => {
    const b = await boot(page);
    const size = await page.getByTestId("canvas").evaluate((c) => {
      const canvas = c as HTMLCanvasElement;
      return { w: canvas.width, h: canvas.height, cw: canvas.clientWidth, ch: canvas.clientHeight, dpr: window.devicePixelRatio };
    });
    expect(size.dpr).toBe(2);
    expect(size.w).toBe(Math.round(size.cw * 2));
    expect(size.h).toBe(Math.round(size.ch * 2));
    const { wall, floor } = await wallAndFloorPoints(page);
    const colors = await labColors(page);
    await redrawn(page, () => page.getByTestId("layer-occupancy").uncheck());
    // Beside the left edge: the margin outside, bare floor a few pixels inside the border.
    const [w, f, outside, edgeIn] = await labPixels(page, [wall, floor, [-0.1, 7], [0.2, 7]]);
    expect(near(w!, colors.wall), `wall at ${wall}: ${w}`).toBe(true);
    expect(near(f!, colors.floor), `floor at ${floor}: ${f}`).toBe(true);
    expect(near(outside!, colors.background), `outside: ${outside}`).toBe(true);
    expect(near(edgeIn!, colors.floor), `just inside the border: ${edgeIn}`).toBe(true);
    assertNoErrors(b);
  });
});

test("Step runs exactly one cycle (button and → key)", async ({ page }) => {
  const b = await boot(page);
  expect(await cycle(page)).toBe(0);
  await page.getByTestId("step").click();
  await expect(page.getByTestId("cycle")).toHaveText("1");
  await page.getByTestId("step").click();
  await expect(page.getByTestId("cycle")).toHaveText("2");
  await page.locator("body").press("ArrowRight");
  await expect(page.getByTestId("cycle")).toHaveText("3");
  await expect(page.getByTestId("mode")).toHaveText("Paused");
  await page.getByTestId("reset").click();
  await expect(page.getByTestId("cycle")).toHaveText("0");
  await expect(page.getByTestId("mode")).toHaveText("Idle");
  assertNoErrors(b);
});

test("the lab's static parts are built once per run and view: stepping reuses them, walls, zoom and a new maze rebuild them", async ({ page }) => {
  const b = await boot(page, "/?maze=default&seed=1");
  const builds = () => page.evaluate(() => window.__rato!.staticBuilds());
  const b0 = await builds();
  expect(b0).toBeGreaterThanOrEqual(1);
  for (let i = 0; i < 3; i++) await redrawn(page, () => page.getByTestId("step-n").click());
  expect(await builds(), "frames of one run and view").toBe(b0);
  await redrawn(page, () => page.getByTestId("layer-walls").click());
  expect(await builds(), "walls off").toBe(b0 + 1);
  await redrawn(page, () => page.getByTestId("layer-occupancy").click());
  expect(await builds(), "a live layer off").toBe(b0 + 1);
  await redrawn(page, () => page.getByTestId("zoom-in").click());
  expect(await builds(), "zoomed").toBe(b0 + 2);
  // A new maze is fitted (another aspect ratio, zoom back to 1): built at least once more.
  await redrawn(page, () => page.getByTestId("maze-select").selectOption("far-target"));
  await expect.poll(builds, { message: "another maze" }).toBeGreaterThanOrEqual(b0 + 3);
  await page.waitForTimeout(300);
  const b1 = await builds();
  for (let i = 0; i < 2; i++) await redrawn(page, () => page.getByTestId("step-n").click());
  expect(await builds(), "frames of the new run").toBe(b1);
  assertNoErrors(b);
});

test("the default maze at top speed reaches FINISHED with success", async ({ page }, info) => {
  const b = await boot(page, "/?maze=default&seed=1&speed=max&autoplay=1");
  await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 60_000 });
  await expect(page.getByTestId("agent-state")).toHaveText("FINISHED");
  await expect(page.getByTestId("result")).toHaveAttribute("data-outcome", "success");
  const s = await page.evaluate(() => window.__rato!.stats());
  const line = await page.getByTestId("stats").textContent();
  console.log(
    `[${info.project.name}] run: ${s.run.cycles} cycles in ${s.run.ms.toFixed(0)} ms = ${s.run.cps.toFixed(0)} cycles/s at ${s.run.fps.toFixed(1)} fps; stats line "${line}"`,
  );
  info.annotations.push({ type: "run", description: JSON.stringify(s.run) });
  expect(line).toMatch(/\d+ cycles\/s · \d+ fps/);
  // The live plot holds every one of the last 400 cycles, though each drawn frame ran many.
  const cycles = await page.evaluate(() => window.__rato!.plotCycles());
  const end = await page.evaluate(() => window.__rato!.cycle());
  expect(cycles.length).toBe(Math.min(400, end + 1));
  expect(cycles[cycles.length - 1]).toBe(end);
  expect(cycles.every((c, i) => i === 0 || c === cycles[i - 1]! + 1)).toBe(true);
  assertNoErrors(b);
});

test("picking another maze redraws", async ({ page }) => {
  const b = await boot(page);
  const options = await page.getByTestId("maze-select").locator("option").evaluateAll((os) => os.map((o) => (o as HTMLOptionElement).value));
  expect(options.length, `mazes: ${options}`).toBeGreaterThan(1);
  const other = options.find((o) => o !== "default")!;
  const before = await page.getByTestId("canvas").screenshot();
  await redrawn(page, () => page.getByTestId("maze-select").selectOption(other));
  await expect(page.getByTestId("error")).toBeHidden();
  await expect(page.getByTestId("cycle")).toHaveText("0");
  const after = await page.getByTestId("canvas").screenshot();
  expect(after.equals(before)).toBe(false);
  expect(page.url()).toContain(`maze=${encodeURIComponent(other)}`);
  await page.getByTestId("step").click();
  await expect(page.getByTestId("cycle")).toHaveText("1");
  assertNoErrors(b);
});

test("a malformed XML shows the located error while the previous maze keeps working", async ({ page }) => {
  const b = await boot(page);
  await page.getByTestId("step").click();
  await expect(page.getByTestId("cycle")).toHaveText("1");
  const bad = '<Lab Name="broken" Width="10" Height="10">\n  <Wall Height="1">\n    <Corner X="1" Y="1"/>\n  </Wal>\n</Lab>\n';
  await page.getByTestId("file-open").setInputFiles({ name: "broken-lab.xml", mimeType: "text/xml", buffer: Buffer.from(bad) });
  await expect(page.getByTestId("error")).toBeVisible();
  await expect(page.getByTestId("error")).toContainText(/broken-lab\.xml:\d+:\d+: error: /);
  await expect(page.getByTestId("maze-select")).toHaveValue("default");
  await expect(page.getByTestId("cycle")).toHaveText("1");
  await page.getByTestId("step").click();
  await expect(page.getByTestId("cycle")).toHaveText("2");
  assertNoErrors(b);
});

test("a failure in the simulation worker is reported in the banner, not a hang", async ({ page }) => {
  const b = await boot(page);
  const worker = page.workers()[0];
  expect(worker, "the simulation worker").toBeDefined();
  // An uncaught error inside the worker, as a crash there would raise.
  await worker!.evaluate(() => void setTimeout(() => { throw new Error("boom in the worker"); }));
  await expect(page.getByTestId("error")).toBeVisible();
  await expect(page.getByTestId("error")).toContainText(/simulation worker failed.*boom in the worker/);
  // Commands no longer reach a dead worker, and nothing throws on the page.
  await page.getByTestId("step").click();
  expect(b.errors.filter((e) => e.startsWith("pageerror")), b.errors.join("\n")).toEqual([]);
});
