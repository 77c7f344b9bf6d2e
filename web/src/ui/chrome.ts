// The page around the run: the light / dark theme toggle (the system's choice until one is
// made, then saved), the help overlay (`?`), the collapsible toolbar on phones, the loading
// state of the view, the live region that announces what happens, and the view's text summary.
import type { Summary } from "../sim/client";
import { scoreExplanation, STATE_HELP } from "../panels/outcome";
import { byId, h, setText } from "./dom";

const THEME_KEY = "rato:theme";

export type Theme = "light" | "dark";

/** The theme in effect (the saved choice, else the system's). */
export function currentTheme(): Theme {
  const t = document.documentElement.dataset.theme;
  if (t === "light" || t === "dark") return t;
  return window.matchMedia?.("(prefers-color-scheme: dark)").matches ? "dark" : "light";
}

export function setTheme(t: Theme): void {
  document.documentElement.dataset.theme = t;
  try {
    localStorage.setItem(THEME_KEY, t);
  } catch {
    /* the choice lasts for this page only */
  }
  reflectTheme();
}

function reflectTheme(): void {
  const next = currentTheme() === "dark" ? "light" : "dark";
  byId("theme").setAttribute("aria-label", `Switch to the ${next} theme`);
}

export class Chrome {
  private readonly help = byId<HTMLDialogElement>("help");
  private readonly announcer = byId("announce");
  private readonly summary = byId("view-summary");
  private lastAnnounced = "";

  constructor(agents: string[], summaries: string[]) {
    reflectTheme();
    byId("theme").addEventListener("click", () => setTheme(currentTheme() === "dark" ? "light" : "dark"));
    window.matchMedia?.("(prefers-color-scheme: dark)").addEventListener?.("change", reflectTheme);
    const toggle = byId("controls-toggle");
    const controls = byId("controls");
    toggle.addEventListener("click", () => {
      const open = !controls.classList.contains("open");
      controls.classList.toggle("open", open);
      toggle.setAttribute("aria-expanded", String(open));
    });
    byId("help-open").addEventListener("click", () => this.openHelp());
    byId("help-agents").replaceChildren(
      ...agents.map((a, i) => h("li", {}, h("b", {}, a), i === 0 ? " (recommended, the default): " : ": ", summaries[i] ?? "")),
    );
    byId("help-states").replaceChildren(
      ...Object.entries(STATE_HELP).map(([n, text]) => h("li", {}, h("code", {}, n), ` — ${text}`)),
    );
    setText(byId("help-score"), scoreExplanation(0));
    window.addEventListener("keydown", (e) => {
      const t = e.target as HTMLElement | null;
      if (t && (t.tagName === "INPUT" || t.tagName === "SELECT" || t.tagName === "TEXTAREA" || t.isContentEditable)) return;
      if (e.key === "?" && !e.ctrlKey && !e.metaKey && !e.altKey) {
        e.preventDefault();
        if (this.help.open) this.help.close();
        else this.openHelp();
      }
    });
  }

  openHelp(): void {
    if (!this.help.open) this.help.showModal();
  }

  get helpOpen(): boolean {
    return this.help.open;
  }

  /** The view is drawn: the loading cover goes. */
  loaded(): void {
    byId("loading").hidden = true;
  }

  /** Says `text` through the polite live region (repeats of the last one are dropped). */
  announce(text: string): void {
    if (!text || text === this.lastAnnounced) return;
    this.lastAnnounced = text;
    setText(this.announcer, text);
  }

  /** The canvas' text alternative: the maze, the robot and the run, in one paragraph. */
  describe(maze: string, size: [number, number], s: Summary): void {
    const r = s.robots[0];
    const [w, hgt] = size;
    let text = `Maze ${maze}, ${w} × ${hgt} units (${Math.round(w / 2)} × ${Math.round(hgt / 2)} cells). Cycle ${s.cycle}` +
      (s.sim_time > 0 ? ` of ${s.sim_time}.` : ".");
    if (r) {
      const deg = Math.round((r.true_pose.heading * 180) / Math.PI);
      text += ` Robot at (${r.true_pose.x.toFixed(1)}, ${r.true_pose.y.toFixed(1)}) heading ${deg}°, state ${r.state || r.sim_state}` +
        `, ${r.collisions} collisions, score ${r.score}` +
        (r.success ? ", target visited and home reached." : r.visited ? ", target visited." : ", target not yet found.");
    }
    setText(this.summary, text);
  }
}
