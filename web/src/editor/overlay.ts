// The editing canvas: an opaque 2D canvas laid over the simulator canvas while editing. It
// draws the edited maze (lattice, walls, target, starts, the validation paths and problem
// markers) with its own lab ↔ CSS-pixel mapping, and turns pointer gestures into edits.
import { legend, paletteColor } from "../sim/client";
import type { EditorModel, Edge, Point, Report, View } from "./model";

export type Tool = "wall" | "erase" | "target" | "start" | "remove-start";

const MARGIN = 14;
/** The renderer's palette (the legend's colours), so the editor looks like the run view. */
function paletteColors() {
  const by = new Map(legend());
  const c = (name: string, fallback: string) => by.get(name) ?? fallback;
  const rgb = (name: string) => `rgb(${paletteColor(name).slice(0, 3).join(",")})`;
  return {
    background: rgb("background"),
    floor: c("floor", "#f4f1e8"),
    lattice: "#d9d4c4",
    wall: c("wall", "#343a40"),
    extra: "#5b4a3a",
    target: c("target", "#f2c230"),
    targetEdge: rgb("target_rim"),
    beacon: c("beacon", "#c2255c"),
    start: c("start", "#2f9e44"),
    path: c("true shortest path", "#212529"),
    error: "#da3633",
    hover: "rgba(24, 100, 171, 0.45)",
  };
}
let COLORS: ReturnType<typeof paletteColors> | null = null;

export class Overlay {
  readonly canvas: HTMLCanvasElement;
  tool: Tool = "wall";
  snap = true;
  /** The start the last gesture touched (for the heading control). */
  selectedStart = 0;
  private view: View | null = null;
  private report: Report | null = null;
  private hover: Edge | null = null;
  private gesture: { paint: boolean; last: string; start: number | null } | null = null;

  constructor(
    box: HTMLElement,
    private readonly model: () => EditorModel,
    private readonly edited: (error?: string) => void,
  ) {
    this.canvas = document.createElement("canvas");
    this.canvas.dataset.testid = "editor-canvas";
    this.canvas.className = "editor-canvas";
    this.canvas.hidden = true;
    box.append(this.canvas);
    this.canvas.addEventListener("pointerdown", (e) => this.down(e));
    this.canvas.addEventListener("pointermove", (e) => this.move(e));
    this.canvas.addEventListener("pointerup", () => this.up());
    this.canvas.addEventListener("pointercancel", () => this.up());
    this.canvas.addEventListener("pointerleave", () => {
      this.hover = null;
      this.draw();
    });
    new ResizeObserver(() => this.draw()).observe(box);
  }

  show(on: boolean): void {
    this.canvas.hidden = !on;
    if (on) this.draw();
  }

  update(view: View, report: Report): void {
    this.view = view;
    this.report = report;
    this.draw();
  }

  private fit(): { s: number; ox: number; oy: number } | null {
    const v = this.view;
    const w = this.canvas.clientWidth;
    const h = this.canvas.clientHeight;
    if (!v || w <= 2 * MARGIN || h <= 2 * MARGIN || !(v.width > 0 && v.height > 0)) return null;
    const s = Math.min((w - 2 * MARGIN) / v.width, (h - 2 * MARGIN) / v.height);
    return { s, ox: (w - v.width * s) / 2, oy: (h + v.height * s) / 2 };
  }

  /** CSS px (from the canvas' top-left) of a lab point. */
  labToCss(x: number, y: number): [number, number] | null {
    const f = this.fit();
    return f ? [f.ox + x * f.s, f.oy - y * f.s] : null;
  }

  /** The lab point under a CSS-px position. */
  cssToLab(x: number, y: number): Point | null {
    const f = this.fit();
    return f ? { x: (x - f.ox) / f.s, y: (f.oy - y) / f.s } : null;
  }

  private at(e: PointerEvent): Point | null {
    const r = this.canvas.getBoundingClientRect();
    return this.cssToLab(e.clientX - r.left, e.clientY - r.top);
  }

