// Mazes opened from disk, kept in the browser (localStorage) with their files' texts, so that
// `?maze=file:NAME` reloads to the same maze and they stay in the maze picker. Bounded: the
// newest MAX_OPENED, at most MAX_CHARS characters in all; a failed write keeps the maze running
// and says why.
import type { MazeSource } from "../sim/client";

const KEY = "ratolab.opened.v1";
export const MAX_OPENED = 8;
export const MAX_CHARS = 2_000_000;

function storage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

type File = { file: string; text: string };
const isFile = (f: unknown): f is File =>
  typeof f === "object" && f !== null && typeof (f as File).file === "string" && typeof (f as File).text === "string";

function valid(x: unknown): x is MazeSource {
  const m = x as MazeSource;
  return (
    typeof m === "object" && m !== null && typeof m.name === "string" && isFile(m.lab) &&
    (m.grid == null || isFile(m.grid)) && (m.params == null || isFile(m.params))
  );
}

/** The opened mazes, newest first (unreadable data reads as none). */
export function listOpened(): MazeSource[] {
  try {
    const raw = storage()?.getItem(KEY);
    if (!raw) return [];
    const parsed: unknown = JSON.parse(raw);
    return Array.isArray(parsed) ? parsed.filter(valid) : [];
  } catch {
    return [];
  }
}

export function findOpened(name: string): MazeSource | undefined {
  return listOpened().find((m) => m.name === name);
}

const size = (m: MazeSource) => m.lab.text.length + (m.grid?.text.length ?? 0) + (m.params?.text.length ?? 0);

/** Keeps `m` (newest first); null when kept, else why not (the maze still runs). */
export function keepOpened(m: MazeSource): string | null {
  const s = storage();
  if (!s) return `'${m.name}' is not kept for reloads: browser storage is not available`;
  if (size(m) > MAX_CHARS) return `'${m.name}' is too large to keep for reloads (${size(m)} characters)`;
  const kept = [m];
  let total = size(m);
  for (const o of listOpened()) {
    if (o.name === m.name || kept.length >= MAX_OPENED || total + size(o) > MAX_CHARS) continue;
    kept.push(o);
    total += size(o);
  }
  try {
    s.setItem(KEY, JSON.stringify(kept));
    return null;
  } catch (e) {
    return `'${m.name}' is not kept for reloads: ${e instanceof Error ? e.message : String(e)}`;
  }
}
