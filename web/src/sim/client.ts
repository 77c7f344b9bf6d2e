// The only module that uses the generated WASM package (web/pkg, one build per graphics
// backend: sim/build.ts). Everything else talks to the simulator and renderer through the small
// types below. The main thread instantiates the module for the renderer (and the editor); the
// simulation worker instantiates the same compiled module for its SimHandle.
import { chooseBuild, glue, moduleUrl, webgpuAdapterAvailable, type Build, type Package } from "./build";
import type * as Pkg from "../../pkg/webgpu/rato_webgpu.js";

/** The maze editor handle (rato_wasm::MazeEditor), wrapped by web/src/editor/model.ts. */
export type MazeEditor = Pkg.MazeEditor;

/** The package in use (set by {@link load} / {@link loadCompiled}). */
let wasm: Package;
/** Every package instantiated in this thread (a renderer may come from the other build). */
const instances: Package[] = [];

/** One robot in the summary (mirrors rato_session::RobotSummary). */
export interface RobotSummary {
  id: number;
  agent: string;
  state: string;
  states: string[];
  sim_state: string;
  leds: { end: boolean; returning: boolean; visiting: boolean };
  score: number;
  collisions: number;
  ir: (number | null | undefined)[];
  compass: number | null | undefined;
  ground: number | null | undefined;
  bumper: boolean | null | undefined;
  estimated_pose: Pose | null | undefined;
  true_pose: Pose;
  pose_error: number | null | undefined;
  heading_error_deg: number | null | undefined;
  visited: boolean;
  success: boolean;
  finished: boolean;
  /** Return cycles over their physical lower bound, once returned. */
  return_ratio: number | null | undefined;
}

/** A pose in the lab frame (units, radians). */
export interface Pose {
  x: number;
  y: number;
  heading: number;
}

/** The panel summary (mirrors rato_session::Summary). */
export interface Summary {
  cycle: number;
  sim_time: number;
  /** Spec §9 scoring mode (0 competitive penalty, 1 RMI C1 control). */
  scoring_mode: number;
  over: boolean;
  robots: RobotSummary[];
}

/** A run's statistics (mirrors rato_session::RunStats, the `ratolab run --json` fields). */
export interface RunStats {
  lab: string;
  seed: number;
  agent: string;
  visited: boolean;
  returned: boolean;
  success: boolean;
  collisions: number;
  arrival_cycle: number | null;
  return_start_cycle: number | null;
  finish_cycle: number | null;
  score: number;
  final_state: string;
  cycles_simulated: number;
}

/** The text files a maze is made of. */
export interface MazeSource {
  /** Display / URL name. */
  name: string;
  lab: { file: string; text: string };
  grid?: { file: string; text: string } | undefined;
  params?: { file: string; text: string } | undefined;
  /** A course challenge preset (listed under "Course challenges"). */
  course?: boolean;
  /** The preset's scoring mode (0–3), used unless the run's config overrides it. */
  scoring?: number;
  /** The preset's rules in one paragraph. */
  summary?: string;
}

/** How a run is set up. */
export interface RunConfig {
  seed: number;
  /** A built-in profile, or {@link USER_AGENT} with `user` set. */
  agent: string;
  /** 0 none, 1 the file's own noise, 2 double. */
  noise: number;
  /** Scoring mode 0–3 over the maze's own (its preset's, else its parameters'); null: keep. */
  scoring?: number | null;
  /** The user agent's code when `agent` (or one of `race.agents`) is {@link USER_AGENT}. */
  user?: { language: "javascript" | "python"; code: string } | undefined;
  /** A race: 2–4 agents (profiles, at most one {@link USER_AGENT}); `agent` is the first. */
  race?: { agents: string[]; ghosts: boolean } | undefined;
}

/** Whether a run of `config` needs the page's own agent. */
export function usesUser(config: RunConfig): boolean {
  return config.agent === USER_AGENT || (config.race?.agents.includes(USER_AGENT) ?? false);
}

/** One line of a race's results table (mirrors rato_session::race::RaceRow). */
export interface RaceRow extends RunStats {
  /** Grid position in one lab, or the racer's number among ghosts. */
  lane: number;
  return_cycles: number | null;
  return_cycles_lower_bound: number | null;
  return_ratio: number | null;
  /** The best of the race, once it is over. */
  winner: boolean;
}

