// The app: the simulation worker's handle, one renderer, the controller, the panels and the
// commands, driven by the frame loop (frame-loop.ts). Cycles run in the worker (sim/remote.ts) on
// its own clock; each animation frame draws the latest snapshot and asks for the next, and
// drawing never changes the run. The test handle is test-handle.ts.
import type { AgentPanel } from "./agent/panel";
import type { RacePanel } from "./race/panel";
import type { EditorHost } from "./editor/host";
import { CoursePanel } from "./panels/course";
import { Plot } from "./panels/plot";
import { LayerToggles, fillLegend } from "./panels/layers";
import { Readout } from "./panels/readout";
import { Sensors } from "./panels/sensors";
import { Stats } from "./panels/stats";
import * as client from "./sim/client";
import { RendererHandle, USER_AGENT, type DrawnText, type MazeSource, type RunConfig } from "./sim/client";
import { course } from "./sim/course";
import { catalogue, findMaze } from "./sim/mazes";
import type { Snapshot } from "./sim/protocol";
import { RemoteSim } from "./sim/remote";
import type { Speed } from "./sim/scheduler";
import { adjacent } from "./timeline/markers";
import { TimelineBar } from "./timeline/bar";
import { GhostOverlay, parseGhost, showCompareStats } from "./timeline/ghost";
import { download, runFileName, shareLink } from "./timeline/runfile";
import { Banner } from "./ui/banner";
import { Controller } from "./ui/controller";
import { byId, setText } from "./ui/dom";
import { bindKeys } from "./ui/keyboard";
import { readParams, SHARED_RUN, writeParams } from "./ui/params";
import { Toolbar } from "./ui/toolbar";
import { Chrome } from "./ui/chrome";
import { Zoom } from "./ui/zoom";
import { isDeferred } from "./library/share";
import type { Language } from "./user/api";
import type { UserCode } from "./user/run";
import { FrameLoop } from "./frame-loop";
import { testHandle, type DrawTiming, type TestHandle } from "./test-handle";

export type { TestHandle };

export class App implements EditorHost {
  readonly controller = new Controller();
  private speed: Speed = 1;
  readonly banner = new Banner();
  readonly slot = byId("editor-slot");
  private readonly readout = new Readout();
  private readonly sensors = new Sensors();
  private readonly plot = new Plot(byId("plot"));
  private readonly course = new CoursePanel(this);
  private readonly stats = new Stats(byId("stats"));
  private readonly toolbar: Toolbar;
  readonly chrome: Chrome;
  readonly zoom: Zoom;
  private readonly layers: LayerToggles;
  private readonly timeline = new TimelineBar((c) => this.seek(c));
  /** The cycle the user asked for last while a seek was on its way (jumps coalesce). */
  private seekTarget: number | null = null;
  private seeking = false;
  private readonly ghosts = new GhostOverlay();
  /** A second replay of the same maze is loaded (its ghost comes with each snapshot). */
  private comparing = false;
  /** What was announced last of the run (state, outcome). */
  private said = { state: "", outcome: "" };
  /** The race panel, loaded the first time it is opened (its own chunk). */
  private racePanel: RacePanel | null = null;
  /** The agent panel, loaded with its editor the first time it is opened (its own chunk). */
  private agentPanel: AgentPanel | null = null;
  /** The user agent's labels over the canvas (the renderer draws its cells and lines). */
  private readonly textLayer = byId("draw-texts");
  private textsKey = "";
  private readonly drawingBit: number;
  private dirty = true;
  private lastPanels = 0;
  /** The snapshot drawn last (a new one arrives as a new object). */
  private drawn: Snapshot | null = null;
  /** The last snapshot drawn while not running: when it was drawn and committed. */
  private lastDraw: DrawTiming | null = null;
  /** Autoplay is still to start (`?autoplay=1`). */
  private autoplay = false;
  readonly loop: FrameLoop;
  /** Autoplay waits this many animation frames after the first draw. */
  static readonly AUTOPLAY_AFTER_FRAMES = 2;
  /** Period of the panels' refresh (run readout, sensors, plot) while running, ms. */
  static readonly PANEL_PERIOD_MS = 100;

