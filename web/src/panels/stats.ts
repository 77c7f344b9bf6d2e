// The stats line: simulated cycles per second and rendered frames per second over the last
// second of running (the window restarts at Play, so idle time before a run never counts), plus
// the time of the first rendered frame since navigation.
import { setText } from "../ui/dom";

export class Stats {
  private frames: number[] = [];
  private cycles: { t: number; n: number }[] = [];
  firstFrameMs: number | null = null;
  /** Peak of the 1-second averages, for reports. */
  peakCps = 0;
  lastCps = 0;
  lastFps = 0;
  private lastShown = -Infinity;
  /** The line's text changes at most this often (ms): readable, and cheap to lay out. */
  static readonly TEXT_PERIOD_MS = 250;
  /** Rates are shown once the window holds this much running time (s), or at the run's end. */
  static readonly MIN_SPAN_S = 0.25;

  /** Totals while Running: wall time, cycles and drawn frames (the Targets' measurement). */
  readonly run = { ms: 0, cycles: 0, frames: 0, simMs: 0, snapMs: 0, drawMs: 0, panelMs: 0 };

  constructor(private readonly el: HTMLElement) {}

  /** Accounts one animation frame spent in Running. */
  running(dtMs: number, cycles: number, drew: boolean): void {
    this.run.ms += dtMs;
    this.run.cycles += cycles;
    if (drew) this.run.frames += 1;
  }

  /** Forgets the previous run: totals, rates and the line's text. */
  reset(): void {
    this.clearRun();
    this.frames = [];
    this.cycles = [];
    this.lastCps = 0;
    this.lastFps = 0;
    this.lastShown = -Infinity;
    setText(this.el, "– cycles/s · – fps");
  }

  clearRun(): void {
    this.run.ms = 0;
    this.run.cycles = 0;
    this.run.frames = 0;
    this.run.simMs = 0;
    this.run.snapMs = 0;
    this.run.drawMs = 0;
    this.run.panelMs = 0;
  }

  /** Starts a new measuring window at `now` (Play). */
  restartWindow(now: number): void {
    this.frames = [now];
    this.cycles = [{ t: now, n: 0 }];
  }

  /** Accounts a drawn frame (at any time: the first one is the first-frame time). */
  drawn(now: number): void {
    if (this.firstFrameMs === null) {
      this.firstFrameMs = now;
      performance.mark("rato:first-frame");
    }
  }

  /** Accounts a frame drawn while running, with the cycles run since the previous one. */
  frame(now: number, cyclesRun: number): void {
    this.drawn(now);
    this.frames.push(now);
    this.cycles.push({ t: now, n: cyclesRun });
    const cut = now - 1000;
    while (this.frames.length > 0 && this.frames[0]! < cut) this.frames.shift();
    while (this.cycles.length > 0 && this.cycles[0]!.t < cut) this.cycles.shift();
    const span = this.frames.length > 1 ? (now - this.frames[0]!) / 1000 : 1;
    this.lastFps = this.frames.length > 1 ? (this.frames.length - 1) / span : 0;
    const n = this.cycles.slice(1).reduce((a, c) => a + c.n, 0);
    this.lastCps = this.frames.length > 1 ? n / span : 0;
    if (span > 0.5) this.peakCps = Math.max(this.peakCps, this.lastCps);
    // A rate over the first few ms of a run means nothing: wait for MIN_SPAN_S of it.
    if (span >= Stats.MIN_SPAN_S && now - this.lastShown >= Stats.TEXT_PERIOD_MS) this.show(now);
  }

  /** Shows the latest figures now, however short the run was (at the end of a run). */
  flush(now: number = performance.now()): void {
    if (this.frames.length > 1) this.show(now);
  }

  private show(now: number): void {
    this.lastShown = now;
    setText(this.el, `${Math.round(this.lastCps)} cycles/s · ${Math.round(this.lastFps)} fps`);
  }
}
