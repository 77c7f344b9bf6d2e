//! EXPLORING_OBJECTIVE (flood fill to the nearest unknown cell until the ground sensor finds the
//! target) and EXPLORING_FINAL_PATH (the known-versus-unknown test: explore the unknown cells
//! of the optimistic way back until the known way is provably as short).
//!
//! Replanning triggers while exploring: the path is empty, the front distance is under the
//! obstacle limit, or the bumper is on. The known and optimistic paths of EXPLORING_FINAL_PATH
//! are recomputed only when a map cell changed state (same decisions as every cycle, for a
//! fraction of the cost).

use rato_types::{CellState, Point};

use super::guards::{blocked_ahead, replan_trigger, stuck};
use super::{returning, second_look, Cmd, Ctx, FinalPath, Mode, Probe, Search, STOP};
use crate::flood_fill::nearest_unknown_with_fallback;
use crate::path::snap;
use crate::search::{moves, Traverse};

/// Trips through weak walls (Traverse::Hopeful) allowed between two ordinary exploration goals.
const MAX_HOPEFUL_TRIPS: u32 = 2;

/// EXPLORING_OBJECTIVE.
pub(super) fn objective(cx: &mut Ctx, mut s: Search) -> (Mode, Cmd) {
    if cx.p.on_target() {
        cx.b.objective = Some(cx.b.robot_cell());
        cx.b.objective_point = Some(cx.robot());
        cx.d.waypoints.clear();
        cx.leds.visiting = Some(true);
        let next = cx.enter(Mode::ExploringFinalPath(FinalPath::default()));
        return (next, STOP);
    }
    if let Some(look) = s.look.as_mut() {
        if let Some(out) = second_look::drive(cx, look) {
            return (Mode::ExploringObjective(s), out);
        }
        s.look = None;
        cx.d.waypoints.clear();
    }
    stuck(cx, &mut s.probe);
    if let Some(out) = probing(cx, &mut s.probe) {
        return (Mode::ExploringObjective(s), out);
    }
    blocked_ahead(cx);
    if let Some(reason) = replan_trigger(cx) {
        cx.replanned(reason);
        let local = cx.c.coverage.local_cells;
        if local > 0 {
            if let Some(cells) = cx.plan.coverage_path(cx.b, cx.c, local) {
                take_coverage_path(cx, cells);
                return (Mode::ExploringObjective(s), cx.follow());
            }
        }
        let c = cx.c;
        let hopeful_left = s.hopeful_trips < MAX_HOPEFUL_TRIPS;
        let mode = if s.empty_floods >= c.guards.unreachable_confirm_probes && hopeful_left {
            Traverse::Hopeful
        } else {
            Traverse::Optimistic
        };
        // With walls only on the lattice, only UNKNOWN cells inside a maze cell's core are
        // worth a trip: wall-slot cells are settled by seeing the faces.
        let (grid, square, cores) = (&cx.b.grid, c.mapping.square_size, c.mapping.wall_lines_only);
        let goal_ok =
            |i: usize| !cores || !crate::mapping::near_lattice_line(grid.center(i), square);
        // A turn charge among nearly equal goals (flood_fill::Preference) was measured worse
        // (96.6 % against 99.4 % success for tuned; BENCH.md): nearest goal only.
        let found = nearest_unknown_with_fallback(
            grid,
            mode,
            cx.b.robot_cell(),
            c.planning.explore_min_cost_cells,
            &c.planning.flood_clearance_cells,
            c.planning.clearance_relax_cells,
            &goal_ok,
            None,
            &mut cx.plan.scratch,
        );
        let found = match found {
            None => cx
                .plan
                .coverage_path(cx.b, c, u32::MAX)
                .map(|cells| (cells, usize::MAX)),
            f => f,
        };
        match found {
            Some((cells, usize::MAX)) => take_coverage_path(cx, cells),
            None if s.empty_floods <= c.guards.unreachable_confirm_probes => {
                // Possibly a spurious wall ring (over-marked arcs): look around in place,
                // which adds ground evidence, then try again.
                s.empty_floods += 1;
                cx.d.waypoints.clear();
                cx.replanned("nothing to explore: looking around");
                s.probe = Some(Probe {
                    cycles_left: c.guards.probe_cycles.max(1),
                    mark: false,
                });
                return (Mode::ExploringObjective(s), STOP);
            }
            None => {
                if c.guards.second_look {
                    if let Some(look) = second_look::start(cx, &mut s.looked) {
                        s.look = Some(look);
                        return (Mode::ExploringObjective(s), STOP);
                    }
                }
                cx.d.waypoints.clear();
                cx.plan.exploration_cells.clear();
                cx.replanned("nothing left to explore");
                cx.leds.end = Some(true);
                return (cx.enter(Mode::TargetUnreachable), STOP);
            }
            Some((cells, _)) => {
                // A trip through weakly evidenced walls is counted (reset only by an ordinary
                // goal), so an outer wall seen only from afar cannot send the robot round the
                // perimeter forever.
                if mode == Traverse::Hopeful {
                    s.hopeful_trips += 1;
                } else {
                    s.hopeful_trips = 0;
                }
                s.empty_floods = 0;
                take_exploration_path(cx, cells, &mut s.probe)
            }
        }
    }
    (Mode::ExploringObjective(s), cx.follow())
}