/** The agent name of a run driven by the page's own agent (rato_wasm::sim::USER_AGENT). */
export const USER_AGENT = "user";

/** A label a user agent drew (lab frame). */
export interface DrawnText {
  x: number;
  y: number;
  text: string;
  color: [number, number, number, number];
}

export type BackendPref = "auto" | Build;

/** A compiled WASM module and the build it is. */
export interface Loaded {
  module: WebAssembly.Module;
  build: Build;
}

let ready: Promise<Loaded> | null = null;

/** Compiles (while it streams) one build's module and binds its glue. */
async function compile(build: Build): Promise<{ loaded: Loaded; pkg: Package }> {
  const url = moduleUrl(build);
  const [module, pkg] = await Promise.all([
    WebAssembly.compileStreaming(fetch(url)).catch(async () => WebAssembly.compile(await (await fetch(url)).arrayBuffer())),
    glue(build),
  ]);
  await pkg.default({ module_or_path: module });
  instances.push(pkg);
  return { loaded: { module, build }, pkg };
}

/**
 * Compiles and instantiates the WASM build for `pref` once (`auto`: WebGPU's when the browser
 * has an adapter, else WebGL2's); the compiled module goes to the worker.
 */
export function load(pref: BackendPref = "auto"): Promise<Loaded> {
  ready ??= (async () => {
    const { loaded, pkg } = await compile(await chooseBuild(pref));
    wasm = pkg;
    return loaded;
  })();
  return ready;
}

/** The build loaded in this thread. */
export async function loadedBuild(): Promise<Build> {
  if (!ready) throw new Error("the WASM module is not loaded");
  return (await ready).build;
}

/** Instantiates an already compiled module in this thread (the simulation worker). */
export async function loadCompiled(loaded: Loaded): Promise<void> {
  ready ??= glue(loaded.build).then(async (pkg) => {
    await pkg.default({ module_or_path: loaded.module });
    instances.push(pkg);
    wasm = pkg;
    return loaded;
  });
  await ready;
}

/** The maze editor class of the loaded package. */
export function mazeEditor(): typeof Pkg.MazeEditor {
  return wasm.MazeEditor;
}

/** A course score for the page (rato_wasm::course). */
export interface CourseScore {
  /** The official scorer's line, e.g. `mapping score:1305`. */
  line: string;
  score: number;
  detail: string;
  /** Mapping: the best shift (reference row offset, agent column offset). */
  shift: [number, number] | null;
}

/** Scores an agent map against a reference (mapping_score.awk); throws the located error. */
export function scoreMapping(reference: string, file: string, text: string): CourseScore {
  return wasm.scoreMapping(reference, file, text) as CourseScore;
}

/** Scores a path file against a planning.out (planning_score.awk); throws the located error. */
export function scorePlanning(reference: string, file: string, text: string, rules: string): CourseScore {
  return wasm.scorePlanning(reference, file, text, rules) as CourseScore;
}

/**
 * The user agent's exchange buffer (crates/wasm/src/user_io.rs): `[0, 15)` the Measures as
 * {@link SimHandle.userMeasures} returns them, `[15, 20)` the answer `[left, right, visiting,
 * returning, end]` (NaN: unchanged, booleans 0 / 1).
 */
export const USER_IO = { len: 20, actionsAt: 15 } as const;
/** The bits {@link SimHandle.userPoll} and {@link SimHandle.userStep} return. */
export const USER_STATUS = { ran: 1, pending: 2, over: 4 } as const;

/** A simulation handle (wraps rato_wasm::Sim). */
export class SimHandle {
  /** {@link SimHandle.userIo}'s view (renewed when the WASM memory has grown). */
  private io: Float64Array | null = null;

  private constructor(
    readonly inner: Pkg.Sim,
    readonly source: MazeSource,
    readonly config: RunConfig,
  ) {}

