// Sensor readings (IR bars, compass, ground, bumper) and the estimated vs true pose.
import type { Summary } from "../sim/client";
import { byId, h, setText } from "../ui/dom";

const IR_NAMES = ["front", "left", "right", "back"];
/** IR values are 1/d capped at 100; bars are drawn on a log-free 0..4 scale (d ≥ 0.25). */
const IR_FULL = 4;

const fmt = (v: number | null | undefined, d = 2) => (v == null || !Number.isFinite(v) ? "–" : v.toFixed(d));

export class Sensors {
  private readonly box = byId("sensors");
  private readonly pose = byId("pose");
  private readonly bars: HTMLElement[] = [];
  private readonly values: HTMLElement[] = [];
  /** Each bar's transform as last set. */
  private readonly shown: string[] = [];
  private readonly compass = h("span");
  private readonly ground = h("span");
  private readonly bumper = h("span");
  private readonly truth = h("span");
  private readonly est = h("span");
  private readonly err = h("span", { "data-testid": "pose-error" });

  constructor() {
    for (const name of IR_NAMES) {
      const bar = h("div", { class: "bar-fill" });
      const val = h("span", { class: "bar-value" });
      this.bars.push(bar);
      this.values.push(val);
      this.box.append(h("div", { class: "ir" }, h("span", { class: "bar-label" }, `IR ${name}`), h("div", { class: "ir-bar" }, bar), val));
    }
    this.box.append(
      h("div", {}, "compass ", this.compass, "°"),
      h("div", {}, "ground ", this.ground),
      h("div", {}, "bumper ", this.bumper),
    );
    this.pose.append(h("div", {}, "true ", this.truth), h("div", {}, "estimate ", this.est), h("div", {}, "error ", this.err));
  }

  update(s: Summary): void {
    const r = s.robots[0];
    if (!r) return;
    r.ir.forEach((v, i) => {
      const bar = this.bars[i];
      const val = this.values[i];
      if (!bar || !val) return;
      const x = v == null ? 0 : Math.min(1, v / IR_FULL);
      // A transform, not a width: the bar changes without a layout of the panel.
      const t = `scaleX(${x.toFixed(3)})`;
      if (this.shown[i] !== t) {
        this.shown[i] = t;
        bar.style.transform = t;
      }
      setText(val, fmt(v, 1));
    });
    setText(this.compass, fmt(r.compass, 0));
    setText(this.ground, r.ground == null ? "–" : r.ground < 0 ? "none" : `target ${r.ground}`);
    setText(this.bumper, r.bumper ? "hit" : "–");
    const p = (q: { x: number; y: number; heading: number } | null | undefined) =>
      q ? `(${q.x.toFixed(2)}, ${q.y.toFixed(2)}) ${((q.heading * 180) / Math.PI).toFixed(1)}°` : "–";
    setText(this.truth, p(r.true_pose));
    setText(this.est, p(r.estimated_pose));
    setText(this.err, r.pose_error == null ? "–" : `${r.pose_error.toFixed(3)} u, ${fmt(r.heading_error_deg, 1)}°`);
  }
}
