// JavaScript user agents: an ES module exporting `step(measures) => actions` (and optionally
// `init(info)`), imported from a Blob URL inside the simulation worker. A syntax error is
// located before import (acorn); an exception thrown by `init` / `step` is located from its
// stack frame in the module.
import { parse } from "acorn";
import { checkActions, UserCodeError, type UserActions, type UserInfo, type UserMeasures } from "./api";

export const JS_FILE = "agent.js";

interface AgentModule {
  step?: unknown;
  init?: unknown;
}

export class JsAgent {
  readonly async = false;
  private constructor(
    private readonly mod: AgentModule,
    private readonly url: string,
  ) {}

  /** Checks and imports `code`; throws a located UserCodeError. `draw` becomes a global. */
  static async compile(code: string, draw: unknown): Promise<JsAgent> {
    try {
      parse(code, { ecmaVersion: "latest", sourceType: "module", locations: true });
    } catch (e) {
      const err = e as SyntaxError & { loc?: { line: number; column: number } };
      const detail = err.message.replace(/\s*\(\d+:\d+\)$/, "");
      throw new UserCodeError(JS_FILE, err.loc?.line ?? null, err.loc ? err.loc.column + 1 : null, `syntax error: ${detail}`);
    }
    (globalThis as { draw?: unknown }).draw = draw;
    const url = URL.createObjectURL(new Blob([code], { type: "text/javascript" }));
    let mod: AgentModule;
    try {
      mod = (await import(/* @vite-ignore */ url)) as AgentModule;
    } catch (e) {
      URL.revokeObjectURL(url);
      throw locate(e, url, "while loading the module");
    }
    if (typeof mod.step !== "function") {
      URL.revokeObjectURL(url);
      throw new UserCodeError(JS_FILE, 1, 1, "the module must export a function step(measures) (export function step(m) { … })");
    }
    return new JsAgent(mod, url);
  }

  init(info: UserInfo): void {
    if (typeof this.mod.init !== "function") return;
    try {
      (this.mod.init as (i: UserInfo) => unknown)(info);
    } catch (e) {
      throw locate(e, this.url, "in init");
    }
  }

  step(m: UserMeasures): UserActions {
    let out: unknown;
    try {
      out = (this.mod.step as (m: UserMeasures) => unknown)(m);
    } catch (e) {
      throw locate(e, this.url, "in step");
    }
    if (out instanceof Promise) throw new UserCodeError(JS_FILE, null, null, "step must return its actions directly, not a Promise (no async step)");
    try {
      return checkActions(out);
    } catch (e) {
      throw new UserCodeError(JS_FILE, null, null, (e as Error).message);
    }
  }

  dispose(): void {
    URL.revokeObjectURL(this.url);
  }
}

/** A located error from an exception thrown by the module at `url` (its first frame there). */
function locate(e: unknown, url: string, where: string): UserCodeError {
  if (e instanceof UserCodeError) return e;
  const err = e instanceof Error ? e : new Error(String(e));
  const detail = `${err.name === "Error" ? "" : `${err.name}: `}${err.message} (${where})`;
  const stack = err.stack ?? "";
  const at = stack.indexOf(url);
  if (at >= 0) {
    const m = /^:(\d+):(\d+)/.exec(stack.slice(at + url.length));
    if (m) return new UserCodeError(JS_FILE, Number(m[1]), Number(m[2]), detail);
  }
  return new UserCodeError(JS_FILE, null, null, detail);
}