  private constructor(
    private readonly sim: RemoteSim,
    private readonly renderer: RendererHandle,
    private readonly build: string,
  ) {
    this.loop = new FrameLoop(renderer.canvas, {
      begin: (_now, dt) => {
        if (this.controller.mode !== "Running") return;
        this.sim.askSnapshot();
        this.stats.running(dt, 0, false);
      },
      due: () => this.sim.latest !== this.drawn || this.dirty,
      draw: (now) => this.drawLatest(now),
      resized: (w, h, dpr) => {
        this.renderer.resize(w, h, dpr);
        this.dirty = true;
      },
      end: () => this.afterFrame(),
    });
    sim.onSnapshot = () => this.loop.drawIfDue();
    sim.onFatal = (m) => {
      this.loop.stop();
      this.banner.show(`internal error: ${m}; reload the page`);
    };
    this.layers = new LayerToggles(client.layers(), () => (this.dirty = true));
    this.drawingBit = client.layers().find(([n]) => n === "drawing")?.[1] ?? 0;
    byId("agent-panel").addEventListener("click", () => void this.panel().then((p) => p.toggle()));
    byId("race-panel").addEventListener("click", () => void this.races().then((p) => p.toggle()));
    // A shared agent link (#agent=…) opens the panel with that agent.
    if (location.hash.startsWith("#agent=")) void this.panel().then((p) => p.open());
    sim.onUserError = (m) => {
      if (this.controller.mode === "Running") this.pause();
      void this.panel().then((p) => p.showError(m));
    };
    sim.onProgress = (stage, loaded, total) => this.agentPanel?.showProgress(stage, loaded, total);
    sim.onHung = (m) => {
      this.controller.send("load");
      this.toolbar.show(this.sim.source.name, this.sim.config, this.speed);
      this.stats.clearRun();
      this.plot.clear();
      this.dirty = true;
      void this.panel().then((p) => p.showError(m));
    };
    fillLegend(client.legend());
    this.toolbar = new Toolbar(this, client.agentNames(), [...catalogue, ...course], client.agentSummaries());
    this.chrome = new Chrome(client.agentNames(), client.agentSummaries());
    this.zoom = new Zoom(() => this.renderer, byId("canvas-box"), () => (this.dirty = true));
    this.controller.onChange((to) => this.toolbar.reflect(to));
    this.controller.onChange((to, _from, cmd) => {
      const c = this.sim.latest.cycle;
      if (to === "Running") this.chrome.announce(`Running at ${this.speed === "max" ? "maximum speed" : `${this.speed}×`}`);
      else if (to === "Paused" && cmd === "pause") this.chrome.announce(`Paused at cycle ${c}`);
      else if (to === "Idle" && (cmd === "reset" || cmd === "load")) this.chrome.announce(`Ready: ${this.sim.source.name}, cycle 0`);
      else if (to === "Editing") this.chrome.announce("Editing the maze");
    });
    // User-timing marks around each run, for profilers (DevTools, the perf test's frame count).
    this.controller.onChange((to, from) => {
      if (to === "Running") performance.mark("rato:run-start");
      else if (from === "Running") {
        performance.mark("rato:run-end");
        this.stats.flush();
      }
    });
    bindKeys({
      togglePlay: () => this.togglePlay(),
      step: () => this.step(1),
      reset: () => this.reset(),
      back: () => this.seek(this.shownCycle() - 1),
      toEvent: (dir) => {
        const c = adjacent(this.sim.events, this.shownCycle(), dir);
        if (c !== null) this.seek(c);
      },
    });
    byId("save-run").addEventListener("click", () => void this.saveRun());
    byId("pin-ghost").addEventListener("click", () => void this.togglePin());
    const compare = byId<HTMLInputElement>("compare-open");
    compare.addEventListener("change", () => {
      const f = compare.files?.[0];
      compare.value = "";
      if (f) void f.text().then((t) => this.compareRun(f.name, t));
    });
    byId("compare-clear").addEventListener("click", () => void this.clearCompare());
    this.controller.onChange((to) => {
      if (to === "Finished" && this.comparing) void this.sim.compareStats().then(showCompareStats, (e: unknown) => this.fail(e));
    });
    byId("share-run").addEventListener("click", () => void this.shareRun());
    // A replay file (or maze files) dropped anywhere on the page opens like Open….
    window.addEventListener("dragover", (e) => {
      if (e.dataTransfer?.types.includes("Files")) e.preventDefault();
    });
    window.addEventListener("drop", (e) => {
      const files = Array.from(e.dataTransfer?.files ?? []);
      if (files.length === 0) return;
      e.preventDefault();
      void this.toolbar.openList(files);
    });
    setText(byId("backend"), renderer.backend);
    byId("backend").title = renderer.adapter;
  }

