// The run panel: cycle / SimTime, score (with what it means), collisions, agent state,
// simulator state, LEDs, the numbered agent-state list with the current one highlighted (each
// state's meaning as its tooltip), and the outcome line (panels/outcome.ts).
import type { Summary } from "../sim/client";
import { byId, h, setText } from "../ui/dom";
import { outcome, Progress, scoreExplanation, scoreMode, simStateText, STATE_HELP, type Outcome } from "./outcome";

export class Readout {
  private readonly cycle = byId("cycle");
  private readonly simTime = byId("sim-time");
  private readonly score = byId("score");
  private readonly scoreHelp = byId("score-help");
  private readonly collisions = byId("collisions");
  private readonly state = byId("agent-state");
  private readonly simState = byId("sim-state");
  private readonly leds = byId("leds");
  private readonly states = byId("agent-states");
  private readonly result = byId("result");
  private readonly progress = new Progress();
  private shownStates = "";
  /** The state highlighted in the list. */
  private shownState = "";
  private shownMode = -1;
  /** The latest outcome (the live region announces it). */
  last: Outcome = { kind: "", text: "" };

  /** Forgets the run (Reset, a new maze). */
  clear(): void {
    this.progress.clear();
    this.last = { kind: "", text: "" };
    setText(this.result, "");
    this.result.dataset.outcome = "";
  }

  update(s: Summary): void {
    const r = s.robots[0];
    setText(this.cycle, String(s.cycle));
    setText(this.simTime, s.sim_time === 0 ? "∞" : String(s.sim_time));
    if (s.scoring_mode !== this.shownMode) {
      this.shownMode = s.scoring_mode;
      const text = scoreExplanation(s.scoring_mode);
      setText(this.scoreHelp, scoreMode(s.scoring_mode));
      this.scoreHelp.title = text;
      this.score.title = text;
    }
    if (!r) return;
    this.progress.note(s.cycle, r);
    setText(this.score, String(r.score));
    setText(this.collisions, String(r.collisions));
    const stopped = s.over && !r.finished;
    setText(this.state, stopped ? `${r.state} (stopped)` : r.state);
    const help = STATE_HELP[r.state] ?? "";
    if (this.state.title !== help) this.state.title = help;
    setText(this.simState, simStateText(s, r));
    const led = (on: boolean, name: string) => `${on ? "●" : "○"} ${name}`;
    setText(this.leds, [led(r.leds.visiting, "visiting"), led(r.leds.returning, "returning"), led(r.leds.end, "end")].join("  "));
    const key = r.states.join(",");
    const listChanged = key !== this.shownStates;
    if (listChanged) {
      this.shownStates = key;
      this.states.replaceChildren(
        ...r.states.map((n, i) => h("li", { "data-state": n, title: STATE_HELP[n] ?? "" }, h("span", { class: "num" }, `${i + 1}`), ` ${n}`)),
      );
    }
    if (listChanged || r.state !== this.shownState) {
      this.shownState = r.state;
      for (const li of Array.from(this.states.children)) {
        const on = (li as HTMLElement).dataset.state === r.state;
        li.classList.toggle("current", on);
        if (on) li.setAttribute("aria-current", "step");
        else li.removeAttribute("aria-current");
      }
    }
    const o = outcome(s, s.over && this.progress.stuck());
    this.last = o;
    setText(this.result, o.text);
    if (this.result.dataset.outcome !== o.kind) this.result.dataset.outcome = o.kind;
  }
}
