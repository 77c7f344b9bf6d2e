// The maze editor and library (issue 5): drawing, live validation from Rust, undo, the browser
// library across reloads, export / import, share links, full storage, and a drawn maze run by
// the agent to the end.
import { expect, test, type Page } from "@playwright/test";
import type { EditorTestHandle } from "../web/src/editor/index";
import { boot } from "./helpers";

declare global {
  interface Window {
    __ratoEditor?: EditorTestHandle;
  }
}

async function openEditor(page: Page): Promise<void> {
  await page.getByTestId("edit").click();
  await expect(page.getByTestId("editor-panel")).toBeVisible();
  await expect(page.getByTestId("mode")).toHaveText("Editing");
}

/** Clicks the editing canvas at a lab point. */
async function clickLab(page: Page, x: number, y: number): Promise<void> {
  await page.getByTestId("editor-canvas").scrollIntoViewIfNeeded();
  const css = await page.evaluate(([x, y]) => window.__ratoEditor!.labToCss(x, y), [x, y] as const);
  const box = await page.getByTestId("editor-canvas").boundingBox();
  if (!css || !box) throw new Error("editor canvas not laid out");
  await page.mouse.click(box.x + css[0], box.y + css[1]);
}

const code = (page: Page) => page.evaluate(() => window.__ratoEditor!.shareCode());
const runCode = (page: Page) => page.evaluate(() => window.__ratoEditor!.runShareCode());

async function generate(page: Page, cols: number, rows: number, loops: number, seed: number): Promise<void> {
  await page.getByTestId("editor-cols").fill(String(cols));
  await page.getByTestId("editor-rows").fill(String(rows));
  await page.getByTestId("gen-loops").fill(String(loops));
  await page.getByTestId("gen-seed").fill(String(seed));
  await page.getByTestId("editor-generate").click();
  await expect(page.getByTestId("editor-status")).toHaveText("valid");
}

test("a wall across the only corridor makes the target unreachable; undo restores it", async ({ page }) => {
  await boot(page, "/?maze=long-corridor");
  await openEditor(page);
  const status = page.getByTestId("editor-status");
  await expect(status).toHaveText("valid");
  await expect(page.getByTestId("editor-paths").locator("li")).toHaveCount(1);
  await page.getByTestId("tool-wall").click();
  await clickLab(page, 14, 9); // the cell side x = 14 across the corridor y ∈ [8, 10]
  await expect(status).toHaveText("1 error");
  const issue = page.getByTestId("editor-issues").locator('li[data-code="unreachable"]');
  await expect(issue).toHaveCount(1);
  await expect(issue).toContainText("cannot be reached from start 1");
  await expect(page.getByTestId("editor-paths").locator("li")).toHaveCount(0);
  // A run cannot start on an invalid maze.
  await page.getByTestId("editor-run").click();
  await expect(page.getByTestId("editor-message")).toContainText("cannot be run");
  await expect(page.getByTestId("mode")).toHaveText("Editing");
  await page.getByTestId("editor-undo").click();
  await expect(status).toHaveText("valid");
  await expect(page.getByTestId("editor-issues").locator("li")).toHaveCount(0);
  await page.getByTestId("editor-redo").click();
  await expect(status).toHaveText("1 error");
  await page.keyboard.press("Control+z");
  await expect(status).toHaveText("valid");
});

test("a saved maze is in the library after a reload, beside the built-ins", async ({ page }) => {
  await boot(page);
  await openEditor(page);
  await generate(page, 6, 4, 0, 3);
  await page.getByTestId("editor-name").fill("Playwright maze");
  await page.getByTestId("editor-name").press("Enter");
  await page.getByTestId("library-save").click();
  await expect(page.getByTestId("editor-message")).toContainText("Saved 'Playwright maze'");
  const saved = await code(page);
  await page.reload();
  await page.waitForFunction(() => window.__ratoEditor != null && window.__rato?.firstFrameMs() != null);
  const option = page.getByTestId("maze-select").locator('option[value="my:Playwright maze"]');
  await expect(option).toHaveCount(1);
  await page.getByTestId("maze-select").selectOption("my:Playwright maze");
  await expect.poll(() => runCode(page)).toBe(saved);
  await openEditor(page);
  const entry = page.getByTestId("library-list").locator('li[data-name="Playwright maze"]');
  await expect(entry).toBeVisible();
  await page.getByTestId("editor-clear").click();
  await entry.getByTestId("library-open").click();
  expect(await code(page)).toBe(saved);
});

test("export then import gives the same maze; a failed import keeps the maze", async ({ page }) => {
  await boot(page);
  await openEditor(page);
  await generate(page, 7, 5, 0.2, 11);
  const before = await code(page);
  const wallsBefore = await page.evaluate(() => window.__ratoEditor!.view()!.walls);
  const save = async (testid: string) => {
    const [d] = await Promise.all([page.waitForEvent("download"), page.getByTestId(testid).click()]);
    const fs = await import("node:fs/promises");
    return { name: d.suggestedFilename(), text: await fs.readFile((await d.path())!, "utf8") };
  };
  const lab = await save("export-lab");
  const grid = await save("export-grid");
  const mm = await save("export-micromouse");
  expect(lab.name).toMatch(/_lab\.xml$/);
  expect(lab.text).toContain("<Lab ");
  expect(grid.text).toContain("<Grid>");
  expect(mm.text).toMatch(/^[o+]---/);
  await page.getByTestId("editor-clear").click();
  expect(await code(page)).not.toBe(before);
  const file = (f: { name: string; text: string }) => ({ name: f.name, mimeType: "text/plain", buffer: Buffer.from(f.text) });
  await page.getByTestId("editor-import").setInputFiles([file(lab), file(grid)]);
  await expect(page.getByTestId("editor-message")).toContainText("Imported");
  expect(await code(page)).toBe(before);
  // A broken file: a located error, and the maze in the editor is unchanged.
  await page.getByTestId("editor-import").setInputFiles([file({ name: "bad_lab.xml", text: '<Lab Width="28" Height="14"><Wall' })]);
  await expect(page.getByTestId("editor-message")).toContainText("Import failed");
  await expect(page.getByTestId("editor-message")).toContainText("bad_lab.xml:");
  expect(await code(page)).toBe(before);
  // Micromouse text keeps the walls.
  await page.getByTestId("editor-import").setInputFiles([file(mm)]);
  await expect(page.getByTestId("editor-message")).toContainText("Imported");
  expect(await page.evaluate(() => window.__ratoEditor!.view()!.walls)).toEqual(wallsBefore);
});

