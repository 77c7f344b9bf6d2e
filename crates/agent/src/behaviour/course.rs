//! The course challenges' states (see [`crate::course`]):
//!
//! - exploring: EXPLORING_OBJECTIVE as it is (flood fill to the nearest unknown cell, probes,
//!   guards), but the ground sensor only notes where each target is instead of ending the
//!   search, and without ground coverage; it ends when nothing reachable is left unknown
//!   (where the 2016 agent would end in TARGET_UNREACHABLE);
//! - then C2 hands in its map and stops (FINISHED, EndLed on); C3/C4 computes the shortest
//!   closed tour through the targets on its map, drives home over known cells and then the
//!   tour through the cell centres, and stops at the start.

use rato_types::Point;

use super::{exploring, Cmd, Ctx, Mode, STOP};
use crate::course::{self, tour::cell_path, Challenge, CourseRun};

/// The first state of a course run.
pub(crate) fn first_mode(challenge: Challenge, c: &crate::config::AgentConfig) -> Mode {
    Mode::CourseExploring(Box::new(CourseRun::new(challenge, c)))
}

/// Exploring every reachable cell (EXPLORING_OBJECTIVE's machinery).
pub(super) fn exploring(cx: &mut Ctx, mut run: Box<CourseRun>) -> (Mode, Cmd) {
    let square = cx.c.mapping.square_size;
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
    let map = course::current_map(None, &cx.b.grid, cx.c);
    run.map = Some(map.clone());
    cx.d.waypoints.clear();
    match run.challenge {
        Challenge::Mapping => {
            cx.replanned("map complete: handing it in");
            cx.leds.end = Some(true);
            (cx.enter(Mode::CourseDone(run)), STOP)
        }
        Challenge::Planning => {
            let tour = course::shortest_tour(&map, &run.targets());
            let square = cx.c.mapping.square_size;
            let here = course::maze_cell(cx.robot(), square);
            let mut cells = cell_path(&map, here, (0, 0)).unwrap_or_default();
            cells.extend(tour.cells.iter().skip(1));
            cx.d.waypoints = corners(&cells, square);
            run.tour = Some(tour);
            cx.replanned("targets found: driving the shortest tour");
            (cx.enter(Mode::CourseTour(run)), STOP)
        }
    }
}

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

/// Driving home and the tour; done at the start.
pub(super) fn touring(cx: &mut Ctx, run: Box<CourseRun>) -> (Mode, Cmd) {
    if cx.d.waypoints.is_empty() {
        cx.leds.end = Some(true);
        return (cx.enter(Mode::CourseDone(run)), STOP);
    }
    (Mode::CourseTour(run), cx.follow())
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
