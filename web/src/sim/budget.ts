// The simulation time budget per animation frame at "max" speed: the largest budget that
// still keeps the page drawing at ≥ 30 fps. Additive increase while frames arrive on time,
// multiplicative decrease when a frame is late for a reason other than the simulation
// overshooting its own budget (an agent replan inside one cycle is not the budget's fault).
// Where 30 fps is out of reach whatever the budget (drawing alone takes longer, e.g. WebGL's
// synchronous canvas read-back on a software compositor), the simulation gets as much time per
// frame as everything else, so the run still goes fast.
// Only the browser's clock is read here; nothing in the simulation sees it.

export class FrameBudget {
  /** A frame is on time when it arrives within this many ms (two 60 Hz vsyncs + jitter). */
  static readonly ON_TIME_MS = 36;
  /** Never less: where 30 fps is out of reach (a slow GPU path), the run still advances. */
  static readonly MIN_MS = 10;
  static readonly MAX_MS = 28;
  static readonly START_MS = 12;
  /** Added after an on-time frame, ms. */
  static readonly GROW_MS = 0.5;
  /** Factor applied after a late frame. */
  static readonly SHRINK = 0.75;

  private budget = FrameBudget.START_MS;
  private lastOvershootMs = 0;
  private lastSimMs = 0;
  /** Smoothed frame time not spent simulating (drawing, panels, the browser), ms. */
  private otherMs = 0;

  /** The simulation budget for this frame, ms. */
  get ms(): number {
    return this.budget;
  }

  /**
   * Adapts the budget to the last frame: `dtMs` since the previous animation frame, and how
   * long the previous frame's simulation actually took (`simMs`) against its budget.
   */
  update(dtMs: number): void {
    if (dtMs <= 0) return;
    const other = Math.max(0, dtMs - this.lastSimMs);
    this.otherMs = this.otherMs === 0 ? other : 0.7 * this.otherMs + 0.3 * other;
    if (this.otherMs + FrameBudget.MIN_MS > FrameBudget.ON_TIME_MS) {
      this.budget = Math.min(FrameBudget.MAX_MS, Math.max(FrameBudget.MIN_MS, this.otherMs));
      return;
    }
    const late = dtMs - this.lastOvershootMs > FrameBudget.ON_TIME_MS;
    this.budget = late
      ? Math.max(FrameBudget.MIN_MS, this.budget * FrameBudget.SHRINK)
      : Math.min(FrameBudget.MAX_MS, this.budget + FrameBudget.GROW_MS);
  }

  /** Records what this frame's simulation took, for the next `update`. */
  spent(simMs: number, budgetMs: number): void {
    this.lastSimMs = simMs;
    this.lastOvershootMs = Math.max(0, simMs - budgetMs);
  }

  /** Back to the starting budget (a new run, a speed change). */
  reset(): void {
    this.budget = FrameBudget.START_MS;
    this.lastOvershootMs = 0;
    this.lastSimMs = 0;
    this.otherMs = 0;
  }
}
