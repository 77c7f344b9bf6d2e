// Python user agents through Pyodide (npm `pyodide`, served from the app's own files under
// pyodide/, loaded the first time Python is chosen). The program is the course's `mainRob.py`:
// it runs as a coroutine (runPythonAsync); each `readSensors()` suspends it through run_sync
// (JavaScript Promise Integration) until the worker hands it the next Measures, so the
// worker's clock (Play / Pause / Step / speed) drives the loop one cycle at a time.
import type { PyodideInterface } from "pyodide";
import type { PyProxy } from "pyodide/ffi";
import { UserCodeError, type UserActions, type UserInfo, type UserMeasures } from "./api";
import { CROBLINK_PY } from "./croblink";

export const PY_FILE = "mainRob.py";

/** Loading progress: bytes of the runtime fetched so far, or a stage name. */
export type Progress = (p: { stage: string; loaded: number; total: number }) => void;

let runtime: Promise<PyodideInterface> | null = null;

/** The files the runtime needs (all in node_modules/pyodide; copied to pyodide/ by the build). */
const FILES = ["pyodide.asm.wasm", "python_stdlib.zip", "pyodide.asm.js", "pyodide-lock.json"];

/** Whether this browser can suspend Python in readSensors() (JavaScript Promise Integration). */
export function hasJspi(): boolean {
  return typeof (WebAssembly as unknown as { Suspending?: unknown }).Suspending === "function";
}

/** Loads Pyodide once (later calls share it), reporting the bytes fetched. */
export function loadPython(base: string, progress: Progress): Promise<PyodideInterface> {
  runtime ??= (async () => {
    if (!hasJspi()) {
      throw new UserCodeError(PY_FILE, null, null,
        "Python agents need WebAssembly JavaScript Promise Integration (Chrome/Edge 137 or later; Firefox and Safari do not have it yet) so that readSensors() can wait for the next cycle");
    }
    await prefetch(base, progress);
    progress({ stage: "starting Python", loaded: 1, total: 1 });
    const mod = (await import(/* @vite-ignore */ `${base}pyodide.mjs`)) as { loadPyodide(o: object): Promise<PyodideInterface> };
    const py = await mod.loadPyodide({ indexURL: base, fullStdLib: false });
    py.FS.writeFile("/home/pyodide/croblink.py", CROBLINK_PY);
    py.runPython("import sys; sys.path.insert(0, '/home/pyodide'); sys.argv = ['mainRob.py']");
    return py;
  })();
  runtime.catch(() => (runtime = null)); // a failed load may be retried
  return runtime;
}

/** Fetches the runtime's big files with byte progress (the HTTP cache then serves Pyodide). */
async function prefetch(base: string, progress: Progress): Promise<void> {
  const responses = await Promise.all(FILES.map((f) => fetch(base + f)));
  const bad = responses.find((r) => !r.ok);
  if (bad) throw new Error(`cannot load the Python runtime: ${bad.url} answered ${bad.status}`);
  const total = responses.reduce((s, r) => s + Number(r.headers.get("content-length") ?? 0), 0);
  let loaded = 0;
  await Promise.all(
    responses.map(async (r) => {
      const reader = r.body?.getReader();
      if (!reader) return;
      for (;;) {
        const { done, value } = await reader.read();
        if (done) break;
        loaded += value.byteLength;
        progress({ stage: "downloading Python", loaded, total: Math.max(total, loaded) });
      }
    }),
  );
}

type Vec = number[] | null;

export class PyAgent {
  readonly async = true;
  /** Python is blocked in readSensors(), waiting for these Measures. */
  private waiting: ((m: Vec) => void) | null = null;
  /** The worker waits for Python's answer to the Measures it handed over. */
  private answer: { resolve(a: UserActions): void; reject(e: Error): void } | null = null;
  /** Set once the program has ended (returned, quit() or raised). */
  private ended: UserCodeError | null = null;
  private firstCall: (() => void) | null = null;
  /**
   * Set by the run while it steps: takes the program's answer synchronously (applies it, runs
   * the cycle) and returns the next Measures, so readSensors() returns without suspending;
   * null when the program must wait for them (the answer then goes through `step`'s promise).
   */
  fast: ((a: UserActions) => Vec) | null = null;

