//! The legs over known cells: RETURN_TO_OBJECTIVE, PREPARE_TO_RETURN and RETURN_TO_START.
//!
//! With [`crate::config::ControlConfig::pursuit`] (profile `swift`) a leg is an any-angle path pulled taut over
//! the known map ([`crate::smooth`]) driven by pure pursuit ([`crate::pursuit`]), replanned after
//! a contact and dropped for cell-centre waypoints after [`LEG_CONTACT_LIMIT`] of them; without
//! it the legs follow cell-centre waypoints with the PD follower, as in the paper.
//!
//! [`crate::config::ControlConfig::pursuit`]: crate::config::AgentConfig::pursuit

use rato_types::Point;

use super::guards::{blocked_ahead, replan_known_to, stuck_returning};
use super::{Cmd, Ctx, Leg, Mode, STOP};
use crate::controller::rotate_toward;
use crate::pursuit::Pursuit;
use crate::search::Traverse;

/// Cycles between two contact replans of a pursuit leg.
const CONTACT_REPLAN_CYCLES: u32 = 5;

/// Distance (units) at which the end of the leg back to the target counts as reached.
const TARGET_REACHED: f64 = 0.15;

/// Points per ring of the look round the target spot, and the ring spacing (units).
const TARGET_PROBE_POINTS: u32 = 6;
const TARGET_PROBE_RADIUS: f64 = 0.3;

/// Speed (units per cycle) below which a robot on the target counts as stopped there.
const ARRIVAL_SPEED: f64 = 0.02;

/// Contact replans after which a pursuit leg falls back to cell-centre waypoints (the PD
/// follower, slower but proven in tight spots).
pub(crate) const LEG_CONTACT_LIMIT: u32 = 2;

/// Which leg a pursuit drives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Towards {
    Target,
    Home,
}

/// Leaves EXPLORING_FINAL_PATH for the target (the best way back is known, or time is short).
pub(super) fn go_to_objective(cx: &mut Ctx, reason: &str) -> (Mode, Cmd) {
    cx.replanned(reason);
    let mut leg = Leg::default();
    if let (Some(obj), Some(_)) = (cx.b.objective, cx.c.control.pursuit) {
        let end = cx.b.objective_point;
        cx.d.waypoints.clear();
        leg.pursuit = Some(pursue(cx, obj, end));
    } else {
        let cells = cx.plan.path_to_objective(cx.b, cx.c);
        let robot = cx.robot();
        cx.d.waypoints = cx.path_waypoints(&cells, robot);
        cx.plan.exploration_cells = cells;
    }
    let next = cx.enter(Mode::ReturnToObjective(leg));
    (next, cx.follow())
}

/// RETURN_TO_OBJECTIVE.
pub(super) fn to_objective(cx: &mut Ctx, mut leg: Leg) -> (Mode, Cmd) {
    let pursuing = cx.c.control.pursuit.is_some();
    if cx.p.on_target() && pursuing {
        // Brake first: at speed the robot would coast out of the target area, and the
        // simulator counts a return only if the ReturningLed comes on inside it.
        let (l, r) = cx.b.pose.outputs();
        if (l + r).abs() / 2.0 > ARRIVAL_SPEED {
            return (Mode::ReturnToObjective(leg), STOP);
        }
        cx.replanned("on target: any-angle return planned");
        leg.contacts = 0;
        let home = pursue(cx, cx.b.start_cell, Some(Point::new(0.0, 0.0)));
        cx.plan.return_waypoints = home.path().to_vec();
        leg.pursuit = Some(home);
        cx.state_changed();
        return prepare(cx, leg);
    }
    if pursuing && leg.contacts < LEG_CONTACT_LIMIT {
        let obj = cx.b.objective.unwrap_or(cx.b.start_cell);
        let end = cx.b.objective_point;
        look_round_target(cx, &mut leg);
        let out = pursue_leg(cx, &mut leg, obj, end, Towards::Target);
        return (Mode::ReturnToObjective(leg), out);
    }
    if cx.p.on_target() {
        let obj = cx.b.objective.unwrap_or_else(|| cx.b.robot_cell());
        let cells = cx
            .plan
            .astar(cx.b, cx.c, obj, cx.b.start_cell, Traverse::Known)
            .unwrap_or_default();
        let robot = cx.robot();
        cx.plan.return_waypoints = cx.path_waypoints(&cells, robot);
        cx.plan.known_cells = cells;
        cx.d.waypoints = cx.plan.return_waypoints.clone();
        cx.state_changed();
        return prepare(cx, leg);
    }
    if let Some(obj) = cx.b.objective {
        if blocked_ahead(cx) || stuck_returning(cx) {
            replan_known_to(cx, obj);
        }
    }
    if cx.d.waypoints.is_empty() {
        if let Some(p) = cx.b.objective_point {
            return (Mode::ReturnToObjective(leg), cx.follow_point(p));
        }
    }
    (Mode::ReturnToObjective(leg), cx.follow())
}

