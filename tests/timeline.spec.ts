// Issue 14 in the browser: the timeline (scrub to a marker = a run stepped there: cycle, digest,
// pixels; ← / → / Shift+→), replay files (Save run → reload → open, a CLI replay opens with the
// same digests and a saved one verifies with the CLI, share links, bad files reported with the
// old run kept) and the jump latency on the longest built-in run (logged, not a timed test).
import { execFileSync } from "node:child_process";
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { expect, test, type Page } from "@playwright/test";
import { assertNoErrors, boot, labPixels } from "./helpers";

/** The native CLI (built on first use; the parity test builds with cargo the same way). */
function ratolab(args: string[]): string {
  return execFileSync("cargo", ["run", "-q", "-p", "rato-cli", "--", ...args], { encoding: "utf8", timeout: 600_000 });
}

async function state(page: Page): Promise<{ cycle: number; digest: string }> {
  return page.evaluate(() => ({ cycle: window.__rato!.cycle(), digest: window.__rato!.digest() }));
}

async function waitCycle(page: Page, c: number): Promise<void> {
  await page.waitForFunction((n) => window.__rato!.cycle() === n, c);
}

async function playToEnd(page: Page): Promise<void> {
  await page.getByTestId("speed").selectOption("max");
  await page.getByTestId("play").click();
  await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 60_000 });
}

/** Moves the timeline as a drag does: sets its value and fires `input`. */
async function scrub(page: Page, c: number): Promise<void> {
  await page.getByTestId("timeline").evaluate((el, v) => {
    const r = el as HTMLInputElement;
    r.value = String(v);
    r.dispatchEvent(new Event("input", { bubbles: true }));
  }, c);
  await waitCycle(page, c);
}

/** A grid of lab points over the default lab (28 × 14): map, walls, robot, trail. */
const POINTS: [number, number][] = [];
for (let x = 1; x < 28; x += 2.5) for (let y = 1; y < 14; y += 2.5) POINTS.push([x, y]);

test("scrubbing to a marker shows exactly the run stepped to that cycle", async ({ page }) => {
  const b = await boot(page, "/?maze=default&seed=3&agent=swift&noise=1");
  await playToEnd(page);
  const end = await state(page);
  await expect(page.getByTestId("timeline")).toHaveAttribute("max", String(end.cycle));
  const marker = page.locator('[data-testid="timeline-marker"][data-kind="state change"]').nth(1);
  const c = Number(await marker.getAttribute("data-cycle"));
  expect(c).toBeGreaterThan(0);
  expect(c).toBeLessThan(end.cycle);
  expect(await marker.getAttribute("title")).toContain(`cycle ${c}: state`);
  await marker.click();
  await waitCycle(page, c);
  await expect(page.getByTestId("mode")).toHaveText("Paused");
  const there = await state(page);
  await expect(page.getByTestId("cycle")).toHaveText(String(c));
  const pixels = await labPixels(page, POINTS);
  // The same run from cycle 0, stepped to c.
  await page.getByTestId("reset").click();
  await waitCycle(page, 0);
  await page.getByTestId("step-count").fill(String(c));
  await page.getByTestId("step-n").click();
  await waitCycle(page, c);
  expect(await state(page)).toEqual(there);
  expect(await labPixels(page, POINTS)).toEqual(pixels);
  // Play resumes from a scrubbed cycle and ends where the run ended.
  await scrub(page, Math.floor(c / 2));
  await page.getByTestId("play").click();
  await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 60_000 });
  expect(await state(page)).toEqual(end);
  assertNoErrors(b);
});

