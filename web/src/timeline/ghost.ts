// The ghost overlay (issue 14 item 4): a 2D canvas over the maze view that draws, faintly, the
// robot, trail and paths of a pinned cycle (Pin) and of a second replay of the same maze at the
// shown cycle (Compare run…), plus the two runs' statistics side by side. It only draws what
// the worker sent (`Sim.ghost`), never touches the run.
import type { RunStats } from "../sim/client";
import type { CompareStats } from "../sim/protocol";
import { RACER_COLOURS } from "../race/colours";
import { byId, h, observeCssSize } from "../ui/dom";

/** Lab → CSS px of the maze view (the renderer's last frame), or null before one. */
export type ToCss = (x: number, y: number) => [number, number] | null;

interface Ghost {
  pose: [number, number, number];
  trail: Float64Array;
  paths: { kind: number; points: Float64Array }[];
}

/** Unflattens `Sim.ghost`'s `[x, y, heading, n, trail…, m, (kind, k, points…)…]`. */
export function parseGhost(v: Float64Array): Ghost | null {
  if (v.length < 5 || !Number.isFinite(v[0]!)) return null;
  const n = v[3]!;
  const trail = v.subarray(4, 4 + 2 * n);
  let i = 4 + 2 * n;
  const m = v[i++] ?? 0;
  const paths = [];
  for (let p = 0; p < m && i + 1 < v.length; p++) {
    const kind = v[i]!;
    const k = v[i + 1]!;
    paths.push({ kind, points: v.subarray(i + 2, i + 2 + 2 * k) });
    i += 2 + 2 * k;
  }
  return { pose: [v[0]!, v[1]!, v[2]!], trail, paths };
}

const PATH_COLOURS = ["#e03131", "#f08c00", "#7048e8", "#2f9e44", "#495057"];
/** The pinned cycle's ghost and the compared run's, in two colours. */
const PIN = "rgba(255, 255, 255, 0.85)";
const COMPARE = "rgba(255, 212, 59, 0.95)";

export class GhostOverlay {
  private readonly canvas = byId<HTMLCanvasElement>("ghost-canvas");
  private readonly ctx = this.canvas.getContext("2d");
  private css = { w: 0, h: 0 };
  /** Whether the canvas holds a drawing (an empty one is left alone: clearing it every frame
   * would make the browser composite, and with a software GPU read back, a full-size layer). */
  private inked = false;
  pinned: { cycle: number; ghost: Ghost } | null = null;
  compared: Ghost | null = null;
  /** A ghost race's other runs (lanes 2…), each in its lane's colour. */
  racers: (Ghost | null)[] = [];

  constructor() {
    observeCssSize(this.canvas, (w, h) => (this.css = { w, h }));
  }

  /** Redraws both ghosts with the view's current lab → CSS mapping. */
  draw(toCss: ToCss): void {
    const ctx = this.ctx;
    if (!ctx) return;
    const empty = !this.pinned && !this.compared && this.racers.every((g) => !g);
    if (empty && !this.inked) return;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(this.css.w * dpr));
    const hgt = Math.max(1, Math.round(this.css.h * dpr));
    if (this.canvas.width !== w || this.canvas.height !== hgt) {
      this.canvas.width = w;
      this.canvas.height = hgt;
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, w, hgt);
    this.inked = !empty;
    if (empty) return;
    // The view is affine in lab coordinates: three points give the whole mapping.
    const o = toCss(0, 0);
    const ex = toCss(1, 0);
    const ey = toCss(0, 1);
    if (!o || !ex || !ey) return;
    ctx.setTransform((ex[0] - o[0]) * dpr, (ex[1] - o[1]) * dpr, (ey[0] - o[0]) * dpr, (ey[1] - o[1]) * dpr, o[0] * dpr, o[1] * dpr);
    const unit = Math.hypot(ex[0] - o[0], ex[1] - o[1]) * dpr; // device px per lab unit
    if (this.pinned) this.drawGhost(ctx, this.pinned.ghost, PIN, unit);
    if (this.compared) this.drawGhost(ctx, this.compared, COMPARE, unit);
    this.racers.forEach((g, i) => g && this.drawGhost(ctx, g, RACER_COLOURS[i + 1] ?? COMPARE, unit));
  }

  private drawGhost(ctx: CanvasRenderingContext2D, g: Ghost, colour: string, unit: number): void {
    ctx.lineJoin = "round";
    ctx.globalAlpha = 0.55;
    for (const p of g.paths) this.polyline(ctx, p.points, PATH_COLOURS[p.kind] ?? colour, 2 / unit, [6 / unit, 4 / unit]);
    ctx.globalAlpha = 0.7;
    this.polyline(ctx, g.trail, colour, 2 / unit, []);
    ctx.globalAlpha = 0.6;
    const [x, y, heading] = g.pose;
    ctx.beginPath();
    ctx.arc(x, y, 0.5, 0, 2 * Math.PI);
    ctx.fillStyle = colour;
    ctx.fill();
    ctx.globalAlpha = 0.9;
    ctx.beginPath();
    ctx.moveTo(x, y);
    ctx.lineTo(x + 0.5 * Math.cos(heading), y + 0.5 * Math.sin(heading));
    ctx.strokeStyle = "#22242c";
    ctx.lineWidth = 2 / unit;
    ctx.stroke();
    ctx.globalAlpha = 1;
  }

  private polyline(ctx: CanvasRenderingContext2D, pts: Float64Array, colour: string, width: number, dash: number[]): void {
    if (pts.length < 4) return;
    ctx.beginPath();
    ctx.moveTo(pts[0]!, pts[1]!);
    for (let i = 2; i + 1 < pts.length; i += 2) ctx.lineTo(pts[i]!, pts[i + 1]!);
    ctx.setLineDash(dash);
    ctx.strokeStyle = colour;
    ctx.lineWidth = width;
    ctx.stroke();
    ctx.setLineDash([]);
  }
}

/** The two runs' statistics, side by side (hidden without a compared run). */
export function showCompareStats(stats: CompareStats | null): void {
  const table = byId<HTMLTableElement>("compare-stats");
  if (!stats?.compared) {
    table.hidden = true;
    table.replaceChildren();
    return;
  }
  const opt = (v: number | null) => (v === null || v === undefined ? "–" : String(v));
  const rows: [string, (s: RunStats) => string][] = [
    ["agent", (s) => s.agent],
    ["seed", (s) => String(s.seed)],
    ["outcome", (s) => (s.success ? "success" : "failure")],
    ["collisions", (s) => String(s.collisions)],
    ["arrival", (s) => opt(s.arrival_cycle)],
    ["return start", (s) => opt(s.return_start_cycle)],
    ["finish", (s) => opt(s.finish_cycle)],
    ["cycles", (s) => String(s.cycles_simulated)],
    ["score", (s) => String(s.score)],
    ["final state", (s) => s.final_state],
  ];
  const { current, compared } = stats;
  table.replaceChildren(
    h("tr", {}, h("th", {}, ""), h("th", {}, "this run"), h("th", { class: "ghost-col" }, "compared (ghost)")),
    ...rows.map(([name, f]) => h("tr", {}, h("th", {}, name), h("td", {}, f(current)), h("td", {}, f(compared)))),
  );
  table.hidden = false;
}
