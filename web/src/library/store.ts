// The maze library: custom mazes saved in the browser (localStorage) under names, as exact
// share codes (rato_sim::edit::share), plus the editor's autosaved draft. Storage never loses a
// maze: a failed write (full or disabled storage) leaves the maze in memory and returns a clear
// message; unreadable stored data is set aside under a backup key, never overwritten.

const KEY = "ratolab.library.v1";
const BACKUP = "ratolab.library.v1.unreadable";
const DRAFT = "ratolab.editor.draft.v1";

export interface Entry {
  name: string;
  /** The maze's share code. */
  code: string;
  /** When it was saved (ISO 8601, the browser's clock; display only). */
  saved: string;
}

export type Result = { ok: true } | { ok: false; error: string };

function storage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

function failure(e: unknown, what: string): Result {
  const full = e instanceof DOMException && (e.name === "QuotaExceededError" || e.code === 22);
  const why = full ? "the browser's storage is full" : `the browser refused (${e instanceof Error ? e.message : String(e)})`;
  return { ok: false, error: `${what} was not saved: ${why}. It is still open in the editor — export it to a file to keep it.` };
}

function valid(e: unknown): e is Entry {
  const x = e as Entry;
  return typeof x === "object" && x !== null && typeof x.name === "string" && typeof x.code === "string" && typeof x.saved === "string";
}

/** Every saved maze, by name. Unreadable stored data is moved to a backup key first. */
export function list(): Entry[] {
  const s = storage();
  const raw = s?.getItem(KEY);
  if (!s || raw == null) return [];
  try {
    const parsed: unknown = JSON.parse(raw);
    if (!Array.isArray(parsed)) throw new Error("not a list");
    return parsed.filter(valid).sort((a, b) => a.name.localeCompare(b.name));
  } catch {
    try {
      if (s.getItem(BACKUP) == null) s.setItem(BACKUP, raw);
      s.removeItem(KEY);
    } catch {
      /* keep the unreadable data where it is */
    }
    return [];
  }
}

export function find(name: string): Entry | undefined {
  return list().find((e) => e.name === name);
}

/** Saves (or replaces) a maze under `name`. */
export function save(name: string, code: string, now: Date = new Date()): Result {
  const s = storage();
  const clean = name.trim();
  if (clean === "") return { ok: false, error: "Give the maze a name before saving it." };
  if (!s) return { ok: false, error: `"${clean}" was not saved: browser storage is not available. It is still open in the editor — export it to a file to keep it.` };
  const entries = list().filter((e) => e.name !== clean);
  entries.push({ name: clean, code, saved: now.toISOString() });
  try {
    s.setItem(KEY, JSON.stringify(entries));
    return { ok: true };
  } catch (e) {
    return failure(e, `"${clean}"`);
  }
}

export function remove(name: string): Result {
  const s = storage();
  if (!s) return { ok: false, error: "browser storage is not available" };
  try {
    s.setItem(KEY, JSON.stringify(list().filter((e) => e.name !== name)));
    return { ok: true };
  } catch (e) {
    return failure(e, "The library change");
  }
}

/** The editor's unsaved work, kept across reloads. */
export function saveDraft(code: string): Result {
  try {
    storage()?.setItem(DRAFT, code);
    return { ok: true };
  } catch (e) {
    return failure(e, "The draft");
  }
}

export function draft(): string | null {
  return storage()?.getItem(DRAFT) ?? null;
}

export function clearDraft(): void {
  try {
    storage()?.removeItem(DRAFT);
  } catch {
    /* nothing to lose */
  }
}
