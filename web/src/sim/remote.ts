// The app's handle on the simulation worker (sim.worker.ts): sends commands, resolves their
// replies, keeps the latest snapshot and the current run's fixed facts, and asks for at most one
// snapshot at a time. Everything the panels and tests read comes from here, synchronously.
import { usesUser, type Loaded, type MazeSource, type RunConfig } from "./client";
import type { CompareStats, Reply, Request, RunInfo, Snapshot, TimelineEvent } from "./protocol";
import type { Speed } from "./scheduler";

type Pending = { resolve(r: Extract<Reply, { ok: true }>): void; reject(e: Error): void };
type Command = Request extends infer R ? (R extends { id: number } ? Omit<R, "id"> : never) : never;

export class RemoteSim {
  private worker!: Worker;
  private module: Loaded | null = null;
  /** When the worker last sent anything (the user-agent watchdog). */
  private lastHeard = performance.now();
  private watchdog = 0;
  /**
   * A user agent whose worker says nothing for this long while the app waits for it is stuck
   * (an endless loop in its step: JavaScript cannot be interrupted, so the worker is replaced).
   * The worker itself stops a step that returns after more than 1 s.
   */
  static readonly HUNG_MS = 1500;
  /** … and while its code is being started (Python loading, the program's top level). */
  static readonly HUNG_STARTING_MS = 30_000;
  private starting = false;
  private readonly pending = new Map<number, Pending>();
  private nextId = 1;
  /** Commands sent (every request but `snapshot`), to compare with `Snapshot.epoch`. */
  private sent = 0;
  /** Snapshot requests on their way (at most MAX_ASKS). */
  private asks = 0;
  /**
   * The main thread reads messages only after it has drawn and composited a frame, so a reply
   * usually lands after the next animation frame has started: with two requests in flight,
   * every frame still finds a fresh snapshot, and nothing queues beyond two.
   */
  static readonly MAX_ASKS = 2;
  private fatal: string | null = null;
  private ranSinceTake = 0;
  private simMsSinceTake = 0;
  private snapMsSinceTake = 0;
  /** The latest snapshot (a new object each time one arrives). */
  latest!: Snapshot;
  info!: RunInfo;
  source!: MazeSource;
  config!: RunConfig;
  /** Every event of the current run up to its horizon, from the snapshots (the timeline's markers). */
  readonly events: TimelineEvent[] = [];
  /** Called after each snapshot that arrives (the app may draw it at once). */
  onSnapshot: () => void = () => {};
  /** Called once when the worker panics or dies (the app stops and reports it). */
  onFatal: (message: string) => void = () => {};
  /** The user agent failed while running (located message); the worker stopped the run. */
  onUserError: (message: string) => void = () => {};
  /** Python loading progress. */
  onProgress: (stage: string, loaded: number, total: number) => void = () => {};
  /**
   * The user agent stopped answering (the worker was replaced and the run rebuilt with
   * `fallback`); `message` says why.
   */
  onHung: (message: string) => void = () => {};

  /** Spawns the worker (its script loads while the main thread compiles the module). */
  constructor() {
    this.spawn();
  }

  private spawn(): void {
    this.worker = new Worker(new URL("./sim.worker.ts", import.meta.url), { type: "module" });
    this.worker.onmessage = (e: MessageEvent<Reply>) => this.receive(e.data);
    this.worker.onerror = (e) => this.die(`the simulation worker failed: ${e.message || "error"}`);
    this.worker.onmessageerror = () => this.die("the simulation worker sent an unreadable message");
  }

  /** Instantiates the compiled module in the worker and builds the first run. */
  async start(module: Loaded, source: MazeSource, config: RunConfig): Promise<this> {
    this.module = module;
    await this.request({ type: "init", module });
    await this.create(source, config);
    return this;
  }

  /** Replaces the run; rejects with the located error and keeps the old run. */
  async create(source: MazeSource, config: RunConfig): Promise<void> {
    this.starting = usesUser(config);
    try {
      const r = await this.request({ type: "create", source, config });
      if (!r.info) throw new Error("the worker sent no run info");
      this.info = r.info;
      this.source = source;
      this.config = config;
    } finally {
      this.starting = false;
    }
  }