test("a shared URL opens the same maze", async ({ page, context }) => {
  await boot(page);
  await openEditor(page);
  await generate(page, 9, 6, 0.1, 42);
  await page.getByTestId("tool-wall").click();
  await clickLab(page, 2, 3);
  const mine = await code(page);
  await page.getByTestId("editor-share").click();
  const link = await page.getByTestId("share-link").inputValue();
  expect(link).toContain("#maze=");
  expect(link.length).toBeLessThan(400);
  const other = await context.newPage();
  await boot(other, link.replace(/^https?:\/\/[^/]+/, ""));
  await expect.poll(() => runCode(other)).toBe(mine);
  await expect(other.getByTestId("error")).toBeHidden();
});

test("unsaved edits survive a reload", async ({ page }) => {
  await boot(page, "/?maze=long-corridor");
  await openEditor(page);
  await clickLab(page, 14, 9);
  await expect(page.getByTestId("editor-status")).toHaveText("1 error");
  const edited = await code(page);
  await page.reload();
  await page.waitForFunction(() => window.__ratoEditor != null && window.__rato?.firstFrameMs() != null);
  await openEditor(page);
  await expect(page.getByTestId("editor-message")).toContainText("unsaved maze from last time");
  expect(await code(page)).toBe(edited);
  await page.getByTestId("editor-from-run").click();
  await expect(page.getByTestId("editor-status")).toHaveText("valid");
});

test("full storage: a clear message and the maze stays in the editor", async ({ page }) => {
  await page.addInitScript(() => {
    const real = Storage.prototype.setItem;
    Storage.prototype.setItem = function (key: string, value: string) {
      if (key.startsWith("ratolab.library")) throw new DOMException("quota", "QuotaExceededError");
      return real.call(this, key, value);
    };
  });
  await boot(page);
  await openEditor(page);
  await generate(page, 5, 5, 0, 9);
  await page.getByTestId("editor-name").fill("Too big");
  await page.getByTestId("editor-name").press("Enter");
  const before = await code(page);
  await page.getByTestId("library-save").click();
  await expect(page.getByTestId("editor-message")).toContainText("storage is full");
  await expect(page.getByTestId("editor-message")).toContainText("still open in the editor");
  expect(await code(page)).toBe(before);
  await expect(page.getByTestId("mode")).toHaveText("Editing");
});

test("the agent plays a drawn maze to FINISHED", async ({ page }) => {
  test.setTimeout(120_000);
  await boot(page, "/?noise=0&speed=max");
  await openEditor(page);
  await page.getByTestId("editor-clear").click();
  await page.getByTestId("editor-cols").fill("5");
  await page.getByTestId("editor-rows").fill("2");
  await page.getByTestId("editor-resize").click();
  // Keep one start: the default grid's five are pulled into the 10 × 4 lab.
  await page.getByTestId("tool-remove-start").click();
  for (let k = 0; k < 8 && (await page.evaluate(() => window.__ratoEditor!.view()!.starts.length)) > 1; k++) {
    const s = await page.evaluate(() => window.__ratoEditor!.view()!.starts.at(-1)!.position);
    await clickLab(page, s.x, s.y);
  }
  await page.getByTestId("tool-start").click();
  const s0 = await page.evaluate(() => window.__ratoEditor!.view()!.starts[0]!.position);
  const from = await page.evaluate(([x, y]) => window.__ratoEditor!.labToCss(x, y), [s0.x, s0.y] as const);
  const to = await page.evaluate(() => window.__ratoEditor!.labToCss(1, 1));
  await page.getByTestId("editor-canvas").scrollIntoViewIfNeeded();
  const box = (await page.getByTestId("editor-canvas").boundingBox())!;
  await page.mouse.move(box.x + from![0], box.y + from![1]);
  await page.mouse.down();
  await page.mouse.move(box.x + to![0], box.y + to![1], { steps: 5 });
  await page.mouse.up();
  await page.getByTestId("tool-target").click();
  await clickLab(page, 9, 1);
  await page.getByTestId("tool-wall").click();
  await clickLab(page, 4, 3); // x = 4 over the top row
  await clickLab(page, 6, 1); // x = 6 over the bottom row: the route winds up and down
  const v = await page.evaluate(() => window.__ratoEditor!.view()!);
  expect(v.starts).toEqual([{ position: { x: 1, y: 1 }, heading_deg: 0 }]);
  expect(v.targets[0]!.center).toEqual({ x: 9, y: 1 });
  expect(v.walls).toHaveLength(2);
  await expect(page.getByTestId("editor-status")).toHaveText("valid");
  const drawn = await code(page);
  await page.getByTestId("editor-run").click();
  await expect(page.getByTestId("mode")).toHaveText("Idle");
  expect(await runCode(page)).toBe(drawn);
  await page.getByTestId("play").click();
  await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 90_000 });
  await expect(page.getByTestId("result")).toHaveAttribute("data-outcome", "success");
});
