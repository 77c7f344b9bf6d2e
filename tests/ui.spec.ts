// The page's second edition (issue 13): outcome lines and their reasons, links that survive a
// reload, the editor's SimTime, the help overlay, themes, the page's accessibility (axe-core),
// the keyboard, and the view fitted to the lab. Small mazes and few cycles: cheap in CI.
import AxeBuilder from "@axe-core/playwright";
import { expect, test, type Page } from "@playwright/test";
import type { EditorTestHandle } from "../web/src/editor/index";
import { assertNoErrors, boot } from "./helpers";

declare global {
  interface Window {
    __ratoEditor?: EditorTestHandle;
  }
}

const finished = (page: Page, timeout = 60_000) =>
  page.waitForFunction(() => window.__rato!.mode() === "Finished", null, { timeout });

async function openEditor(page: Page): Promise<void> {
  await page.getByTestId("edit").click();
  await expect(page.getByTestId("editor-panel")).toBeVisible();
  await expect(page.getByTestId("mode")).toHaveText("Editing");
}

async function generate(page: Page, cols: number, rows: number, seed: number): Promise<void> {
  await page.getByTestId("editor-cols").fill(String(cols));
  await page.getByTestId("editor-rows").fill(String(rows));
  await page.getByTestId("gen-loops").fill("0.1");
  await page.getByTestId("gen-seed").fill(String(seed));
  await page.getByTestId("editor-generate").click();
  await expect(page.getByTestId("editor-status")).toHaveText("valid");
}

/** The serious and critical axe-core violations of the page as it is now. */
async function seriousViolations(page: Page): Promise<string[]> {
  const r = await new AxeBuilder({ page }).analyze();
  return r.violations
    .filter((v) => v.impact === "serious" || v.impact === "critical")
    .map((v) => `${v.id} (${v.impact}): ${v.nodes.map((n) => n.target.join(" ")).join(", ")}`);
}

test("success: the outcome line names it with the return ratio, announces it, and Reset clears it and the stats", async ({ page }) => {
  const b = await boot(page, "/?maze=default&seed=1&speed=max&autoplay=1");
  await finished(page);
  await expect(page.getByTestId("result")).toHaveAttribute("data-outcome", "success");
  await expect(page.getByTestId("result")).toContainText(/success.*home reached.*× the fastest possible/);
  await expect(page.getByTestId("announce")).toContainText("success");
  await expect(page.getByTestId("stats")).toContainText(/\d+ cycles\/s/);
  await expect(page.getByTestId("view-summary")).toContainText("Maze default, 28 × 14 units");
  await expect(page.getByTestId("score-help")).toContainText("lower is better");
  // States keep their numbers; the current one is marked and explained.
  const current = page.locator("[data-testid=agent-states] li.current");
  await expect(current).toHaveAttribute("aria-current", "step");
  await expect(current).toContainText("7 FINISHED");
  expect(await current.getAttribute("title")).toMatch(/Home reached/);
  await page.getByTestId("reset").click();
  await expect(page.getByTestId("result")).toHaveText("");
  await expect(page.getByTestId("stats")).toHaveText("– cycles/s · – fps");
  assertNoErrors(b);
});

test("a detected unreachable target is a correct outcome, not a failure", async ({ page }) => {
  test.setTimeout(120_000);
  await boot(page, "/?maze=unreachable-target&seed=1&speed=max&autoplay=1");
  await finished(page, 100_000);
  await expect(page.getByTestId("result")).toHaveAttribute("data-outcome", "unreachable");
  await expect(page.getByTestId("result")).toContainText("target unreachable, detected correctly");
});