  /** Builds the app from the URL parameters and starts the animation loop. */
  static async start(module: client.Loaded, remote: RemoteSim, initial: MazeSource | null = null): Promise<App> {
    const p = readParams();
    const agents = client.agentNames();
    // Shared, library and opened mazes (`shared`, `my:…`, `file:…`) come resolved from main.ts.
    const source = initial ?? ((p.maze && findMaze(p.maze)) || findMaze("default") || catalogue[0]);
    if (!source) throw new Error("no built-in maze in the bundle");
    const config: RunConfig = {
      seed: p.seed ?? 1,
      agent: p.agent && agents.includes(p.agent) ? p.agent : (agents[0] ?? "paper"),
      noise: p.noise ?? 1,
    };
    // The worker builds the run while the main thread binds the canvas. A stored maze that no
    // longer loads falls back to the default one, with the reason in the banner.
    let refused: string | null = null;
    const fallback = findMaze("default") ?? catalogue[0]!;
    const [sim, renderer] = await Promise.all([
      remote
        .start(module, source, config)
        .catch((e: unknown) => {
          if (!initial) throw e;
          refused = `'${initial.name}' cannot be opened: ${e instanceof Error ? e.message : String(e)}`;
          return remote.start(module, fallback, config);
        })
        .finally(() => performance.mark("rato:run-built")),
      RendererHandle.create(byId<HTMLCanvasElement>("canvas"), p.backend).finally(() => performance.mark("rato:renderer-ready")),
    ]);
    const app = new App(sim, renderer, module.build);
    performance.mark("rato:app-built");
    if (refused) app.banner.show(refused);
    if (!initial && p.maze && !findMaze(p.maze) && !isDeferred(p.maze)) app.banner.show(`unknown maze '${p.maze}': showing '${source.name}'`);
    app.fitView();
    if (p.speed !== null) app.setSpeed(p.speed);
    app.toolbar.show(sim.source.name, config, app.speed);
    app.toolbar.reflect(app.controller.mode);
    app.autoplay = p.autoplay;
    app.loop.start();
    return app;
  }

  // ---- commands (from the toolbar, the keyboard and the editor) ----

  togglePlay(): void {
    if (this.controller.mode === "Running") this.pause();
    else this.play();
  }

  play(): void {
    if (!this.controller.send("play")) return;
    this.stats.restartWindow(performance.now());
    this.sim.play(this.speed);
  }

  pause(): void {
    if (!this.controller.send("pause")) return;
    // The worker stops at an exact cycle; its snapshot (cycle, digest) is drawn next.
    this.sim.pause().then(
      (s) => {
        if (s.over) this.controller.send("finish"); // it ended just before the pause arrived
        this.dirty = true;
      },
      (e: unknown) => this.fail(e),
    );
  }

  /** Runs exactly `n` cycles (fewer at the end of the run) while not running. */
  step(n: number): void {
    if (!this.controller.send("step")) return; // logs the refusal
    this.sim.step(Math.max(1, Math.floor(n))).then(
      (s) => {
        if (s.over) this.controller.send("finish"); // the new snapshot is drawn as it is new
      },
      (e: unknown) => this.fail(e),
    );
  }