  /** Builds a run; throws an Error whose message is the located diagnostic. */
  static create(source: MazeSource, config: RunConfig): SimHandle {
    const seed = BigInt(Math.max(0, Math.floor(config.seed)));
    const files = [source.lab.file, source.lab.text, source.grid?.file, source.grid?.text, source.params?.file, source.params?.text] as const;
    const inner = config.race
      ? wasm.Sim.createRace(...files, seed, config.race.agents, config.race.ghosts, config.noise)
      : wasm.Sim.create(...files, seed, config.agent, config.noise);
    const scoring = config.scoring ?? source.scoring;
    if (scoring !== undefined && scoring !== null) {
      try {
        inner.set_scoring(scoring);
      } catch (e) {
        inner.free();
        throw e;
      }
    }
    return new SimHandle(inner, source, config);
  }

  /**
   * Opens a `.ratorun` replay file: the run re-simulated to its end, every keyframe digest
   * checked; throws an Error naming the file and what is wrong.
   */
  static fromRunFile(file: string, text: string): SimHandle {
    const inner = wasm.Sim.fromRunFile(file, text);
    const [name, lab, grid, params] = inner.mazeXml();
    const source: MazeSource = {
      name: `run:${file}`,
      lab: { file: `${name ?? "run"}-lab.xml`, text: lab ?? "" },
      grid: { file: `${name ?? "run"}-grid.xml`, text: grid ?? "" },
      params: { file: `${name ?? "run"}-params.xml`, text: params ?? "" },
    };
    // The parameters hold the run's noise: the file's own noise (1) rebuilds the same run.
    const seed = Number(inner.seed());
    const [language, code] = inner.replayCode();
    const lang: "javascript" | "python" | null = language === "javascript" || language === "python" ? language : null;
    const user: RunConfig["user"] = code !== undefined && lang !== null ? { language: lang, code } : undefined;
    return new SimHandle(inner, source, { seed, agent: inner.agent(), noise: 1, user });
  }

  /** A user agent's run opened from a file: the keyframes its re-run must meet (else empty). */
  replayKeyframes(): { cycle: number; digest: string }[] {
    return this.inner.replayKeyframes() as { cycle: number; digest: string }[];
  }

