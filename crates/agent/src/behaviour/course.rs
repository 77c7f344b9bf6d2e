//! The course challenges' states (see [`crate::course`]):
//!
//! - exploring: EXPLORING_OBJECTIVE as it is (flood fill to the nearest unknown cell, probes,
//!   guards), but the ground sensor only notes where each target is instead of ending the
//!   search, and without ground coverage; it ends when nothing reachable is left unknown
//!   (where the 2016 agent would end in TARGET_UNREACHABLE);
//! - then C2 hands in its map and stops (FINISHED, EndLed on); C3/C4 computes the shortest
//!   closed tour through the targets on its map, drives home over known cells and then the
//!   tour through the cell centres, and stops at the start;
//! - C1 drives laps of the control loop from the start ([`crate::course::laps`]), with no
//!   exploration first, until the simulator's time is up (never the EndLed: it would throw
//!   the laps' credit away).

use rato_types::Point;

use super::{exploring, Cmd, Ctx, Mode, STOP};
use crate::course::{self, laps::Aim, tour::cell_path, Challenge, CourseRun};

/// Cycles allowed per maze cell of a leg to a cell not driven over yet, plus a slack.
const LEG_CYCLES_PER_CELL: u32 = 30;
/// See [`LEG_CYCLES_PER_CELL`].
const LEG_SLACK: u32 = 60;

/// The first state of a course run.
pub(crate) fn first_mode(challenge: Challenge, c: &crate::config::AgentConfig) -> Mode {
    let run = Box::new(CourseRun::new(challenge, c));
    match challenge {
        Challenge::Control => Mode::CourseTour(run),
        Challenge::Mapping | Challenge::Planning => Mode::CourseExploring(run),
    }
}

/// Exploring every reachable cell (EXPLORING_OBJECTIVE's machinery).
pub(super) fn exploring(cx: &mut Ctx, mut run: Box<CourseRun>) -> (Mode, Cmd) {
    let square = cx.c.mapping.square_size;
    run.passed(cx.robot(), square);
    let mut visiting = false;
    if cx.p.ground >= 0 {
        visiting = !run.votes.keys().any(|&(k, _, _)| k == cx.p.ground);
        run.saw_target(cx.p.ground, cx.robot(), square);
    }
    let mut p = cx.p.clone();
    p.ground = -1;
    p.ground_streak = 0;
    let search = std::mem::take(&mut run.search);
    let (mode, cmd) = {
        let mut inner = Ctx {
            c: &run.explore_config,
            p: &p,
            b: &mut *cx.b,
            plan: &mut *cx.plan,
            d: &mut *cx.d,
            leds: &mut *cx.leds,
        };
        exploring::objective(&mut inner, search)
    };
    // VisitingLed for one cycle at each target's first report (the in-simulator score of
    // mode 3 counts each target's first visit; the LED on off a target costs every cycle).
    cx.leds.visiting = Some(visiting);
    match mode {
        Mode::ExploringObjective(s) => {
            run.search = s;
            (Mode::CourseExploring(run), cmd)
        }
        _ => explored(cx, run),
    }
}

/// Exploration is over: the map is final; C2 is done, C3/C4 plan and drive the tour.
fn explored(cx: &mut Ctx, mut run: Box<CourseRun>) -> (Mode, Cmd) {
    cx.leds.end = None;
    cx.leds.visiting = Some(false);
    run.map = Some(course::current_map(None, &cx.b.grid, cx.c));
    cx.d.waypoints.clear();
    match run.challenge {
        Challenge::Mapping | Challenge::Control => {
            cx.replanned("map complete: handing it in");
            cx.leds.end = Some(true);
            (cx.enter(Mode::CourseDone(run)), STOP)
        }
        Challenge::Planning => {
            cx.replanned("map complete: passing over the cells not driven over yet");
            (cx.enter(Mode::CourseTour(run)), STOP)
        }
    }
}

/// Planning after exploration: the ground sensor has not been over every free cell yet (a
/// dead end seen from outside may hold a target), so the nearest such cell is driven to, over
/// the map, until none is left; then the shortest tour through the targets is computed and
/// driven (home first).
fn next_leg(cx: &mut Ctx, run: &mut CourseRun) -> bool {
    let square = cx.c.mapping.square_size;
    let Some(map) = run.map.clone() else {
        return false;
    };
    let here = course::maze_cell(cx.robot(), square);
    if run.tour.is_none() {
        let mut best: Option<Vec<(i64, i64)>> = None;
        for goal in run.unvisited(&map) {
            if let Some(p) = cell_path(&map, here, goal) {
                if best.as_ref().is_none_or(|b| p.len() < b.len()) {
                    best = Some(p);
                }
            }
        }
        if let Some(p) = best {
            let goal = p[p.len() - 1];
            run.leg = Some((
                goal,
                cx.p.time,
                LEG_CYCLES_PER_CELL * p.len() as u32 + LEG_SLACK,
            ));
            cx.d.waypoints = from_centre(cx.robot(), here, corners(&p, square), square);
            if cx.d.waypoints.is_empty() {
                // Standing in that cell already, off its centre: drive to the centre.
                let c = p[p.len() - 1];
                cx.d.waypoints = vec![Point::new(c.0 as f64 * square, c.1 as f64 * square)];
            }
            return true;
        }
        let tour = course::shortest_tour(&map, &run.targets());
        let mut cells = cell_path(&map, here, (0, 0)).unwrap_or_default();
        cells.extend(tour.cells.iter().skip(1));
        cx.d.waypoints = from_centre(cx.robot(), here, corners(&cells, square), square);
        run.tour = Some(tour);
        cx.replanned("targets found: driving the shortest tour");
        return !cx.d.waypoints.is_empty();
    }
    false
}

