//! The guards of the behaviour (documented fixes of the original's failures):
//!
//! - the stuck guard: no 0.5 units of progress for [`crate::config::GuardConfig::stuck_cycles`] starts a
//!   look-around in place (exploring) or a replan from where the robot is (returning);
//! - the blocked-path guard: when the front sensor sees a wall (or the bumper fires with one
//!   near) short of the next waypoint ahead, the wall is painted into the grid so every planner
//!   avoids it, and the path is replanned (the original never replanned return paths and drove
//!   into walls its IR had seen);
//! - the intermittent-contact guard of the return legs ([`crate::config::GuardConfig::contact_guard`]).
//!
//! [`crate::config::GuardConfig::stuck_cycles`]: crate::config::AgentConfig::stuck_cycles
//! [`crate::config::GuardConfig::contact_guard`]: crate::config::AgentConfig::contact_guard

use rato_types::{CellState, Point};

use super::{Ctx, Probe};
use crate::controller::heading_error_deg;
use crate::sensing::FRONT;

/// A waypoint counts as "ahead" within this many degrees of the heading.
const AHEAD_DEG: f64 = 25.0;

/// Consecutive bumped cycles after which a return leg replans from where the robot is.
const BUMP_STREAK_REPLAN: u32 = 8;

/// The exploring states' stuck guard: starts a look-around in place (more wall evidence) when
/// the robot made no progress, after which planning resumes.
pub(super) fn stuck(cx: &mut Ctx, probe: &mut Option<Probe>) -> bool {
    if cx.c.guards.probe_cycles > 0 && no_progress(cx, probe.is_some()) {
        cx.replanned("stuck: probing");
        *probe = Some(Probe {
            cycles_left: cx.c.guards.probe_cycles,
            mark: false,
        });
        return true;
    }
    false
}

/// No 0.5 units of progress for `stuck_cycles` (0 disables); restarts the count when true, and
/// whenever the robot moved or a probe runs.
fn no_progress(cx: &mut Ctx, probing: bool) -> bool {
    let (pos, now) = (cx.robot(), cx.p.time);
    if pos.distance(cx.d.anchor.0) > 0.5 || probing {
        cx.d.anchor = (pos, now);
        return false;
    }
    let limit = cx.c.guards.stuck_cycles;
    if limit > 0 && now >= cx.d.anchor.1 + limit {
        cx.d.anchor = (pos, now);
        return true;
    }
    false
}

/// The stuck guard of the return legs: true (replan the path from where the robot is) after
/// no progress for `stuck_cycles`, 8 bumped cycles in a row, or the contact guard's count — a
/// robot wedged against a wall end by a stale waypoint list then gets a fresh one.
pub(super) fn stuck_returning(cx: &mut Ctx) -> bool {
    if !cx.c.guards.blocked_path_guard {
        return false;
    }
    let wedged = cx.d.bump_streak >= BUMP_STREAK_REPLAN
        || cx
            .c
            .guards
            .contact_guard
            .is_some_and(|(window, count)| cx.p.contacts_within(window) >= count);
    if !(wedged || no_progress(cx, false)) {
        return false;
    }
    cx.d.bump_streak = 0;
    cx.replanned("stuck: replanning");
    true
}

/// Why the exploring states replan now, if they do: no path, the bumper, or a wall ahead.
pub(super) fn replan_trigger(cx: &Ctx) -> Option<&'static str> {
    if cx.d.waypoints.is_empty() {
        Some("path empty")
    } else if cx.p.bumped {
        Some("bumper")
    } else if cx.p.front().is_some_and(|d| d < cx.c.guards.obstacle_limit) {
        Some("wall ahead")
    } else {
        None
    }
}