  step(n: number): number {
    return this.inner.step(n);
  }
  /** Shows cycle `cycle` of the run so far (clamped to the horizon); returns the cycle shown. */
  seek(cycle: number): number {
    return this.inner.seek(Math.max(0, Math.floor(cycle)));
  }
  /** Re-places the keyframes for about `sliceMs` while idle (`Sim.refine`); true: more to do. */
  refine(sliceMs: number): boolean {
    return this.inner.refine(sliceMs);
  }
  /** Robot 1's pose, trail and planned paths, flattened for the ghost overlay (`Sim.ghost`). */
  ghost(): Float64Array {
    return this.inner.ghost();
  }
  /** A race's results at the shown cycle (one row per agent), or null for a single run. */
  raceResults(): RaceRow[] | null {
    return (this.inner.raceResults() as RaceRow[] | undefined) ?? null;
  }
  /** A ghost race's other runs at the shown cycle, each flattened as {@link ghost}. */
  raceGhosts(): Float64Array[] {
    const n = this.inner.raceGhostCount();
    return Array.from({ length: n }, (_, i) => this.inner.raceGhost(i));
  }
  /** Robot 1's statistics at the furthest cycle computed (`ratolab run --json`'s fields). */
  finalStats(): RunStats {
    return this.inner.finalStats() as RunStats;
  }
  /** `[name, lab XML, grid XML, parameters XML]` of the run's maze. */
  mazeXml(): string[] {
    return this.inner.mazeXml();
  }
  /** The keyframe budget in bytes (0: none, for a run that is never scrubbed). */
  setKeyframeBudget(bytes: number): void {
    this.inner.setKeyframeBudget(bytes);
  }
  get horizon(): number {
    return this.inner.horizon();
  }
  get eventCount(): number {
    return this.inner.eventCount();
  }
  eventsFrom(start: number): unknown[] {
    return this.inner.eventsFrom(start) as unknown[];
  }
  /** `[interval, keyframes, bytes, copies 1/0, live heap bytes]`. */
  timelineInfo(): Float64Array {
    return Float64Array.from(this.inner.timelineInfo());
  }
  /** The run so far as a `.ratorun` replay file (JSON text). */
  runFile(noise: string): string {
    return this.inner.runFile(noise, this.config.user?.language, this.config.user?.code);
  }
  /** The scoring mode in effect. */
  get scoring(): number {
    return this.inner.scoring();
  }
  /** Robot 1's reference mapping.out / planning.out (modes 2 and 3), else null. */
  courseReference(): string | null {
    return this.inner.course_reference() ?? null;
  }
  /** Robot 1's agent's own map (mode 2) or path file (mode 3) so far, else null. */
  agentCourseOutput(): string | null {
    return this.inner.agentCourseOutput() ?? null;
  }
  reset(): void {
    this.inner.reset();
  }
  get cycle(): number {
    return this.inner.cycle();
  }
  get isOver(): boolean {
    return this.inner.isOver();
  }
  get labName(): string {
    return this.inner.labName();
  }
  /** The lab's width and height, units. */
  get labSize(): [number, number] {
    const v = this.inner.labSize();
    return [v[0] ?? 1, v[1] ?? 1];
  }
  get warnings(): string[] {
    return this.inner.warnings();
  }
  summary(): Summary {
    return this.inner.summary() as Summary;
  }
  digest(): string {
    return this.inner.digest();
  }
  /** Flattened walls: `[height, n, x0, y0, …]` per wall. */
  walls(): Float64Array {
    return this.inner.walls();
  }
  /** Robot 1's last cycles, six numbers each: cycle, the four IR readings, the pose error. */
  plotHistory(): Float32Array {
    return this.inner.plotHistory();
  }
  /** The render frame, serialised for `RendererHandle.draw` (a copy, transferable). */
  frameBytes(): Uint8Array {
    return this.inner.frameBytes();
  }
  /** The Measures robot 1's user agent must answer (flat, see `Sim.userMeasures`), if any. */
  userMeasures(): Float64Array | undefined {
    return this.inner.userMeasures();
  }
  /**
   * The user agent's exchange buffer ({@link USER_IO}), a view of the WASM memory: valid until
   * the next call into the module (which may grow the memory), so take it again after one.
   */
  userIo(): Float64Array {
    // A grown memory detaches the old buffer: the view's length drops to 0.
    if (this.io === null || this.io.length === 0) {
      const memory = wasm.wasmMemory() as WebAssembly.Memory;
      this.io = new Float64Array(memory.buffer, this.inner.userIo(), USER_IO.len);
    }
    return this.io;
  }
  /** Writes the Measures robot 1's user agent must answer into {@link userIo}, if any; {@link USER_STATUS} bits. */
  userPoll(): number {
    return this.inner.userPoll();
  }
  /**
   * With `answer`, robot 1's user agent answers what {@link userIo} holds (no drawing: use
   * {@link answer}); then one cycle and {@link userPoll}. Returns {@link USER_STATUS} bits.
   */
  userStep(answer: boolean): number {
    return this.inner.userStep(answer);
  }
  /**
   * Robot 1's user agent's answer (missing fields: unchanged) and its drawing commands of this
   * cycle (`rato_types::DrawCommand` values); throws the reason of a malformed drawing.
   */
  answer(a: { left?: number | undefined; right?: number | undefined; visiting?: boolean | undefined; returning?: boolean | undefined; end?: boolean | undefined }, draw: readonly unknown[]): void {
    this.inner.answer(a.left, a.right, a.visiting, a.returning, a.end, draw.length > 0 ? draw : undefined);
  }
  /** The labels user agents drew (lab frame). */
  drawnTexts(): DrawnText[] {
    return (this.inner.drawnTexts() as { text: DrawnText }[]).map((t) => t.text);
  }
  free(): void {
    this.inner.free();
  }
}

/** A renderer bound to a canvas (wraps rato_wasm::Renderer). */
/**
 * The WebGL2 context the renderer gets (made here first: wgpu then takes the canvas' existing
 * context). wgpu draws into its own texture and blits it to the canvas, so the canvas needs no
 * depth or stencil buffer. (Not `alpha: false`: measured in headless Chromium with SwiftShader,
 * it cost the GPU process about 30 instead of 19 ms of CPU a drawn frame.)
 */
const WEBGL_CONTEXT: WebGLContextAttributes = { depth: false, stencil: false, antialias: false, preserveDrawingBuffer: false };

