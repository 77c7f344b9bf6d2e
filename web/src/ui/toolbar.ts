// The run controls: buttons, speed, seed, agent, noise, scoring mode, maze picker (the
// built-in mazes, then the course challenges with their rules summary) and "open from disk".
import type { MazeSource, RunConfig } from "../sim/client";
import { scoringNames } from "../sim/course";
import { classify } from "../sim/mazes";
import { isRunFile } from "../timeline/runfile";
import { parseSpeed, type Speed } from "../sim/scheduler";
import type { Mode } from "./controller";
import { byId, h, setText } from "./dom";
import { keepOpened, listOpened } from "../library/opened";
import { gallery } from "../sim/gallery";

/** What the toolbar drives (the App). */
export interface ToolbarTarget {
  play(): void;
  pause(): void;
  step(n: number): void;
  reset(): void;
  setSpeed(s: Speed): void;
  configure(c: RunConfig): Promise<boolean>;
  loadSource(s: MazeSource, config?: RunConfig): Promise<boolean>;
  /** Opens a `.ratorun` replay file (its maze, settings and whole timeline). */
  openRun(file: string, text: string): Promise<boolean>;
  currentSource(): MazeSource;
  readonly banner: { show(m: string): void };
}

export class Toolbar {
  private readonly play = byId<HTMLButtonElement>("play");
  private readonly pause = byId<HTMLButtonElement>("pause");
  private readonly stepBtn = byId<HTMLButtonElement>("step");
  private readonly stepN = byId<HTMLButtonElement>("step-n");
  private readonly stepCount = byId<HTMLInputElement>("step-count");
  private readonly reset = byId<HTMLButtonElement>("reset");
  private readonly speed = byId<HTMLSelectElement>("speed");
  private readonly seed = byId<HTMLInputElement>("seed");
  private readonly agent = byId<HTMLSelectElement>("agent");
  private readonly noise = byId<HTMLSelectElement>("noise");
  private readonly maze = byId<HTMLSelectElement>("maze");
  private readonly scoring = byId<HTMLSelectElement>("scoring");
  private readonly summary = byId("maze-summary");
  private readonly file = byId<HTMLInputElement>("file");
  private readonly mode = byId("mode");
  private opened: MazeSource[] = listOpened();
  /** Opened files and other mazes that are not built in (shared links, …). */
  private readonly openedGroup = h("optgroup", { label: "Opened files", "data-testid": "opened-group" });

  constructor(
    private readonly app: ToolbarTarget,
    agents: string[],
    private readonly mazes: MazeSource[],
    summaries: string[] = [],
  ) {
    // Each profile's one-line summary is its option's tooltip (the registry's own table).
    this.agent.replaceChildren(
      ...agents.map((a, i) => h("option", { value: a, title: summaries[i] ?? "" }, a)),
    );
    const option = (m: MazeSource) => h("option", { value: m.name }, m.name);
    const group = (label: string, list: MazeSource[]) => {
      const g = h("optgroup", { label });
      g.append(...list.map(option));
      return g;
    };
    const course = mazes.filter((m) => m.course);
    this.maze.replaceChildren(
      ...(course.length > 0
        ? [group("Mazes", mazes.filter((m) => !m.course)), group("Course challenges", course)]
        : mazes.map(option)),
    );
    this.openedGroup.replaceChildren(...this.opened.map((m) => h("option", { value: m.name }, m.name.replace(/^file:/, ""))));
    this.maze.prepend(this.openedGroup);
    // The contest gallery: real competition mazes with their origin as the tooltip.
    this.maze.append(
      h(
        "optgroup",
        { label: "Contest gallery", "data-testid": "gallery-group" },
        ...gallery.map((g) => h("option", { value: g.source.name, title: g.origin }, g.title)),
      ),
    );
    // The scoring picker sits in the Run panel (the toolbar keeps one line at 1280 px).
    this.scoring.replaceChildren(
      h("option", { value: "", title: "the maze's own: its preset's, else its parameters' ScoringMode" }, "auto (the maze's own)"),
      ...scoringNames().map((n, i) => h("option", { value: String(i) }, n)),
    );
    this.play.addEventListener("click", () => app.play());
    this.pause.addEventListener("click", () => app.pause());
    this.stepBtn.addEventListener("click", () => app.step(1));
    this.stepN.addEventListener("click", () => app.step(Number(this.stepCount.value) || 1));
    this.reset.addEventListener("click", () => app.reset());
    this.speed.addEventListener("change", () => {
      const s = parseSpeed(this.speed.value);
      if (s !== null) app.setSpeed(s);
    });
    const reconfigure = () => void app.configure(this.config());
    this.seed.addEventListener("change", reconfigure);
    this.agent.addEventListener("change", reconfigure);
    this.noise.addEventListener("change", reconfigure);
    this.scoring.addEventListener("change", reconfigure);
    this.maze.addEventListener("change", () => {
      const m = [...this.opened, ...this.mazes, ...gallery.map((g) => g.source)].find((x) => x.name === this.maze.value);
      if (!m) return;
      // A course preset brings its scoring mode; any other maze its parameters' own.
      this.scoring.value = m.scoring !== undefined ? String(m.scoring) : "";
      void app.loadSource(m, this.config());
    });
    this.file.addEventListener("change", () => {
      const list = Array.from(this.file.files ?? []);
      this.file.value = "";
      void this.openList(list);
    });
  }

