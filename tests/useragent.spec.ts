// The agent panel: the user's own JavaScript and Python agents run in the simulation worker,
// draw in their own frame, and fail with located errors without losing the code or the page.
// Every request outside the app's own server is refused, so Pyodide comes from the built app.
import { expect, test, type Page } from "@playwright/test";
import { JS_REACTIVE, PY_REACTIVE } from "./agents";
import { assertNoErrors, boot, labPixels, near } from "./helpers";

const APP = `http://127.0.0.1:${process.env.RATO_TEST_PORT ?? 4173}`;

async function open(page: Page, url = "/?speed=max"): Promise<ReturnType<typeof boot>> {
  await page.route((u) => !u.href.startsWith(APP) && !u.href.startsWith("blob:") && !u.href.startsWith("data:"), (r) => r.abort());
  const b = boot(page, url);
  await b;
  await page.getByTestId("agent-panel").click();
  await expect(page.getByTestId("agent-code").locator(".cm-content")).toBeVisible();
  return b;
}

/** Replaces the editor's text (as if typed, in one input event). */
async function setCode(page: Page, code: string): Promise<void> {
  await page.getByTestId("agent-code").locator(".cm-content").click();
  await page.keyboard.press("ControlOrMeta+A");
  await page.keyboard.insertText(code);
}

async function editorText(page: Page): Promise<string> {
  return page.getByTestId("agent-code").locator(".cm-content").evaluate((e) => (e as HTMLElement).innerText);
}

const robot = (page: Page) => page.evaluate(() => window.__rato!.summary().robots[0]!);

test("the JavaScript wall follower template runs in the worker and reaches the default maze's target", async ({ page }) => {
  const b = await open(page);
  expect(await editorText(page)).toContain("Left-hand wall follower");
  await page.getByTestId("agent-run").click();
  await expect(page.getByTestId("agent-select")).toHaveValue("user");
  await page.waitForFunction(() => window.__rato!.summary().robots[0]!.visited, null, { timeout: 60_000 });
  const r = await robot(page);
  expect(r.agent).toBe("user");
  expect(r.true_pose.x).toBeGreaterThan(20); // the default target is at (25, 7), the start at (5, 7)
  assertNoErrors(await b);
});

test("what the agent draws appears in its colour, in its own frame, and the layer toggles it", async ({ page }) => {
  await open(page, "/");
  await setCode(page, [
    "export function step(m) {",
    "  if (m.time === 0) draw.cell(0, 4, 'rgb(255, 0, 255)');",
    "  return { left: 0, right: 0 };",
    "}",
  ].join("\n"));
  await page.getByTestId("agent-run").click();
  await page.getByTestId("pause").click();
  await page.getByTestId("step").click();
  await expect(page.getByTestId("mode")).toHaveText("Paused");
  // The default start is (5, 7): the agent-frame point (0, 4) is lab point (5, 11), the centre
  // of the cell drawn
  // (away from the robot's IR cones, which are drawn over it).
  const [on] = await labPixels(page, [[5.3, 11.3]]);
  expect(near(on!, [255, 0, 255]), `drawn cell: ${on}`).toBe(true);
  await page.getByTestId("layer-drawing").uncheck();
  await page.waitForTimeout(200);
  const [off] = await labPixels(page, [[5.3, 11.3]]);
  expect(near(off!, [255, 0, 255]), `layer off: ${off}`).toBe(false);
});

test("a syntax error is shown located and marked; the code survives a reload", async ({ page }) => {
  await open(page, "/");
  await setCode(page, "export function step(m) {\n  return { left: 0.1, right: 0.1 };\n  let = ;\n}\n");
  await page.getByTestId("agent-run").click();
  await expect(page.getByTestId("error")).toContainText("agent.js:3:");
  await expect(page.getByTestId("agent-code").locator(".cm-lint-marker-error")).toHaveCount(1);
  await page.reload();
  await page.waitForFunction(() => window.__rato?.firstFrameMs() != null);
  await page.getByTestId("agent-panel").click();
  await expect(page.getByTestId("agent-code").locator(".cm-content")).toContainText("let = ;");
});

test("an exception in step names its line; an endless loop is stopped and the page still steps the built-in agent", async ({ page }) => {
  await open(page, "/");
  await setCode(page, "export function step(m) {\n  if (m.time > 3) {\n    throw new Error('boom');\n  }\n  return { left: 0.1, right: 0.1 };\n}\n");
  await page.getByTestId("agent-run").click();
  await expect(page.getByTestId("error")).toContainText("agent.js:3:");
  await expect(page.getByTestId("error")).toContainText("boom");
  await expect(page.getByTestId("agent-code").locator(".cm-lint-marker-error")).toHaveCount(1);

  await setCode(page, "export function step(m) {\n  while (true) {}\n}\n");
  await page.getByTestId("agent-run").click();
  await expect(page.getByTestId("error")).toContainText("did not answer", { timeout: 10_000 });
  await expect(page.getByTestId("agent-select")).not.toHaveValue("user");
  const c0 = await page.evaluate(() => window.__rato!.cycle());
  await page.getByTestId("step").click();
  await page.waitForFunction((c) => window.__rato!.cycle() === c + 1, c0);
  expect(await editorText(page)).toContain("while (true)");
});

