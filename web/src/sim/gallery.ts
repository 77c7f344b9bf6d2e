// The contest gallery: a curated dozen real micromouse competition mazes (16 × 16, in the
// `o---o` text format), embedded from `mazes/gallery/`, each with its name and origin. They
// load as micromouse files (cells of 2 units, SimTime 12 000) under `gallery:NAME`.
import type { MazeSource } from "./client";

const files = import.meta.glob("../../../mazes/gallery/*.txt", { query: "?raw", import: "default", eager: true }) as Record<
  string,
  string
>;

/** Title and origin of each gallery maze, by file stem. */
const ORIGIN: Record<string, [string, string]> = {
  "alljapan-005-1984": ["All Japan 1984", "5th All Japan Micromouse Contest, 1984"],
  "alljapan-032-2011-exp-fin": ["All Japan 2011 expert final", "32nd All Japan Micromouse Contest, 2011, expert final"],
  "japan2015-ef": ["Japan 2015 expert final", "All Japan Micromouse Contest, 2015, expert final"],
  apec1998: ["APEC 1998", "APEC Micromouse Contest, 1998"],
  apec2023: ["APEC 2023", "APEC Micromouse Contest, 2023"],
  us91: ["US 1991", "US micromouse contest, 1991"],
  uk2017f: ["UK 2017 final", "UK Micromouse contest, 2017, final"],
  taiwan2011f: ["Taiwan 2011 final", "Taiwan Micromouse contest, 2011, final"],
  "portugal-2017-qualifier": ["Portugal 2017 qualifier", "Portuguese micromouse contest, 2017, qualifier"],
  oshwdem2019: ["OSHWDEM 2019", "OSHWDEM micromouse contest, 2019"],
  "br2025-robochallenge-day1": ["RoboChallenge 2025 day 1", "RoboChallenge micromouse (br), 2025, day 1"],
  AAMC22Maze: ["AAMC 2022", "All American Micromouse Contest (AAMC), 2022"],
};

export interface GalleryMaze {
  source: MazeSource;
  title: string;
  origin: string;
}

export const gallery: GalleryMaze[] = Object.entries(files)
  .map(([path, text]) => {
    const file = path.replace(/^.*\//, "");
    const stem = file.replace(/\.txt$/, "");
    const [title, origin] = ORIGIN[stem] ?? [stem, "public micromouse maze archive"];
    return { source: { name: `gallery:${stem}`, lab: { file, text } }, title, origin };
  })
  .sort((a, b) => a.title.localeCompare(b.title));
