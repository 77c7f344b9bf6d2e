// The user-agent contract shared by the JavaScript and Python runtimes (both run in the
// simulation worker): the Measures an agent receives each cycle, the Actions it answers, the
// located error of user code. Field names are documented in the README ("Your own agent").

/** What a user agent receives each cycle (RatoLab's own agent gets the same Measures). */
export interface UserMeasures {
  /** The cycle (`Time`): 0 before the first running cycle, then 1, 2, … */
  time: number;
  /** IR obstacle sensors by id (0 front, 1 left +60°, 2 right −60°, 3 back), ≈ 1/distance; null when not sent. */
  ir: (number | null)[];
  /** Compass heading, whole degrees −180..180 (noisy); null when not sent. */
  compass: number | null;
  /** Index of the target area fully under the robot, −1 for none; null when not sent. */
  ground: number | null;
  /** Bumper: the last move was refused; null when not sent. */
  collision: boolean | null;
  /** GPS position (lab units, with the simulator's offset), only when the maze turns GPS on. */
  gps: { x: number; y: number } | null;
  /** The simulator's Start / Stop buttons. */
  start: boolean;
  stop: boolean;
  /** The LEDs as the simulator echoes them. */
  leds: { visiting: boolean; returning: boolean; end: boolean };
}

/** What a user agent answers: motor powers (clamped to ±0.15) and LEDs; missing = unchanged. */
export interface UserActions {
  left?: number | undefined;
  right?: number | undefined;
  visiting?: boolean | undefined;
  returning?: boolean | undefined;
  end?: boolean | undefined;
}

/** What `init(info)` receives once before the first step. */
export interface UserInfo {
  /** Registered IR sensor angles, degrees, by sensor id. */
  irAngles: number[];
  /** The run's SimTime in cycles (0: untimed). */
  simTime: number;
  /** The robot's id (grid position). */
  robotId: number;
}

export type Language = "javascript" | "python";

/** An error in user code, located in the user's file (1-based line and column). */
export class UserCodeError extends Error {
  constructor(
    readonly file: string,
    readonly line: number | null,
    readonly column: number | null,
    readonly detail: string,
  ) {
    super(line !== null ? `${file}:${line}:${column ?? 1}: error: ${detail}` : `${file}: error: ${detail}`);
    this.name = "UserCodeError";
  }
}

/** Decodes `Sim.userMeasures()` or the exchange buffer `SimHandle.userIo()` (their flat layout: crates/wasm/src/user_io.rs). */
export function decodeMeasures(v: Float64Array): UserMeasures {
  const num = (x: number | undefined): number | null => (x === undefined || Number.isNaN(x) ? null : x);
  const bool = (x: number | undefined): boolean | null => (x === undefined || Number.isNaN(x) ? null : x !== 0);
  const gx = num(v[8]);
  const gy = num(v[9]);
  return {
    time: v[0] ?? 0,
    ir: [num(v[1]), num(v[2]), num(v[3]), num(v[4])],
    compass: num(v[5]),
    ground: num(v[6]),
    collision: bool(v[7]),
    gps: gx !== null && gy !== null ? { x: gx, y: gy } : null,
    start: v[10] === 1,
    stop: v[11] === 1,
    leds: { visiting: v[12] === 1, returning: v[13] === 1, end: v[14] === 1 },
  };
}

/** Writes checked Actions into the answer part of the exchange buffer (`SimHandle.userIo`). */
export function encodeActions(a: UserActions, io: Float64Array, at: number): void {
  const flag = (b: boolean | undefined) => (b === undefined ? NaN : b ? 1 : 0);
  io[at] = a.left ?? NaN;
  io[at + 1] = a.right ?? NaN;
  io[at + 2] = flag(a.visiting);
  io[at + 3] = flag(a.returning);
  io[at + 4] = flag(a.end);
}

/** Checks what `step` returned; throws a TypeError naming the bad field. */
export function checkActions(a: unknown): UserActions {
  if (a === undefined || a === null) return {};
  if (typeof a !== "object" || Array.isArray(a)) {
    throw new TypeError(`step must return an object like { left: 0.1, right: 0.1 }, got ${Array.isArray(a) ? "an array" : typeof a}`);
  }
  const o = a as Record<string, unknown>;
  const out: UserActions = {};
  for (const k of ["left", "right"] as const) {
    const x = o[k];
    if (x === undefined || x === null) continue;
    if (typeof x !== "number" || !Number.isFinite(x)) throw new TypeError(`actions.${k} must be a finite number, got ${String(x)}`);
    out[k] = x;
  }
  for (const k of ["visiting", "returning", "end"] as const) {
    const x = o[k];
    if (x === undefined || x === null) continue;
    if (typeof x !== "boolean") throw new TypeError(`actions.${k} must be true or false, got ${String(x)}`);
    out[k] = x;
  }
  return out;
}
