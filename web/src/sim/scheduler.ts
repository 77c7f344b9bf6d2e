// The fixed-cycle accumulator: how many simulation cycles to run in one animation frame.
// 1× is real CiberRato time (20 cycles/s, 50 ms a cycle); "max" runs cycles for a time budget
// per frame so the page keeps rendering. Step runs exactly one cycle while paused (elsewhere).

/** Cycles per second at 1×. */
export const REAL_TIME_CPS = 20;

export type Speed = number | "max";

export class Scheduler {
  private acc = 0;
  /** Never run more than this many frames' worth of backlog (a hidden tab, a slow frame). */
  private static readonly MAX_BACKLOG_S = 0.25;
  /**
   * Simulation budget per animation frame at "max": this share of the last frame interval,
   * clamped to [MAX_BUDGET_MIN_MS, MAX_BUDGET_MAX_MS] so drawing keeps ≥ 30 fps.
   */
  static readonly MAX_SHARE = 0.7;
  static readonly MAX_BUDGET_MIN_MS = 6;
  static readonly MAX_BUDGET_MAX_MS = 22;
  /** Cycles run between clock reads at "max". */
  static readonly MAX_CHUNK = 4;

  constructor(public speed: Speed = 1) {}

  /** Forget any accumulated fraction (after pause, reset, a speed change). */
  clear(): void {
    this.acc = 0;
  }

  /**
   * Runs the cycles due after `dtMs` of wall time through `run(n) -> ran`. Returns cycles run.
   * `now` gives the clock for the "max" budget.
   */
  tick(dtMs: number, run: (n: number) => number, now: () => number = () => performance.now()): number {
    if (this.speed === "max") {
      const budget = Math.min(Math.max(dtMs * Scheduler.MAX_SHARE, Scheduler.MAX_BUDGET_MIN_MS), Scheduler.MAX_BUDGET_MAX_MS);
      const t0 = now();
      let total = 0;
      while (now() - t0 < budget) {
        const ran = run(Scheduler.MAX_CHUNK);
        total += ran;
        if (ran < Scheduler.MAX_CHUNK) break;
      }
      return total;
    }
    const rate = REAL_TIME_CPS * this.speed;
    const dt = Math.min(Math.max(dtMs, 0) / 1000, Scheduler.MAX_BACKLOG_S);
    this.acc += dt * rate;
    const due = Math.floor(this.acc);
    this.acc -= due;
    if (due <= 0) return 0;
    const ran = run(due);
    if (ran < due) this.acc = 0;
    return ran;
  }
}

/** Parses a URL / select speed value: a positive multiple of real time, or "max". */
export function parseSpeed(v: string | null | undefined): Speed | null {
  if (v == null) return null;
  if (v === "max") return "max";
  const x = Number(v);
  return Number.isFinite(x) && x > 0 ? x : null;
}