  reset(): void {
    if (!this.controller.send("reset")) return;
    this.forgetRun();
    this.sim.reset().then(
      () => {
        // A snapshot of the old run may have landed (and been drawn) meanwhile: forget it.
        this.sim.take();
        this.plot.clear();
        this.dirty = true;
      },
      (e: unknown) => this.fail(e),
    );
  }

  /**
   * Shows cycle `cycle` of the run so far (the timeline, ←, Shift+← / →, a marker): the worker
   * restores the last keyframe before it and re-simulates the rest. A jump asked for while one
   * is on its way replaces the waiting one, so dragging never queues up.
   */
  seek(cycle: number): void {
    if (this.controller.mode === "Editing" || !Number.isFinite(cycle)) return;
    const target = Math.max(0, Math.min(Math.floor(cycle), this.sim.latest.horizon));
    if (!this.controller.send("seek")) return;
    this.seekTarget = target;
    if (!this.seeking) void this.runSeeks();
  }

  private async runSeeks(): Promise<void> {
    this.seeking = true;
    try {
      while (this.seekTarget !== null) {
        const c = this.seekTarget;
        this.seekTarget = null;
        // The snapshot is drawn as it arrives (or in the next frame: it is new), never twice:
        // a redraw of the same frame costs a jump its drawing and, in WebGL, a canvas read-back.
        const s = await this.sim.seek(c);
        if (s.over && this.controller.mode === "Paused") this.controller.send("finish");
      }
    } catch (e) {
      this.fail(e);
    } finally {
      this.seeking = false;
    }
  }

  private shownCycle(): number {
    return this.sim.latest.cycle;
  }

  /** The noise setting's name in a replay file. */
  private noiseName(): string {
    return ["none", "maze", "×2"][this.sim.config.noise] ?? `×${this.sim.config.noise}`;
  }

  /** Downloads the run so far as a `.ratorun` replay file. */
  async saveRun(): Promise<void> {
    try {
      const text = await this.sim.runFile(this.noiseName());
      const c = this.sim.config;
      download(runFileName(this.sim.source.name, c.seed, c.agent), text);
    } catch (e) {
      this.fail(e);
    }
  }

  /** Puts a link that carries the run so far in the share field (and the clipboard). */
  async shareRun(): Promise<void> {
    const field = byId<HTMLInputElement>("share-run-link");
    try {
      const link = await shareLink(await this.sim.runFile(this.noiseName()));
      field.value = link;
      field.hidden = false;
      field.select();
      await navigator.clipboard?.writeText(link).catch(() => undefined);
    } catch (e) {
      this.fail(e);
    }
  }

  /**
   * Opens a `.ratorun` replay file: the worker re-simulates and checks it, then shows its last
   * cycle with the whole timeline. A bad file is reported in the banner and the current run,
   * maze and settings stay as they were.
   */
  async openRun(file: string, text: string, name?: string): Promise<boolean> {
    if (this.controller.mode === "Editing") {
      this.banner.show("finish editing the maze before opening a replay file");
      return false;
    }
    try {
      await this.sim.openRun(file, text);
    } catch (e) {
      this.fail(e);
      return false;
    }
    if (name) this.sim.source = { ...this.sim.source, name };
    this.forgetGhosts();
    this.banner.clear();
    this.controller.send("load");
    this.stats.clearRun();
    this.sim.take();
    this.plot.clear();
    this.toolbar.remember(this.sim.source);
    this.toolbar.show(this.sim.source.name, this.sim.config, this.speed);
    this.share();
    this.dirty = true;
    if (this.sim.latest.over) this.controller.send("finish");
    return true;
  }

  /** Pins the shown cycle's robot, trail and paths as a ghost (or unpins it). */
  async togglePin(): Promise<void> {
    const button = byId<HTMLButtonElement>("pin-ghost");
    if (this.ghosts.pinned) {
      this.ghosts.pinned = null;
    } else {
      const ghost = parseGhost(await this.sim.ghost());
      if (ghost) this.ghosts.pinned = { cycle: this.shownCycle(), ghost };
    }
    const pinned = this.ghosts.pinned;
    button.setAttribute("aria-pressed", String(pinned !== null));
    button.textContent = pinned ? `Unpin ghost (cycle ${pinned.cycle})` : "Pin ghost";
    this.dirty = true;
  }

