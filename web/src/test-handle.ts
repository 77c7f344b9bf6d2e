// What Playwright and the console can read of the app (`window.__rato`): never a way to change
// the run.
import type { Plot } from "./panels/plot";
import type { Stats } from "./panels/stats";
import * as client from "./sim/client";
import type { Snapshot } from "./sim/protocol";
import type { RemoteSim } from "./sim/remote";
import { markedEvents } from "./timeline/markers";
import type { Mode } from "./ui/controller";

/** A snapshot drawn while not running: its cycle, `performance.now()` once the view and panels
 * were drawn, and once that frame was committed to the compositor (null until then). */
export interface DrawTiming {
  cycle: number;
  drawnAt: number;
  committedAt: number | null;
}

export interface TestHandle {
  firstFrameMs(): number | null;
  mode(): Mode;
  cycle(): number;
  /** The last snapshot drawn while not running (a jump, a step): when it was drawn and committed. */
  lastDraw(): DrawTiming | null;
  digest(): string;
  labToCss(x: number, y: number): [number, number] | null;
  stats(): {
    cps: number;
    fps: number;
    peakCps: number;
    draws: number;
    run: { ms: number; cycles: number; frames: number; simMs: number; snapMs: number; drawMs: number; panelMs: number; cps: number; fps: number };
  };
  walls(): Float64Array;
  summary(): client.Summary;
  /** The cycles the live plot holds, oldest first. */
  plotCycles(): number[];
  palette(name: string): number[];
  /** The furthest cycle computed (the timeline's end). */
  horizon(): number;
  /** The timeline's keyframes (interval, count, bytes, copies, live heap bytes). */
  keyframes(): Snapshot["keyframes"];
  /** Events of the run so far (the timeline's markers come from these). */
  eventCount(): number;
  /** Cycles of the events that have a timeline marker, in run order. */
  markedCycles(): number[];
  /** The worker's ms for the last jump (restore + re-simulation). */
  lastSeekMs(): number;
  /** The worker's ms for building the last snapshot. */
  lastSnapshotMs(): number;
  /** Epoch ms of the last exchange: request sent, received by the worker, snapshot posted, reply heard. */
  lastTiming(): { sent: number; received: number; posted: number; heard: number };
  /** Device px per lab unit in the last drawn frame (zoom included). */
  viewScale(): number;
  /** How many times the renderer built and uploaded the lab's static parts (walls, targets, starts). */
  staticBuilds(): number;
  /** The WASM build the page loaded (`webgpu` or `webgl`: one per graphics backend). */
  build(): string;
}

declare global {
  interface Window {
    __rato?: TestHandle;
  }
}

/** The parts of the app the handle reads. */
export interface Readable {
  stats: Stats;
  sim: RemoteSim;
  renderer: client.RendererHandle;
  plot: Plot;
  mode(): Mode;
  draws(): number;
  lastDraw(): DrawTiming | null;
  build: string;
}

export function testHandle(app: Readable): TestHandle {
  const { stats, sim, renderer, plot } = app;
  return {
    firstFrameMs: () => stats.firstFrameMs,
    mode: () => app.mode(),
    cycle: () => sim.latest.cycle,
    lastDraw: () => {
      const d = app.lastDraw();
      return d ? { ...d } : null;
    },
    digest: () => sim.latest.digest,
    labToCss: (x, y) => renderer.labToCss(x, y),
    stats: () => {
      const r = stats.run;
      const sec = r.ms / 1000;
      return {
        cps: stats.lastCps,
        fps: stats.lastFps,
        peakCps: stats.peakCps,
        draws: app.draws(),
        run: { ...r, cps: sec > 0 ? r.cycles / sec : 0, fps: sec > 0 ? r.frames / sec : 0 },
      };
    },
    walls: () => sim.info.walls.slice(),
    summary: () => sim.latest.summary,
    plotCycles: () => plot.cycles(),
    palette: (name) => client.paletteColor(name),
    horizon: () => sim.latest.horizon,
    keyframes: () => sim.latest.keyframes,
    eventCount: () => sim.events.length,
    markedCycles: () => markedEvents(sim.events).map((e) => e.cycle),
    lastSeekMs: () => sim.latest.seekMs,
    lastSnapshotMs: () => sim.latest.snapshotMs,
    lastTiming: () => ({
      sent: sim.sentAt,
      received: sim.latest.workerAt[0],
      posted: sim.latest.workerAt[1],
      heard: sim.heardAt,
    }),
    viewScale: () => renderer.viewScale()?.[1] ?? 0,
    staticBuilds: () => renderer.staticBuilds(),
    build: () => app.build,
  };
}
