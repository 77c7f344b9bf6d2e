// A live plot of the last few hundred cycles: the four IR readings and the pose error, drawn on
// a canvas of its own (no charting dependency). Every cycle is plotted at any speed: each
// snapshot carries the session's per-cycle history (`Sim.plotHistory`), x = cycle. The canvas
// size comes from a ResizeObserver, so drawing never forces a layout mid-frame.
import { observeCssSize } from "../ui/dom";

const WINDOW_CYCLES = 400;
const COLORS = ["#e03131", "#1c7ed6", "#2f9e44", "#9c36b5", "#111111"];
const LABELS = ["IR front", "IR left", "IR right", "IR back", "pose error ×10"];

interface Sample {
  cycle: number;
  v: number[];
}

export class Plot {
  private samples: Sample[] = [];
  private readonly ctx: CanvasRenderingContext2D | null;
  /** CSS size of the canvas, kept up to date by a ResizeObserver. */
  private css = { w: 0, h: 0 };

  constructor(private readonly canvas: HTMLCanvasElement) {
    // A CPU-backed canvas: a few thousand short strokes rasterise faster on the CPU than through
    // the GPU canvas path, and with a software GPU (SwiftShader) the GPU process is the one
    // that also composites every frame of the maze view.
    this.ctx = canvas.getContext("2d", { willReadFrequently: true });
    this.css = { w: canvas.clientWidth, h: canvas.clientHeight };
    observeCssSize(canvas, (w, h) => (this.css = { w, h }));
  }

  clear(): void {
    this.samples = [];
  }

  /** The cycles plotted, oldest first. */
  cycles(): number[] {
    return this.samples.map((s) => s.cycle);
  }

  /** Replaces the samples with a snapshot's history: six numbers a cycle (cycle, 4 IR, pose error). */
  setHistory(h: Float32Array): void {
    const samples: Sample[] = [];
    for (let i = 0; i + 6 <= h.length; i += 6) {
      const err = h[i + 5]!;
      samples.push({ cycle: h[i]!, v: [h[i + 1]!, h[i + 2]!, h[i + 3]!, h[i + 4]!, err * 10] });
    }
    const last = samples[samples.length - 1];
    this.samples = last ? samples.filter((s) => s.cycle >= last.cycle - WINDOW_CYCLES) : samples;
  }

  draw(): void {
    const ctx = this.ctx;
    if (!ctx) return;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(this.css.w * dpr));
    const hgt = Math.max(1, Math.round(this.css.h * dpr));
    if (this.canvas.width !== w || this.canvas.height !== hgt) {
      this.canvas.width = w;
      this.canvas.height = hgt;
    }
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const cw = w / dpr;
    const ch = hgt / dpr;
    ctx.clearRect(0, 0, cw, ch);
    ctx.fillStyle = "#fafafa";
    ctx.fillRect(0, 0, cw, ch);
    const last = this.samples[this.samples.length - 1];
    const x1 = last ? Math.max(last.cycle, WINDOW_CYCLES) : WINDOW_CYCLES;
    const x0 = x1 - WINDOW_CYCLES;
    const ymax = 5;
    const top = 14;
    const X = (c: number) => ((c - x0) / WINDOW_CYCLES) * cw;
    const Y = (v: number) => top + (1 - Math.min(v, ymax) / ymax) * (ch - top - 2);
    ctx.lineWidth = 1.25;
    COLORS.forEach((color, k) => {
      ctx.strokeStyle = color;
      ctx.beginPath();
      let pen = false;
      for (const s of this.samples) {
        const v = s.v[k];
        if (v === undefined || !Number.isFinite(v)) {
          pen = false;
          continue;
        }
        if (pen) ctx.lineTo(X(s.cycle), Y(v));
        else ctx.moveTo(X(s.cycle), Y(v));
        pen = true;
      }
      ctx.stroke();
    });
    ctx.font = "10px system-ui, sans-serif";
    let lx = 4;
    LABELS.forEach((label, k) => {
      ctx.fillStyle = COLORS[k]!;
      ctx.fillText(label, lx, 10);
      lx += ctx.measureText(label).width + 10;
    });
    ctx.fillStyle = "#666";
    ctx.fillText(`cycles ${Math.max(0, x0)}–${x1}`, cw - 90, ch - 4);
  }
}