test("a time-out names the phase, and the panels agree that the run ended", async ({ page }) => {
  await boot(page, "/?noise=0&speed=max");
  await openEditor(page);
  await generate(page, 6, 4, 3);
  await page.getByTestId("editor-simtime").fill("60");
  await page.getByTestId("editor-simtime").dispatchEvent("change");
  await page.getByTestId("editor-run").click();
  await expect(page.getByTestId("sim-time")).toHaveText("60");
  await page.getByTestId("play").click();
  await finished(page);
  await expect(page.getByTestId("result")).toHaveAttribute("data-outcome", /timeout|stuck/);
  await expect(page.getByTestId("result")).toContainText("while exploring");
  await expect(page.getByTestId("sim-state")).toContainText("ended by time limit");
  await expect(page.getByTestId("agent-state")).toContainText("(stopped)");
});

test("an editor 16 × 16 maze gets the micromouse SimTime and finishes with the recommended agent", async ({ page }) => {
  test.setTimeout(150_000);
  await boot(page, "/?noise=0&speed=max");
  await expect(page.getByTestId("agent-select")).toHaveValue("swift");
  await openEditor(page);
  await generate(page, 16, 16, 7);
  await expect(page.getByTestId("editor-simtime")).toHaveValue("12000");
  await page.getByTestId("editor-run").click();
  await expect(page.getByTestId("sim-time")).toHaveText("12000");
  // The view takes the square lab's shape.
  const box = (await page.getByTestId("canvas").boundingBox())!;
  expect(Math.abs(box.width / box.height - 1)).toBeLessThan(0.02);
  await page.getByTestId("play").click();
  await finished(page, 120_000);
  await expect(page.getByTestId("result")).toHaveAttribute("data-outcome", "success");
});

test("links survive a reload: shared, library, opened file; the picker is never blank", async ({ page }) => {
  // A shared link (the editor's Run puts the maze in the fragment).
  const b = await boot(page, "/?noise=0&seed=4");
  await openEditor(page);
  await generate(page, 5, 3, 2);
  const shared = await page.evaluate(() => window.__ratoEditor!.shareCode()!);
  await page.getByTestId("editor-run").click();
  await expect(page.getByTestId("mode")).toHaveText("Idle");
  expect(page.url()).toContain("maze=shared");
  await page.reload();
  await page.waitForFunction(() => window.__rato?.firstFrameMs() != null);
  await page.waitForFunction((c) => window.__ratoEditor!.runShareCode() === c, shared);
  await expect(page.getByTestId("error")).toBeHidden();
  await expect(page.getByTestId("seed")).toHaveValue("4");
  await expect(page.getByTestId("maze-select")).toHaveValue("shared");
  // … and joined the library.
  await expect(page.locator("[data-testid=library-group] option")).toContainText(["shared 1"]);

  // An opened micromouse file.
  const text = ["o---o---o", "|     G |", "o   o   o", "| S     |", "o---o---o", ""].join("\n");
  await page.getByTestId("file-open").setInputFiles({ name: "tiny.txt", mimeType: "text/plain", buffer: Buffer.from(text) });
  await expect(page.getByTestId("maze-select")).toHaveValue("file:tiny.txt");
  expect(page.url()).toContain("maze=file%3Atiny.txt");
  await page.reload();
  await page.waitForFunction(() => window.__rato?.firstFrameMs() != null);
  await expect(page.getByTestId("maze-select")).toHaveValue("file:tiny.txt");
  await expect(page.getByTestId("error")).toBeHidden();
  await expect(page.getByTestId("view-summary")).toContainText("4 × 4 units");
  assertNoErrors(b);
});

test("help overlay opens with ? and closes with Escape; Escape closes the editor", async ({ page }) => {
  await boot(page);
  await page.keyboard.press("?");
  await expect(page.getByTestId("help-overlay")).toBeVisible();
  await expect(page.locator("#help-agents li").first()).toContainText("swift (recommended, the default)");
  await expect(page.locator("#help-states li")).toHaveCount(8);
  await page.keyboard.press("Escape");
  await expect(page.getByTestId("help-overlay")).toBeHidden();
  await openEditor(page);
  // The tools are reachable from the keyboard: focus one and pick another with the arrows.
  await page.locator("[data-testid=tool-wall] input").focus();
  await page.keyboard.press("ArrowRight");
  await expect(page.locator("[data-testid=tool-erase] input")).toBeChecked();
  await page.keyboard.press("Escape");
  await expect(page.getByTestId("mode")).toHaveText("Idle");
  await expect(page.getByTestId("editor-panel")).toBeHidden();
});

