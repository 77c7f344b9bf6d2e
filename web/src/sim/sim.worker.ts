// The simulation worker: owns its own instance of the WASM module and the run (a SimHandle),
// runs cycles at the requested speed on its own clock (sim/scheduler.ts) and answers the app's
// requests (sim/protocol.ts) with snapshots. It never draws; the main thread renders the
// latest snapshot, so simulating and drawing overlap on two cores.
import type { UserRun } from "../user/run";
import { agentNames, hasPanicked, loadCompiled, SimHandle, USER_AGENT, usesUser, type MazeSource, type RunConfig } from "./client";
import type { CompareStats, KeyframeInfo, Reply, Request, RunInfo, Snapshot, TimelineEvent } from "./protocol";
import { Scheduler, tickAsync } from "./scheduler";

/** The worker's side of the channel (the DOM typings do not describe worker scopes). */
interface Port {
  postMessage(m: Reply, options?: { transfer?: Transferable[] }): void;
  onmessage: ((e: MessageEvent<Request>) => void) | null;
}
const port = self as unknown as Port;

const scheduler = new Scheduler();
let sim: SimHandle | null = null;
/** The page's own agent driving robot 1 of `sim`, when the run has one. */
let user: UserRun | null = null;
/** Settles when an asynchronous (Python) tick in progress has finished. */
let busy: Promise<void> = Promise.resolve();
/** An asynchronous tick is in progress (it schedules the next one itself). */
let ticking = false;
/** Where the Python runtime is served (the app's own files, copied from npm `pyodide`). */
const PY_BASE = new URL(`${import.meta.env.BASE_URL}pyodide/`, self.location.origin).href;
let running = false;
let scheduled = false;
let lastTick = 0;
/** Commands handled so far (the app counts the ones it sent: equal means up to date). */
let epoch = 0;
/** Cycles run and ms simulated since the last snapshot. */
let ran = 0;
let simMs = 0;
/** Events of the run already sent to the app (a new run starts again at 0). */
let eventsSent = 0;
/** A second replay of the same maze, drawn as a ghost at the shown cycle (issue 14 item 4). */
let compared: SimHandle | null = null;
/** The worker's ms for the last jump (the timeline's figure). */
let lastSeekMs = 0;
/** Wakes the loop right after pending messages at "max" (setTimeout(0) would be clamped). */
const wake = new MessageChannel();
wake.port1.onmessage = () => loop();

/**
 * A throwaway copy of the first run, stepped in short slices while nothing else happens after
 * loading, so the engine compiles the simulator's hot code to its optimising tier before the
 * user's first run instead of during it. It stops for good at the first request that runs,
 * steps, resets or replaces the run, or after WARM_UP_CYCLES; it never touches the real run.
 */
let warmUp: SimHandle | null = null;
let warmedUp = false;
const WARM_UP_CYCLES = 2000;
const WARM_UP_SLICE_MS = 8;

function startWarmUp(source: MazeSource, config: RunConfig): void {
  try {
    warmUp = SimHandle.create(source, config);
    warmUp.setKeyframeBudget(0); // never scrubbed: no keyframes
  } catch {
    return; // the real run was built from the same input; nothing to warm if this fails
  }
  let done = 0;
  const slice = () => {
    const w = warmUp;
    if (!w) return;
    const t0 = performance.now();
    while (done < WARM_UP_CYCLES && !w.isOver && performance.now() - t0 < WARM_UP_SLICE_MS) done += w.step(1);
    if (done < WARM_UP_CYCLES && !w.isOver) setTimeout(slice, 0);
    else stopWarmUp();
  };
  setTimeout(slice, 0);
}

function stopWarmUp(): void {
  warmUp?.free();
  warmUp = null;
}

/**
 * While nothing runs, the keyframes are re-placed where they make the dearest jump least
 * (`Sim.refine`, once per horizon), in slices short enough that a request waits at most one.
 */
let refining = false;
const REFINE_SLICE_MS = 6;

function refineWhenIdle(): void {
  if (refining || !sim || keyframeInfo(sim).refined) return;
  refining = true;
  setTimeout(refineSlice, 0);
}