export class RendererHandle {
  private constructor(
    private readonly inner: Pkg.Renderer,
    readonly canvas: HTMLCanvasElement,
  ) {}

  /**
   * Binds a renderer: WebGPU when the browser offers a working adapter, else WebGL2. The
   * WebGPU build holds no WebGL2 path: when WebGPU fails there, the WebGL2 build is loaded for
   * the renderer alone (the simulation keeps the first build). A canvas that failed with WebGPU
   * is replaced by a fresh one (a canvas keeps its first context type).
   */
  static async create(canvas: HTMLCanvasElement, pref: BackendPref): Promise<RendererHandle> {
    const errors: string[] = [];
    const order: Build[] = pref === "auto" ? ["webgpu", "webgl"] : [pref];
    const build = await loadedBuild();
    let current = canvas;
    for (const backend of order) {
      if (backend === "webgpu" && pref === "auto" && !(await webgpuAdapterAvailable())) {
        errors.push("webgpu: no adapter");
        continue;
      }
      try {
        const pkg = backend === build ? wasm : (await compile(backend)).pkg;
        if (backend === "webgl") current.getContext("webgl2", WEBGL_CONTEXT);
        const inner = await pkg.Renderer.create(current, backend);
        return new RendererHandle(inner, current);
      } catch (e) {
        errors.push(String(e instanceof Error ? e.message : e));
        const fresh = current.cloneNode(false) as HTMLCanvasElement;
        current.replaceWith(fresh);
        current = fresh;
      }
    }
    throw new Error(`no graphics backend: ${errors.join("; ")}`);
  }

  get backend(): string {
    return this.inner.backend();
  }
  get adapter(): string {
    return this.inner.adapter();
  }
  resize(width: number, height: number, pixelRatio: number): void {
    this.inner.resize(width, height, pixelRatio);
  }
  /** Draws a frame snapshot (`SimHandle.frameBytes`); false when the browser skipped it. */
  draw(frame: Uint8Array, layers: number): boolean {
    return this.inner.draw(frame, layers);
  }
  /** How many times the lab's static parts were built and uploaded (once per run and view). */
  staticBuilds(): number {
    return this.inner.staticBuilds();
  }
  /** Magnifies the view `zoom` times around lab point (x, y) (NaN: the lab's centre). */
  setZoom(zoom: number, x: number, y: number): void {
    this.inner.setZoom(zoom, x, y);
  }
  /** `[zoom, device px per lab unit]` of the last drawn frame, or null before it. */
  viewScale(): [number, number] | null {
    const v = this.inner.viewScale();
    return v.length === 2 ? [v[0]!, v[1]!] : null;
  }
  /** CSS px (from the canvas' top-left) of a lab point, in the last drawn frame. */
  labToCss(x: number, y: number): [number, number] | null {
    const v = this.inner.labToCss(x, y);
    return v.length === 2 ? [v[0]!, v[1]!] : null;
  }
  /** Lab point under a CSS-px canvas position, in the last drawn frame. */
  cssToLab(x: number, y: number): [number, number] | null {
    const v = this.inner.cssToLab(x, y);
    return v.length === 2 ? [v[0]!, v[1]!] : null;
  }
}

/** Whether Rust has panicked (the UI stops and reports it). */
export function hasPanicked(): boolean {
  return instances.some((p) => p.hasPanicked());
}

export function agentNames(): string[] {
  return wasm.agentNames();
}

/** One-line summary of each agent of {@link agentNames}, same order. */
export function agentSummaries(): string[] {
  return wasm.agentSummaries();
}

/** `[name, bit]` of each render layer. */
export function layers(): [string, number][] {
  const names = wasm.layerNames();
  const bits = wasm.layerBits();
  return names.map((n, i) => [n, bits[i] ?? 0]);
}

/** `[label, css colour]` legend entries. */
export function legend(): [string, string][] {
  const flat = wasm.legend();
  const out: [string, string][] = [];
  for (let i = 0; i + 1 < flat.length; i += 2) out.push([flat[i]!, flat[i + 1]!]);
  return out;
}

/** sRGB bytes of a palette colour (`floor`, `wall`, `background`, `robot`, `map_unknown`, `target_rim`). */
export function paletteColor(name: string): number[] {
  return Array.from(wasm.paletteColor(name));
}
