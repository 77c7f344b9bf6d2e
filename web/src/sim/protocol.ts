// The messages between the app (main thread) and the simulation worker (sim.worker.ts). The
// worker owns the run; the app sends commands and asks for at most one snapshot per animation
// frame, so no message ever queues up unboundedly. Typed arrays travel as transferables.
import type { DrawnText, Loaded, MazeSource, RaceRow, RunConfig, RunStats, Summary } from "./client";
import type { Speed } from "./scheduler";

/** Everything the app shows of a run at one moment (the latest one the worker had). */
export interface Snapshot {
  /** How many commands (every request but `snapshot`) the worker had handled when it took this. */
  epoch: number;
  cycle: number;
  over: boolean;
  /** The parity digest at `cycle` (16 hex digits). */
  digest: string;
  /** The render frame, serialised (`Sim.frameBytes`), for `Renderer.draw`. */
  frame: Uint8Array;
  /** Robot 1's last cycles for the plot (`Sim.plotHistory`: cycle, 4 IR, pose error per cycle). */
  history: Float32Array;
  summary: Summary;
  /** Robot 1's reference mapping.out / planning.out (scoring modes 2 and 3, once running). */
  reference: string | null;
  /** Robot 1's agent's own map (mode 2) or path file (mode 3) so far; null when it hands in none. */
  agentOutput: string | null;
  /** Cycles run and ms spent simulating since the previous snapshot (the stats line). */
  ran: number;
  simMs: number;
  /** The furthest cycle of the run computed so far (the timeline's end). */
  horizon: number;
  /** The run's events from index `eventsFrom` on that the app has not had yet. */
  eventsFrom: number;
  events: TimelineEvent[];
  /** Keyframes: interval, count, bytes, whether the agent can be copied, live heap bytes. */
  keyframes: KeyframeInfo;
  /** The worker's ms for the last jump (restore + re-simulation), 0 before one. */
  seekMs: number;
  /** The worker's ms for building this snapshot (frame, summary, plot, events). */
  snapshotMs: number;
  /** Epoch ms (`timeOrigin + now()`) the worker received the request this answers, and posted the snapshot. */
  workerAt: [number, number];
  /** Labels the user agent drew (the page draws text over the canvas). */
  texts: DrawnText[];
  /** A race's results table at this cycle (one row per agent); absent for a single run. */
  race?: RaceRow[];
  /** A ghost race's other runs at this cycle (`Sim.raceGhost`), drawn over the view. */
  raceGhosts?: Float64Array[];
  /** The compared run (a second replay of the same maze) at the same cycle, if one is loaded. */
  compare?: { cycle: number; ghost: Float64Array };
}

/** Both runs' statistics for the side-by-side table. */
export interface CompareStats {
  current: RunStats;
  compared: RunStats | null;
}

/** One event of the run (mirrors rato_session::Event, its kind flattened). */
export interface TimelineEvent {
  cycle: number;
  robot: number;
  event: "state" | "target_found" | "collision" | "led" | "replan" | "finished" | "draw";
  from?: string;
  to?: string;
  target?: number;
  led?: string;
  on?: boolean;
  reason?: string;
}

export interface KeyframeInfo {
  /** The widest gap between keyframes (cycles; cycle 0 and the horizon included). */
  interval: number;
  count: number;
  bytes: number;
  /** The dearest gap: ms of re-simulation (what a jump costs at most, as first computed). */
  gapMs: number;
  /** Keyframes left near the shown cycle by jumps (part of `count`). */
  near: number;
  /** False: the agent cannot be copied and jumps back re-simulate from cycle 0. */
  copies: boolean;
  /** The keyframes were re-placed for the horizon while idle (`Sim.refine`). */
  refined: boolean;
  heapBytes: number;
}

/** What does not change during a run. */
export interface RunInfo {
  labName: string;
  /** The lab's width and height, units. */
  labSize: [number, number];
  warnings: string[];
  /** Flattened walls: `[height, n, x0, y0, …]` per wall. */
  walls: Float64Array;
  /** A run opened from a replay file: its maze and settings (the app shows them). */
  opened?: { source: MazeSource; config: RunConfig };
}

/** App → worker. Requests with an `id` get exactly one `Reply` with that id. */
export type Request =
  | { type: "init"; id: number; module: Loaded }
  | { type: "create"; id: number; source: MazeSource; config: RunConfig }
  | { type: "reset"; id: number }
  | { type: "step"; id: number; n: number }
  | { type: "pause"; id: number }
  | { type: "seek"; id: number; cycle: number }
  | { type: "openRun"; id: number; file: string; text: string }
  | { type: "runFile"; id: number; noise: string }
  | { type: "ghost"; id: number }
  | { type: "compare"; id: number; file: string; text: string }
  | { type: "uncompare"; id: number }
  | { type: "stats"; id: number }
  | { type: "play"; speed: Speed }
  | { type: "speed"; speed: Speed }
  | { type: "snapshot" };

/** Worker → app. */
export type Reply =
  | { type: "reply"; id: number; ok: true; info?: RunInfo; snapshot?: Snapshot; text?: string; ghost?: Float64Array; stats?: CompareStats }
  | { type: "reply"; id: number; ok: false; error: string }
  | { type: "snapshot"; snapshot: Snapshot }
  /** The keyframes were re-placed while idle: their new figures. */
  | { type: "keyframes"; keyframes: KeyframeInfo }
  | { type: "panic"; error: string }
  /** The user agent failed while running (its located message); the worker stopped the run. */
  | { type: "user-error"; error: string }
  /** Loading the Python runtime: bytes so far (a progress bar). */
  | { type: "progress"; stage: string; loaded: number; total: number };
