// The app: one simulation handle, one renderer, the controller, the scheduler and the panels,
// driven by requestAnimationFrame. Simulation cycles run only here (and on Step); drawing reads
// a snapshot and never changes the run.
import type { EditorHost } from "./editor/host";
import { Plot } from "./panels/plot";
import { LayerToggles, fillLegend } from "./panels/layers";
import { Readout } from "./panels/readout";
import { Sensors } from "./panels/sensors";
import { Stats } from "./panels/stats";
import * as client from "./sim/client";
import { RendererHandle, SimHandle, type MazeSource, type RunConfig } from "./sim/client";
import { catalogue, findMaze } from "./sim/mazes";
import { Scheduler, type Speed } from "./sim/scheduler";
import { Banner } from "./ui/banner";
import { Controller, type Mode } from "./ui/controller";
import { byId, setText } from "./ui/dom";
import { bindKeys } from "./ui/keyboard";
import { readParams, writeParams } from "./ui/params";
import { Toolbar } from "./ui/toolbar";

/** What Playwright and the console can read (never a way to change the run). */
export interface TestHandle {
  firstFrameMs(): number | null;
  mode(): Mode;
  cycle(): number;
  digest(): string;
  labToCss(x: number, y: number): [number, number] | null;
  stats(): {
    cps: number;
    fps: number;
    peakCps: number;
    draws: number;
    run: { ms: number; cycles: number; frames: number; simMs: number; drawMs: number; panelMs: number; cps: number; fps: number };
  };
  walls(): Float64Array;
  summary(): client.Summary;
  palette(name: string): number[];
}

declare global {
  interface Window {
    __rato?: TestHandle;
  }
}

export class App implements EditorHost {
  readonly controller = new Controller();
  readonly scheduler = new Scheduler(1);
  readonly banner = new Banner();
  readonly slot = byId("editor-slot");
  private readonly readout = new Readout();
  private readonly sensors = new Sensors();
  private readonly plot = new Plot(byId<HTMLCanvasElement>("plot"));
  private readonly stats = new Stats(byId("stats"));
  private readonly toolbar: Toolbar;
  private readonly layers: LayerToggles;
  private dirty = true;
  private last = 0;
  private draws = 0;
  private stopped = false;
  private sizeKey = "";
  private lastPanels = 0;
  /** Period of the sensor panel and plot refresh while running, ms. */
  static readonly PANEL_PERIOD_MS = 100;

  private constructor(
    private sim: SimHandle,
    private readonly renderer: RendererHandle,
  ) {
    this.layers = new LayerToggles(client.layers(), () => (this.dirty = true));
    fillLegend(client.legend());
    this.toolbar = new Toolbar(this, client.agentNames(), catalogue);
    this.controller.onChange((to) => this.toolbar.reflect(to));
    bindKeys({ togglePlay: () => this.togglePlay(), step: () => this.step(1), reset: () => this.reset() });
    setText(byId("backend"), renderer.backend);
    byId("backend").title = renderer.adapter;
  }

  /** Builds the app from the URL parameters and starts the animation loop. */
  static async start(): Promise<App> {
    const p = readParams();
    const agents = client.agentNames();
    const source = (p.maze && findMaze(p.maze)) || findMaze("default") || catalogue[0];
    if (!source) throw new Error("no built-in maze in the bundle");
    const config: RunConfig = {
      seed: p.seed ?? 1,
      agent: p.agent && agents.includes(p.agent) ? p.agent : (agents[0] ?? "paper"),
      noise: p.noise ?? 1,
    };
    const sim = SimHandle.create(source, config);
    const renderer = await RendererHandle.create(byId<HTMLCanvasElement>("canvas"), p.backend);
    const app = new App(sim, renderer);
    if (p.maze && !findMaze(p.maze)) app.banner.show(`unknown maze '${p.maze}': showing '${source.name}'`);
    if (p.speed !== null) app.setSpeed(p.speed);
    app.toolbar.show(source.name, config, app.scheduler.speed);
    app.toolbar.reflect(app.controller.mode);
    requestAnimationFrame((t) => app.frame(t, p.autoplay));
    return app;
  }

  // ---- commands (from the toolbar, the keyboard and the editor) ----

  togglePlay(): void {
    this.controller.send(this.controller.mode === "Running" ? "pause" : "play");
    this.scheduler.clear();
  }

  play(): void {
    if (this.controller.send("play")) this.scheduler.clear();
  }

  pause(): void {
    this.controller.send("pause");
  }

  /** Runs exactly `n` cycles (fewer at the end of the run) while not running. */
  step(n: number): void {
    if (!this.controller.can("step")) {
      this.controller.send("step"); // logs the refusal
      return;
    }
    this.sim.step(Math.max(1, Math.floor(n)));
    this.controller.send("step");
    if (this.sim.isOver) this.controller.send("finish");
    this.dirty = true;
  }

  reset(): void {
    if (!this.controller.can("reset")) return void this.controller.send("reset");
    try {
      this.sim.reset();
    } catch (e) {
      return this.fail(e);
    }
    this.controller.send("reset");
    this.stats.clearRun();
    this.plot.clear();
    this.scheduler.clear();
    this.dirty = true;
  }