/// `waypoints` from the robot at `robot` in maze cell `here`, with that cell's centre first
/// when the robot stands off it (the first leg would otherwise cut the corner of a wall end).
fn from_centre(robot: Point, here: (i64, i64), waypoints: Vec<Point>, square: f64) -> Vec<Point> {
    let centre = Point::new(here.0 as f64 * square, here.1 as f64 * square);
    if robot.distance(centre) <= OFF_CENTRE || waypoints.is_empty() {
        return waypoints;
    }
    let mut out = Vec::with_capacity(waypoints.len() + 1);
    out.push(centre);
    out.extend(waypoints);
    out
}

/// A robot farther than this from its cell's centre drives to the centre first (units).
const OFF_CENTRE: f64 = 0.25;

/// The turning points of a walk of maze cells (and its end), as agent-frame points.
fn corners(cells: &[(i64, i64)], square: f64) -> Vec<Point> {
    let at = |(i, j): (i64, i64)| Point::new(i as f64 * square, j as f64 * square);
    let mut out = Vec::new();
    for (k, &c) in cells.iter().enumerate().skip(1) {
        let prev = cells[k - 1];
        let straight = cells
            .get(k + 1)
            .is_some_and(|&n| (c.0 - prev.0, c.1 - prev.1) == (n.0 - c.0, n.1 - c.1));
        if !straight {
            out.push(at(c));
        }
    }
    out
}

/// Passing over the cells not driven over yet, then driving home and the tour; done at the
/// start.
pub(super) fn touring(cx: &mut Ctx, mut run: Box<CourseRun>) -> (Mode, Cmd) {
    let square = cx.c.mapping.square_size;
    if run.challenge == Challenge::Control {
        return lap(cx, run);
    }
    run.passed(cx.robot(), square);
    let mut visiting = false;
    if cx.p.ground >= 0 {
        visiting = !run.votes.keys().any(|&(k, _, _)| k == cx.p.ground);
        run.saw_target(cx.p.ground, cx.robot(), square);
    }
    cx.leds.visiting = Some(visiting);
    if let Some((goal, since, budget)) = run.leg {
        if run.visited.contains(&goal) {
            run.leg = None;
        } else if cx.p.time.saturating_sub(since) > budget {
            // Not reached in time (a cell the map shows free that the robot cannot enter):
            // given up, so the tour is not held up.
            run.visited.insert(goal);
            run.leg = None;
            cx.d.waypoints.clear();
            cx.replanned("cell not reached: given up");
        }
    }
    if cx.d.waypoints.is_empty() && !next_leg(cx, &mut run) {
        cx.leds.end = Some(true);
        return (cx.enter(Mode::CourseDone(run)), STOP);
    }
    (Mode::CourseTour(run), cx.follow())
}

/// Motor powers under this on both wheels are standing still.
const STILL: f64 = 0.005;
/// Cycles standing still before a waypoint before the lap takes its last move back.
const STALL_CYCLES: u32 = 12;
/// Fastest turn in place while looking at an unknown side (motor power).
const LOOK_SPIN: f64 = 0.08;

/// C1: the next step of the lap ([`crate::course::laps`]).
fn lap(cx: &mut Ctx, mut run: Box<CourseRun>) -> (Mode, Cmd) {
    let square = cx.c.mapping.square_size;
    let aim = run.lap.advance(
        &cx.b.grid,
        square,
        cx.b.pose.pose,
        cx.p.distance[crate::sensing::FRONT],
    );
    let cmd = match aim {
        Aim::Drive(goal) => {
            cx.d.waypoints = vec![goal];
            let cmd = cx.follow();
            let still = cmd.0.abs() < STILL && cmd.1.abs() < STILL && !cx.d.waypoints.is_empty();
            run.lap.stall = if still { run.lap.stall + 1 } else { 0 };
            if run.lap.stall > STALL_CYCLES {
                run.lap.undo();
                cx.replanned("lap: the way on is blocked; back to the cell before");
            }
            cmd
        }
        Aim::Look(heading) => {
            cx.d.waypoints.clear();
            let e = libm::remainder(heading - cx.b.pose.pose.heading, std::f64::consts::TAU);
            let spin = (0.5 * e).clamp(-LOOK_SPIN, LOOK_SPIN);
            (-spin, spin)
        }
    };
    (Mode::CourseTour(run), cmd)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corners_keep_the_turns_and_the_end() {
        let cells = [(0, 0), (1, 0), (2, 0), (2, 1), (2, 2), (1, 2)];
        let c = corners(&cells, 2.0);
        assert_eq!(
            c,
            vec![
                Point::new(4.0, 0.0),
                Point::new(4.0, 4.0),
                Point::new(2.0, 4.0)
            ]
        );
    }
}