  /** Whether the current run (or the one being built) is driven by the user agent. */
  private userActive(): boolean {
    return (this.config !== undefined && usesUser(this.config)) || this.starting;
  }

  /** Checks that a user agent's worker still answers; replaces it when it is stuck. */
  private watch(): void {
    if (this.watchdog || !this.userActive() || this.fatal) return;
    this.watchdog = window.setTimeout(() => {
      this.watchdog = 0;
      const waiting = this.asks > 0 || this.pending.size > 0;
      const limit = this.starting ? RemoteSim.HUNG_STARTING_MS : RemoteSim.HUNG_MS;
      const silent = performance.now() - this.lastHeard;
      if (waiting && silent >= limit) void this.recover(silent);
      else this.watch();
    }, 250);
  }

  /** Replaces a stuck worker: a fresh one, the same maze with the built-in agent `fallback`. */
  fallback = "swift";
  private async recover(silentMs: number): Promise<void> {
    const file = this.config?.user?.language === "python" ? "mainRob.py" : "agent.js";
    const message = `${file}: error: your agent did not answer for ${(silentMs / 1000).toFixed(1)} s (an endless loop?); it was stopped and the run went back to the built-in agent '${this.fallback}'. Your code is kept in the editor.`;
    this.worker.onmessage = null;
    this.worker.onerror = null;
    this.worker.terminate();
    const stale = [...this.pending.values()];
    this.pending.clear();
    this.asks = 0;
    this.starting = false;
    for (const p of stale) p.reject(new Error(message));
    this.sent = 0; // the new worker counts its commands from 0
    this.spawn();
    this.lastHeard = performance.now();
    const config: RunConfig = { ...this.config, agent: this.fallback, user: undefined, race: undefined };
    try {
      if (!this.module) throw new Error("no compiled module");
      await this.request({ type: "init", module: this.module });
      await this.create(this.source, config);
    } catch (e) {
      return this.die(`could not restart the simulation after a stuck agent: ${e instanceof Error ? e.message : String(e)}`);
    }
    this.onHung(message);
  }

  /**
   * Opens a `.ratorun` replay file as the run (at its last cycle); rejects with the reason
   * (truncated, edited, future version, not reproduced) and keeps the old run.
   */
  async openRun(file: string, text: string): Promise<void> {
    // A user agent's run is replayed by re-running its code: watched like a starting agent.
    this.starting = userRunFile(text);
    try {
      const r = await this.request({ type: "openRun", file, text });
      if (!r.info?.opened) throw new Error("the worker sent no run info");
      this.info = r.info;
      this.source = r.info.opened.source;
      this.config = r.info.opened.config;
    } finally {
      this.starting = false;
    }
  }

  /** Shows cycle `cycle` of the run so far (the worker stops running); resolves with its snapshot. */
  async seek(cycle: number): Promise<Snapshot> {
    await this.request({ type: "seek", cycle });
    return this.latest;
  }

  /** The run so far as a `.ratorun` replay file. */
  async runFile(noise: string): Promise<string> {
    const r = await this.request({ type: "runFile", noise });
    return r.text ?? "";
  }

  /** Robot 1's pose, trail and paths at the shown cycle (the pinned ghost). */
  async ghost(): Promise<Float64Array> {
    const r = await this.request({ type: "ghost" });
    return r.ghost ?? new Float64Array();
  }

  /** Loads a second replay of the same maze to draw as a ghost; rejects with the reason. */
  async compare(file: string, text: string): Promise<CompareStats | null> {
    return (await this.request({ type: "compare", file, text })).stats ?? null;
  }

  /** Drops the compared run. */
  async uncompare(): Promise<void> {
    await this.request({ type: "uncompare" });
  }

  /** Both runs' statistics at their furthest cycles. */
  async compareStats(): Promise<CompareStats | null> {
    return (await this.request({ type: "stats" })).stats ?? null;
  }

  /** Restarts the run from cycle 0 (the worker stops running). */
  async reset(): Promise<void> {
    await this.request({ type: "reset" });
  }

