// The run panel: cycle / SimTime, score, collisions, agent state, simulator state, LEDs, and the
// agent-state list with the current one highlighted.
import type { Summary } from "../sim/client";
import { byId, h, setText } from "../ui/dom";

export class Readout {
  private readonly cycle = byId("cycle");
  private readonly simTime = byId("sim-time");
  private readonly score = byId("score");
  private readonly collisions = byId("collisions");
  private readonly state = byId("agent-state");
  private readonly simState = byId("sim-state");
  private readonly leds = byId("leds");
  private readonly states = byId("agent-states");
  private readonly result = byId("result");
  private shownStates = "";

  update(s: Summary): void {
    const r = s.robots[0];
    setText(this.cycle, String(s.cycle));
    setText(this.simTime, s.sim_time === 0 ? "∞" : String(s.sim_time));
    if (!r) return;
    setText(this.score, String(r.score));
    setText(this.collisions, String(r.collisions));
    setText(this.state, r.state);
    setText(this.simState, r.sim_state);
    const led = (on: boolean, name: string) => `${on ? "●" : "○"} ${name}`;
    setText(this.leds, [led(r.leds.visiting, "visiting"), led(r.leds.returning, "returning"), led(r.leds.end, "end")].join("  "));
    const key = r.states.join(",");
    if (key !== this.shownStates) {
      this.shownStates = key;
      this.states.replaceChildren(...r.states.map((n) => h("li", { "data-state": n }, n)));
    }
    for (const li of Array.from(this.states.children)) {
      li.classList.toggle("current", (li as HTMLElement).dataset.state === r.state);
    }
    const outcome = r.success ? "success" : r.finished || s.over ? "failed" : "";
    setText(this.result, outcome === "success" ? "✔ success" : outcome === "failed" ? "✘ not completed" : "");
    this.result.dataset.outcome = outcome;
  }
}