test("the dark theme darkens the page and survives a reload", async ({ page }) => {
  await boot(page);
  const bg = () => page.evaluate(() => getComputedStyle(document.documentElement).backgroundColor);
  const light = await bg();
  await page.getByTestId("theme-toggle").click();
  await expect(page.locator("html")).toHaveAttribute("data-theme", "dark");
  const dark = await bg();
  // The page background's pixels: light vs dark (from a screenshot of a bare corner).
  const lum = (css: string) => {
    const [r, g, b] = css.match(/\d+/g)!.map(Number);
    return 0.2126 * r! + 0.7152 * g! + 0.0722 * b!;
  };
  expect(lum(light)).toBeGreaterThan(200);
  expect(lum(dark)).toBeLessThan(40);
  const png = await page.screenshot({ clip: { x: 2, y: 600, width: 4, height: 4 } });
  const pixel = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement("canvas");
    [c.width, c.height] = [img.width, img.height];
    const ctx = c.getContext("2d")!;
    ctx.drawImage(img, 0, 0);
    return Array.from(ctx.getImageData(1, 1, 1, 1).data);
  }, png.toString("base64"));
  expect(lum(`rgb(${pixel.slice(0, 3).join(",")})`)).toBeLessThan(40);
  await page.reload();
  await expect(page.locator("html")).toHaveAttribute("data-theme", "dark");
});

test("axe-core: no serious or critical violations on the run view and the editor", async ({ page }) => {
  await boot(page);
  expect(await seriousViolations(page)).toEqual([]);
  await openEditor(page);
  expect(await seriousViolations(page)).toEqual([]);
});

test("the toolbar keeps one line at 1280 px; on a phone it collapses", async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await boot(page);
  const h1 = (await page.locator("header.bar").boundingBox())!.height;
  expect(h1).toBeLessThan(56);
  await page.setViewportSize({ width: 390, height: 800 });
  await expect(page.locator("#controls")).toBeHidden();
  const h2 = (await page.locator("header.bar").boundingBox())!.height;
  expect(h2).toBeLessThan(60);
  await page.locator("#controls-toggle").click();
  await expect(page.getByTestId("play")).toBeVisible();
});

test("zoom changes the drawn scale and Fit restores it", async ({ page }) => {
  await boot(page);
  const scale = () => page.evaluate(() => window.__rato!.viewScale());
  const s0 = await scale();
  expect(s0).toBeGreaterThan(0);
  await page.getByTestId("zoom-in").click();
  await page.waitForFunction((s) => window.__rato!.viewScale() > s * 1.4, s0);
  await page.keyboard.press("+");
  await page.waitForFunction((s) => window.__rato!.viewScale() > s * 2.2, s0);
  await page.getByTestId("zoom-fit").click();
  await page.waitForFunction((s) => Math.abs(window.__rato!.viewScale() - s) < 1e-6, s0);
});

test("the contest gallery: a real maze with its origin, whose link survives a reload", async ({ page }) => {
  await boot(page);
  const options = page.locator("[data-testid=gallery-group] option");
  await expect(options).toHaveCount(12);
  expect(await options.filter({ hasText: "Japan 2015 expert final" }).getAttribute("title")).toContain("2015");
  await page.getByTestId("maze-select").selectOption("gallery:japan2015-ef");
  await expect(page.getByTestId("sim-time")).toHaveText("12000");
  await page.reload();
  await page.waitForFunction(() => window.__rato?.firstFrameMs() != null);
  await expect(page.getByTestId("maze-select")).toHaveValue("gallery:japan2015-ef");
  await expect(page.getByTestId("view-summary")).toContainText("32 × 32 units");
});
