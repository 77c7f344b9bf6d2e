// The timeline under the maze view: a range input whose value is the shown cycle (0 … the
// furthest cycle computed), event markers above it (click to jump, tooltip to read), the
// keyframe figures. It only reports where the user wants to go (`onSeek`); the app asks the
// worker and the next snapshot moves the bar.
import type { Snapshot, TimelineEvent } from "../sim/protocol";
import { byId, h, observeCssSize, setText } from "../ui/dom";
import { describe, KINDS, LANES, layout } from "./markers";

export class TimelineBar {
  private readonly range = byId<HTMLInputElement>("timeline");
  private readonly markers = byId("timeline-markers");
  private readonly label = byId("timeline-label");
  private readonly info = byId("timeline-info");
  private width = 0;
  /** What the markers were last laid out for: events count, horizon, width. */
  private drawnKey = "";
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
      this.drawnKey = "";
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
    this.range.setAttribute("aria-valuetext", `cycle ${s.cycle} of ${s.horizon}`);
    setText(this.label, `cycle ${s.cycle} / ${s.horizon}`);
    const k = s.keyframes;
    const mb = (b: number) => (b / (1024 * 1024)).toFixed(1);
    setText(
      this.info,
      k.copies
        ? `${k.count} keyframes (${mb(k.bytes)} MB), at most ${k.interval} cycles or ${Math.round(k.gapMs)} ms of re-simulation apart`
        : "this agent cannot be copied: jumps back re-simulate from cycle 0",
    );
    const key = `${events.length}:${s.horizon}:${this.width}`;
    if (key !== this.drawnKey) {
      this.drawnKey = key;
      this.drawMarkers(events, s.horizon);
    }
  }

  private drawMarkers(events: readonly TimelineEvent[], horizon: number): void {
    const laneHeight = 100 / LANES;
    const nodes = layout(events, horizon, this.width).map((m) => {
      const first = m.events[0]!;
      const more = m.events.length > 1 ? `\n… ${m.events.length} events here` : "";
      const title = m.events.slice(0, 6).map(describe).join("\n") + more;
      const b = h("button", {
        type: "button",
        class: "tl-marker",
        "data-testid": "timeline-marker",
        "data-kind": m.kind.name,
        "data-cycle": String(first.cycle),
        title,
        "aria-label": describe(first),
        style: `left:${m.x}px;top:${m.kind.lane * laneHeight}%;height:${laneHeight}%;background:${m.kind.colour}`,
      });
      b.tabIndex = -1;
      return b;
    });
    this.markers.replaceChildren(...nodes);
  }
}