function refineSlice(): void {
  const s = sim;
  if (!s || running || ticking || user || warmUp) {
    refining = false; // the next request or the end of the run starts it again
    return;
  }
  let more = false;
  try {
    more = s.refine(REFINE_SLICE_MS);
  } catch (err) {
    refining = false;
    return failed(err, null);
  }
  if (more) {
    setTimeout(refineSlice, 0);
    return;
  }
  refining = false;
  // The timeline's keyframe figures (the dearest gap) without a snapshot.
  if (keyframeInfo(s).refined) port.postMessage({ type: "keyframes", keyframes: keyframeInfo(s) });
}

function current(): SimHandle {
  if (!sim) throw new Error("no run yet");
  return sim;
}

function keyframeInfo(s: SimHandle): KeyframeInfo {
  const [interval = 0, count = 0, bytes = 0, copies = 0, heapBytes = 0, gapMs = 0, near = 0, refined = 0] = s.timelineInfo();
  return { interval, count, bytes, copies: copies === 1, heapBytes, gapMs, near, refined: refined === 1 };
}

function snapshot(): Snapshot {
  const t0 = performance.now();
  const s = current();
  const eventsFrom = Math.min(eventsSent, s.eventCount);
  const events = s.eventsFrom(eventsFrom) as TimelineEvent[];
  eventsSent = eventsFrom + events.length;
  const snap: Snapshot = {
    epoch,
    cycle: s.cycle,
    over: s.isOver,
    digest: s.digest(),
    frame: s.frameBytes(),
    history: s.plotHistory(),
    summary: s.summary(),
    reference: s.courseReference(),
    agentOutput: s.agentCourseOutput(),
    ran,
    simMs,
    horizon: s.horizon,
    eventsFrom,
    events,
    keyframes: keyframeInfo(s),
    seekMs: lastSeekMs,
    snapshotMs: 0,
    workerAt: [receivedAt, 0],
    texts: user ? s.drawnTexts() : [],
  };
  const race = s.raceResults();
  if (race) {
    snap.race = race;
    snap.raceGhosts = s.raceGhosts();
  }
  if (compared) {
    compared.seek(s.cycle);
    snap.compare = { cycle: compared.cycle, ghost: compared.ghost() };
  }
  snap.snapshotMs = performance.now() - t0;
  snap.workerAt[1] = performance.timeOrigin + performance.now();
  ran = 0;
  simMs = 0;
  return snap;
}

function post(reply: Reply): void {
  const transfer: Transferable[] = [];
  if ("snapshot" in reply && reply.snapshot) {
    transfer.push(reply.snapshot.frame.buffer, reply.snapshot.history.buffer);
    if (reply.snapshot.compare) transfer.push(reply.snapshot.compare.ghost.buffer);
    reply.snapshot.raceGhosts?.forEach((g) => transfer.push(g.buffer));
  }
  if ("info" in reply && reply.info) transfer.push(reply.info.walls.buffer);
  if ("ghost" in reply && reply.ghost) transfer.push(reply.ghost.buffer);
  port.postMessage(reply, { transfer });
}

function simulate(run: () => number): void {
  const t0 = performance.now();
  ran += run();
  simMs += performance.now() - t0;
}

/** Runs up to `n` cycles of `s` (with its user agent, if any, synchronously). */
function advance(s: SimHandle, n: number): number {
  return user ? user.stepSync(s, n) : s.step(n);
}

function loop(): void {
  scheduled = false;
  if (!running || !sim || ticking) return;
  const s = sim;
  const now = performance.now();
  const dt = now - lastTick;
  lastTick = now;
  if (user?.async) {
    busy = loopAsync(s, user, dt);
    return;
  }
  try {
    const u = user;
    const until = u ? (deadline: number) => u.stepSync(s, Number.MAX_SAFE_INTEGER, deadline) : undefined;
    simulate(() => scheduler.tick(dt, (n) => advance(s, n), undefined, until));
  } catch (err) {
    return failed(err, null);
  }
  if (s.isOver) {
    running = false; // the app sees it in its next snapshot
    refineWhenIdle();
  } else schedule();
}

