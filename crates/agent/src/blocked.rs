//! The blocked-path guard (a fix beyond the paper): when the front sensor sees a wall closer
//! than the obstacle limit while the next waypoint lies straight ahead beyond it, or the bumper
//! fires while driving toward it, the map is wrong there (an evidence hole in a wall line). The
//! cells in front (a band one maze cell wide) get wall observations until they read WALL, and return paths — which the
//! original never replanned — are recomputed over known cells.

use rato_types::{CellState, Point};

use crate::agent::{PathfinderAgent, FRONT};
use crate::astar::astar_with_fallback;
use crate::controller::heading_error_deg;
use crate::search::Traverse;

/// Waypoint bearing tolerance for "straight ahead", degrees.
const AHEAD_DEG: f64 = 25.0;

impl PathfinderAgent {
    /// Whether the current waypoint is blocked by what the front sensor (or bumper) reports; if
    /// so, paints the wall ahead into the map. Returns true when it did (the caller replans).
    pub(crate) fn blocked_ahead(&mut self) -> bool {
        if !self.config.blocked_path_guard {
            return false;
        }
        let Some(&next) = self.waypoints.first() else {
            return false;
        };
        let pose = self.pose.pose;
        if heading_error_deg(pose, next).abs() > AHEAD_DEG {
            return false;
        }
        let front = self.filters.distance(FRONT).unwrap_or(f64::INFINITY);
        let sensed = front < self.config.obstacle_limit;
        // The bumper alone, with the front sensor clear, is a side contact (a wall end or a
        // corridor wall grazed in a turn), not a wall across the path: painting ahead then
        // sealed open corridors and left the robot pushing against the wall for good.
        let bumped_ahead = self.bumped && front < 2.0 * self.config.obstacle_limit;
        if !(sensed || bumped_ahead) {
            return false;
        }
        let d = if sensed { front } else { 0.05 };
        let reach = self.config.sensor_offset + d;
        if pose.position().distance(next) <= reach + 0.25 {
            return false;
        }
        let (c, s) = (libm::cos(pose.heading), libm::sin(pose.heading));
        for lateral in [-0.75, -0.5, -0.25, 0.0, 0.25, 0.5, 0.75] {
            for extra in [0.0, 0.1] {
                let r = reach + extra;
                let p = Point::new(pose.x + r * c - lateral * s, pose.y + r * s + lateral * c);
                let Some(idx) = self.grid.index_of(p) else {
                    continue;
                };
                if self.grid.state(idx) != CellState::Wall {
                    self.grid.force_wall(idx);
                }
            }
        }
        // Replan even when every cell ahead already read WALL: the path then slips through a
        // hole beside the waypoint line, which the band above has just closed.
        self.replanned("path blocked: wall painted");
        true
    }

    /// Whether the front sensor sees a wall closer than the obstacle limit between the robot and
    /// waypoint `w` lying ahead (within the "ahead" tolerance).
    pub(crate) fn wall_between(&self, w: Point) -> bool {
        if !self.config.blocked_path_guard {
            return false;
        }
        let pose = self.pose.pose;
        let Some(front) = self.filters.nearest(FRONT) else {
            return false;
        };
        front < self.config.obstacle_limit
            && heading_error_deg(pose, w).abs() <= AHEAD_DEG
            && pose.position().distance(w) > self.config.sensor_offset + front + 0.25
    }

    /// The cell path from the robot to `goal` over known cells; when the map no longer holds a
    /// known way (walls painted across it), the optimistic one — standing still or driving
    /// straight at the goal would not get there either. Empty when neither exists.
    pub(crate) fn known_else_optimistic_to(&mut self, goal: usize) -> Vec<usize> {
        let (cl, relax) = (
            &self.config.astar_clearance_cells,
            self.config.clearance_relax_cells,
        );
        let from = self.robot_cell();
        [Traverse::Known, Traverse::Optimistic]
            .into_iter()
            .find_map(|t| {
                astar_with_fallback(&self.grid, from, goal, t, cl, relax, &mut self.scratch)
            })
            .unwrap_or_default()
    }

    /// Recomputes the known path (else the optimistic one) from the robot to `goal` as the new
    /// waypoint list.
    pub(crate) fn replan_known_to(&mut self, goal: usize) {
        let cells = self.known_else_optimistic_to(goal);
        let robot = self.pose.pose.position();
        self.waypoints = self.path_waypoints(&cells, robot);
        self.exploration_cells = cells;
    }
}

#[cfg(test)]
mod tests {
    use rato_types::{Agent, CellState, Measures, Point};

    use crate::{AgentConfig, PathfinderAgent};

    /// An agent at the start facing +x with a waypoint 4 units ahead and the given front
    /// reading (1/d) and bumper.
    fn agent(front_reading: f64, bumped: bool) -> PathfinderAgent {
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
        a.waypoints = vec![Point::new(4.0, 0.0)];
        a.bumped = bumped;
        a
    }

    fn walls_ahead(a: &PathfinderAgent) -> usize {
        (0..8)
            .filter_map(|k| a.grid.index_of(Point::new(0.55 + 0.1 * k as f64, 0.0)))
            .filter(|&i| a.grid.state(i) == CellState::Wall)
            .count()
    }

    #[test]
    fn a_side_contact_with_the_front_clear_paints_nothing() {
        let mut a = agent(0.4, true);
        assert!(!a.blocked_ahead());
        assert_eq!(walls_ahead(&a), 0);
    }

    #[test]
    fn a_wall_seen_ahead_across_the_waypoint_is_painted() {
        let mut a = agent(1.0 / 0.3, false);
        assert!(a.blocked_ahead());
        assert!(walls_ahead(&a) > 0);
        assert_eq!(
            a.status().unwrap().last_replan_reason,
            "path blocked: wall painted"
        );
    }
}
