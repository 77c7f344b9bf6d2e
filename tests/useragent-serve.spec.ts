// The user-agent APIs against `ratolab serve` (issue 16's mapping test): one scripted agent
// (the `reactive` fixture ported to JavaScript, recording what it is given and what it answers)
// runs twice on the same maze, seed and noise: in the page (the simulation worker's user-agent
// API) and as a CiberRato robot over UDP against `ratolab serve --lockstep` (a minimal client
// below: the protocol's `<Measures>` XML read into the API's Measures object, the Actions sent
// back as `<Actions>`). Every cycle's Measures and Actions must be the same on both sides. The
// Python port (the course client's API) then runs in the page and must answer every cycle as
// the served run did. The served run is capped at CYCLES (`--max-cycles`); the page's traces
// are compared over the same cycles.
import { spawn, type ChildProcess } from "node:child_process";
import { createSocket } from "node:dgram";
import { mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { pathToFileURL } from "node:url";
import { expect, test, type Page } from "@playwright/test";
import { JS_REACTIVE, PY_REACTIVE } from "./agents";
import { assertNoErrors, boot } from "./helpers";

const APP = `http://127.0.0.1:${process.env.RATO_TEST_PORT ?? 4173}`;
const CYCLES = 400;
const SEED = 3;

/** The reactive fixture in JavaScript (tests/agents.ts), recording what it is given and answers. */
const AGENT = `${JS_REACTIVE.replace("export function step(m) {", "function decide(m) {")}
const trace = (globalThis.__trace = []);
export function step(m) {
  const a = decide(m);
  trace.push(JSON.stringify({ m, a }));
  return a;
}
`;

/** The API's Measures from a `<Measures>` datagram (the fields the page's agent gets). */
function measuresOf(xml: string) {
  const attr = (tag: string, name: string): string | null => {
    const el = new RegExp(`<${tag}\\b[^>]*>`).exec(xml)?.[0];
    return el ? (new RegExp(`\\b${name}="([^"]*)"`).exec(el)?.[1] ?? null) : null;
  };
  const num = (v: string | null) => (v === null ? null : Number(v));
  const ir: (number | null)[] = [null, null, null, null];
  for (const m of xml.matchAll(/<IRSensor Id="(\d)" Value="([^"]*)"\s*\/>/g)) ir[Number(m[1])] = Number(m[2]);
  const collision = attr("Sensors", "Collision");
  const gx = num(attr("GPS", "X"));
  const gy = num(attr("GPS", "Y"));
  return {
    time: Number(attr("Measures", "Time")),
    ir,
    compass: num(attr("Sensors", "Compass")),
    ground: num(attr("Sensors", "Ground")),
    collision: collision === null ? null : collision === "Yes",
    gps: gx !== null && gy !== null ? { x: gx, y: gy } : null,
    start: attr("Buttons", "Start") === "On",
    stop: attr("Buttons", "Stop") === "On",
    leds: { visiting: attr("Leds", "VisitingLed") === "On", returning: attr("Leds", "ReturningLed") === "On", end: attr("Leds", "EndLed") === "On" },
  };
}

/** `<Actions>` for the API's answer. */
function actionsXml(a: { left?: number; right?: number; visiting?: boolean; returning?: boolean; end?: boolean }): string {
  const on = (b: boolean) => (b ? "On" : "Off");
  let s = "<Actions";
  if (a.left !== undefined) s += ` LeftMotor="${a.left}"`;
  if (a.right !== undefined) s += ` RightMotor="${a.right}"`;
  if (a.end !== undefined) s += ` EndLed="${on(a.end)}"`;
  if (a.returning !== undefined) s += ` ReturningLed="${on(a.returning)}"`;
  if (a.visiting !== undefined) s += ` VisitingLed="${on(a.visiting)}"`;
  return `${s}/>\n\0`;
}

/** Starts `ratolab serve` and resolves with its port once it listens. */
function serve(json: string): Promise<{ child: ChildProcess; port: number; done: Promise<number | null> }> {
  const args = ["run", "-q", "-p", "rato-cli", "--bin", "ratolab", "--", "serve", "--lab", "mazes/default-lab.xml", "--grid", "mazes/default-grid.xml"];
  args.push("--seed", String(SEED), "--port", "0", "--lockstep", "--autostart", "1", "--max-cycles", String(CYCLES), "--json", json, "--quiet");
  const child = spawn("cargo", args, { stdio: ["ignore", "pipe", "inherit"] });
  const done = new Promise<number | null>((resolve) => child.on("exit", resolve));
  return new Promise((resolve, reject) => {
    let out = "";
    child.stdout!.on("data", (d: Buffer) => {
      out += d.toString();
      const m = /listening on [^:]+:(\d+)/.exec(out);
      if (m) resolve({ child, port: Number(m[1]), done });
    });
    child.on("exit", (code) => reject(new Error(`ratolab serve exited (${code}) before listening: ${out}`)));
  });
}

/** Runs the agent module as a CiberRato robot against the server on `port`; its trace. */
async function robot(port: number, file: string): Promise<string[]> {
  const g = globalThis as { __trace?: string[]; draw?: unknown };
  g.draw = { cell() {}, line() {}, text() {}, clear() {} };
  const agent = (await import(pathToFileURL(file).href)) as { step(m: unknown): Record<string, number | boolean> };
  const socket = createSocket("udp4");
  const registration = `<Robot Id="1" Name="js">\n${[0, 60, -60, 180].map((a, i) => `\t<IRSensor Id="${i}" Angle="${a}"/>`).join("\n")}\n</Robot>\n\0`;
  try {
    await new Promise<void>((resolve, reject) => {
      let robotPort = 0;
      let given = -1;
      const idle = () => setTimeout(() => reject(new Error(`no Measures for 10 s after time ${given}`)), 10_000);
      let timer = idle();
      socket.on("message", (msg, from) => {
        const xml = msg.toString("utf8").replace(/\0.*$/s, "");
        if (xml.startsWith("<Reply")) {
          if (!/Status="Ok"/.test(xml)) reject(new Error(`registration refused: ${xml}`));
          robotPort = from.port;
          return;
        }
        if (!xml.startsWith("<Measures") || !robotPort) return;
        clearTimeout(timer);
        timer = idle();
        const m = measuresOf(xml);
        // As the course clients: the first Measures, then each new Time once; Start and Stop
        // both off after the first cycle is the end of the run.
        if (given >= 0 && !m.start && !m.stop) {
          clearTimeout(timer);
          resolve();
          return;
        }
        if (m.time === given || (given >= 0 && m.stop)) return;
        given = m.time;
        socket.send(actionsXml(agent.step(m)), robotPort, "127.0.0.1");
      });
      socket.send(registration, port, "127.0.0.1");
    });
  } finally {
    socket.close();
  }
  return g.__trace ?? [];
}

/**
 * The same fixture in Python (the course client's API), recording `[time, left, right]` of each
 * cycle in the worker's `ratoPyTrace` (JSON with JavaScript's number spelling).
 */
const PY_AGENT = PY_REACTIVE.replace("from croblink import *", "from croblink import *\nimport js, json\njs.ratoPyTrace = js.Array.new()").replace(
  "    rob.driveMotors(l, r)",
  '    rob.driveMotors(l, r)\n    js.ratoPyTrace.push(json.dumps([m.time, l, r], separators=(",", ":")))',
);

/** The first `cycles` entries of the array `name` the user agent fills in the simulation worker. */
async function pageTrace(page: Page, name: string, cycles: number): Promise<string[]> {
  const read = async (): Promise<string[]> => {
    const worker = page.workers().find((w) => w.url().includes("sim.worker"));
    return ((await worker?.evaluate((n) => (globalThis as unknown as Record<string, string[] | undefined>)[n] ?? [], name)) ?? []).slice(0, cycles);
  };
  await expect.poll(async () => (await read()).length, { timeout: 120_000 }).toBeGreaterThanOrEqual(cycles);
  return read();
}

/** Runs `code` as the page's user agent in `language` on the test's maze, seed and noise. */
async function runInPage(page: Page, language: "javascript" | "python", code: string, reset: boolean): Promise<void> {
  if (reset) {
    await page.getByTestId("reset").click();
    await page.waitForFunction(() => window.__rato!.cycle() === 0);
  }
  await page.getByTestId("agent-language").selectOption(language);
  await page.getByTestId("agent-code").locator(".cm-content").click();
  await page.keyboard.press("ControlOrMeta+A");
  await page.keyboard.insertText(code);
  await page.getByTestId("agent-run").click();
}

test("the JavaScript and Python APIs give an agent the Measures `ratolab serve` sends and take the Actions it reads: a scripted agent runs the same in the page and served", async ({ page }) => {
  test.setTimeout(600_000); // `cargo run` may have to build the CLI first
  const dir = mkdtempSync(join(tmpdir(), "rato-serve-"));
  const file = join(dir, "agent.mjs");
  writeFileSync(file, AGENT);
  const json = join(dir, "stats.json");
  const server = await serve(json);
  let served: string[];
  try {
    served = await robot(server.port, file);
  } finally {
    if ((await Promise.race([server.done, new Promise((r) => setTimeout(() => r("running"), 15_000))])) === "running") server.child.kill();
  }
  const stats = JSON.parse(readFileSync(json, "utf8").trim().split("\n")[0]!) as { cycles_simulated: number };
  expect(stats.cycles_simulated, "the served run's length").toBe(CYCLES);

  await page.route((u) => !u.href.startsWith(APP) && !u.href.startsWith("blob:") && !u.href.startsWith("data:"), (r) => r.abort());
  const b = boot(page, `/?maze=default&seed=${SEED}&noise=1&speed=max`);
  await b;
  await page.getByTestId("agent-panel").click();
  await runInPage(page, "javascript", AGENT, false);
  const browser = await pageTrace(page, "__trace", served.length);

  expect(served.length, "the served run's cycles (Time 0 included)").toBeGreaterThanOrEqual(CYCLES);
  for (let i = 0; i < served.length; i++) {
    // Field by field, cycle by cycle: the first difference is the message.
    if (browser[i] !== served[i]) expect(browser[i], `cycle ${i}: page vs ratolab serve`).toBe(served[i]);
  }
  // Not trivial: the robot moved, turned and saw walls.
  const exchanges = served.map((s) => JSON.parse(s) as { m: { time: number; ir: (number | null)[]; compass: number | null }; a: { left: number; right: number } });
  expect(new Set(exchanges.map((e) => e.m.compass)).size).toBeGreaterThan(10);
  expect(Math.max(...exchanges.map((e) => e.m.ir[0] ?? 0))).toBeGreaterThan(1);

  // The Python API: the same fixture answers each cycle as the served JavaScript one did (its
  // Measures are the course client's; any difference in them changes the noisy run's answers).
  await runInPage(page, "python", PY_AGENT, true);
  const python = await pageTrace(page, "ratoPyTrace", served.length);
  exchanges.forEach((e, i) => {
    const want = JSON.stringify([e.m.time, e.a.left, e.a.right]);
    if (python[i] !== want) expect(python[i], `cycle ${i}: the Python API in the page vs ratolab serve`).toBe(want);
  });
  console.log(`ratolab serve: ${served.length} exchanges equal (JavaScript: Measures and Actions; Python: Actions); served outcome ${JSON.stringify(stats)}`);
  assertNoErrors(await b);
});