/** One tick of a run whose agent answers asynchronously (Python). */
async function loopAsync(s: SimHandle, u: UserRun, dt: number): Promise<void> {
  const t0 = performance.now();
  ticking = true;
  try {
    // Not `ran += await …`: that would add to the value read before the await, undoing a
    // snapshot's reset of `ran` meanwhile (the cycles would be counted twice).
    const n = await tickAsync(scheduler, dt, (k, deadline) => u.stepAsync(s, k, deadline));
    ran += n;
  } catch (err) {
    return failed(err, null);
  } finally {
    ticking = false;
    simMs += performance.now() - t0;
  }
  if (s !== sim || !running) return; // replaced, reset or paused meanwhile
  if (s.isOver) running = false;
  else schedule();
}

/** Builds the user agent of a run (compiles / starts the code); throws its located error. */
async function userRun(s: SimHandle, config: RunConfig): Promise<UserRun> {
  if (!config.user) throw new Error("a run with the user agent needs its code");
  // Its own chunk (acorn, the runtimes): only runs with a user agent load it.
  const { UserRun } = await import("../user/run");
  return UserRun.create(config.user, s, PY_BASE, (p) => port.postMessage({ type: "progress", ...p }));
}

/**
 * Replays a user agent's run opened from a file: re-runs its embedded code from cycle 0 and
 * checks every keyframe digest of the file (throws the first mismatch, located).
 */
async function replayUser(s: SimHandle, u: UserRun, file: string): Promise<void> {
  for (const k of s.replayKeyframes()) {
    if (k.cycle > s.cycle) await u.stepAsync(s, k.cycle - s.cycle);
    const actual = s.digest();
    if (s.cycle !== k.cycle || actual !== k.digest) {
      throw new Error(
        `${file}: error: the agent's code does not reproduce this run: at keyframe cycle ${k.cycle} the file has digest ${k.digest}, ` +
          `the re-run ${actual} at cycle ${s.cycle} (does the code use Math.random(), Date or other state from outside its Measures? or the simulator changed since the file was written)`,
      );
    }
  }
}

function schedule(): void {
  if (scheduled) return;
  scheduled = true;
  if (scheduler.speed === "max") wake.port2.postMessage(null);
  else setTimeout(loop, Scheduler.TICK_MS);
}

/** Handles one request; returns the reply's payload for requests that carry an id. */
function compareStats(): CompareStats {
  return { current: current().finalStats(), compared: compared?.finalStats() ?? null };
}

/** Makes `next` the run (the old one is freed, and a compared run with it). */
function install(next: SimHandle): RunInfo {
  compared?.free();
  compared = null;
  sim?.free();
  sim = next;
  running = false;
  ran = 0;
  simMs = 0;
  eventsSent = 0;
  scheduler.clear();
  return { labName: next.labName, labSize: next.labSize, warnings: next.warnings, walls: next.walls() };
}

/** What a reply carries besides its id. */
type Payload = Omit<Extract<Reply, { ok: true }>, "type" | "id" | "ok">;

