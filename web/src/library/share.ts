// Share links: the maze's exact share code (rato_sim::edit::share, base64url) in the URL
// fragment, `#maze=<code>`, so it never reaches a server log.
import { EditorModel } from "../editor/model";
import type { MazeSource } from "../sim/client";
import { find } from "./store";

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
    return { name, lab: f.lab, grid: f.grid };
  } finally {
    m.free();
  }
}

/**
 * The maze the page should start on, besides the built-ins: the shared maze in the fragment,
 * or a library maze named `my:NAME` in `?maze=`. `error` is set when one was asked for but
 * could not be opened.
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
  return { source: null, error: null };
}
