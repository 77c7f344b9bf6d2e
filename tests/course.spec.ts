// The course challenges in the maze picker: a preset brings its scoring mode and its rules
// summary; the scoring picker overrides the mode; other mazes have neither.
import { expect, test } from "@playwright/test";
import { assertNoErrors, boot, cycle } from "./helpers";

test("a course preset selects its scoring mode and shows its rules next to the maze", async ({ page }) => {
  const b = await boot(page, "/?maze=rmi-2425%20C2");
  const maze = page.getByTestId("maze-select");
  await expect(maze).toHaveValue("rmi-2425 C2");
  const course = maze.locator('optgroup[label="Course challenges"] option');
  await expect(course).toHaveCount(17);
  await expect(course.first()).toHaveText("rmi-2122 C1");
  await expect(page.getByTestId("scoring")).toHaveValue("2");
  await expect(page.getByTestId("maze-summary")).toBeVisible();
  await expect(page.getByTestId("maze-summary")).toContainText("C2 mapping (scoring mode 2)");
  await expect(page.getByTestId("error")).toBeHidden();

  // Another preset from the picker: its own mode and summary.
  await maze.selectOption("rmi-2425 C4");
  await expect(page.getByTestId("scoring")).toHaveValue("3");
  await expect(page.getByTestId("maze-summary")).toContainText("no GPS (odometry only)");
  // The picker overrides the mode; the run is rebuilt and steps.
  await page.getByTestId("scoring").selectOption("1");
  await page.getByTestId("step").click();
  await expect.poll(() => cycle(page)).toBe(1);
  await expect(page.getByTestId("error")).toBeHidden();

  // A built-in maze: the parameters' own mode, no summary.
  await maze.selectOption("default");
  await expect(page.getByTestId("scoring")).toHaveValue("");
  await expect(page.getByTestId("maze-summary")).toBeHidden();
  await expect(page.getByTestId("course-panel")).toBeHidden();
  assertNoErrors(b);
});

test("mode 2: the reference mapping.out is shown, downloaded, and an uploaded map is scored", async ({ page }) => {
  const b = await boot(page, "/?maze=rmi-2425%20C2");
  const panel = page.getByTestId("course-panel");
  // The run starts with the session (Time 0): the reference is there at cycle 0.
  await expect(panel).toBeVisible();
  expect(await cycle(page)).toBe(0);
  const reference = (await page.getByTestId("course-reference").textContent()) ?? "";
  const rows = reference.replace(/\n$/, "").split("\n");
  expect(rows.length).toBe(27);
  expect(rows.every((r) => r.length === 55)).toBe(true);
  expect(rows[13]![27]).toBe("I");

  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("course-download").click()]);
  expect(download.suggestedFilename()).toBe("mapping.out");

  // The reference scores 10 per marked character at shift (0, 0).
  const marked = reference.replace(/[ \n]/g, "").length;
  await page.getByTestId("course-upload").setInputFiles({ name: "mine.map", mimeType: "text/plain", buffer: Buffer.from(reference) });
  await expect(page.getByTestId("course-score")).toContainText(`mapping score:${10 * marked} — best shift 0 rows, 0 columns`);
  await expect(page.getByTestId("course-mismatch").locator("mark")).toHaveCount(0);
  // One wrong character is marked.
  const wrong = reference.replace("I", "X");
  await page.getByTestId("course-upload").setInputFiles({ name: "mine.map", mimeType: "text/plain", buffer: Buffer.from(wrong) });
  await expect(page.getByTestId("course-score")).toContainText(`mapping score:${10 * marked - 15}`);
  await expect(page.getByTestId("course-mismatch").locator("mark")).toHaveCount(1);
  // A malformed map is a located error in the banner.
  await page.getByTestId("course-upload").setInputFiles({ name: "bad.map", mimeType: "text/plain", buffer: Buffer.from("XX\n") });
  await expect(page.getByTestId("error")).toBeVisible();
  await expect(page.getByTestId("error")).toContainText("bad.map:1:3: error: line 1 has 2 characters");
  assertNoErrors(b);
});
