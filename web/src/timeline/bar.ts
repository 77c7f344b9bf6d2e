// The timeline under the maze view: a range input whose value is the shown cycle (0 … the
// furthest cycle computed), event markers above it (click to jump, tooltip to read), the
// keyframe figures. It only reports where the user wants to go (`onSeek`); the app asks the
// worker and the next snapshot moves the bar.
import type { Snapshot, TimelineEvent } from "../sim/protocol";
import { byId, h, observeCssSize, setText } from "../ui/dom";
import { column, describe, kindOf, KINDS, LANES } from "./markers";

export class TimelineBar {
  private readonly range = byId<HTMLInputElement>("timeline");
  private readonly markers = byId("timeline-markers");
  private readonly label = byId("timeline-label");
  private readonly info = byId("timeline-info");
  private width = 0;
  /** The markers as laid out: the horizon and width of the layout, the events placed (and the last one, to notice a replaced run), the markers by lane and column. */
  private laid: {
    span: number;
    width: number;
    count: number;
    last: TimelineEvent | undefined;
    at: Map<string, { events: TimelineEvent[]; el: HTMLElement }>;
  } | null = null;
  /** The `--tl-k` scale last set. */
  private shownScale = "";
  /** While the user drags, the bar follows the pointer, not the snapshots. */
  private dragging = false;

  constructor(private readonly onSeek: (cycle: number) => void) {
    this.range.addEventListener("input", () => this.onSeek(Number(this.range.value)));
    this.range.addEventListener("pointerdown", () => (this.dragging = true));
    window.addEventListener("pointerup", () => (this.dragging = false));
    // The range has its own arrow-key handling; the app's keys (← →, Shift+← →) apply instead.
    this.range.addEventListener("keydown", (e) => {
      if (e.key === "ArrowLeft" || e.key === "ArrowRight" || e.key === "ArrowUp" || e.key === "ArrowDown") e.preventDefault();
    });
    this.markers.addEventListener("click", (e) => {
      const t = (e.target as HTMLElement).closest<HTMLElement>("[data-cycle]");
      if (t) this.onSeek(Number(t.dataset.cycle));
    });
    observeCssSize(this.markers, (w) => {
      this.width = Math.round(w);
    });
    const legend = byId("timeline-legend");
    legend.replaceChildren(
      ...Object.values(KINDS).map((k) => h("span", { class: "tl-key" }, h("i", { style: `background:${k.colour}` }), k.name)),
    );
  }

  /** Follows a snapshot: the shown cycle, the horizon, new markers. */
  update(s: Snapshot, events: readonly TimelineEvent[]): void {
    const max = String(s.horizon);
    if (this.range.max !== max) this.range.max = max;
    if (!this.dragging && this.range.value !== String(s.cycle)) this.range.value = String(s.cycle);
    const valueText = `cycle ${s.cycle} of ${s.horizon}`;
    if (this.range.getAttribute("aria-valuetext") !== valueText) this.range.setAttribute("aria-valuetext", valueText);
    setText(this.label, `cycle ${s.cycle} / ${s.horizon}`);
    const k = s.keyframes;
    const mb = (b: number) => (b / (1024 * 1024)).toFixed(1);
    setText(
      this.info,
      k.copies
        ? `${k.count} keyframes (${mb(k.bytes)} MB), at most ${k.interval} cycles or ${Math.round(k.gapMs)} ms of re-simulation apart`
        : "this agent cannot be copied: jumps back re-simulate from cycle 0",
    );
    this.placeMarkers(events, s.horizon);
  }

  /**
   * Keeps the markers in step with the events, cheaply while a run grows: markers are laid out
   * against the horizon of their last full layout and scaled to the current one by one CSS
   * variable (`--tl-k`); new events only add markers (or join one in their column). A full
   * layout happens when the run changes (events replaced), the bar's width changes, or the
   * horizon has doubled (the columns would have become too fine) or shrunk.
   */
  private placeMarkers(events: readonly TimelineEvent[], horizon: number): void {
    const span = Math.max(1, horizon);
    const l = this.laid;
    const replaced = !l || events.length < l.count || (l.count > 0 && events[l.count - 1] !== l.last);
    if (replaced || l.width !== this.width || span < l.span || span > 2 * l.span) {
      this.laid = { span, width: this.width, count: 0, last: undefined, at: new Map() };
      this.markers.replaceChildren();
    }
    const laid = this.laid!;
    const added: HTMLElement[] = [];
    const laneHeight = 100 / LANES;
    for (let i = laid.count; i < events.length; i++) {
      const e = events[i]!;
      const kind = kindOf(e);
      if (!kind) continue;
      const x = column(e.cycle, laid.span, laid.width);
      const key = `${kind.lane}:${x}`;
      const got = laid.at.get(key);
      if (got) {
        got.events.push(e);
        got.el.title = title(got.events);
        continue;
      }
      const el = h("button", {
        type: "button",
        class: "tl-marker",
        "data-testid": "timeline-marker",
        "data-kind": kind.name,
        "data-cycle": String(e.cycle),
        title: title([e]),
        "aria-label": describe(e),
        style: `left:calc(${x}px * var(--tl-k, 1));top:${kind.lane * laneHeight}%;height:${laneHeight}%;background:${kind.colour}`,
      });
      el.tabIndex = -1;
      laid.at.set(key, { events: [e], el });
      added.push(el);
    }
    laid.count = events.length;
    laid.last = events[events.length - 1];
    if (added.length > 0) this.markers.append(...added);
    const k = (laid.span / span).toFixed(5);
    if (k !== this.shownScale) {
      this.shownScale = k;
      this.markers.style.setProperty("--tl-k", k);
    }
  }
}

/** A marker's tooltip: its first few events. */
function title(events: readonly TimelineEvent[]): string {
  const more = events.length > 1 ? `\n… ${events.length} events here` : "";
  return events.slice(0, 6).map(describe).join("\n") + more;
}