/// The blocked-path guard: true (and the wall painted as WALL cells ahead) when the next
/// waypoint lies ahead beyond a wall the front sensor sees, or beyond the bumper's contact.
pub(crate) fn blocked_ahead(cx: &mut Ctx) -> bool {
    if !cx.c.guards.blocked_path_guard {
        return false;
    }
    let Some(&next) = cx.d.waypoints.first() else {
        return false;
    };
    let pose = cx.b.pose.pose;
    if heading_error_deg(pose, next).abs() > AHEAD_DEG {
        return false;
    }
    let front = cx.p.distance[FRONT].unwrap_or(f64::INFINITY);
    let sensed = front < cx.c.guards.obstacle_limit;
    let bumped_ahead = cx.p.bumped && front < 2.0 * cx.c.guards.obstacle_limit;
    if !(sensed || bumped_ahead) {
        return false;
    }
    let d = if sensed { front } else { 0.05 };
    let reach = cx.c.sensing.sensor_offset + d;
    if pose.position().distance(next) <= reach + 0.25 {
        return false;
    }
    let (c, s) = (libm::cos(pose.heading), libm::sin(pose.heading));
    for lateral in [-0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75] {
        for extra in [0.0, 0.1] {
            let r = reach + extra;
            let p = Point::new(pose.x + r * c - lateral * s, pose.y + r * s + lateral * c);
            let Some(idx) = cx.b.grid.index_of(p) else {
                continue;
            };
            if cx.b.grid.state(idx) != CellState::Wall {
                cx.b.grid.force_wall(idx);
            }
        }
    }
    cx.replanned("path blocked: wall painted");
    true
}

/// Whether the front sensor (nearest reading) sees a wall before waypoint `w` ahead.
pub(super) fn wall_between(cx: &Ctx, w: Point) -> bool {
    if !cx.c.guards.blocked_path_guard {
        return false;
    }
    let pose = cx.b.pose.pose;
    let Some(front) = cx.p.nearest[FRONT] else {
        return false;
    };
    front < cx.c.guards.obstacle_limit
        && heading_error_deg(pose, w).abs() <= AHEAD_DEG
        && pose.position().distance(w) > cx.c.sensing.sensor_offset + front + 0.25
}

/// Replans the waypoints to `goal` over known cells (else optimistic ones) from the robot.
pub(super) fn replan_known_to(cx: &mut Ctx, goal: usize) {
    let cells = cx.plan.known_else_optimistic_to(cx.b, cx.c, goal);
    let robot = cx.robot();
    cx.d.waypoints = cx.path_waypoints(&cells, robot);
    cx.plan.exploration_cells = cells;
}

#[cfg(test)]
mod tests {
    use rato_types::{Agent, CellState, Measures, Point};

    use super::blocked_ahead;
    use crate::behaviour::Leds;
    use crate::{AgentConfig, PathfinderAgent};

    /// An agent that has seen `front_reading` ahead for three cycles, with a waypoint 4 units
    /// ahead, and whether the bumper is on: the blocked-path guard's verdict and the WALL cells
    /// then ahead of it.
    fn guard(front_reading: f64, bumped: bool) -> (bool, usize, String) {
        let mut a = PathfinderAgent::new(AgentConfig::tuned());
        let m = Measures {
            time: 1,
            compass: Some(0.0),
            ir: [Some(0.5), Some(front_reading), Some(0.5), Some(0.5)],
            ..Measures::default()
        };
        for _ in 0..3 {
            a.step(&m);
        }
        let mut p = a.senses.perceive(&m);
        p.bumped = bumped;
        a.drive.waypoints = vec![Point::new(4.0, 0.0)];
        let blocked = a.with_ctx(&p, &mut Leds::default(), blocked_ahead);
        let g = a.grid();
        let walls = (0..8)
            .filter_map(|k| g.index_of(Point::new(0.55 + 0.1 * k as f64, 0.0)))
            .filter(|&i| g.state(i) == CellState::Wall)
            .count();
        (blocked, walls, a.status().unwrap().last_replan_reason)
    }

    #[test]
    fn a_side_contact_with_the_front_clear_paints_nothing() {
        let (blocked, walls, _) = guard(0.4, true);
        assert!(!blocked);
        assert_eq!(walls, 0);
    }

    #[test]
    fn a_wall_seen_ahead_across_the_waypoint_is_painted() {
        let (blocked, walls, reason) = guard(1.0 / 0.3, false);
        assert!(blocked);
        assert!(walls > 0);
        assert_eq!(reason, "path blocked: wall painted");
    }
}
