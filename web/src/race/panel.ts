// The race panel ("🏁 Race", data-testid="race-panel"; its own chunk, loaded when first
// opened): up to four agents — built-in profiles and the page's own agent (the code in the
// agent panel) in any mix — on the current maze and seed, either as robots of one lab (grid
// positions 1..N, robot–robot collisions, as CiberRato runs a heat) or as ghosts (each alone
// from start 1, drawn together), and the results table (data-testid="race-results") at the
// shown cycle, the winner highlighted once the race is over.
import type { UserCode } from "../user/run";
import { MAX_RACERS, RACER_COLOURS } from "./colours";
import type { RaceRow } from "../sim/client";
import { USER_AGENT } from "../sim/client";
import { byId, h, setText } from "../ui/dom";
import * as store from "../agent/store";

/** What the panel drives (the App). */
export interface RaceHost {
  /** Starts the race on the current maze and seed; false when it could not start. */
  runRace(agents: string[], ghosts: boolean, user: UserCode | undefined): Promise<boolean>;
  /** The built-in agent profiles (the recommended one first). */
  readonly agentNames: string[];
}

const NONE = "";

export class RacePanel {
  private readonly box = byId("race-box");
  private readonly button = byId<HTMLButtonElement>("race-panel");
  private readonly picks: HTMLSelectElement[] = [];
  private readonly ghosts = h("input", { type: "checkbox", "data-testid": "race-ghosts" });
  private readonly start = h("button", { "data-testid": "race-start", title: "Race these agents on the current maze and seed" }, "🏁 Start race");
  private readonly status = h("span", { "data-testid": "race-status", class: "agent-status", role: "status" });
  private readonly table = h("table", { "data-testid": "race-results", class: "race-results", "aria-label": "Race results" });
  private key = "";

  constructor(private readonly app: RaceHost) {
    const names = app.agentNames;
    const defaults = [names.includes("paper") ? "paper" : (names[1] ?? NONE), names[0] ?? NONE, NONE, NONE];
    for (let i = 0; i < MAX_RACERS; i++) {
      const sel = h("select", { "data-testid": `race-agent-${i + 1}`, "aria-label": `Racer ${i + 1}` },
        ...(i >= 2 ? [h("option", { value: NONE }, "—")] : []),
        ...names.map((n) => h("option", { value: n }, n)),
        h("option", { value: USER_AGENT, title: "the code in the agent panel ({ } My agent)" }, "my agent"));
      sel.value = defaults[i] ?? NONE;
      this.picks.push(sel);
    }
    const lanes = this.picks.map((p, i) => h("label", { class: "race-lane" },
      h("span", { class: "race-swatch", style: `background:${RACER_COLOURS[i]}` }), `${i + 1}`, p));
    this.box.append(
      h("div", { class: "agent-bar" }, ...lanes,
        h("label", { title: "Ghosts: each agent alone from start 1, no interaction (lane 1 is drawn as the run, the others as coloured ghosts). Off: robots 1..N of one lab, at grid positions 1..N, robots collide" }, this.ghosts, "ghosts"),
        this.start, this.status),
      this.table,
    );
    this.start.addEventListener("click", () => void this.race());
  }

  /** Opens or closes the panel (the Race button). */
  toggle(): void {
    this.box.hidden = !this.box.hidden;
    this.button.setAttribute("aria-expanded", String(!this.box.hidden));
  }

  open(): void {
    if (this.box.hidden) this.toggle();
  }

  /** Shows a snapshot's results (nothing changes for a run that is not a race). */
  show(rows: RaceRow[] | undefined): void {
    if (!rows) return;
    const key = JSON.stringify(rows);
    if (key === this.key) return;
    this.key = key;
    const over = rows.some((r) => r.winner) || rows.every((r) => r.finish_cycle !== null);
    const opt = (v: number | null | undefined) => (v === null || v === undefined ? "–" : String(v));
    const head = ["lane", "agent", "arrival", "return cycles", "ratio to lower bound", "collisions", "score", "final state"];
    this.table.replaceChildren(
      h("tr", {}, ...head.map((c) => h("th", { scope: "col" }, c))),
      ...rows.map((r) => h("tr", r.winner ? { class: "race-winner", "data-testid": "race-winner" } : {},
        h("td", {}, h("span", { class: "race-swatch", style: `background:${RACER_COLOURS[r.lane - 1] ?? "#888"}` }), String(r.lane)),
        h("td", {}, r.agent === USER_AGENT ? "my agent" : r.agent, r.winner ? " 🏆" : ""),
        h("td", {}, opt(r.arrival_cycle)),
        h("td", {}, opt(r.return_cycles)),
        h("td", {}, r.return_ratio === null || r.return_ratio === undefined ? "–" : r.return_ratio.toFixed(2)),
        h("td", {}, String(r.collisions)),
        h("td", {}, String(r.score)),
        h("td", {}, r.final_state)),
      ),
    );
    setText(this.status, rows.some((r) => r.winner) ? "race over" : over ? "race over (a tie)" : "racing…");
  }

  private async race(): Promise<void> {
    const agents = this.picks.map((p) => p.value).filter((v) => v !== NONE);
    if (agents.length < 2) {
      setText(this.status, "choose at least two agents");
      return;
    }
    if (agents.filter((a) => a === USER_AGENT).length > 1) {
      setText(this.status, "your own agent can race once");
      return;
    }
    let user: UserCode | undefined;
    if (agents.includes(USER_AGENT)) {
      const doc = store.load();
      user = { language: doc.language, code: doc.code[doc.language] };
    }
    this.start.disabled = true;
    setText(this.status, "starting…");
    this.key = "";
    try {
      const ok = await this.app.runRace(agents, this.ghosts.checked, user);
      setText(this.status, ok ? "racing…" : "not started");
    } finally {
      this.start.disabled = false;
    }
  }
}