  private place(p: Point): Point {
    if (!this.snap) return { x: Math.round(p.x * 10) / 10, y: Math.round(p.y * 10) / 10 };
    return { x: Math.floor(p.x / 2) * 2 + 1, y: Math.floor(p.y / 2) * 2 + 1 };
  }

  private nearStart(p: Point): number | null {
    const starts = this.view?.starts ?? [];
    let best: number | null = null;
    let bd = 0.8;
    starts.forEach((s, i) => {
      const d = Math.hypot(s.position.x - p.x, s.position.y - p.y);
      if (d < bd) [best, bd] = [i, d];
    });
    return best;
  }

  private run(f: () => void): void {
    try {
      f();
      this.edited();
    } catch (err) {
      this.edited(err instanceof Error ? err.message : String(err));
    }
  }

  private down(e: PointerEvent): void {
    const p = this.at(e);
    if (!p || e.button !== 0) return;
    this.canvas.setPointerCapture(e.pointerId);
    const m = this.model();
    m.begin();
    this.gesture = { paint: true, last: "", start: null };
    this.run(() => {
      switch (this.tool) {
        case "wall":
        case "erase": {
          const edge = m.nearestEdge(p.x, p.y, 0.6);
          if (!edge) return;
          this.gesture!.paint = this.tool === "wall" && !m.hasWall(edge);
          this.gesture!.last = key(edge);
          m.apply({ op: "set_wall", edge, on: this.gesture!.paint });
          return;
        }
        case "target":
          m.apply({ op: "move_target", index: 0, to: this.place(p) });
          return;
        case "start": {
          const near = this.nearStart(p);
          if (near !== null) {
            this.gesture!.start = near;
            this.selectedStart = near;
            return;
          }
          const heading = this.view?.starts[this.selectedStart]?.heading_deg ?? 0;
          m.apply({ op: "add_start", at: this.place(p), heading_deg: heading });
          this.selectedStart = (this.view?.starts.length ?? 0);
          this.gesture!.start = this.selectedStart;
          return;
        }
        case "remove-start": {
          const near = this.nearStart(p);
          if (near !== null) m.apply({ op: "remove_start", index: near });
          this.selectedStart = 0;
          return;
        }
      }
    });
  }

  private move(e: PointerEvent): void {
    const p = this.at(e);
    if (!p) return;
    const m = this.model();
    if (!this.gesture) {
      const edge = this.tool === "wall" || this.tool === "erase" ? m.nearestEdge(p.x, p.y, 0.6) : null;
      if (key(edge) !== key(this.hover)) {
        this.hover = edge;
        this.draw();
      }
      return;
    }
    const g = this.gesture;
    this.run(() => {
      if (this.tool === "wall" || this.tool === "erase") {
        const edge = m.nearestEdge(p.x, p.y, 0.6);
        if (edge && key(edge) !== g.last) {
          g.last = key(edge);
          m.apply({ op: "set_wall", edge, on: g.paint });
        }
      } else if (this.tool === "target") {
        m.apply({ op: "move_target", index: 0, to: this.place(p) });
      } else if (this.tool === "start" && g.start !== null) {
        m.apply({ op: "move_start", index: g.start, to: this.place(p) });
      }
    });
  }

  private up(): void {
    if (!this.gesture) return;
    this.gesture = null;
    this.model().end();
  }

