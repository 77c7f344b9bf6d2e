// The built-in maze catalogue: every lab in the repository's mazes/ folder, embedded in the
// bundle at build time. Files are grouped by name (`foo-lab.xml`, `foo-grid.xml`,
// `foo-params.xml`, or `foo.xml` / `foo.txt` alone) and classified by their content.
import type { MazeSource } from "./client";
import { course } from "./course";
import { gallery } from "./gallery";

// The course challenges (`mazes/course/`) are left out: they are listed from their manifest;
// so is the contest gallery (`mazes/gallery/`, sim/gallery.ts).
const files = import.meta.glob(
  ["../../../mazes/**/*.xml", "../../../mazes/**/*.txt", "!../../../mazes/course/**", "!../../../mazes/gallery/**"],
  {
    query: "?raw",
    import: "default",
    eager: true,
  },
) as Record<string, string>;

export type FileKind = "lab" | "grid" | "params" | "micromouse" | "unknown";

/** What a maze file is, from its content (root element, or micromouse ASCII art). */
export function classify(text: string): FileKind {
  const body = text.replace(/<\?xml[^>]*\?>/, "").replace(/<!--[\s\S]*?-->/g, "").trimStart();
  if (/^<Lab[\s>]/i.test(body)) return "lab";
  if (/^<Grid[\s>]/i.test(body)) return "grid";
  if (/^<Parameters[\s>]/i.test(body)) return "params";
  if (body.startsWith("<")) return "unknown";
  if (/^[+o.][-+o. ]*$/m.test(text) || /^\s*\d+\s+\d+\s+\d+/m.test(text)) return "micromouse";
  return "unknown";
}

/** Strips the folder, extension and a `-lab` / `_grid` / … suffix. */
export function stem(path: string): string {
  const rel = path.replace(/^.*?mazes\//, "");
  return rel.replace(/\.(xml|txt)$/i, "").replace(/[-_.]?(lab|grid|params|parameters|config)$/i, "");
}

/** Builds maze sources from named texts (the catalogue, or files opened from disk). */
export function group(entries: { file: string; text: string }[]): MazeSource[] {
  const byStem = new Map<string, MazeSource>();
  const grids = new Map<string, { file: string; text: string }>();
  const params = new Map<string, { file: string; text: string }>();
  for (const e of entries) {
    const kind = classify(e.text);
    const s = stem(e.file);
    const file = e.file.replace(/^.*\//, "");
    if (kind === "grid") grids.set(s, { file, text: e.text });
    else if (kind === "params") params.set(s, { file, text: e.text });
    else if (kind === "micromouse" || /\.txt$/i.test(file)) {
      // Self-contained (own start and goal): listed under its file name, e.g. `default.txt`.
      const name = `${s}.txt`;
      byStem.set(name, { name, lab: { file, text: e.text } });
    } else byStem.set(s, { name: s, lab: { file, text: e.text } });
  }
  for (const [s, m] of byStem) {
    m.grid = grids.get(s);
    m.params = params.get(s);
  }
  return [...byStem.values()];
}

/** Every built-in maze, `default` first, then by name. */
export const catalogue: MazeSource[] = group(
  Object.entries(files).map(([file, text]) => ({ file, text })),
).sort((a, b) => (a.name === "default" ? -1 : b.name === "default" ? 1 : a.name.localeCompare(b.name)));

/** A built-in maze or course preset by name. */
export function findMaze(name: string): MazeSource | undefined {
  return (
    catalogue.find((m) => m.name === name) ??
    course.find((m) => m.name === name) ??
    gallery.find((g) => g.source.name === name)?.source
  );
}