  /** Loads a second replay of the same maze, drawn as a ghost at the shown cycle. */
  async compareRun(file: string, text: string): Promise<boolean> {
    try {
      showCompareStats(await this.sim.compare(file, text));
    } catch (e) {
      this.fail(e);
      return false;
    }
    this.comparing = true;
    byId("compare-clear").hidden = false;
    this.dirty = true;
    return true;
  }

  async clearCompare(): Promise<void> {
    await this.sim.uncompare().catch((e: unknown) => this.fail(e));
    this.forgetCompare();
    this.dirty = true;
  }

  /** A new run drops the ghosts (the worker drops the compared run with the old run). */
  private forgetGhosts(): void {
    this.ghosts.pinned = null;
    const button = byId<HTMLButtonElement>("pin-ghost");
    button.setAttribute("aria-pressed", "false");
    button.textContent = "Pin ghost";
    this.forgetCompare();
  }

  private forgetCompare(): void {
    this.comparing = false;
    this.ghosts.compared = null;
    byId("compare-clear").hidden = true;
    showCompareStats(null);
  }

  /** Opens the run a share link carries (`#run=…`). */
  openSharedRun(text: string): Promise<boolean> {
    return this.openRun("shared link", text, SHARED_RUN);
  }

  setSpeed(s: Speed): void {
    this.speed = s;
    this.sim.setSpeed(s);
    this.share();
  }

  /** Rebuilds the run with a new seed / agent / noise on the same maze. */
  configure(config: RunConfig): Promise<boolean> {
    // The user agent keeps its code when only the seed or the noise changes.
    const c = config.agent === USER_AGENT ? { ...config, user: this.sim.config.user } : config;
    return this.replace(this.sim.source, c);
  }

  /** The agent panel (loads its chunk the first time). */
  private async panel(): Promise<AgentPanel> {
    if (!this.agentPanel) {
      const { AgentPanel } = await import("./agent/panel");
      this.agentPanel ??= new AgentPanel(this);
    }
    return this.agentPanel;
  }

  /** The race panel (loads its chunk the first time). */
  private async races(): Promise<RacePanel> {
    if (!this.racePanel) {
      const { RacePanel } = await import("./race/panel");
      this.racePanel ??= new RacePanel({ agentNames: client.agentNames(), runRace: (a, g, u) => this.runRace(a, g, u) });
    }
    return this.racePanel;
  }

  /** Races `agents` on the current maze and seed (the race panel's Start). */
  async runRace(agents: string[], ghosts: boolean, user: UserCode | undefined): Promise<boolean> {
    if (this.controller.mode === "Editing") {
      this.banner.show("finish editing the maze (Run this maze or Done) before starting a race");
      return false;
    }
    const prev = this.sim.config;
    if (prev.agent !== USER_AGENT) this.sim.fallback = prev.agent;
    if (this.controller.mode === "Running") this.pause();
    const config: RunConfig = { ...prev, agent: agents[0] ?? prev.agent, user, race: { agents, ghosts } };
    const ok = user
      ? await this.replace(this.sim.source, config, (e) => void this.panel().then((p) => p.showError(e instanceof Error ? e.message : String(e))))
      : await this.replace(this.sim.source, config);
    if (ok) this.play();
    return ok;
  }

  /** Runs the current maze and seed with the page's own agent (the agent panel's Run). */
  async runUser(language: Language, code: string): Promise<boolean> {
    if (this.controller.mode === "Editing") {
      this.banner.show("finish editing the maze (Run this maze or Done) before running your agent");
      return false;
    }
    const prev = this.sim.config;
    if (prev.agent !== USER_AGENT) this.sim.fallback = prev.agent;
    if (this.controller.mode === "Running") this.pause();
    const config: RunConfig = { ...prev, agent: USER_AGENT, user: { language, code } };
    const ok = await this.replace(this.sim.source, config, (e) => void this.panel().then((p) => p.showError(e instanceof Error ? e.message : String(e))));
    if (ok) this.play();
    return ok;
  }