test("the Python wall follower template runs through Pyodide from the built app and reaches the target", async ({ page }) => {
  test.setTimeout(150_000);
  const b = await open(page);
  await page.getByTestId("agent-language").selectOption("python");
  await expect(page.getByTestId("agent-code").locator(".cm-content")).toContainText("from croblink import *");
  await page.getByTestId("agent-run").click();
  await page.waitForFunction(() => window.__rato!.summary().robots[0]!.agent === "user", null, { timeout: 90_000 });
  await page.waitForFunction(() => window.__rato!.summary().robots[0]!.visited, null, { timeout: 60_000 });
  expect((await robot(page)).true_pose.x).toBeGreaterThan(20);
  // Reset restarts the program; Step and Step ×50 drive its readSensors() loop exactly.
  await page.getByTestId("reset").click();
  await page.waitForFunction(() => window.__rato!.cycle() === 0);
  await page.getByTestId("step").click();
  await page.waitForFunction(() => window.__rato!.cycle() === 1);
  await page.getByTestId("step-n").click(); // 50 cycles
  await page.waitForFunction(() => window.__rato!.cycle() === 51);
  await page.getByTestId("step").click();
  await page.waitForFunction(() => window.__rato!.cycle() === 52);
  expect((await robot(page)).true_pose.x).toBeGreaterThan(5.5); // it drove off the start (5, 7)
  assertNoErrors(await b);
});

test("a user agent's run is saved with its code and replays from the file; code that does not reproduce it is reported", async ({ page }) => {
  const b = await open(page);
  const code = [
    "// Deterministic: it only reads its Measures.",
    "export function step(m) {",
    "  const turn = (m.ir[0] ?? 0) > 1.2;",
    "  return { left: 0.1, right: turn ? -0.1 : 0.1, end: m.time >= 300 };",
    "}",
  ].join("\n");
  await setCode(page, code);
  await page.getByTestId("agent-run").click();
  await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 30_000 });
  const end = await page.evaluate(() => ({ cycle: window.__rato!.cycle(), digest: window.__rato!.digest() }));
  const [dl] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save-run").click()]);
  const text = await (await import("node:fs/promises")).readFile(await dl.path(), "utf8");
  const file = JSON.parse(text) as { agent: { profile: string; user: { language: string; code: string } }; cycles: number };
  expect(file.agent.profile).toBe("user");
  expect(file.agent.user).toEqual({ language: "javascript", code });
  expect(file.cycles).toBe(end.cycle);

  await page.reload();
  await page.waitForFunction(() => window.__rato?.firstFrameMs() != null);
  await page.getByTestId("file-open").setInputFiles({ name: "mine.ratorun", mimeType: "application/json", buffer: Buffer.from(text) });
  await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 30_000 });
  expect(await page.evaluate(() => ({ cycle: window.__rato!.cycle(), digest: window.__rato!.digest() }))).toEqual(end);
  await expect(page.getByTestId("agent-select")).toHaveValue("user");

  // The same file with code that answers differently: refused, located, and the run stays.
  const edited = text.replace("? -0.1 : 0.1", "? -0.1 : 0.11");
  await page.getByTestId("file-open").setInputFiles({ name: "edited.ratorun", mimeType: "application/json", buffer: Buffer.from(edited) });
  await expect(page.getByTestId("error")).toContainText("edited.ratorun: error: the agent's code does not reproduce this run");
  expect(await page.evaluate(() => window.__rato!.digest())).toBe(end.digest);
  assertNoErrors(await b);
});


test("both APIs map the built-in agent's Measures and Actions exactly: the reactive fixture ported to JavaScript and Python runs as the built-in one", async ({ page }) => {
  test.setTimeout(170_000);
  const b = await open(page, "/?speed=max&agent=reactive&seed=3&noise=1");
  const state = () => page.evaluate(() => ({ cycle: window.__rato!.cycle(), digest: window.__rato!.digest() }));
  await page.getByTestId("play").click();
  await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 60_000 });
  const ref = await state();
  expect(ref.cycle).toBeGreaterThan(500); // a whole run (SimTime), noise on: every cycle's Measures and Actions count
  for (const [language, code] of [["javascript", JS_REACTIVE], ["python", PY_REACTIVE]] as const) {
    await page.getByTestId("reset").click();
    await page.waitForFunction(() => window.__rato!.cycle() === 0);
    await page.getByTestId("agent-language").selectOption(language);
    await setCode(page, code);
    await page.getByTestId("agent-run").click();
    await expect.poll(state, { timeout: 120_000, message: `${language}: the same final cycle and state digest` }).toEqual(ref);
    expect((await robot(page)).agent).toBe("user");
  }
  assertNoErrors(await b);
});
