// The simulation worker's pacing clock: how many cycles to run now. 1× is real CiberRato time
// (20 cycles/s, 50 ms a cycle) from an accumulator of elapsed wall time; "max" runs cycles back
// to back for a short slice, then the worker yields so it can answer the app (snapshots,
// pause). Only the worker's clock is read here; nothing in the simulation sees it.

/** Cycles per second at 1×. */
export const REAL_TIME_CPS = 20;

export type Speed = number | "max";

export class Scheduler {
  private acc = 0;
  /** Never run more than this much backlog at once (a throttled worker, a slow cycle). */
  private static readonly MAX_BACKLOG_S = 0.25;
  /** At "max": ms of cycles between two looks at the worker's message queue. */
  static readonly SLICE_MS = 4;
  /** At a real-time speed: ms between two ticks. */
  static readonly TICK_MS = 10;

  constructor(public speed: Speed = 1) {}

  /** Forget any accumulated fraction (after pause, reset, a speed change). */
  clear(): void {
    this.acc = 0;
  }

  /**
   * Runs the cycles due after `dtMs` of wall time through `run(n) -> ran`; at "max", one cycle
   * at a time for `SLICE_MS` of `now`, or, given `runUntil(deadline) -> ran` (a runner that
   * watches the clock itself: a user agent's loop, which reads it every cycle anyway), the
   * whole slice in one call. Returns cycles run (fewer once the run is over).
   */
  tick(dtMs: number, run: (n: number) => number, now: () => number = () => performance.now(), runUntil?: (deadline: number) => number): number {
    if (this.speed === "max") {
      const t0 = now();
      if (runUntil) return runUntil(t0 + Scheduler.SLICE_MS);
      let total = 0;
      do {
        const ran = run(1);
        total += ran;
        if (ran < 1) break;
      } while (now() - t0 < Scheduler.SLICE_MS);
      return total;
    }
    const dt = Math.min(Math.max(dtMs, 0) / 1000, Scheduler.MAX_BACKLOG_S);
    this.acc += dt * REAL_TIME_CPS * this.speed;
    const due = Math.floor(this.acc);
    this.acc -= due;
    if (due <= 0) return 0;
    const ran = run(due);
    if (ran < due) this.acc = 0;
    return ran;
  }
}

/**
 * {@link Scheduler.tick} for a run whose cycles finish asynchronously (a Python agent answers
 * through a promise): the same pacing, awaiting `run(n, deadline)`, which runs up to `n`
 * cycles and stops at the `deadline` (a `now()` value; at "max", the end of the slice).
 */
export async function tickAsync(
  s: Scheduler,
  dtMs: number,
  run: (n: number, deadline: number) => Promise<number>,
  now: () => number = () => performance.now(),
): Promise<number> {
  if (s.speed === "max") {
    const t0 = now();
    let total = 0;
    do {
      const ran = await run(Number.MAX_SAFE_INTEGER, t0 + Scheduler.SLICE_MS);
      total += ran;
      if (ran < 1) break;
    } while (now() - t0 < Scheduler.SLICE_MS);
    return total;
  }
  let due = 0;
  s.tick(dtMs, (n) => {
    due = n;
    return n;
  });
  if (due <= 0) return 0;
  const ran = await run(due, Infinity);
  if (ran < due) s.clear();
  return ran;
}

/** Parses a URL / select speed value: a positive multiple of real time, or "max". */
export function parseSpeed(v: string | null | undefined): Speed | null {
  if (v == null) return null;
  if (v === "max") return "max";
  const x = Number(v);
  return Number.isFinite(x) && x > 0 ? x : null;
}