  // ---- EditorHost ----

  currentSource(): MazeSource {
    return this.sim.source;
  }

  loadSource(source: MazeSource, config?: RunConfig): Promise<boolean> {
    return this.replace(source, config ?? this.sim.config);
  }

  beginEditing(): boolean {
    if (this.controller.mode === "Running") this.controller.send("pause");
    return this.controller.send("edit");
  }

  endEditing(): void {
    this.controller.send("done");
    this.dirty = true;
  }

  cssToLab(x: number, y: number): [number, number] | null {
    return this.renderer.cssToLab(x, y);
  }

  labToCss(x: number, y: number): [number, number] | null {
    return this.renderer.labToCss(x, y);
  }

  // ---- internals ----

  /** Swaps in a new run; on error the banner shows the located message and the old run stays. */
  private async replace(source: MazeSource, config: RunConfig, onError: (e: unknown) => void = (e) => this.fail(e)): Promise<boolean> {
    try {
      await this.sim.create(source, config);
    } catch (e) {
      onError(e);
      this.toolbar.show(this.sim.source.name, this.sim.config, this.speed);
      return false;
    }
    this.forgetGhosts();
    this.banner.clear();
    const w = this.sim.info.warnings;
    if (w.length > 0) console.info(`maze warnings:\n${w.join("\n")}`);
    if (this.controller.mode !== "Editing") this.controller.send("load");
    this.forgetRun();
    this.sim.take();
    this.fitView();
    this.zoom.fit();
    this.toolbar.show(source.name, config, this.speed);
    this.share();
    this.dirty = true;
    return true;
  }

  /** Clears everything the panels show of the previous run (stats, plot, outcome). */
  private forgetRun(): void {
    this.stats.reset();
    this.plot.clear();
    this.readout.clear();
    this.said = { state: "", outcome: "" };
  }

  /** Gives the view the lab's aspect ratio (square mazes get a square view). */
  fitView(): void {
    const [w, h] = this.sim.info.labSize;
    const aspect = w > 0 && h > 0 ? Math.min(4, Math.max(0.25, w / h)) : 2;
    byId("canvas-box").style.setProperty("--lab-aspect", aspect.toFixed(4));
  }

  private share(): void {
    const c = this.sim.config;
    writeParams({ maze: this.sim.source.name, seed: c.seed, speed: this.speed, agent: c.agent, noise: c.noise });
  }

  private fail(e: unknown): void {
    const msg = e instanceof Error ? e.message : String(e);
    this.banner.show(msg);
  }

  /** After each animation frame: stops on a panic, starts autoplay; false stops the loop. */
  private afterFrame(): boolean {
    if (client.hasPanicked()) {
      this.banner.show("internal error: the renderer panicked (see the console); reload the page");
      return false;
    }
    // Autoplay once the first drawn frame is on screen: a later animation frame begins only after
    // the browser has composited the earlier ones (the first ones after loading can take long).
    if (this.autoplay && this.controller.mode !== "Idle") this.autoplay = false;
    if (this.autoplay && this.loop.framesSinceFirstDraw > App.AUTOPLAY_AFTER_FRAMES) {
      this.autoplay = false;
      this.play();
    }
    return true;
  }

  /** Draws the latest snapshot (the frame loop found it due); false when nothing was drawn. */
  private drawLatest(now: number): boolean {
    const snap = this.sim.latest;
    const running = this.controller.mode === "Running";
    const { ran, simMs, snapMs } = this.sim.take();
    if (!this.render(now, running ? ran : 0, snap)) return false;
    if (!running) return true;
    this.stats.run.simMs += simMs;
    this.stats.run.snapMs += snapMs;
    this.stats.running(0, ran, true);
    // Only a snapshot taken after the last command counts (not the end of a run just reset).
    if (snap.over && this.sim.isCurrent(snap)) this.controller.send("finish");
    return true;
  }

