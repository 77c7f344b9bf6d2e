// The course challenges: the presets of mazes/manifests/course.json (name `YEAR Cn`, files in
// mazes/course/, scoring mode, rules summary), embedded at build time like the catalogue.
import type { MazeSource } from "./client";

const manifests = import.meta.glob("../../../mazes/manifests/course.json", {
  query: "?raw",
  import: "default",
  eager: true,
}) as Record<string, string>;

const files = import.meta.glob("../../../mazes/course/**/*.xml", {
  query: "?raw",
  import: "default",
  eager: true,
}) as Record<string, string>;

/** One manifest item (paths relative to mazes/manifests/). */
interface Item {
  name: string;
  lab: string;
  grid?: string;
  params?: string;
  scoring?: number;
  summary?: string;
}

const SCORING_NAMES = ["competitive (mode 0)", "C1 control (mode 1)", "C2 mapping (mode 2)", "C3/C4 planning (mode 3)"];

/** The scoring modes the simulator implements, as picker labels (index = mode). */
export function scoringNames(): readonly string[] {
  return SCORING_NAMES;
}

/** `../course/rmi-2425/C2-lab.xml` → the embedded file (name and text), or an error. */
function resolve(rel: string, item: string): { file: string; text: string } {
  const key = `../../../mazes/${rel.replace(/^\.\.\//, "")}`;
  const text = files[key];
  if (text === undefined) throw new Error(`mazes/manifests/course.json: ${item}: ${rel} is not in mazes/course/`);
  return { file: rel.replace(/^.*\//, ""), text };
}

function isItem(x: unknown): x is Item {
  if (typeof x !== "object" || x === null) return false;
  const o = x as Record<string, unknown>;
  const opt = (k: string, t: string) => o[k] === undefined || typeof o[k] === t;
  return typeof o.name === "string" && typeof o.lab === "string" && opt("grid", "string") && opt("params", "string") && opt("scoring", "number") && opt("summary", "string");
}

/** Parses the manifest text into maze sources (throws a message naming the bad item). */
export function parseCourse(text: string): MazeSource[] {
  const items: unknown = JSON.parse(text);
  if (!Array.isArray(items)) throw new Error("mazes/manifests/course.json: not a list");
  return items.map((it, k) => {
    if (!isItem(it)) throw new Error(`mazes/manifests/course.json: item ${k + 1} is not {name, lab, grid?, params?, scoring?, summary?}`);
    const m: MazeSource = { name: it.name, lab: resolve(it.lab, it.name), course: true };
    if (it.grid) m.grid = resolve(it.grid, it.name);
    if (it.params) m.params = resolve(it.params, it.name);
    if (it.scoring !== undefined) m.scoring = it.scoring;
    if (it.summary !== undefined) m.summary = it.summary;
    return m;
  });
}

/** The course presets, in manifest order. */
export const course: MazeSource[] = Object.values(manifests).flatMap(parseCourse);
