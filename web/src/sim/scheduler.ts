// The fixed-cycle accumulator: how many simulation cycles to run in one animation frame.
// 1× is real CiberRato time (20 cycles/s, 50 ms a cycle); "max" runs cycles for an adaptive
// time budget per frame (sim/budget.ts) so the page keeps rendering at ≥ 30 fps. Step runs
// exactly one cycle while paused (elsewhere).
import { FrameBudget } from "./budget";

/** Cycles per second at 1×. */
export const REAL_TIME_CPS = 20;

export type Speed = number | "max";

export class Scheduler {
  private acc = 0;
  /** Never run more than this many frames' worth of backlog (a hidden tab, a slow frame). */
  private static readonly MAX_BACKLOG_S = 0.25;
  /** Cycles run between clock reads at "max" (1: a slow cycle overshoots by itself only). */
  static readonly MAX_CHUNK = 1;
  /** The per-frame simulation budget at "max". */
  readonly budget = new FrameBudget();

  constructor(public speed: Speed = 1) {}

  /** Forget any accumulated fraction (after pause, reset, a speed change). */
  clear(): void {
    this.acc = 0;
    this.budget.reset();
  }

  /**
   * Runs the cycles due after `dtMs` of wall time through `run(n) -> ran`. Returns cycles run.
   * `now` gives the clock for the "max" budget.
   */
  tick(dtMs: number, run: (n: number) => number, now: () => number = () => performance.now()): number {
    if (this.speed === "max") {
      this.budget.update(dtMs);
      const budget = this.budget.ms;
      const t0 = now();
      let total = 0;
      let spent = 0;
      while (spent < budget) {
        const ran = run(Scheduler.MAX_CHUNK);
        total += ran;
        spent = now() - t0;
        if (ran < Scheduler.MAX_CHUNK) break;
      }
      this.budget.spent(spent, budget);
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