  /** Draws the current frame and updates the panels; false when nothing was drawn. */
  private render(now: number, ran: number, snap: Snapshot): boolean {
    const t0 = performance.now();
    try {
      if (!this.renderer.draw(snap.frame, this.layers.bits)) return false;
    } catch (e) {
      this.fail(e);
      return false;
    }
    this.ghosts.compared = snap.compare ? parseGhost(snap.compare.ghost) : null;
    this.ghosts.racers = snap.raceGhosts?.map(parseGhost) ?? [];
    this.racePanel?.show(snap.race);
    this.ghosts.draw((x, y) => this.renderer.labToCss(x, y));
    this.drawTexts(snap.texts);
    const t1 = performance.now();
    this.stats.run.drawMs += t1 - t0;
    if (this.loop.draws === 0) this.chrome.loaded();
    this.dirty = false;
    this.drawn = snap;
    const s = snap.summary;
    // While running, the panels (text and plot) follow at most every PANEL_PERIOD_MS: faster
    // text cannot be read, and every changed glyph costs layout, raster and compositing.
    if (this.controller.mode !== "Running" || snap.over || now - this.lastPanels >= App.PANEL_PERIOD_MS) {
      this.lastPanels = now;
      this.readout.update(s);
      this.sensors.update(s);
      this.timeline.update(snap, this.sim.events);
      this.chrome.describe(this.sim.source.name, this.sim.info.labSize, s);
      this.announceRun(s);
      this.course.update(snap.reference, snap.agentOutput);
      this.plot.setHistory(snap.history);
      this.plot.draw();
    }
    if (this.controller.mode === "Running") this.stats.frame(now, ran);
    else this.stats.drawn(now);
    const done = performance.now();
    this.stats.run.panelMs += done - t1;
    if (this.controller.mode !== "Running") {
      // When a jump (a step, a pause) was drawn and then committed: the timeline's figures.
      const d: DrawTiming = { cycle: snap.cycle, drawnAt: done, committedAt: null };
      this.lastDraw = d;
      this.loop.afterCommit(() => (d.committedAt = performance.now()));
    }
    return true;
  }

  /** Announces agent state changes and the outcome through the live region. */
  private announceRun(s: client.Summary): void {
    const r = s.robots[0];
    if (!r) return;
    const o = this.readout.last;
    if (o.text) {
      // The outcome is the last word on a run: no state announcements after it.
      if (o.text === this.said.outcome) return;
      this.said.outcome = o.text;
      this.said.state = r.state;
      this.chrome.announce(o.text.replace(/^[✔✘⊘]\s*/, ""));
    } else if (r.state && r.state !== this.said.state) {
      this.said.state = r.state;
      if (s.cycle > 0) this.chrome.announce(`State ${r.state.toLowerCase().replace(/_/g, " ")}`);
    }
  }

  /** Places the user agent's labels over the canvas (only when they or the view changed). */
  private drawTexts(texts: DrawnText[]): void {
    const shown = (this.layers.bits & this.drawingBit) !== 0;
    // The view (size, zoom, pan) as two lab points on screen, and the labels.
    const view = JSON.stringify([this.renderer.labToCss(0, 0), this.renderer.labToCss(1, 1)]);
    const key = shown && texts.length > 0 ? `${view}|${JSON.stringify(texts)}` : "";
    if (key === this.textsKey) return;
    this.textsKey = key;
    const spans: HTMLElement[] = [];
    if (shown) {
      for (const t of texts.slice(0, 500)) {
        const at = this.renderer.labToCss(t.x, t.y);
        if (!at) continue;
        const span = document.createElement("span");
        span.textContent = t.text;
        span.style.left = `${at[0]}px`;
        span.style.top = `${at[1]}px`;
        span.style.color = `rgba(${t.color[0]},${t.color[1]},${t.color[2]},${t.color[3] / 255})`;
        spans.push(span);
      }
    }
    this.textLayer.replaceChildren(...spans);
  }

  testHandle(): TestHandle {
    return testHandle({
      stats: this.stats,
      sim: this.sim,
      renderer: this.renderer,
      plot: this.plot,
      mode: () => this.controller.mode,
      draws: () => this.loop.draws,
      lastDraw: () => this.lastDraw,
      build: this.build,
    });
  }
}