  draw(): void {
    const c = this.canvas;
    if (c.hidden) return;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(c.clientWidth * dpr));
    const h = Math.max(1, Math.round(c.clientHeight * dpr));
    if (c.width !== w || c.height !== h) [c.width, c.height] = [w, h];
    const ctx = c.getContext("2d");
    if (!ctx) return;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const C = (COLORS ??= paletteColors());
    ctx.fillStyle = C.background;
    ctx.fillRect(0, 0, c.clientWidth, c.clientHeight);
    const f = this.fit();
    const v = this.view;
    if (!f || !v) return;
    // Lab frame: x right, y up, 1 unit = s px.
    ctx.setTransform(dpr * f.s, 0, 0, -dpr * f.s, dpr * f.ox, dpr * f.oy);
    ctx.fillStyle = C.floor;
    ctx.fillRect(0, 0, v.width, v.height);
    ctx.strokeStyle = C.lattice;
    ctx.lineWidth = 0.03;
    ctx.beginPath();
    for (let i = 1; i < v.cols; i++) [ctx.moveTo(2 * i, 0), ctx.lineTo(2 * i, v.height)];
    for (let j = 1; j < v.rows; j++) [ctx.moveTo(0, 2 * j), ctx.lineTo(v.width, 2 * j)];
    ctx.stroke();
    for (const t of v.targets) {
      ctx.fillStyle = C.target;
      ctx.strokeStyle = C.targetEdge;
      ctx.lineWidth = 0.06;
      disc(ctx, t.center, t.radius);
      ctx.fill();
      ctx.stroke();
    }
    ctx.fillStyle = C.beacon;
    for (const b of v.beacons) [disc(ctx, b.position, 0.15), ctx.fill()];
    ctx.fillStyle = C.extra;
    for (const wall of v.extra_walls) {
      ctx.beginPath();
      wall.corners.forEach((p, k) => (k === 0 ? ctx.moveTo(p.x, p.y) : ctx.lineTo(p.x, p.y)));
      ctx.closePath();
      ctx.fill();
    }
    ctx.fillStyle = C.wall;
    for (const e of v.walls) segment(ctx, e);
    ctx.strokeStyle = C.wall;
    ctx.lineWidth = 0.2;
    ctx.strokeRect(0, 0, v.width, v.height);
    if (this.hover) [(ctx.fillStyle = C.hover), segment(ctx, this.hover)];
    ctx.strokeStyle = C.path;
    ctx.lineWidth = 0.08;
    ctx.setLineDash([0.25, 0.15]);
    for (const p of this.report?.paths ?? []) {
      ctx.beginPath();
      p.path.points.forEach((q, k) => (k === 0 ? ctx.moveTo(q.x, q.y) : ctx.lineTo(q.x, q.y)));
      ctx.stroke();
    }
    ctx.setLineDash([]);
    v.starts.forEach((s, i) => {
      ctx.fillStyle = C.start;
      disc(ctx, s.position, 0.5);
      ctx.fill();
      const a = (s.heading_deg * Math.PI) / 180;
      ctx.strokeStyle = "#ffffff";
      ctx.lineWidth = 0.1;
      ctx.beginPath();
      ctx.moveTo(s.position.x, s.position.y);
      ctx.lineTo(s.position.x + 0.45 * Math.cos(a), s.position.y + 0.45 * Math.sin(a));
      ctx.stroke();
      label(ctx, f, dpr, s.position, String(i + 1));
    });
    ctx.strokeStyle = C.error;
    ctx.lineWidth = 0.1;
    for (const issue of this.report?.issues ?? []) {
      if (issue.severity !== "error" || issue.subject.kind === "lab") continue;
      const { x, y } = issue.at;
      ctx.beginPath();
      [ctx.moveTo(x - 0.3, y - 0.3), ctx.lineTo(x + 0.3, y + 0.3), ctx.moveTo(x - 0.3, y + 0.3), ctx.lineTo(x + 0.3, y - 0.3)];
      ctx.stroke();
    }
  }
}

function key(e: Edge | null): string {
  return e ? `${e.orient}:${e.i}:${e.j}` : "";
}

function disc(ctx: CanvasRenderingContext2D, c: Point, r: number): void {
  ctx.beginPath();
  ctx.arc(c.x, c.y, r, 0, 2 * Math.PI);
}

function segment(ctx: CanvasRenderingContext2D, e: Edge): void {
  if (e.orient === "horizontal") ctx.fillRect(2 * e.i, 2 * e.j - 0.1, 2, 0.2);
  else ctx.fillRect(2 * e.i - 0.1, 2 * e.j, 0.2, 2);
}

function label(ctx: CanvasRenderingContext2D, f: { s: number; ox: number; oy: number }, dpr: number, p: Point, text: string): void {
  ctx.save();
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  ctx.fillStyle = "#ffffff";
  ctx.font = `${Math.max(9, Math.round(f.s * 0.45))}px sans-serif`;
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  ctx.fillText(text, f.ox + p.x * f.s, f.oy - p.y * f.s - f.s * 0.08);
  ctx.restore();
}
