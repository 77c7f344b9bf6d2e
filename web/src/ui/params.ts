// URL parameters: ?maze=NAME&seed=N&speed=X&agent=P&noise=0|1|2&backend=auto|webgpu|webgl&autoplay=1
import type { BackendPref } from "../sim/client";
import { parseSpeed, type Speed } from "../sim/scheduler";

export interface UrlParams {
  maze: string | null;
  seed: number | null;
  speed: Speed | null;
  agent: string | null;
  noise: number | null;
  backend: BackendPref;
  autoplay: boolean;
}

/** The maze name of a run opened from a share link's fragment (`#run=…`). */
export const SHARED_RUN = "run:shared-link";

export function readParams(search: string = location.search): UrlParams {
  const q = new URLSearchParams(search);
  const seed = q.get("seed");
  const noise = q.get("noise");
  const backend = q.get("backend");
  const n = seed === null ? NaN : Number(seed);
  const k = noise === null ? NaN : Number(noise);
  return {
    maze: q.get("maze"),
    seed: Number.isInteger(n) && n >= 0 ? n : null,
    speed: parseSpeed(q.get("speed")),
    agent: q.get("agent"),
    noise: [0, 1, 2].includes(k) ? k : null,
    backend: backend === "webgpu" || backend === "webgl" ? backend : "auto",
    autoplay: q.get("autoplay") === "1",
  };
}

/** Writes the shareable part of the current run into the address bar (no reload). */
export function writeParams(p: { maze: string; seed: number; speed: Speed; agent: string; noise: number }): void {
  const q = new URLSearchParams(location.search);
  q.set("maze", p.maze);
  q.set("seed", String(p.seed));
  q.set("speed", String(p.speed));
  q.set("agent", p.agent);
  q.set("noise", String(p.noise));
  q.delete("autoplay");
  // A shared maze (issue 5) or run (issue 14) lives in the fragment: keep it while it is loaded.
  const sharedRun = p.maze === SHARED_RUN && location.hash.startsWith("#run=");
  const hash = p.maze === "shared" || sharedRun ? location.hash : "";
  history.replaceState(null, "", `${location.pathname}?${q.toString()}${hash}`);
}