  setSpeed(s: Speed): void {
    this.scheduler.speed = s;
    this.scheduler.clear();
    this.share();
  }

  /** Rebuilds the run with a new seed / agent / noise on the same maze. */
  configure(config: RunConfig): boolean {
    return this.replace(this.sim.source, config);
  }

  // ---- EditorHost ----

  currentSource(): MazeSource {
    return this.sim.source;
  }

  loadSource(source: MazeSource): boolean {
    return this.replace(source, this.sim.config);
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
  private replace(source: MazeSource, config: RunConfig): boolean {
    let next: SimHandle;
    try {
      next = SimHandle.create(source, config);
    } catch (e) {
      this.fail(e);
      this.toolbar.show(this.sim.source.name, this.sim.config, this.scheduler.speed);
      return false;
    }
    this.sim.free();
    this.sim = next;
    this.banner.clear();
    const w = next.warnings;
    if (w.length > 0) console.info(`maze warnings:\n${w.join("\n")}`);
    if (this.controller.mode !== "Editing") this.controller.send("load");
    this.stats.clearRun();
    this.plot.clear();
    this.scheduler.clear();
    this.toolbar.show(source.name, config, this.scheduler.speed);
    this.share();
    this.dirty = true;
    return true;
  }

  private share(): void {
    const c = this.sim.config;
    writeParams({ maze: this.sim.source.name, seed: c.seed, speed: this.scheduler.speed, agent: c.agent, noise: c.noise });
  }

  private fail(e: unknown): void {
    const msg = e instanceof Error ? e.message : String(e);
    this.banner.show(msg);
  }

  private frame(now: number, autoplay: boolean): void {
    if (this.stopped) return;
    const dt = this.last === 0 ? 0 : now - this.last;
    this.last = now;
    let ran = 0;
    const running = this.controller.mode === "Running";
    if (running) {
      const t0 = performance.now();
      ran = this.scheduler.tick(dt, (n) => this.sim.step(n));
      this.stats.run.simMs += performance.now() - t0;
      if (this.sim.isOver) this.controller.send("finish");
    }
    this.resize();
    const drew = (ran > 0 || this.dirty || running) && this.render(now, ran);
    if (running) this.stats.running(dt, ran, drew);
    if (client.hasPanicked()) {
      this.stopped = true;
      this.banner.show("internal error: the simulator panicked (see the console); reload the page");
      return;
    }
    if (autoplay && this.draws > 0 && this.controller.mode === "Idle") {
      this.play();
      autoplay = false;
    }
    requestAnimationFrame((t) => this.frame(t, autoplay && this.controller.mode === "Idle"));
  }

  /** Draws the current frame and updates the panels; false when nothing was drawn. */
  private render(now: number, ran: number): boolean {
    const t0 = performance.now();
    try {
      if (!this.renderer.draw(this.sim, this.layers.bits)) return false;
    } catch (e) {
      this.fail(e);
      return false;
    }
    const t1 = performance.now();
    this.stats.run.drawMs += t1 - t0;
    this.draws += 1;
    this.dirty = false;
    const s = this.sim.summary();
    this.readout.update(s);
    const r = s.robots[0];
    this.plot.push(s.cycle, r?.ir ?? [], r?.pose_error);
    // The heavier panels follow at most every PANEL_PERIOD_MS while running.
    if (this.controller.mode !== "Running" || now - this.lastPanels >= App.PANEL_PERIOD_MS) {
      this.lastPanels = now;
      this.sensors.update(s);
      this.plot.draw();
    }
    this.stats.frame(now, ran);
    this.stats.run.panelMs += performance.now() - t1;
    return true;
  }

  private resize(): void {
    const c = this.renderer.canvas;
    const dpr = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(c.clientWidth * dpr));
    const h = Math.max(1, Math.round(c.clientHeight * dpr));
    const key = `${w}x${h}@${dpr}`;
    if (key === this.sizeKey) return;
    this.sizeKey = key;
    c.width = w;
    c.height = h;
    this.renderer.resize(w, h, dpr);
    this.dirty = true;
  }

  testHandle(): TestHandle {
    return {
      firstFrameMs: () => this.stats.firstFrameMs,
      mode: () => this.controller.mode,
      cycle: () => this.sim.cycle,
      digest: () => this.sim.digest(),
      labToCss: (x, y) => this.renderer.labToCss(x, y),
      stats: () => {
        const r = this.stats.run;
        const sec = r.ms / 1000;
        return {
          cps: this.stats.lastCps,
          fps: this.stats.lastFps,
          peakCps: this.stats.peakCps,
          draws: this.draws,
          run: { ...r, cps: sec > 0 ? r.cycles / sec : 0, fps: sec > 0 ? r.frames / sec : 0 },
        };
      },
      walls: () => this.sim.walls(),
      summary: () => this.sim.summary(),
      palette: (name) => client.paletteColor(name),
    };
  }
}