async function handle(req: Request): Promise<Payload | undefined> {
  if (req.type !== "snapshot") epoch += 1;
  if (req.type !== "snapshot" && req.type !== "speed") stopWarmUp();
  if (req.type !== "snapshot" && req.type !== "speed" && req.type !== "play") await busy;
  switch (req.type) {
    case "init":
      await loadCompiled(req.module);
      return {};
    case "create": {
      const next = SimHandle.create(req.source, req.config); // throws the located error
      let nextUser: UserRun | null = null;
      if (usesUser(req.config)) {
        try {
          nextUser = await userRun(next, req.config); // the located error of the user's code
        } catch (e) {
          next.free();
          throw e;
        }
      }
      user?.dispose();
      user = nextUser;
      const info = install(next);
      if (!warmedUp) {
        warmedUp = true;
        const first = req.config.race?.agents.find((a) => a !== USER_AGENT) ?? req.config.agent;
        const builtIn = first === USER_AGENT ? (agentNames()[0] ?? "paper") : first;
        startWarmUp(req.source, { ...req.config, agent: builtIn, user: undefined, race: undefined });
      }
      return { info, snapshot: snapshot() };
    }
    case "reset":
      running = false;
      current().reset();
      if (user) {
        user.dispose();
        user = null;
        const config = current().config;
        user = await userRun(current(), config);
      }
      ran = 0;
      simMs = 0;
      eventsSent = 0;
      return { snapshot: snapshot() };
    case "seek": {
      running = false;
      const s = current();
      const t0 = performance.now();
      s.seek(req.cycle);
      lastSeekMs = performance.now() - t0;
      simMs += lastSeekMs;
      return { snapshot: snapshot() };
    }
    case "openRun": {
      // Parsed, re-simulated and checked before the current run is touched: on an error the
      // old run stays as it was.
      const next = SimHandle.fromRunFile(req.file, req.text);
      let nextUser: UserRun | null = null;
      if (usesUser(next.config)) {
        try {
          nextUser = await userRun(next, next.config);
          await replayUser(next, nextUser, req.file);
        } catch (e) {
          nextUser?.dispose();
          next.free();
          throw e;
        }
      }
      user?.dispose();
      user = nextUser;
      const info = install(next);
      info.opened = { source: next.source, config: next.config };
      return { info, snapshot: snapshot() };
    }
    case "runFile":
      return { text: current().runFile(req.noise) };
    case "ghost":
      return { ghost: current().ghost() };
    case "compare": {
      const next = SimHandle.fromRunFile(req.file, req.text); // parsed, re-simulated, checked
      if (usesUser(next.config)) {
        next.free();
        throw new Error(`${req.file}: error: a run of a user agent cannot be compared yet (its code would have to run next to the current run); open it instead to watch it`);
      }
      const [, lab, grid] = next.mazeXml();
      const [, myLab, myGrid] = current().mazeXml();
      if (lab !== myLab || grid !== myGrid) {
        next.free();
        throw new Error(`${req.file}: error: this replay is of another maze (or start grid) than the current run; open it instead to watch it`);
      }
      compared?.free();
      compared = next;
      return { stats: compareStats(), snapshot: snapshot() };
    }
    case "uncompare":
      compared?.free();
      compared = null;
      return { snapshot: snapshot() };
    case "stats":
      return { stats: compareStats() };
    case "step": {
      running = false;
      const s = current();
      const n = Math.max(1, Math.floor(req.n));
      const t0 = performance.now();
      try {
        const done = user ? await user.stepAsync(s, n) : s.step(n);
        ran += done;
      } finally {
        simMs += performance.now() - t0;
      }
      return { snapshot: snapshot() };
    }
    case "pause":
      running = false;
      return { snapshot: snapshot() };
    case "play":
      scheduler.speed = req.speed;
      scheduler.clear();
      running = sim !== null && !sim.isOver;
      lastTick = performance.now();
      if (running) schedule();
      return undefined;
    case "speed":
      scheduler.speed = req.speed;
      scheduler.clear();
      if (running) schedule();
      return undefined;
    case "snapshot":
      if (sim) post({ type: "snapshot", snapshot: snapshot() });
      return undefined;
  }
}

function message(e: unknown): string {
  return e instanceof Error ? e.message : String(e);
}

/** Epoch ms the last request arrived (the jump figures' message latency). */
let receivedAt = 0;

port.onmessage = (e) => {
  receivedAt = performance.timeOrigin + performance.now();
  const req = e.data;
  const id = "id" in req ? req.id : null;
  handle(req).then(
    (payload) => {
      if (id !== null) post({ type: "reply", id, ok: true, ...payload });
      refineWhenIdle();
    },
    (err: unknown) => failed(err, id),
  );
};

/** Reports an error: a panic stops the worker's run for good; else the request fails. */
function failed(err: unknown, id: number | null): void {
  if (err instanceof Error && err.name === "UserCodeError" && id === null) {
    running = false;
    port.postMessage({ type: "user-error", error: err.message });
    return;
  }
  const panicked = hasPanickedSafe();
  if (panicked || id === null) {
    running = false;
    const what = panicked ? "panicked" : "failed";
    post({ type: "panic", error: `the simulator ${what} (${message(err)}); see the console` });
  } else post({ type: "reply", id, ok: false, error: message(err) });
}

/** `hasPanicked` needs an instantiated module; before `init` nothing can have panicked. */
function hasPanickedSafe(): boolean {
  try {
    return hasPanicked();
  } catch {
    return false;
  }
}
