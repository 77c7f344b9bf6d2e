// Zoom, pan and fullscreen of the maze view: the + / − / fit / fullscreen buttons on the view,
// the mouse wheel (around the pointer), dragging while zoomed in, and the keys + − 0. The
// renderer does the transform (Renderer.setZoom); this only keeps the zoom and its centre.
import { h } from "./dom";

export interface ZoomTarget {
  setZoom(zoom: number, x: number, y: number): void;
  viewScale(): [number, number] | null;
  cssToLab(x: number, y: number): [number, number] | null;
  readonly canvas: HTMLCanvasElement;
}

export const MAX_ZOOM = 16;
const STEP = 1.5;

export class Zoom {
  private z = 1;
  private cx = NaN;
  private cy = NaN;
  private drag: { x: number; y: number; cx: number; cy: number } | null = null;

  constructor(
    private readonly target: () => ZoomTarget,
    box: HTMLElement,
    private readonly changed: () => void,
  ) {
    const btn = (label: string, title: string, testid: string, on: () => void) => {
      const b = h("button", { type: "button", title, "aria-label": title, "data-testid": testid }, label);
      b.addEventListener("click", on);
      return b;
    };
    const tools = h(
      "div",
      { class: "view-tools", role: "group", "aria-label": "View" },
      btn("+", "Zoom in (+)", "zoom-in", () => this.by(STEP)),
      btn("−", "Zoom out (−)", "zoom-out", () => this.by(1 / STEP)),
      btn("Fit", "Fit the whole lab (0)", "zoom-fit", () => this.fit()),
      btn("⤢", "Fullscreen", "fullscreen", () => void this.fullscreen(box)),
    );
    box.append(tools);
    box.addEventListener(
      "wheel",
      (e) => {
        if (document.body.dataset.mode === "Editing") return;
        e.preventDefault();
        const r = this.target().canvas.getBoundingClientRect();
        this.by(e.deltaY < 0 ? 1.25 : 0.8, e.clientX - r.left, e.clientY - r.top);
      },
      { passive: false },
    );
    const c = () => this.target().canvas;
    box.addEventListener("pointerdown", (e) => {
      if (this.z <= 1 || e.target !== c() || document.body.dataset.mode === "Editing") return;
      const [cx, cy] = this.centre();
      this.drag = { x: e.clientX, y: e.clientY, cx, cy };
      c().setPointerCapture(e.pointerId);
    });
    box.addEventListener("pointermove", (e) => {
      const d = this.drag;
      const s = this.cssScale();
      if (!d || !s) return;
      this.cx = d.cx - (e.clientX - d.x) / s;
      this.cy = d.cy + (e.clientY - d.y) / s;
      this.apply();
    });
    const end = () => (this.drag = null);
    box.addEventListener("pointerup", end);
    box.addEventListener("pointercancel", end);
    window.addEventListener("keydown", (e) => {
      const t = e.target as HTMLElement | null;
      if (t && (t.tagName === "INPUT" || t.tagName === "SELECT" || t.tagName === "TEXTAREA")) return;
      if (e.ctrlKey || e.metaKey || e.altKey || document.body.dataset.mode === "Editing") return;
      if (e.key === "+" || e.key === "=") this.by(STEP);
      else if (e.key === "-" || e.key === "_") this.by(1 / STEP);
      else if (e.key === "0") this.fit();
      else return;
      e.preventDefault();
    });
  }

  get zoom(): number {
    return this.z;
  }

  /** Back to the whole lab (a new maze starts so). */
  fit(): void {
    this.z = 1;
    this.cx = this.cy = NaN;
    this.apply();
  }

  /** Zooms by `k`, keeping the lab point under CSS position (px, py) in place (default: the centre). */
  by(k: number, px?: number, py?: number): void {
    const next = Math.min(MAX_ZOOM, Math.max(1, this.z * k));
    if (next === this.z) return;
    const t = this.target();
    const [cx, cy] = this.centre();
    if (px !== undefined && py !== undefined) {
      const p = t.cssToLab(px, py);
      const s = this.cssScale();
      if (p && s) {
        const s2 = (s * next) / this.z;
        const mx = px - t.canvas.clientWidth / 2;
        const my = py - t.canvas.clientHeight / 2;
        this.cx = p[0] - mx / s2;
        this.cy = p[1] + my / s2;
      }
    } else {
      this.cx = cx;
      this.cy = cy;
    }
    this.z = next;
    if (this.z === 1) this.cx = this.cy = NaN;
    this.apply();
  }

  private centre(): [number, number] {
    if (Number.isFinite(this.cx) && Number.isFinite(this.cy)) return [this.cx, this.cy];
    const c = this.target().canvas;
    return this.target().cssToLab(c.clientWidth / 2, c.clientHeight / 2) ?? [NaN, NaN];
  }

  /** CSS px per lab unit in the last drawn frame. */
  private cssScale(): number | null {
    const v = this.target().viewScale();
    return v ? v[1] / (window.devicePixelRatio || 1) : null;
  }

  private apply(): void {
    this.target().setZoom(this.z, this.cx, this.cy);
    this.changed();
  }

  private async fullscreen(box: HTMLElement): Promise<void> {
    try {
      if (document.fullscreenElement) await document.exitFullscreen();
      else await box.requestFullscreen();
    } catch {
      /* not allowed here: nothing to do */
    }
  }
}
