// Share links: the maze's exact share code (rato_sim::edit::share, base64url) in the URL
// fragment, `#maze=<code>`, so it never reaches a server log.
import { EditorModel } from "../editor/model";
import type { MazeSource } from "../sim/client";
import { findOpened } from "./opened";
import { find, list, save } from "./store";

const PREFIX = "#maze=";

/** The link that opens `code`. */
export function shareUrl(code: string, loc: Location = location): string {
  return `${loc.origin}${loc.pathname}${PREFIX}${code}`;
}

/** The share code in the current URL fragment, if any. */
export function sharedCode(hash: string = location.hash): string | null {
  return hash.startsWith(PREFIX) && hash.length > PREFIX.length ? decodeURIComponent(hash.slice(PREFIX.length)) : null;
}

/** A maze source from a share code (throws an Error with the located reason). */
export function sourceFromCode(code: string, name: string): MazeSource {
  const m = EditorModel.fromShare(code);
  try {
    const f = m.files();
    return { name, lab: f.lab, grid: f.grid, params: f.params };
  } finally {
    m.free();
  }
}

/** Whether a `?maze=` name is resolved here rather than among the built-ins. */
export function isDeferred(name: string | null): boolean {
  return name === "shared" || !!name?.startsWith("my:") || !!name?.startsWith("file:");
}

/**
 * A shared maze joins the library (once: a maze whose code is already saved is not saved
 * again), under `shared N`. Returns its library name, or null when storage refused.
 */
export function keepShared(code: string): string | null {
  const entries = list();
  const same = entries.find((e) => e.code === code);
  if (same) return same.name;
  let n = 1;
  while (entries.some((e) => e.name === `shared ${n}`)) n += 1;
  return save(`shared ${n}`, code).ok ? `shared ${n}` : null;
}

/**
 * The maze the page should start on, besides the built-ins: the shared maze in the fragment,
 * a library maze named `my:NAME` or an opened file `file:NAME` (kept in this browser) in
 * `?maze=`. `error` is set when one was asked for but could not be opened.
 */
export function startSource(mazeParam: string | null): { source: MazeSource | null; error: string | null } {
  const code = sharedCode();
  try {
    if (code) return { source: sourceFromCode(code, "shared"), error: null };
  } catch (e) {
    return { source: null, error: `the shared link's maze cannot be opened: ${e instanceof Error ? e.message : String(e)}` };
  }
  if (mazeParam?.startsWith("my:")) {
    const entry = find(mazeParam.slice(3));
    if (!entry) return { source: null, error: `'${mazeParam.slice(3)}' is not in this browser's maze library` };
    try {
      return { source: sourceFromCode(entry.code, mazeParam), error: null };
    } catch (e) {
      return { source: null, error: `library maze '${entry.name}' cannot be opened: ${e instanceof Error ? e.message : String(e)}` };
    }
  }
  if (mazeParam?.startsWith("file:")) {
    const m = findOpened(mazeParam);
    if (!m) return { source: null, error: `'${mazeParam.slice(5)}' was opened in another browser or is no longer kept here: open the file again` };
    return { source: m, error: null };
  }
  if (mazeParam === "shared") return { source: null, error: "this link's shared maze is missing from its address (#maze=…)" };
  return { source: null, error: null };
}
