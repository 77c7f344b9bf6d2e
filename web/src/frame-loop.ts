// The animation loop: one requestAnimationFrame scheduled at a time (as eframe's web runner),
// the canvas kept at its CSS size × devicePixelRatio, and the rule for when a snapshot is drawn.
// What a frame asks for, draws and refreshes is the app's (the hooks); this file only paces it.
import { observeCssSize } from "./ui/dom";

/** What the loop drives. */
export interface FrameHooks {
  /** Called at the start of every animation frame (ask the worker for a snapshot, count time). */
  begin(now: number, dtMs: number): void;
  /** Whether there is something new to draw (a new snapshot, a changed view). */
  due(): boolean;
  /** Draws it; false when nothing was drawn (the browser skipped the frame, an error). */
  draw(now: number): boolean;
  /** The canvas was resized to `w` × `h` device px at `dpr`. */
  resized(w: number, h: number, dpr: number): void;
  /** After each animation frame; false stops the loop for good (a panic). */
  end(now: number): boolean;
}

export class FrameLoop {
  private last = 0;
  private scheduled = false;
  private stopped = false;
  /** Whether an animation frame has begun since the last draw. */
  private frameOpen = false;
  private sizeKey = "";
  /** The canvas' CSS size, kept by a ResizeObserver (reading clientWidth each frame would force a layout). */
  private cssSize: { w: number; h: number } | null = null;
  /** Inside an animation frame callback (what it drew is committed when it returns). */
  private inFrame = false;
  /** Frames drawn so far. */
  draws = 0;
  /** Animation frames begun since the first draw. */
  framesSinceFirstDraw = 0;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly hooks: FrameHooks,
  ) {
    observeCssSize(canvas, (w, h) => (this.cssSize = { w, h }));
  }

  /** Schedules the next animation frame unless one is scheduled already. */
  start(): void {
    if (this.scheduled || this.stopped) return;
    this.scheduled = true;
    requestAnimationFrame((t) => this.frame(t));
  }

  stop(): void {
    this.stopped = true;
  }

  get isStopped(): boolean {
    return this.stopped;
  }

  private frame(now: number): void {
    this.scheduled = false;
    if (this.stopped) return;
    const dt = this.last === 0 ? 0 : now - this.last;
    this.last = now;
    this.hooks.begin(now, dt);
    this.resize();
    this.frameOpen = true;
    this.inFrame = true;
    try {
      this.drawIfDue(now);
    } finally {
      this.inFrame = false;
    }
    if (this.draws > 0) this.framesSinceFirstDraw += 1;
    if (!this.hooks.end(now)) {
      this.stopped = true;
      return;
    }
    this.start();
  }

  /**
   * Draws if something is due, at most once per animation frame: from the frame callback, or as
   * soon as a snapshot arrives when this frame has not drawn yet. (The main thread often reads
   * the worker's messages only after the next frame callback has run, e.g. behind WebGL's
   * synchronous canvas read-back; waiting for the next callback would then skip every other
   * frame.)
   */
  drawIfDue(now: number = performance.now()): void {
    if (!this.frameOpen || this.stopped || !this.hooks.due()) return;
    if (!this.hooks.draw(now)) return;
    this.frameOpen = false;
    this.draws += 1;
  }

  /**
   * Calls `done` once what was drawn last has been committed to the compositor: right after
   * the current animation frame's task (its commit follows the callbacks), or after the next
   * frame's when it was drawn outside one (a snapshot drawn as it arrived). What the timeline's
   * jump figures call "on screen".
   */
  afterCommit(done: () => void): void {
    const after = () => {
      const c = new MessageChannel();
      c.port1.onmessage = () => {
        c.port1.close();
        done();
      };
      c.port2.postMessage(null);
    };
    if (this.inFrame) after();
    else requestAnimationFrame(after);
  }

  private resize(): void {
    const c = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const css = this.cssSize ?? { w: c.clientWidth, h: c.clientHeight };
    const w = Math.max(1, Math.round(css.w * dpr));
    const h = Math.max(1, Math.round(css.h * dpr));
    const key = `${w}x${h}@${dpr}`;
    if (key === this.sizeKey) return;
    this.sizeKey = key;
    c.width = w;
    c.height = h;
    this.hooks.resized(w, h, dpr);
  }
}
