// The `draw` object user agents get (JavaScript and Python): shapes in the agent's own frame
// (origin at its start, axes of the lab: x east, y north, as the compass), collected per cycle
// and handed to the session (Sim.draw), which keeps them, records them in the event trace and
// puts them in the render frame.

type Rgba = [number, number, number, number];
/** `rato_types::DrawCommand` as serde (externally tagged) reads it. */
type Command =
  | { add: { cell: { x: number; y: number; color: Rgba } } }
  | { add: { line: { points: { x: number; y: number }[]; color: Rgba } } }
  | { add: { text: { x: number; y: number; text: string; color: Rgba } } }
  | "clear";

/** The default colour (the legend's "user drawing" swatch). */
const DEFAULT: Rgba = [0xd6, 0x33, 0x84, 255];

/** What {@link DrawRecorder.take} returns for a cycle without drawing. */
const NOTHING: readonly Command[] = Object.freeze([]);

export class DrawRecorder {
  private pending: Command[] = [];
  private readonly colors = new Map<string, Rgba>();
  private ctx: OffscreenCanvasRenderingContext2D | null = null;

  /** The API object (`draw.cell(x, y, colour)`, …); bound methods, safe to destructure. */
  readonly api = {
    /** Fills the maze cell (2 × 2 units) centred at agent-frame point (x, y). */
    cell: (x: unknown, y: unknown, color?: unknown) => {
      this.push({ add: { cell: { x: num(x, "draw.cell", "x"), y: num(y, "draw.cell", "y"), color: this.color(color, "draw.cell") } } });
    },
    /** A polyline through points given as [x, y] pairs or {x, y} objects. */
    line: (points: unknown, color?: unknown) => {
      this.push({ add: { line: { points: pointsOf(points), color: this.color(color, "draw.line") } } });
    },
    /** A label starting at agent-frame point (x, y). */
    text: (x: unknown, y: unknown, s: unknown, color?: unknown) => {
      this.push({ add: { text: { x: num(x, "draw.text", "x"), y: num(y, "draw.text", "y"), text: String(s), color: this.color(color, "draw.text") } } });
    },
    /** Removes everything this agent drew. */
    clear: () => {
      this.pending = ["clear"];
    },
  };

  /** Takes the commands of this cycle (empty when nothing was drawn). */
  take(): readonly Command[] {
    const p = this.pending;
    if (p.length === 0) return NOTHING; // most cycles: no new array
    this.pending = [];
    return p;
  }

  private push(c: Command): void {
    if (this.pending.length >= 20_000) throw new RangeError("draw: more than 20 000 shapes in one cycle");
    this.pending.push(c);
  }

  /** A CSS colour as sRGB bytes (parsed by a 2D canvas, cached). */
  private color(c: unknown, what: string): Rgba {
    if (c === undefined || c === null) return DEFAULT;
    if (Array.isArray(c) && (c.length === 3 || c.length === 4) && c.every((v) => typeof v === "number")) {
      const [r, g, b, a = 255] = c as number[];
      return [r, g, b, a].map((v) => Math.max(0, Math.min(255, Math.round(v!)))) as Rgba;
    }
    const key = String(c);
    const hit = this.colors.get(key);
    if (hit) return hit;
    this.ctx ??= new OffscreenCanvas(1, 1).getContext("2d", { willReadFrequently: true });
    const ctx = this.ctx;
    if (!ctx) return DEFAULT;
    ctx.fillStyle = "#010203";
    ctx.fillStyle = key;
    if (ctx.fillStyle === "#010203" && key.replace(/\s/g, "").toLowerCase() !== "#010203") {
      throw new TypeError(`${what}: '${key}' is not a CSS colour`);
    }
    ctx.clearRect(0, 0, 1, 1);
    ctx.fillRect(0, 0, 1, 1);
    const d = ctx.getImageData(0, 0, 1, 1).data;
    const alpha = d[3] ?? 255;
    // getImageData un-premultiplies; an opaque colour comes back exact.
    const rgba: Rgba = [d[0] ?? 0, d[1] ?? 0, d[2] ?? 0, alpha];
    if (this.colors.size < 1000) this.colors.set(key, rgba);
    return rgba;
  }
}

function num(v: unknown, what: string, name: string): number {
  const x = typeof v === "number" ? v : Number.NaN;
  if (!Number.isFinite(x)) throw new TypeError(`${what}: ${name} must be a finite number, got ${String(v)}`);
  return x;
}

function pointsOf(points: unknown): { x: number; y: number }[] {
  const list = Array.isArray(points) ? points : points && typeof points === "object" && Symbol.iterator in points ? [...(points as Iterable<unknown>)] : null;
  if (!list) throw new TypeError("draw.line: points must be a list of [x, y] pairs");
  return list.map((p: unknown) => {
    if (Array.isArray(p) || (p && typeof p === "object" && Symbol.iterator in p)) {
      const [x, y] = [...(p as Iterable<unknown>)];
      return { x: num(x, "draw.line", "x"), y: num(y, "draw.line", "y") };
    }
    const o = p as { x?: unknown; y?: unknown } | null;
    return { x: num(o?.x, "draw.line", "x"), y: num(o?.y, "draw.line", "y") };
  });
}