/// PREPARE_TO_RETURN: on the target, turn toward the way home, then the ReturningLed.
pub(super) fn prepare(cx: &mut Ctx, mut leg: Leg) -> (Mode, Cmd) {
    if cx.c.control.pursuit.is_some() && !cx.p.on_target() {
        // Drifted off the target while turning: back to it before the ReturningLed.
        cx.replanned("off target: back to it");
        leg.pursuit = None;
        return (cx.enter(Mode::ReturnToObjective(leg)), STOP);
    }
    let pc = cx.c.control.pursuit.unwrap_or_default();
    let robot = cx.robot();
    let aim = match leg.pursuit.as_mut() {
        Some(p) => p.goal(robot, &pc),
        None => cx.d.waypoints.first().copied(),
    };
    let Some(first) = aim else {
        cx.leds.returning = Some(true);
        return (cx.enter(Mode::ReturnToStart(leg)), STOP);
    };
    let (l, r, done) = rotate_toward(cx.b.pose.pose, first, cx.c);
    // swift: the ground sensor must have fired in the last two Measures too (a real-time
    // client may act on a stale one while the robot still drifts).
    let settled = cx.c.control.pursuit.is_none() || cx.p.ground_streak >= 2;
    if done && settled {
        cx.leds.returning = Some(true);
        return (cx.enter(Mode::ReturnToStart(leg)), (l, r));
    }
    (Mode::PrepareToReturn(leg), (l, r))
}

/// RETURN_TO_START.
pub(super) fn to_start(cx: &mut Ctx, mut leg: Leg) -> (Mode, Cmd) {
    cx.leds.returning = Some(true);
    let home = Point::new(0.0, 0.0);
    if cx.robot().distance(home) < cx.c.control.home_reached {
        cx.d.waypoints.clear();
        cx.leds.end = Some(true);
        return (cx.enter(Mode::Finished), STOP);
    }
    if cx.c.control.pursuit.is_some() && leg.contacts < LEG_CONTACT_LIMIT {
        let out = pursue_leg(cx, &mut leg, cx.b.start_cell, Some(home), Towards::Home);
        return (Mode::ReturnToStart(leg), out);
    }
    if blocked_ahead(cx) || stuck_returning(cx) {
        replan_known_to(cx, cx.b.start_cell);
        cx.plan.return_waypoints = cx.d.waypoints.clone();
    }
    if cx.d.waypoints.is_empty() {
        return (Mode::ReturnToStart(leg), cx.follow_point(home));
    }
    (Mode::ReturnToStart(leg), cx.follow())
}

/// The any-angle path over known cells (else optimistic ones) from the robot to `goal`, ending
/// at `end` (default: the goal cell's centre).
fn pursue(cx: &mut Ctx, goal: usize, end: Option<Point>) -> Pursuit {
    let cells = cx.plan.known_else_optimistic_to(cx.b, cx.c, goal);
    let robot = cx.robot();
    let points = if cx.c.mapping.wall_lines_only {
        cx.path_waypoints(&cells, robot)
    } else {
        crate::path::centres(&cx.b.grid, &cells)
    };
    let mut path = pulled(cx, &points);
    if let (Some(e), Some(last)) = (end, path.last_mut()) {
        *last = e;
    }
    if path.len() < 2 {
        path = vec![robot, end.unwrap_or(cx.b.grid.center(goal))];
    }
    cx.plan.exploration_cells = cells;
    Pursuit::new(path)
}

