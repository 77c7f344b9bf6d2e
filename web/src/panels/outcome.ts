// What happened in a run, in words: success (with the return ratio), a target the agent
// correctly found unreachable, a time-out while exploring or returning (and whether the robot
// was stuck), or an agent that gave up; plus what the score means and what each state does.
import type { RobotSummary, Summary } from "../sim/client";

export type OutcomeKind = "" | "success" | "unreachable" | "timeout" | "stuck" | "failed";

export interface Outcome {
  kind: OutcomeKind;
  /** The one-line text ("" while the run goes on). */
  text: string;
}

/** A robot that moved less than this (units) over the last STUCK_CYCLES cycles was stuck. */
export const STUCK_UNITS = 0.5;
export const STUCK_CYCLES = 400;

/** The robot's true positions seen by the panels, to tell a stuck robot from a slow one. */
export class Progress {
  private seen: { cycle: number; x: number; y: number }[] = [];

  clear(): void {
    this.seen = [];
  }

  note(cycle: number, r: RobotSummary): void {
    const last = this.seen[this.seen.length - 1];
    if (last && last.cycle >= cycle) {
      if (last.cycle > cycle) this.seen = []; // a new run
      else return;
    }
    this.seen.push({ cycle, x: r.true_pose.x, y: r.true_pose.y });
    if (this.seen.length > 4096) this.seen.splice(0, 2048);
  }

  /** Whether every position seen over the last `STUCK_CYCLES` cycles (and one at or before
   * their start) lies within `STUCK_UNITS` of the last one; false when too little was seen. */
  stuck(): boolean {
    const end = this.seen[this.seen.length - 1];
    if (!end) return false;
    let covered = false;
    for (let i = this.seen.length - 1; i >= 0; i--) {
      const p = this.seen[i]!;
      if (Math.hypot(p.x - end.x, p.y - end.y) > STUCK_UNITS) return false;
      if (end.cycle - p.cycle >= STUCK_CYCLES) {
        covered = true;
        break;
      }
    }
    return covered;
  }
}

/** The outcome of robot 1's run in `s` ("" kind while it goes on). */
export function outcome(s: Summary, stuck: boolean): Outcome {
  const r = s.robots[0];
  if (!r) return { kind: "", text: "" };
  if (r.success) {
    const ratio = r.return_ratio == null ? "" : `; the return took ${r.return_ratio.toFixed(2)}× the fastest possible`;
    return { kind: "success", text: `✔ success: target visited and home reached at cycle ${s.cycle}${ratio}` };
  }
  if (r.state === "TARGET_UNREACHABLE") {
    return {
      kind: "unreachable",
      text: `⊘ target unreachable, detected correctly: nothing reachable was left to explore (cycle ${s.cycle})`,
    };
  }
  if (r.finished) {
    const what = r.visited ? "visited the target but did not return home" : "never found the target";
    return { kind: "failed", text: `✘ the agent ended its run (${r.state || r.sim_state}): it ${what}` };
  }
  if (!s.over) return { kind: "", text: "" };
  const phase = r.visited ? "while returning home" : "while exploring (target not found)";
  const limit = s.sim_time > 0 ? `SimTime ${s.sim_time}` : `the ${s.cycle}-cycle limit`;
  if (stuck) {
    return {
      kind: "stuck",
      text: `✘ stuck ${phase}: the robot moved less than ${STUCK_UNITS} units in its last ${STUCK_CYCLES} cycles before ${limit}`,
    };
  }
  return { kind: "timeout", text: `✘ time-out ${phase}: ${limit} reached` };
}

/** The simulator state as shown: a run stopped by its time limit is "ended", not "Running". */
export function simStateText(s: Summary, r: RobotSummary): string {
  if (s.over && !r.finished) return `${r.sim_state} → ended by time limit`;
  return r.sim_state;
}

/** One line on the scoring mode (the panel's hint; the full rule is its tooltip). */
export function scoreMode(mode: number): string {
  if (mode === 1) return "Score: RMI C1 control laps, higher is better (hover for the rule).";
  return "Score: CiberRato 2016 competitive penalty, lower is better (hover for the rule).";
}

/** What the score means for the lab's scoring mode (spec §9). */
export function scoreExplanation(mode: number): string {
  if (mode === 1) return "RMI C1 control score: higher is better (laps of the track minus penalties).";
  const tail = mode === 0 ? "" : ` (mode ${mode} is scored as mode 0 here)`;
  return (
    "Competitive score (CiberRato 2016): a penalty, lower is better. 200 at start, −100 on visiting the target, " +
    "−100 when the return starts, then 100 × the remaining distance home / the start distance, +2 per collision, " +
    `+5 per cycle of a wrong Visiting LED, +15 if not finished${tail}.`
  );
}

/** What each of the agent's states means (tooltips of the state list). */
export const STATE_HELP: Record<string, string> = {
  STOPPED: "Waiting for the start button; maps what it sees.",
  EXPLORING_OBJECTIVE: "Exploring: flood fill to the nearest unknown cell until the target's ground sensor fires.",
  EXPLORING_FINAL_PATH:
    "Target found: exploring until the return path over known cells is provably the best one (no shorter path through unknown cells).",
  RETURN_TO_OBJECTIVE: "Driving back to the target over known cells.",
  PREPARE_TO_RETURN: "On the target: rotating in place toward the first return waypoint.",
  RETURN_TO_START: "Returning LED on: following the return path home.",
  FINISHED: "Home reached: End LED on, motors off.",
  TARGET_UNREACHABLE: "Nothing reachable is left unexplored and no target was found: the target cannot be reached; End LED on.",
};
