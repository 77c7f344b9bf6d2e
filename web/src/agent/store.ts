// The user's agent code, kept in the browser (localStorage, next to the maze library) on every
// edit, per language, so nothing typed is lost on reload; exported as a file and shared in a
// link (#agent=… in the fragment, base64url of the JSON). A failed write says so and keeps
// the code in the editor.
import type { Language } from "../user/api";
import { starter } from "./templates";

const KEY = "ratolab.agent.v1";
const BACKUP = "ratolab.agent.v1.unreadable";
const PREFIX = "#agent=";

export interface AgentDoc {
  language: Language;
  code: Record<Language, string>;
}

export type Saved = { ok: true } | { ok: false; error: string };

function storage(): Storage | null {
  try {
    return window.localStorage;
  } catch {
    return null;
  }
}

function fresh(): AgentDoc {
  return { language: "javascript", code: { javascript: starter("javascript").code, python: starter("python").code } };
}

function valid(x: unknown): x is AgentDoc {
  const d = x as AgentDoc;
  return (
    typeof d === "object" && d !== null && (d.language === "javascript" || d.language === "python") &&
    typeof d.code === "object" && d.code !== null && typeof d.code.javascript === "string" && typeof d.code.python === "string"
  );
}

/** The stored agent (the templates when nothing is stored; unreadable data is set aside). */
export function load(): AgentDoc {
  const s = storage();
  const raw = s?.getItem(KEY);
  if (!s || raw == null) return fresh();
  try {
    const d: unknown = JSON.parse(raw);
    if (valid(d)) return d;
    throw new Error("not an agent");
  } catch {
    try {
      if (s.getItem(BACKUP) == null) s.setItem(BACKUP, raw);
    } catch {
      /* keep it where it is */
    }
    return fresh();
  }
}

export function save(doc: AgentDoc): Saved {
  const s = storage();
  if (!s) return { ok: false, error: "your agent's code is not saved: the browser's storage is disabled; export it to a file to keep it" };
  try {
    s.setItem(KEY, JSON.stringify(doc));
    return { ok: true };
  } catch (e) {
    const full = e instanceof DOMException && (e.name === "QuotaExceededError" || e.code === 22);
    const why = full ? "the browser's storage is full" : `the browser refused (${e instanceof Error ? e.message : String(e)})`;
    return { ok: false, error: `your agent's code is not saved: ${why}; it is still in the editor — export it to a file to keep it` };
  }
}

function toBase64Url(text: string): string {
  const bytes = new TextEncoder().encode(text);
  let bin = "";
  for (const b of bytes) bin += String.fromCharCode(b);
  return btoa(bin).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

function fromBase64Url(code: string): string {
  const b64 = code.replace(/-/g, "+").replace(/_/g, "/");
  const bin = atob(b64 + "=".repeat((4 - (b64.length % 4)) % 4));
  return new TextDecoder().decode(Uint8Array.from(bin, (c) => c.charCodeAt(0)));
}

/** A link to this page that opens `code` in the panel. */
export function shareUrl(language: Language, code: string, loc: Location = location): string {
  return `${loc.origin}${loc.pathname}${loc.search}${PREFIX}${toBase64Url(JSON.stringify({ language, code }))}`;
}

/** The agent a link carries (`#agent=…`), or an error for a damaged one; null without one. */
export function shared(hash: string = location.hash): { language: Language; code: string } | { error: string } | null {
  if (!hash.startsWith(PREFIX)) return null;
  try {
    const d = JSON.parse(fromBase64Url(hash.slice(PREFIX.length))) as { language?: unknown; code?: unknown };
    if ((d.language === "javascript" || d.language === "python") && typeof d.code === "string") return { language: d.language, code: d.code };
  } catch {
    /* below */
  }
  return { error: "the agent in this link is damaged (it could not be decoded); your own code is unchanged" };
}

/** The file name an agent is exported as. */
export function fileName(language: Language): string {
  return language === "python" ? "mainRob.py" : "agent.js";
}
