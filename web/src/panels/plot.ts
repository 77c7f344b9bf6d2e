// A live plot of the last few hundred cycles, drawn with uPlot: the four IR readings (1/d,
// left axis) and the pose error (units, right axis), x = cycle. Every cycle is plotted at any
// speed (each snapshot carries the session's per-cycle history, `Sim.plotHistory`). The y
// ranges follow the data (nothing is clipped), the legend is uPlot's HTML one under the plot.
import uPlot from "uplot";
import "uplot/dist/uPlot.min.css";
import { observeCssSize } from "../ui/dom";

const WINDOW_CYCLES = 400;
/** Series colours: distinct hues, each ≥ 3:1 against the plot's light and dark backgrounds. */
const SERIES: { label: string; stroke: string; scale: string; dash?: number[] }[] = [
  { label: "IR front", stroke: "#e03131", scale: "ir" },
  { label: "IR left", stroke: "#1c7ed6", scale: "ir" },
  { label: "IR right", stroke: "#2f9e44", scale: "ir" },
  { label: "IR back", stroke: "#ae3ec9", scale: "ir" },
  { label: "pose error (u)", stroke: "#e8590c", scale: "err", dash: [6, 3] },
];
/** Room for the legend under the chart until its real height is known. */
const LEGEND_H = 26;

export class Plot {
  private cyc: number[] = [];
  private series: number[][] = SERIES.map(() => []);
  private readonly chart: uPlot;
  private size = { w: 0, h: 0 };
  /** The legend's height (measured when the box resizes: it wraps on narrow screens). */
  private legendH = LEGEND_H;
  /** The axes' colour: the page's --fg, read again only when the theme changes. */
  private readonly fg = themeColour("--fg", "#1d1f27");

  constructor(box: HTMLElement) {
    const axis = (label: string, scale: string, side: 1 | 2 | 3): uPlot.Axis => ({
      scale,
      side,
      label,
      labelSize: 16,
      labelFont: "12px system-ui, sans-serif",
      font: "12px system-ui, sans-serif",
      size: 42,
      stroke: () => this.fg.value,
      grid: { stroke: "rgba(128,128,128,0.22)", width: 1 },
      ticks: { stroke: "rgba(128,128,128,0.4)", width: 1 },
    });
    const opts: uPlot.Options = {
      width: Math.max(100, box.clientWidth),
      height: Math.max(60, box.clientHeight - LEGEND_H),
      pxAlign: 0,
      cursor: { show: false },
      legend: { show: true, live: false },
      scales: {
        x: { time: false },
        // From 0 to at least 1 (the data's own maximum above that): nothing is clipped.
        ir: { range: (_u, _min, max) => [0, niceCeil(Math.max(1, max))] },
        err: { range: (_u, _min, max) => [0, niceCeil(Math.max(0.1, max))] },
      },
      axes: [
        { ...axis("cycle", "x", 2), size: 34, labelSize: 14 },
        axis("IR (1/distance)", "ir", 3),
        { ...axis("pose error (u)", "err", 1), grid: { show: false } },
      ],
      series: [
        { label: "cycle" },
        ...SERIES.map((s) => ({ label: s.label, stroke: s.stroke, width: 1.25, scale: s.scale, points: { show: false }, ...(s.dash ? { dash: s.dash } : {}) })),
      ],
    };
    this.chart = withCpuCanvas(() => new uPlot(opts, this.data(), box));
    this.chart.root.dataset.testid = "plot-chart";
    observeCssSize(box, (w, h) => {
      this.size = { w, h };
      const legend = this.chart.root.querySelector<HTMLElement>(".u-legend");
      this.legendH = Math.max(LEGEND_H, (legend?.offsetHeight ?? 0) + 4);
    });
  }

  clear(): void {
    this.cyc = [];
    this.series = SERIES.map(() => []);
  }

  /** The cycles plotted, oldest first. */
  cycles(): number[] {
    return this.cyc.slice();
  }

  /** Replaces the samples with a snapshot's history: six numbers a cycle (cycle, 4 IR, pose error). */
  setHistory(h: Float32Array): void {
    const n = Math.floor(h.length / 6);
    const last = n > 0 ? h[(n - 1) * 6]! : 0;
    this.cyc = [];
    this.series = SERIES.map(() => []);
    for (let i = 0; i < n; i++) {
      const o = i * 6;
      const c = h[o]!;
      if (c < last - WINDOW_CYCLES) continue;
      this.cyc.push(c);
      for (let k = 0; k < 5; k++) {
        const v = h[o + 1 + k]!;
        this.series[k]!.push(Number.isFinite(v) ? v : NaN);
      }
    }
  }

  draw(): void {
    const w = Math.round(this.size.w);
    const hgt = Math.round(this.size.h) - this.legendH;
    if (w > 0 && hgt > 0 && (w !== this.chart.width || hgt !== this.chart.height)) this.chart.setSize({ width: w, height: hgt });
    const last = this.cyc[this.cyc.length - 1] ?? 0;
    const x1 = Math.max(last, WINDOW_CYCLES);
    this.chart.batch(() => {
      this.chart.setData(this.data(), false);
      this.chart.setScale("x", { min: x1 - WINDOW_CYCLES, max: x1 });
    });
  }

  private data(): uPlot.AlignedData {
    return [this.cyc, ...this.series.map((s) => s.map((v) => (Number.isNaN(v) ? null : v)))] as uPlot.AlignedData;
  }
}

/**
 * Runs `make` with 2D canvases created CPU-backed (`willReadFrequently`), as the plot's canvas
 * was before uPlot: through a software GPU (SwiftShader in headless Chromium) its strokes would
 * cost the GPU process, which also composites every frame of the maze view. uPlot asks for its
 * context once, synchronously, in its constructor.
 */
function withCpuCanvas<T>(make: () => T): T {
  const proto = HTMLCanvasElement.prototype as unknown as { getContext: (type: string, o?: object) => unknown };
  const original = proto.getContext;
  proto.getContext = function (this: HTMLCanvasElement, type: string, o?: object) {
    return original.call(this, type, type === "2d" ? { ...o, willReadFrequently: true } : o);
  };
  try {
    return make();
  } finally {
    proto.getContext = original;
  }
}

/**
 * A CSS custom property of the root, cached: read on first use and after each theme change (the
 * root's `data-theme`, the system's colour scheme). Reading it at every draw would make the
 * browser recompute the page's style right after the panels' writes, every frame.
 */
function themeColour(name: string, fallback: string): { readonly value: string } {
  let cached: string | null = null;
  const forget = () => (cached = null);
  new MutationObserver(forget).observe(document.documentElement, { attributes: true, attributeFilter: ["data-theme", "class", "style"] });
  window.matchMedia?.("(prefers-color-scheme: dark)").addEventListener?.("change", forget);
  return {
    get value() {
      cached ??= getComputedStyle(document.documentElement).getPropertyValue(name).trim() || fallback;
      return cached;
    },
  };
}

/** The smallest of 1, 2, 2.5, 5 × 10^k at or above `v`. */
function niceCeil(v: number): number {
  const p = Math.pow(10, Math.floor(Math.log10(v)));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * p >= v - 1e-12) return m * p;
  return 10 * p;
}