/// The any-angle path from the robot through `points` (maze-cell centres in a lattice maze,
/// else grid-cell centres), pulled taut ([`crate::smooth::pull`]).
fn pulled(cx: &Ctx, points: &[Point]) -> Vec<Point> {
    let pc = cx.c.control.pursuit.unwrap_or_default();
    let robot = cx.robot();
    let square = cx.c.mapping.square_size;
    let posts =
        cx.c.mapping
            .wall_lines_only
            .then_some(crate::smooth::Posts {
                square,
                clearance: pc.post_clearance,
            });
    let grid = &cx.b.grid;
    // In a lattice maze the fallback points are maze-cell centres joined by lattice moves
    // (safe to drive between, whatever the evidence grid says about wall ends).
    let points = if posts.is_some() {
        let mut centres = vec![crate::path::snap(robot, square)];
        centres.extend_from_slice(points);
        crate::smooth::with_midpoints(&crate::smooth::orthogonal(grid, &centres))
    } else {
        points.to_vec()
    };
    crate::smooth::pull(grid, &points, robot, pc.clearance, posts)
}

/// At the end of the leg back to the target without the ground sensor firing (the pose error
/// put the robot beside the spot where it fired): visit points round that spot, one after the
/// other, until it fires.
fn look_round_target(cx: &mut Ctx, leg: &mut Leg) {
    let (Some(spot), Some(p)) = (cx.b.objective_point, leg.pursuit.as_ref()) else {
        return;
    };
    let robot = cx.robot();
    if !p.end().is_some_and(|e| e.distance(robot) < TARGET_REACHED) {
        return;
    }
    leg.target_probes += 1;
    let k = leg.target_probes;
    let ring = 1 + (k - 1) / TARGET_PROBE_POINTS;
    let a = (k % TARGET_PROBE_POINTS) as f64 * std::f64::consts::TAU / TARGET_PROBE_POINTS as f64;
    let r = (TARGET_PROBE_RADIUS * ring as f64).min(1.0);
    let aim = Point::new(spot.x + r * libm::cos(a), spot.y + r * libm::sin(a));
    cx.replanned("target not under the robot: looking round it");
    leg.pursuit = Some(Pursuit::new(vec![robot, aim]));
}

/// One cycle of a pursuit leg toward `goal` (`end`): replans after a contact (at most every
/// few cycles) or when stuck, and drives the pursuit follower.
fn pursue_leg(
    cx: &mut Ctx,
    leg: &mut Leg,
    goal: usize,
    end: Option<Point>,
    towards: Towards,
) -> Cmd {
    let pc = cx.c.control.pursuit.unwrap_or_default();
    let contact = cx.p.bumped && cx.p.time >= cx.d.contact_replan + CONTACT_REPLAN_CYCLES;
    if leg.pursuit.is_none() || contact || stuck_returning(cx) {
        if contact {
            cx.d.contact_replan = cx.p.time;
            leg.contacts += 1;
            if leg.contacts >= LEG_CONTACT_LIMIT {
                // Tight spot: the rest of this leg on cell-centre waypoints.
                cx.replanned("contacts: back to cell-centre waypoints");
                leg.pursuit = None;
                replan_known_to(cx, goal);
                if towards == Towards::Home {
                    cx.plan.return_waypoints = cx.d.waypoints.clone();
                }
                return cx.follow();
            }
            cx.replanned("contact: any-angle path replanned");
        }
        let path = pursue(cx, goal, end);
        if towards == Towards::Home {
            cx.plan.return_waypoints = path.path().to_vec();
        }
        leg.pursuit = Some(path);
    }
    let (pose, out) = (cx.b.pose.pose, cx.b.pose.outputs());
    // The leg to the target slows down at its end (the target is small); home is reached at
    // speed.
    let arrive = towards == Towards::Target;
    leg.pursuit
        .as_mut()
        .and_then(|p| p.command(pose, out, &pc, arrive))
        .unwrap_or(STOP)
}