  /** Runs exactly `n` cycles (fewer at the end of the run); resolves with the new snapshot. */
  async step(n: number): Promise<Snapshot> {
    await this.request({ type: "step", n });
    return this.latest;
  }

  /** Stops the worker's clock; resolves with the exact snapshot it stopped at. */
  async pause(): Promise<Snapshot> {
    await this.request({ type: "pause" });
    return this.latest;
  }

  play(speed: Speed): void {
    this.send({ type: "play", speed });
  }

  setSpeed(speed: Speed): void {
    this.send({ type: "speed", speed });
  }

  /** Asks for a fresh snapshot (once per animation frame) unless enough are on their way. */
  askSnapshot(): void {
    if (this.asks >= RemoteSim.MAX_ASKS || this.fatal) return;
    this.asks += 1;
    this.send({ type: "snapshot" });
  }

  /** Whether `s` was taken after the worker had handled every command sent so far. */
  isCurrent(s: Snapshot): boolean {
    return s.epoch === this.sent;
  }

  /** Cycles run, ms the worker simulated and ms it spent building snapshots since the last call. */
  take(): { ran: number; simMs: number; snapMs: number } {
    const t = { ran: this.ranSinceTake, simMs: this.simMsSinceTake, snapMs: this.snapMsSinceTake };
    this.ranSinceTake = 0;
    this.simMsSinceTake = 0;
    this.snapMsSinceTake = 0;
    return t;
  }

  private send(m: Request): void {
    this.sentAt = performance.timeOrigin + performance.now();
    if (this.fatal) return;
    if (m.type !== "snapshot") this.sent += 1;
    if (this.asks + this.pending.size === 0) this.lastHeard = performance.now();
    this.worker.postMessage(m);
    this.watch();
  }

  private request(c: Command): Promise<Extract<Reply, { ok: true }>> {
    if (this.fatal) return Promise.reject(new Error(this.fatal));
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject });
      this.send({ ...c, id } as Request);
    });
  }

  /** Epoch ms of the last request sent and the last reply heard (the jump figures). */
  sentAt = 0;
  heardAt = 0;

  private receive(r: Reply): void {
    this.lastHeard = performance.now();
    this.heardAt = performance.timeOrigin + this.lastHeard;
    switch (r.type) {
      case "user-error":
        return this.onUserError(r.error);
      case "progress":
        return this.onProgress(r.stage, r.loaded, r.total);
      case "snapshot":
        this.asks -= 1;
        return this.accept(r.snapshot);
      case "keyframes":
        // The same snapshot with the re-placed keyframes' figures (drawn once more).
        if (!this.latest) return;
        this.latest = { ...this.latest, keyframes: r.keyframes, ran: 0, simMs: 0, events: [], eventsFrom: this.events.length };
        return this.onSnapshot();
      case "panic":
        return this.die(r.error);
      case "reply": {
        const p = this.pending.get(r.id);
        this.pending.delete(r.id);
        if (r.ok && r.snapshot) this.accept(r.snapshot);
        if (!p) return;
        if (r.ok) p.resolve(r);
        else p.reject(new Error(r.error));
      }
    }
  }

  private accept(s: Snapshot): void {
    this.latest = s;
    this.events.length = Math.min(this.events.length, s.eventsFrom);
    for (const e of s.events) this.events.push(e);
    this.ranSinceTake += s.ran;
    this.simMsSinceTake += s.simMs;
    this.snapMsSinceTake += s.snapshotMs;
    this.onSnapshot();
  }

  private die(message: string): void {
    if (this.fatal) return;
    this.fatal = message;
    for (const p of this.pending.values()) p.reject(new Error(message));
    this.pending.clear();
    this.worker.terminate();
    this.onFatal(message);
  }
}

/** Whether a replay file's text is a user agent's run (its code re-runs in the worker). */
function userRunFile(text: string): boolean {
  try {
    return (JSON.parse(text) as { agent?: { profile?: unknown } }).agent?.profile === "user";
  } catch {
    return false; // the worker reports what is wrong with it
  }
}
