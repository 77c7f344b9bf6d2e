// The timeline's event markers: which events get one, in which lane and colour, with what
// tooltip; events that fall on the same pixel column of the same lane share one marker.
import type { TimelineEvent } from "../sim/protocol";

/** A marker kind: its lane (top to bottom) and colour. */
export interface MarkerKind {
  name: string;
  lane: number;
  colour: string;
}

export const KINDS: Record<string, MarkerKind> = {
  target: { name: "target found", lane: 0, colour: "#2b8a3e" },
  return: { name: "return started", lane: 0, colour: "#1c7ed6" },
  finished: { name: "finished", lane: 0, colour: "#22242c" },
  state: { name: "state change", lane: 1, colour: "#7048e8" },
  collision: { name: "collision", lane: 2, colour: "#e03131" },
  replan: { name: "replan", lane: 3, colour: "#e8590c" },
};

export const LANES = 4;

/** The marker kind of an event, or null (LED changes other than the return's get none). */
export function kindOf(e: TimelineEvent): MarkerKind | null {
  switch (e.event) {
    case "target_found":
      return KINDS.target!;
    case "led":
      return e.led === "returning" && e.on ? KINDS.return! : null;
    case "finished":
      return KINDS.finished!;
    case "state":
      return KINDS.state!;
    case "collision":
      return KINDS.collision!;
    case "replan":
      return KINDS.replan!;
    case "draw":
      return null; // a user agent's drawing: shown on the canvas, not as a marker
  }
}

/** One line of a marker's tooltip. */
export function describe(e: TimelineEvent): string {
  switch (e.event) {
    case "target_found":
      return `cycle ${e.cycle}: target ${e.target ?? 0} found`;
    case "led":
      return `cycle ${e.cycle}: return started (ReturningLed on)`;
    case "finished":
      return `cycle ${e.cycle}: finished`;
    case "state":
      return `cycle ${e.cycle}: state ${e.from ?? "?"} → ${e.to ?? "?"}`;
    case "collision":
      return `cycle ${e.cycle}: collision`;
    case "replan":
      return `cycle ${e.cycle}: replan${e.reason ? ` (${e.reason})` : ""}`;
    case "draw":
      return `cycle ${e.cycle}: drawing`;
  }
}

/** Events that get a marker, in cycle order (the run's order). */
export function markedEvents(events: readonly TimelineEvent[]): TimelineEvent[] {
  return events.filter((e) => kindOf(e) !== null);
}

/** A drawn marker: one lane, one pixel column, the events there (the first one is the jump target). */
export interface Marker {
  kind: MarkerKind;
  x: number;
  events: TimelineEvent[];
}

/** The pixel column of `cycle` on a bar `width` px wide over cycles 0…`span`. */
export function column(cycle: number, span: number, width: number): number {
  return Math.round((Math.max(0, cycle) / Math.max(1, span)) * Math.max(1, width - 1));
}

/** Groups marked events by lane and pixel column of a bar `width` px wide over cycles 0…`end`. */
export function layout(events: readonly TimelineEvent[], end: number, width: number): Marker[] {
  const out = new Map<string, Marker>();
  const span = Math.max(1, end);
  for (const e of events) {
    const kind = kindOf(e);
    if (!kind) continue;
    const x = column(Math.min(e.cycle, span), span, width);
    const key = `${kind.lane}:${x}`;
    const m = out.get(key);
    if (m) m.events.push(e);
    else out.set(key, { kind, x, events: [e] });
  }
  return [...out.values()];
}

/** The cycle of the nearest marked event before (`dir` −1) or after (+1) `cycle`, if any. */
export function adjacent(events: readonly TimelineEvent[], cycle: number, dir: -1 | 1): number | null {
  let best: number | null = null;
  for (const e of events) {
    if (!kindOf(e)) continue;
    if (dir < 0 && e.cycle < cycle && (best === null || e.cycle > best)) best = e.cycle;
    if (dir > 0 && e.cycle > cycle && (best === null || e.cycle < best)) best = e.cycle;
  }
  return best;
}