test("← steps back, → forward, Shift+→ / Shift+← jump to the next / previous event", async ({ page }) => {
  const b = await boot(page, "/?maze=default&seed=1&agent=swift&noise=1");
  const seen: string[] = [(await state(page)).digest];
  for (let i = 1; i <= 40; i++) {
    await page.keyboard.press("ArrowRight");
    await waitCycle(page, i);
    seen.push((await state(page)).digest);
  }
  for (const c of [39, 38, 37, 36, 35]) {
    await page.keyboard.press("ArrowLeft");
    await waitCycle(page, c);
    expect((await state(page)).digest).toBe(seen[c]);
  }
  await page.keyboard.press("ArrowRight");
  await waitCycle(page, 36);
  expect((await state(page)).digest).toBe(seen[36]);
  const marked = await page.evaluate(() => window.__rato!.markedCycles());
  const next = marked.find((m) => m > 36);
  const prev = [...marked].reverse().find((m) => m < 36);
  expect(prev, `events ${marked}`).toBeDefined();
  await page.keyboard.press("Shift+ArrowLeft");
  await waitCycle(page, prev!);
  expect((await state(page)).digest).toBe(seen[prev!]);
  if (next !== undefined) {
    await page.keyboard.press("Shift+ArrowRight");
    await page.keyboard.press("Shift+ArrowRight");
    const after = marked.find((m) => m > prev!)!;
    const second = marked.find((m) => m > after) ?? after;
    await waitCycle(page, second);
  }
  assertNoErrors(b);
});

test("Save run → reload → open gives the same run; CLI and browser replay files agree", async ({ page }) => {
  test.setTimeout(600_000); // cargo may build the CLI first
  const dir = join(tmpdir(), `ratolab-timeline-${process.pid}`);
  mkdirSync(dir, { recursive: true });
  const b = await boot(page, "/?maze=default&seed=2&agent=swift&noise=1");
  await playToEnd(page);
  const end = await state(page);
  const [dl] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save-run").click()]);
  expect(dl.suggestedFilename()).toBe("default-seed2-swift.ratorun");
  const saved = join(dir, "browser.ratorun");
  await dl.saveAs(saved);
  const file = JSON.parse(readFileSync(saved, "utf8")) as { cycles: number; keyframes: { cycle: number; digest: string }[] };
  expect(file.cycles).toBe(end.cycle);
  expect(file.keyframes.at(-1)).toEqual({ cycle: end.cycle, digest: end.digest });
  // The browser's file verifies with the native build.
  expect(ratolab(["replay", "--verify", saved])).toContain("reproduced");

  await page.reload();
  await page.waitForFunction(() => window.__rato?.firstFrameMs() != null);
  await page.getByTestId("file-open").setInputFiles(saved);
  await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: 60_000 });
  expect(await state(page)).toEqual(end);
  expect(await page.evaluate(() => window.__rato!.horizon())).toBe(end.cycle);
  await scrub(page, 200);
  expect((await state(page)).digest).toBe(file.keyframes.find((k) => k.cycle === 200)!.digest);

  // A CLI recording opens in the browser with the CLI's digests.
  const cli = join(dir, "cli.ratorun");
  ratolab(["run", "--lab", "mazes/loops-lab.xml", "--grid", "mazes/loops-grid.xml", "--params", "mazes/loops-params.xml", "--seed", "5", "--agent", "paper", "--max-cycles", "700", "--record", cli]);
  const cliFile = JSON.parse(readFileSync(cli, "utf8")) as { cycles: number; keyframes: { cycle: number; digest: string }[] };
  await page.getByTestId("file-open").setInputFiles(cli);
  await page.waitForFunction((n) => window.__rato!.horizon() === n, cliFile.cycles);
  expect(await state(page)).toEqual({ cycle: cliFile.cycles, digest: cliFile.keyframes.at(-1)!.digest });
  await expect(page.getByTestId("agent-select")).toHaveValue("paper");
  for (const k of cliFile.keyframes) {
    await scrub(page, k.cycle);
    expect((await state(page)).digest, `keyframe ${k.cycle}`).toBe(k.digest);
  }
  assertNoErrors(b);
});