/// EXPLORING_FINAL_PATH.
pub(super) fn final_path(cx: &mut Ctx, mut s: FinalPath) -> (Mode, Cmd) {
    cx.leds.visiting = Some(false);
    cx.plan.refresh_paths(cx.b, cx.c);
    if cx.plan.out_of_time(cx.b, cx.c, cx.p.time) {
        return returning::go_to_objective(cx, "out of time");
    }
    let (known, unknown) = (&cx.plan.known_cells, &cx.plan.unknown_cells);
    let best = !known.is_empty() && moves(known) <= moves(unknown);
    if best || (known.is_empty() && unknown.is_empty()) {
        s.settle += 1;
        if s.settle >= cx.c.planning.settle_cycles {
            return returning::go_to_objective(cx, "best path known");
        }
        return (Mode::ExploringFinalPath(s), STOP);
    }
    s.settle = 0;
    stuck(cx, &mut s.probe);
    if let Some(out) = probing(cx, &mut s.probe) {
        return (Mode::ExploringFinalPath(s), out);
    }
    blocked_ahead(cx);
    if let Some(reason) = replan_trigger(cx) {
        cx.replanned(reason);
        let grid = &cx.b.grid;
        let goal = cx
            .plan
            .unknown_cells
            .iter()
            .copied()
            .find(|&c| grid.state(c) == CellState::Unknown);
        if let Some(goal) = goal {
            let from = cx.b.robot_cell();
            match cx.plan.astar(cx.b, cx.c, from, goal, Traverse::Optimistic) {
                Some(cells) => take_exploration_path(cx, cells, &mut s.probe),
                None => cx.d.waypoints.clear(),
            }
        }
    }
    (Mode::ExploringFinalPath(s), cx.follow())
}

/// Adopts a fine path to an exploration goal; an empty waypoint list (the goal lies in the
/// robot's own maze cell) starts a probe instead of standing still.
fn take_exploration_path(cx: &mut Ctx, cells: Vec<usize>, probe: &mut Option<Probe>) {
    let robot = cx.robot();
    cx.d.waypoints = cx.path_waypoints(&cells, robot);
    cx.plan.exploration_cells = cells;
    if cx.d.waypoints.is_empty() && cx.c.guards.probe_cycles > 0 {
        cx.replanned("goal in own cell: probing");
        *probe = Some(Probe {
            cycles_left: cx.c.guards.probe_cycles,
            mark: true,
        });
    }
}

/// Adopts a path to a coverage goal: cell waypoints plus the goal cell's own centre (the
/// target may lie off the maze-cell centres).
fn take_coverage_path(cx: &mut Ctx, cells: Vec<usize>) {
    let robot = cx.robot();
    let mut w = cx.path_waypoints(&cells, robot);
    if let Some(&last) = cells.last() {
        w.push(cx.b.grid.center(last));
    }
    cx.d.waypoints = w;
    cx.plan.exploration_cells = cells;
    cx.replanned("covering ground");
}

/// Rotating in place to look at an exploration goal in the robot's own maze cell. When the
/// look-around ends, UNKNOWN cells of that maze cell it could not see get a wall observation
/// (unobservable from here, so assumed blocked) and planning resumes.
fn probing(cx: &mut Ctx, probe: &mut Option<Probe>) -> Option<Cmd> {
    let p = probe.as_mut()?;
    if p.cycles_left > 0 {
        p.cycles_left -= 1;
        let v = cx.c.control.max_speed;
        return Some((-v, v));
    }
    let mark = p.mark;
    *probe = None;
    cx.d.waypoints.clear();
    if !mark {
        return Some(STOP);
    }
    let square = cx.c.mapping.square_size;
    let centre = snap(cx.robot(), square);
    let half = square / 2.0;
    let grid = &mut cx.b.grid;
    let cs = grid.cell_size();
    let n = (square / cs).round() as i32;
    for j in 0..n {
        for i in 0..n {
            let q = Point::new(
                centre.x - half + (i as f64 + 0.5) * cs,
                centre.y - half + (j as f64 + 0.5) * cs,
            );
            if let Some(idx) = grid.index_of(q) {
                if grid.state(idx) == CellState::Unknown {
                    grid.add_wall(idx);
                }
            }
        }
    }
    Some(STOP)
}