  private constructor() {}

  /** Starts `code` as `__main__` and waits for its first readSensors(); throws located errors. */
  static async compile(py: PyodideInterface, code: string, draw: unknown): Promise<PyAgent> {
    const agent = new PyAgent();
    py.runPython("import sys\nfor _m in ('croblink', '_ratolab_bridge'):\n    sys.modules.pop(_m, None)");
    py.registerJsModule("_ratolab_bridge", {
      cycle: (l?: number, r?: number, v?: boolean, ret?: boolean, end?: boolean) => agent.cycle({ left: l, right: r, visiting: v, returning: ret, end }),
      draw,
    });
    const globals: PyProxy = py.toPy({ __name__: "__main__", __file__: PY_FILE });
    const started = new Promise<void>((resolve) => (agent.firstCall = resolve));
    const program = py.runPythonAsync(code, { globals, filename: PY_FILE }).then(
      () => agent.end(new UserCodeError(PY_FILE, null, null, "the program ended (it returned from its readSensors() loop); the robot stops")),
      (e: unknown) => agent.end(pythonError(e)),
    );
    await Promise.race([started, program]);
    if (agent.ended) throw agent.ended;
    return agent;
  }

  init(_info: UserInfo): void {}

  /** Hands Python the Measures its readSensors() waits for; resolves with its next commands. */
  step(_m: UserMeasures, raw?: Float64Array): Promise<UserActions> {
    if (this.ended) return Promise.reject(this.ended);
    const wake = this.waiting;
    if (!wake) return Promise.reject(new UserCodeError(PY_FILE, null, null, "the program is not waiting in readSensors()"));
    return new Promise((resolve, reject) => {
      this.answer = { resolve, reject };
      this.waiting = null;
      wake(raw ? Array.from(raw) : null);
    });
  }

  /** Ends the program at its readSensors() (it raises a BaseException that unwinds it). */
  dispose(): void {
    const wake = this.waiting;
    this.waiting = null;
    this.ended ??= new UserCodeError(PY_FILE, null, null, "stopped");
    wake?.(null);
  }

  /**
   * Python's readSensors(): the commands of the cycle that ends; the next Measures at once
   * (the fast path) or a promise of them (readSensors() suspends in run_sync).
   */
  private cycle(a: UserActions): Vec | Promise<Vec> {
    const next = this.answer && !this.ended ? (this.fast?.(a) ?? null) : null;
    if (next) return next;
    const answer = this.answer;
    this.answer = null;
    answer?.resolve(a);
    this.firstCall?.();
    this.firstCall = null;
    return new Promise((resolve) => (this.waiting = resolve));
  }

  private end(e: UserCodeError | null): void {
    if (this.ended) return; // disposed: its _RatoStop unwound the program
    this.ended = e;
    const answer = this.answer;
    this.answer = null;
    if (e) answer?.reject(e);
  }
}

/** A located error from a PythonError (its last frame in mainRob.py and its last line). */
function pythonError(e: unknown): UserCodeError {
  const text = e instanceof Error ? e.message : String(e);
  if (/_RatoStop/.test(text)) return new UserCodeError(PY_FILE, null, null, "stopped");
  if (/SystemExit/.test(text)) return new UserCodeError(PY_FILE, null, null, "the program exited (quit() / sys.exit()); the robot stops");
  const lines = text.trim().split("\n");
  const last = lines[lines.length - 1] ?? text;
  let line: number | null = null;
  const re = new RegExp(`File "${PY_FILE}", line (\\d+)`, "g");
  for (const m of text.matchAll(re)) line = Number(m[1]);
  if (line === null) {
    const syn = /line (\d+)/.exec(last);
    if (syn) line = Number(syn[1]);
  }
  return new UserCodeError(PY_FILE, line, null, last);
}
