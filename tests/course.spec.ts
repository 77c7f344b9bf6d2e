// The course challenges in the maze picker: a preset brings its scoring mode and its rules
// summary; the scoring picker overrides the mode; other mazes have neither.
import { execFileSync } from "node:child_process";
import { mkdtempSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { expect, test } from "@playwright/test";
import { assertNoErrors, boot, cycle, labPixels, near, redrawn } from "./helpers";

/** The native CLI (built on first use, as the timeline test does). */
function ratolab(args: string[]): string {
  return execFileSync("cargo", ["run", "-q", "-p", "rato-cli", "--", ...args], { encoding: "utf8", timeout: 600_000 });
}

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

test("mode 2: the pathfinder's own map is scored live and downloads as `ratolab score` scores it", async ({ page }) => {
  test.setTimeout(240_000);
  const b = await boot(page, "/?maze=rmi-2425%20C2&seed=1&speed=max&autoplay=1");
  await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 180_000 });
  const live = page.getByTestId("course-agent-score");
  await expect(live).toContainText("Agent's map: mapping score:");
  await expect(live).toContainText("(the perfect map scores 3110)");
  const score = /mapping score:(-?[0-9.e+]+)/.exec((await live.textContent()) ?? "")![1]!;
  // The target: at least 95 % of the perfect map's score.
  expect(Number(score)).toBeGreaterThanOrEqual(0.95 * 3110);

  // The agent's map with its mismatches marked: at shift (0, 0) every non-space character is
  // compared, so raw = 10 · marked − 15 · wrong.
  const detail = (await live.textContent()) ?? "";
  const counts = /best shift 0 rows, 0 columns \(raw (-?\d+)\); (\d+) characters marked/.exec(detail);
  expect(counts, detail).not.toBeNull();
  const wrong = (10 * Number(counts![2]) - Number(counts![1])) / 15;
  await expect(page.getByTestId("course-agent-map-toggle")).toBeVisible();
  await expect(page.getByTestId("course-agent-map").locator("mark")).toHaveCount(wrong);
  // On the view, the reference is a faint layer: a reachable gap between two cells, away from
  // the robot, shows its tint over the bare floor, and the floor once the layer is off.
  const reference = (await page.getByTestId("course-reference").textContent()) ?? "";
  const robot = await page.evaluate(() => window.__rato!.summary().robots[0]!.true_pose);
  // rmi-2425 C2 starts in cell (1, 5): the map's centre (column 27, row 13) is the lab point (3, 11).
  let gap = null as [number, number] | null;
  reference.split("\n").forEach((row, r) => {
    [...row].forEach((ch, c) => {
      const [x, y] = [3 + c - 27, 11 + 13 - r];
      if (ch === "X" && (c - 27) % 2 !== 0 && (r - 13) % 2 === 0 && Math.hypot(x - robot.x, y - robot.y) > 3) gap ??= [x, y + 0.3];
    });
  });
  expect(gap).not.toBeNull();
  for (const layer of ["occupancy", "trail", "agent-map"]) await redrawn(page, () => page.getByTestId(`layer-${layer}`).uncheck());
  const [floor, tint] = await page.evaluate(() => [window.__rato!.palette("floor"), window.__rato!.palette("course_reference_free")]);
  const a = tint![3]!;
  const over = [0, 1, 2].map((i) => Math.floor((tint![i]! * a + floor![i]! * (255 - a) + 127) / 255));
  const [on] = await labPixels(page, [gap!]);
  expect(near(on!, over), `reference tint at ${gap}: ${on} vs ${over}`).toBe(true);
  await redrawn(page, () => page.getByTestId("layer-reference").uncheck());
  const [off] = await labPixels(page, [gap!]);
  expect(near(off!, floor!), `floor at ${gap}: ${off} vs ${floor}`).toBe(true);

  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("course-agent-download").click()]);
  expect(download.suggestedFilename()).toBe("agent-map.out");
  const dir = mkdtempSync(join(tmpdir(), "ratolab-course-"));
  const file = join(dir, "agent-map.out");
  await download.saveAs(file);
  const lab = "mazes/course/rmi-2425/C2-lab.xml";
  const grid = "mazes/course/rmi-2425/C2-grid.xml";
  const scored = ratolab(["score", "mapping", "--lab", lab, "--grid", grid, file]);
  expect(scored.split("\n")[0]).toBe(`mapping score:${score}`);
  // The same run natively hands in the same map, byte for byte.
  const native = join(dir, "native");
  ratolab(["run", "--lab", lab, "--grid", grid, "--params", "mazes/course/rmi-2425/C2-config.xml", "--scoring", "2", "--seed", "1", "--course-out", native]);
  expect(readFileSync(join(native, "agent-map.out"), "utf8")).toBe(readFileSync(file, "utf8"));
  assertNoErrors(b);
});
