// Summarises the throughput results of tests/perf.spec.ts (test-results/perf/*.json, one per
// project × maze × repeat): the median over repeats of cycles/s and fps (frames the app drew;
// and frames the browser's compositor displayed), cold and sustained, and of the first drawn
// frame, against issue 13's targets (>= 20 000 cycles/s while drawing >= 30 fps; first frame
// <= 500 ms).
import { readdirSync, readFileSync } from "node:fs";

const dir = "test-results/perf";
const CPS = 20000;
const FIRST_MS = 500;
const FPS = 30;
let files;
try {
  files = readdirSync(dir).filter((f) => f.endsWith(".json"));
} catch {
  files = [];
}
if (files.length === 0) {
  console.error(`perf-report: no results in ${dir} (run: npx playwright test tests/perf.spec.ts)`);
  process.exit(1);
}
const groups = new Map();
for (const f of files) {
  const r = JSON.parse(readFileSync(`${dir}/${f}`, "utf8"));
  const key = `${r.project} (${r.build ?? "?"} build) ${r.maze}`;
  if (!groups.has(key)) groups.set(key, []);
  groups.get(key).push(r);
}
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2;
};
/** The median boot marks (ms since navigation), when the results have them. */
const bootLine = (rs) => {
  const names = Object.keys(rs.find((r) => r.boot)?.boot ?? {});
  if (names.length === 0) return "";
  const at = (n) => median(rs.map((r) => r.boot?.[n]).filter((v) => typeof v === "number"));
  return ` (boot: ${names.map((n) => `${n} ${Math.round(at(n))}`).join(", ")})`;
};
const fmt = (cps, fps) => `${Math.round(cps)} cycles/s @ ${fps.toFixed(1)} fps${cps >= CPS && fps >= FPS ? " (meets)" : ""}`;
console.log(`perf-report: medians over repeats; targets >= ${CPS} cycles/s at >= ${FPS} fps, first frame <= ${FIRST_MS} ms`);
for (const [key, rs] of [...groups].sort()) {
  const cold = fmt(median(rs.map((r) => r.cold.cps)), median(rs.map((r) => r.cold.fps)));
  const sus = fmt(median(rs.map((r) => r.sustained.cps)), median(rs.map((r) => r.sustained.fps)));
  const range = (xs) => `${Math.min(...xs).toFixed(1)}–${Math.max(...xs).toFixed(1)}`;
  const perFrame = (k) => median(rs.map((r) => (r.sustained.frames > 0 ? (r.sustained[k] ?? 0) / r.sustained.frames : 0))).toFixed(1);
  const shown = (part) => median(rs.map((r) => r[part].displayedFps ?? 0)).toFixed(1);
  console.log(
    `${key} (${rs.length} repeats): sustained ${sus} [drawn fps ${range(rs.map((r) => r.sustained.fps))}; ` +
      `displayed ${shown("sustained")} fps]; cold ${cold} [displayed ${shown("cold")} fps]; ` +
      `first frame ${Math.round(median(rs.map((r) => r.firstFrameMs)))} ms${bootLine(rs)}; per drawn frame (sustained) ` +
      `worker sim ${perFrame("simMs")} ms, snapshots ${perFrame("snapMs")} ms, draw ${perFrame("drawMs")} ms, panels ${perFrame("panelMs")} ms`,
  );
}
