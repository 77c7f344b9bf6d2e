// The pathfinder's official course scores: every preset of mazes/manifests/course.json, seeds
// 1..N, run with `ratolab run --scoring M --course-out DIR`; prints each run's score (C1: the
// simulator's mode-1 score; C2/C3/C4: mapping_score.awk / planning_score.awk, 2021 rules) and
// collisions, and per preset the minimum and mean next to the maximum possible (C1: an upper
// bound, every cycle of SimTime at full speed 0.15 along the loop with no turn, 10 per cell; the
// reference map's own score; an optimal tour scores 1) and the issue's target (C1 no collision,
// C2 >= 95 % of the maximum, C3/C4 >= 0.95).
//
//   cargo build --release -p rato-cli && node scripts/course-scores.mjs [SEEDS=10] [NAME-FILTER]
import { execFileSync, spawnSync } from "node:child_process";
import { mkdtempSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";

const root = resolve(dirname(new URL(import.meta.url).pathname), "..");
const exe = process.env.RATOLAB ?? join(root, "target/release/ratolab");
const seeds = Number(process.argv[2] ?? 10);
const only = process.argv[3] ?? "";
const manifestDir = join(root, "mazes/manifests");
const presets = JSON.parse(readFileSync(join(manifestDir, "course.json"), "utf8"));

const number = (text, key) => {
  const m = new RegExp(`${key}\\s*(-?[0-9.e+]+)`).exec(text);
  return m ? Number(m[1]) : null;
};

for (const p of presets) {
  if (![1, 2, 3].includes(p.scoring) || !p.name.includes(only)) continue;
  const [lab, grid, params] = [p.lab, p.grid, p.params].map((f) => resolve(manifestDir, f));
  const key = p.scoring === 2 ? "mapping score:" : "Planning score:";
  const runs = [];
  let max = p.scoring === 2 ? null : 1;
  if (p.scoring === 1) {
    const simTime = Number(/SimTime="([0-9]+)"/.exec(readFileSync(params, "utf8"))?.[1] ?? 0);
    max = 10 * Math.floor((simTime * 0.15) / 2);
  }
  for (let seed = 1; seed <= seeds; seed++) {
    const dir = mkdtempSync(join(tmpdir(), "ratolab-course-"));
    const r = spawnSync(exe, ["run", "--lab", lab, "--grid", grid, "--params", params, "--scoring", String(p.scoring), "--seed", String(seed), "--course-out", dir, "--json"], { encoding: "utf8" });
    if (r.status !== 0) throw new Error(`${p.name} seed ${seed}: ${r.stderr}`);
    const stats = JSON.parse(r.stdout);
    runs.push({ score: p.scoring === 1 ? stats.score : number(r.stderr, key), collisions: stats.collisions });
    if (max === null) {
      const out = execFileSync(exe, ["score", "mapping", "--lab", lab, "--grid", grid, join(dir, "mapping.out")], { encoding: "utf8" });
      max = number(out, key);
    }
  }
  const scores = runs.map((r) => r.score ?? 0);
  const min = Math.min(...scores);
  const mean = scores.reduce((a, b) => a + b, 0) / scores.length;
  const target = p.scoring === 1 ? 0 : p.scoring === 2 ? 0.95 * max : 0.95;
  const met = p.scoring === 1 ? runs.every((r) => r.collisions === 0) && min > 0 : min >= target;
  const mark = met ? "meets" : "BELOW";
  console.log(
    `${p.name.padEnd(20)} max ${String(max).padStart(5)}  min ${String(min).padStart(6)}  mean ${mean.toFixed(3).padStart(9)}  target ${p.scoring === 1 ? "no collision" : target.toFixed(2).padStart(7)} ${mark}  ` +
      `[${runs.map((r) => `${r.score}${r.collisions ? `/${r.collisions}c` : ""}`).join(" ")}]`,
  );
}