test("a share link carries the run; bad replay files are reported and the run stays", async ({ page }) => {
  const b = await boot(page, "/?maze=default&seed=4&agent=swift&noise=2");
  await page.getByTestId("step-count").fill("120");
  await page.getByTestId("step-n").click();
  await waitCycle(page, 120);
  const at120 = await state(page);
  const [dl] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save-run").click()]);
  const text = readFileSync((await dl.path())!, "utf8");
  const open = (name: string, body: string) =>
    page.getByTestId("file-open").setInputFiles({ name, mimeType: "application/json", buffer: Buffer.from(body) });

  await open("cut.ratorun", text.slice(0, Math.floor(text.length / 2)));
  await expect(page.getByTestId("error")).toContainText("cut.ratorun");
  await expect(page.getByTestId("error")).toContainText("truncated");
  expect(await state(page)).toEqual(at120);
  await open("future.ratorun", text.replace('"version": 2', '"version": 99'));
  await expect(page.getByTestId("error")).toContainText("newer than this build");
  const edited = text.replace(/"digest": "[0-9a-f]{16}"\n(\s*)\}\n(\s*)\]/, '"digest": "0123456789abcdef"\n$1}\n$2]');
  expect(edited).not.toBe(text);
  await open("edited.ratorun", edited);
  await expect(page.getByTestId("error")).toContainText("does not reproduce the run");
  expect(await state(page)).toEqual(at120);

  // Dropping the file on the page opens it (after a Reset, so only the drop can bring it back).
  await page.getByTestId("reset").click();
  await page.waitForFunction(() => window.__rato!.horizon() === 0);
  await page.evaluate((body) => {
    const dt = new DataTransfer();
    dt.items.add(new File([body], "dropped.ratorun", { type: "application/json" }));
    window.dispatchEvent(new DragEvent("drop", { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, text);
  await page.waitForFunction(() => window.__rato!.horizon() === 120);
  expect(await state(page)).toEqual(at120);

  await page.getByTestId("share-run").click();
  await expect(page.getByTestId("share-run-link")).toHaveValue(/#run=/);
  const link = await page.getByTestId("share-run-link").inputValue();
  // A fresh tab opens the link.
  const other = await page.context().newPage();
  const b2 = await boot(other, link);
  await other.waitForFunction(() => window.__rato?.horizon() === 120);
  expect(await state(other)).toEqual(at120);
  await expect(other.getByTestId("noise")).toHaveValue("1"); // the file's own (doubled) noise
  assertNoErrors(b2);
  const errors = b.errors.filter((e) => !e.includes("cut.ratorun") && !e.includes("future.ratorun") && !e.includes("edited.ratorun"));
  expect(errors, errors.join("\n")).toEqual([]);
});

/**
 * The run the jump figures are measured on (CI: unreachable-target; `TIMELINE_PERF_MAZE=gallery:taiwan2011f`
 * for the longest built-in run, 10 917 cycles, or a maze file's path, opened as Open… does),
 * the agent (`TIMELINE_PERF_AGENT`, default swift) and the number of jumps
 * (`TIMELINE_PERF_JUMPS`, default 40; each is followed by one cycle back).
 */
const PERF_MAZE = process.env.TIMELINE_PERF_MAZE ?? "unreachable-target";
const PERF_AGENT = process.env.TIMELINE_PERF_AGENT ?? "swift";
const PERF_JUMPS = Number(process.env.TIMELINE_PERF_JUMPS ?? 40);
const PERF_FILE = PERF_MAZE.includes("/");

test("jumps on a long built-in run: latency and keyframe memory (logged)", async ({ page }, info) => {
  test.setTimeout(PERF_FILE ? 3_600_000 : 600_000);
  const b = await boot(page, `/?${PERF_FILE ? "" : `maze=${PERF_MAZE}&`}seed=1&agent=${PERF_AGENT}&noise=1`);
  if (PERF_FILE) {
    const name = PERF_MAZE.split("/").pop()!;
    await page.getByTestId("file-open").setInputFiles({ name, mimeType: "text/plain", buffer: readFileSync(PERF_MAZE) });
    await expect(page.getByTestId("maze-select")).toHaveValue(`file:${name}`);
  }
  await page.getByTestId("speed").selectOption("max");
  await page.getByTestId("play").click();
  await expect(page.getByTestId("mode")).toHaveText("Finished", { timeout: PERF_FILE ? 3_000_000 : 300_000 });
  const end = await state(page);
  expect(end.cycle).toBeGreaterThan(3500);
  // The worker re-places the keyframes once the run is over (in slices between requests).
  const unrefined = await page.evaluate(() => window.__rato!.keyframes());
  await page.waitForFunction(() => window.__rato!.keyframes().refined, null, { timeout: PERF_FILE ? 1_800_000 : 300_000 });
  // Jumps to pseudo-random cycles, each timed from the input event to the snapshot that shows it,
  // each followed by one cycle back (←).
  const times = await page.evaluate(async ([horizon, jumps]) => {
    const range = document.querySelector<HTMLInputElement>('[data-testid="timeline"]')!;
    const out: number[] = [];
    const worker: number[] = [];
    const drawn: number[] = [];
    const back: number[] = [];
    const backWorker: number[] = [];
    // Where a jump's time goes besides the re-simulation: the worker's snapshot, the main
    // thread's drawing and panels.
    const snapshot: number[] = [];
    const draw: number[] = [];
    const panels: number[] = [];
    // Message latency: input event → worker, worker → reply heard; reply heard → committed.
    const toWorker: number[] = [];
    const toPage: number[] = [];
    const toPoll: number[] = [];
    const jump = async (target: number, shown: number[], inWorker: number[]) => {
      const r = window.__rato!;
      const before = r.stats().run;
      const t0 = performance.now();
      range.value = String(target);
      range.dispatchEvent(new Event("input", { bubbles: true }));
      // On screen: the frame that shows it (view and panels) committed to the compositor.
      const landed = () => {
        const d = r.lastDraw();
        return d !== null && d.cycle === target && d.committedAt !== null ? d : null;
      };
      while (r.cycle() !== target || !landed()) await new Promise((res) => setTimeout(res, 0));
      const d = landed()!;
      const t1 = d.committedAt!;
      shown.push(t1 - t0);
      if (shown === out) drawn.push(d.drawnAt - t0);
      const at = r.lastTiming();
      toWorker.push(at.received - (performance.timeOrigin + t0));
      toPage.push(at.heard - at.posted);
      toPoll.push(performance.timeOrigin + t1 - at.heard);
      inWorker.push(r.lastSeekMs());
      snapshot.push(r.lastSnapshotMs());
      const after = r.stats().run;
      draw.push(after.drawMs - before.drawMs);
      panels.push(after.panelMs - before.panelMs);
    };
    let x = 12345;
    for (let i = 0; i < jumps; i++) {
      x = (x * 1103515245 + 12345) % 2147483648;
      let target = x % (horizon + 1);
      if (target === window.__rato!.cycle()) target = (target + 1) % (horizon + 1);
      await jump(target, out, worker);
      if (target > 0) await jump(target - 1, back, backWorker);
    }
    return { out, worker, drawn, back, backWorker, snapshot, draw, panels, toWorker, toPage, toPoll };
  }, [end.cycle, PERF_JUMPS] as const);
  const stat = (xs: number[]) => {
    const s = [...xs].sort((a, b) => a - b);
    return { median: s[Math.floor(s.length / 2)]!, max: s[s.length - 1]! };
  };
  // "shown": from the input event to the frame that shows the cycle committed (on screen);
  // "drawnMs": to the view and panels drawn; "worker": the restore and re-simulation alone (the
  // rest is the main thread's drawing, the compositor and message latency).
  const shown = stat(times.out);
  const worker = stat(times.worker);
  const max = shown.max;
  const k = await page.evaluate(() => window.__rato!.keyframes());
  const figures = {
    project: info.project.name,
    maze: PERF_MAZE,
    agent: PERF_AGENT,
    cycles: end.cycle,
    jumps: times.out.length,
    shownMs: shown,
    workerMs: worker,
    drawnMs: stat(times.drawn),
    backShownMs: stat(times.back),
    backWorkerMs: stat(times.backWorker),
    snapshotMs: stat(times.snapshot),
    drawMs: stat(times.draw),
    panelMs: stat(times.panels),
    toWorkerMs: stat(times.toWorker),
    toPageMs: stat(times.toPage),
    toCommitMs: stat(times.toPoll),
    keyframes: k,
    /** The dearest gap as the run was first computed (before the idle re-placement). */
    unrefinedGapMs: unrefined.gapMs,
  };
  console.log(`[${info.project.name}] timeline jumps on ${PERF_MAZE} (${end.cycle} cycles): ${JSON.stringify(figures)}`);
  mkdirSync("test-results/perf", { recursive: true });
  writeFileSync(`test-results/perf/timeline-${PERF_MAZE.split("/").pop()!.replace(/\W+/g, "_")}-${PERF_AGENT}-${info.project.name}.json`, JSON.stringify(figures, null, 2));
  expect(k.bytes).toBeLessThanOrEqual(64 * 1024 * 1024);
  expect(max).toBeLessThan(5000); // a sanity bound; the figure itself is machine-dependent
  assertNoErrors(b);
});

/** Alpha of the ghost overlay at a lab point (0: nothing drawn there). */
async function ghostAlpha(page: Page, x: number, y: number): Promise<number> {
  return page.evaluate(
    ([lx, ly]) => {
      const c = document.querySelector<HTMLCanvasElement>('[data-testid="ghost-canvas"]')!;
      const p = window.__rato!.labToCss(lx!, ly!)!;
      const k = c.width / c.clientWidth;
      return c.getContext("2d")!.getImageData(Math.round(p[0] * k), Math.round(p[1] * k), 1, 1).data[3]!;
    },
    [x, y],
  );
}

async function truePose(page: Page): Promise<{ x: number; y: number }> {
  return page.evaluate(() => window.__rato!.summary().robots[0]!.true_pose);
}

test("ghosts: a pinned cycle, a second replay of the same maze, both runs' statistics", async ({ page }) => {
  const b = await boot(page, "/?maze=default&seed=2&agent=swift&noise=1");
  await playToEnd(page);
  const [dl] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save-run").click()]);
  const swiftRun = readFileSync((await dl.path())!, "utf8");
  await scrub(page, 150);
  const swiftAt150 = await truePose(page);
  await scrub(page, 60);
  const at60 = await truePose(page);
  await page.getByTestId("pin-ghost").click();
  await expect(page.getByTestId("pin-ghost")).toHaveAttribute("aria-pressed", "true");
  await scrub(page, 300);
  expect(await ghostAlpha(page, at60.x, at60.y), "the pinned robot is drawn").toBeGreaterThan(0);
  await page.getByTestId("pin-ghost").click();
  await scrub(page, 301);
  expect(await ghostAlpha(page, at60.x, at60.y), "unpinned: nothing drawn").toBe(0);

  // Another agent on the same maze and seed, compared with the swift replay.
  await page.getByTestId("agent-select").selectOption("paper");
  await page.waitForFunction(() => window.__rato!.summary().robots[0]!.agent === "paper");
  await playToEnd(page);
  await page.getByTestId("compare-open").setInputFiles({ name: "swift.ratorun", mimeType: "application/json", buffer: Buffer.from(swiftRun) });
  const table = page.getByTestId("compare-stats");
  await expect(table).toBeVisible();
  await expect(table).toContainText("paper");
  await expect(table).toContainText("swift");
  await scrub(page, 150);
  await expect.poll(() => ghostAlpha(page, swiftAt150.x, swiftAt150.y)).toBeGreaterThan(0);
  await page.getByTestId("compare-clear").click();
  await expect(table).toBeHidden();
  // A replay of another maze is refused; the run stays.
  await page.getByTestId("maze-select").selectOption("long-corridor");
  await page.waitForFunction(() => window.__rato!.cycle() === 0);
  const before = await state(page);
  await page.getByTestId("compare-open").setInputFiles({ name: "other.ratorun", mimeType: "application/json", buffer: Buffer.from(swiftRun) });
  await expect(page.getByTestId("error")).toContainText("other.ratorun: error: this replay is of another maze");
  expect(await state(page)).toEqual(before);
  const errors = b.errors.filter((e) => !e.includes("other.ratorun"));
  expect(errors, errors.join("\n")).toEqual([]);
});