  private config(): RunConfig {
    const seed = Math.max(0, Math.floor(Number(this.seed.value) || 0));
    const scoring = this.scoring.value === "" ? null : Number(this.scoring.value);
    return { seed, agent: this.agent.value, noise: Number(this.noise.value), scoring };
  }

  /** Shows a run's settings in the controls. */
  show(maze: string, c: RunConfig, speed: Speed): void {
    // A maze not in the list (a shared link, a library maze) gets an entry, so the picker is
    // never blank.
    if (![...this.maze.options].some((o) => o.value === maze)) {
      const label = maze === "shared" ? "shared link" : maze.replace(/^(file|my):/, "");
      this.openedGroup.prepend(h("option", { value: maze }, label));
    }
    this.maze.value = maze;
    this.seed.value = String(c.seed);
    if (![...this.agent.options].some((o) => o.value === c.agent)) this.agent.append(h("option", { value: c.agent, title: "the agent in the agent panel" }, c.agent === "user" ? "my agent" : c.agent));
    this.agent.value = c.agent;
    this.noise.value = String(c.noise);
    const m = [...this.opened, ...this.mazes].find((x) => x.name === maze);
    const mode = c.scoring ?? m?.scoring;
    this.scoring.value = mode === undefined || mode === null ? "" : String(mode);
    setText(this.summary, m?.summary ?? "");
    this.summary.hidden = !m?.summary;
    const sv = String(speed);
    if (![...this.speed.options].some((o) => o.value === sv)) this.speed.append(h("option", { value: sv }, `${sv}×`));
    this.speed.value = sv;
  }

  /** Enables the buttons that are legal in `mode`. */
  reflect(mode: Mode): void {
    setText(this.mode, mode);
    const editing = mode === "Editing";
    this.play.disabled = editing || mode === "Running" || mode === "Finished";
    this.pause.disabled = mode !== "Running";
    this.stepBtn.disabled = !(mode === "Idle" || mode === "Paused");
    this.stepN.disabled = this.stepBtn.disabled;
    this.reset.disabled = editing;
    document.body.dataset.mode = mode;
  }

  /**
   * Files opened or dropped: a `.ratorun` replay file, or a CiberRato lab (+ grid,
   * + parameters) or a micromouse file.
   */
  async openList(list: File[]): Promise<void> {
    if (list.length === 0) return;
    const texts = await Promise.all(list.map(async (f) => ({ file: f.name, text: await f.text() })));
    const run = texts.find((t) => isRunFile(t.file, t.text));
    if (run) {
      if (texts.length > 1) this.app.banner.show(`opening the replay file ${run.file} alone (a replay file holds its maze)`);
      await this.app.openRun(run.file, run.text);
      return;
    }
    const pick = (kinds: string[]) => texts.find((t) => kinds.includes(classify(t.text)));
    const lab = pick(["lab", "micromouse"]) ?? texts.find((t) => !["grid", "params"].includes(classify(t.text)));
    if (!lab) {
      this.app.banner.show(`no lab among ${texts.map((t) => t.file).join(", ")}: open a Lab XML or a micromouse text file`);
      return;
    }
    const source: MazeSource = { name: `file:${lab.file}`, lab, grid: pick(["grid"]), params: pick(["params"]) };
    if (await this.app.loadSource(source)) {
      this.remember(source);
      // Kept in this browser, so `?maze=file:NAME` reloads it (a refusal is only a warning).
      const why = keepOpened(source);
      if (why) this.app.banner.show(`${why}; it runs now but a reload will not find it`);
    }
  }

  /** Lists an opened maze in the maze picker (under "Opened files") and selects it. */
  remember(source: MazeSource): void {
    this.opened = [source, ...this.opened.filter((o) => o.name !== source.name)];
    if (![...this.maze.options].some((o) => o.value === source.name)) {
      this.openedGroup.prepend(h("option", { value: source.name }, source.name.replace(/^file:/, "")));
    }
    this.maze.value = source.name;
  }
}
