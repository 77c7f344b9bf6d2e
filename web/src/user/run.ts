// One user agent driving robot 1 of a run in the simulation worker: each cycle it answers the
// pending Measures (Sim.userMeasures) with its Actions (Sim.answer) and drawing (Sim.draw),
// then the simulator steps. JavaScript agents are synchronous; Python agents answer through a
// promise (their readSensors() loop is suspended between cycles).
import { USER_AGENT, USER_IO, USER_STATUS, type SimHandle } from "../sim/client";
import { decodeMeasures, encodeActions, UserCodeError, type Language, type UserActions, type UserInfo, type UserMeasures } from "./api";
import { DrawRecorder } from "./draw";
import { JS_FILE, JsAgent } from "./js";
import { loadPython, PY_FILE, PyAgent, type Progress } from "./python";

/** The code of a user agent, as the page sends it. */
export interface UserCode {
  language: Language;
  code: string;
}

interface Runtime {
  readonly async: boolean;
  /** Python: takes the program's next answers synchronously while set (see PyAgent.fast). */
  fast?: ((a: UserActions) => number[] | null) | null;
  init(info: UserInfo): void;
  step(m: UserMeasures, raw?: Float64Array): UserActions | Promise<UserActions>;
  dispose(): void;
}

/** A step that takes longer than this (wall time in the worker) stops the agent. */
export const STEP_LIMIT_MS = 1000;

export class UserRun {
  private constructor(
    private readonly agent: Runtime,
    private readonly draw: DrawRecorder,
    private readonly file: string,
  ) {}

  get async(): boolean {
    return this.agent.async;
  }

  /** Compiles / starts the agent; throws a located UserCodeError. */
  static async create(user: UserCode, sim: SimHandle, pyBase: string, progress: Progress): Promise<UserRun> {
    const draw = new DrawRecorder();
    let agent: Runtime;
    if (user.language === "python") {
      const py = await loadPython(pyBase, progress);
      agent = await PyAgent.compile(py, user.code, draw.api);
    } else {
      agent = await JsAgent.compile(user.code, draw.api);
    }
    const run = new UserRun(agent, draw, user.language === "python" ? PY_FILE : JS_FILE);
    // Its robot: in a race in one lab, its grid position (its lane); else robot 1.
    const race = sim.config.race;
    const robotId = race && !race.ghosts ? race.agents.indexOf(USER_AGENT) + 1 : 1;
    const info: UserInfo = { irAngles: [0, 60, -60, 180], simTime: sim.summary().sim_time, robotId };
    agent.init(info); // what init draws goes with the first answer
    return run;
  }

  /**
   * Runs up to `n` cycles of a synchronous (JavaScript) agent, stopping after the cycle that
   * passes `deadline` (a `performance.now()` value); returns how many ran. Each cycle is one
   * call into the module: the Measures and the answer pass through the exchange buffer
   * (`SimHandle.userIo`); a cycle with drawing answers through `SimHandle.answer`.
   */
  stepSync(sim: SimHandle, n: number, deadline = Infinity): number {
    let ran = 0;
    let status = sim.userPoll();
    while (ran < n && !(status & USER_STATUS.over)) {
      if (!(status & USER_STATUS.pending)) {
        // A cycle before the furthest one computed (after a jump back in time): the run
        // replays the agent's logged answers; the agent itself is asked again past them.
        status = sim.userStep(false);
        ran += status & USER_STATUS.ran;
        if (deadline !== Infinity && performance.now() >= deadline) break;
        continue;
      }
      const io = sim.userIo();
      const t0 = performance.now();
      const a = this.agent.step(decodeMeasures(io), io) as UserActions;
      const t1 = performance.now();
      this.checkTime(t1 - t0, io);
      const drawn = this.draw.take();
      if (drawn.length > 0) this.apply(sim, a, drawn);
      else encodeActions(a, sim.userIo(), USER_IO.actionsAt);
      try {
        status = sim.userStep(drawn.length === 0);
      } catch (e) {
        throw this.refused(e);
      }
      ran += status & USER_STATUS.ran;
      if (t1 >= deadline) break; // the clock read after the agent's step serves the slice too
    }
    return ran;
  }

  /**
   * Runs up to `n` cycles of any agent (awaiting a Python agent's answers), stopping at
   * `deadline` (a `performance.now()` value). A Python program suspends in readSensors() only
   * when the worker must get control back (the `n` cycles or the deadline reached, the run
   * over): until then each answer is applied and the next Measures returned synchronously
   * (the agent's `fast` path), so a cycle costs no suspension.
   */
  async stepAsync(sim: SimHandle, n: number, deadline = Infinity): Promise<number> {
    if (!this.agent.async) return this.stepSync(sim, n);
    let ran = 0;
    while (ran < n && !sim.isOver) {
      const raw = sim.userMeasures();
      if (!raw) {
        ran += sim.step(1); // replayed from the logged answers (see stepSync)
        continue;
      }
      // The Measures Python answers now, and when it got them.
      let asked = raw;
      let handed = performance.now();
      /** The answer awaited below was applied by the fast path (the run ended with it). */
      let applied = false;
      let failure: unknown = null;
      this.agent.fast = (a) => {
        if (ran + 1 >= n || performance.now() >= deadline) return null; // the last one: below
        try {
          this.checkTime(performance.now() - handed, asked);
          this.apply(sim, a);
        } catch (e) {
          failure = e; // not applied: thrown below, outside Python
          return null;
        }
        ran += sim.step(1);
        const next = sim.isOver ? undefined : sim.userMeasures();
        if (!next) {
          applied = true;
          return null;
        }
        asked = next;
        handed = performance.now();
        return Array.from(next);
      };
      let a: UserActions;
      try {
        a = await this.agent.step(decodeMeasures(raw), raw);
      } finally {
        this.agent.fast = null;
      }
      if (failure) throw failure;
      if (applied) continue;
      this.checkTime(performance.now() - handed, asked);
      this.apply(sim, a);
      ran += sim.step(1);
      if (performance.now() >= deadline) break;
    }
    return ran;
  }

  dispose(): void {
    this.agent.dispose();
  }

  private apply(sim: SimHandle, a: UserActions, drawn = this.draw.take()): void {
    try {
      sim.answer(a, drawn);
    } catch (e) {
      throw this.refused(e);
    }
  }

  /** The agent's error for an answer the run refused (a malformed drawing, a full log). */
  private refused(e: unknown): UserCodeError {
    return new UserCodeError(this.file, null, null, e instanceof Error ? e.message : String(e));
  }

  private checkTime(ms: number, raw: Float64Array): void {
    if (ms > STEP_LIMIT_MS) {
      throw new UserCodeError(this.file, null, null, `the agent's step at cycle ${raw[0]} took ${Math.round(ms)} ms (the limit is ${STEP_LIMIT_MS} ms); the agent was stopped`);
    }
  }
}
