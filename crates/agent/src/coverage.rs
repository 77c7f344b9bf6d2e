//! Ground coverage (fix, see [`crate::config::AgentConfig::coverage`]): the ground sensor has a
//! footprint (it fires only while the robot centre is within 0.5 of the target centre), so a
//! target off the maze-cell centres (micromouse: on the central post point of the goal area) is
//! found only if the robot centre passes over it. Every cell within the coverage radius of a
//! robot-centre position is *covered*; uncovered GROUND cells the robot centre can reach are
//! exploration goals, driven to with an unsnapped final waypoint.

use rato_types::Point;

use crate::agent::PathfinderAgent;
use crate::flood_fill::nearest_uncovered;
use crate::search::{passable, Traverse};

impl PathfinderAgent {
    /// Marks the cells within the coverage radius of the estimated robot centre as covered.
    pub(crate) fn cover(&mut self) {
        if !self.config.coverage {
            return;
        }
        if self.covered.len() != self.grid.width() * self.grid.height() {
            self.covered = vec![false; self.grid.width() * self.grid.height()];
        }
        let p = self.pose.pose.position();
        let r = self.config.coverage_radius;
        let cs = self.grid.cell_size();
        let n = (r / cs).ceil() as i32 + 1;
        for dy in -n..=n {
            for dx in -n..=n {
                let q = Point::new(p.x + dx as f64 * cs, p.y + dy as f64 * cs);
                if let Some(idx) = self.grid.index_of(q) {
                    if self.grid.center(idx).distance(p) <= r {
                        self.covered[idx] = true;
                    }
                }
            }
        }
    }

    /// The path to the nearest uncovered GROUND cell with goal clearance, within `max_cost`
    /// moves (`u32::MAX` = anywhere), or `None`.
    pub(crate) fn coverage_path(&mut self, max_cost: u32) -> Option<Vec<usize>> {
        if !self.config.coverage || self.covered.is_empty() {
            return None;
        }
        let c = &self.config;
        let (grid, covered, w) = (&self.grid, &self.covered, self.grid.width());
        let gc = c.coverage_goal_clearance_cells;
        let (vertices, square) = (c.coverage_vertices_only, c.square_size);
        let near_vertex = |p: Point| {
            let half = square / 2.0;
            let off = |v: f64| (v - half - libm::round((v - half) / square) * square).abs();
            off(p.x) <= 0.25 && off(p.y) <= 0.25
        };
        let local = max_cost != u32::MAX;
        // A vertex "enclosed" by walls at all of its eight neighbour vertices (one square
        // away): the centre of a small room such as a micromouse goal area. Open rooms (free
        // neighbour vertices) are left to the last-resort sweep.
        let enclosed = |p: Point| {
            let mut blocked = 0;
            for (dx, dy) in [
                (-1, -1),
                (0, -1),
                (1, -1),
                (-1, 0),
                (1, 0),
                (-1, 1),
                (0, 1),
                (1, 1),
            ] {
                let q = Point::new(p.x + dx as f64 * square, p.y + dy as f64 * square);
                let Some((x, y)) = grid.cell_of(q) else {
                    blocked += 1;
                    continue;
                };
                if !passable(grid, x as isize, y as isize, Traverse::Optimistic, 1) {
                    blocked += 1;
                }
            }
            blocked >= 8
        };
        let goal = |i: usize| {
            !covered[i]
                && (!vertices || near_vertex(grid.center(i)))
                && (!local || enclosed(grid.center(i)))
                && passable(
                    grid,
                    (i % w) as isize,
                    (i / w) as isize,
                    Traverse::Optimistic,
                    gc,
                )
        };
        nearest_uncovered(
            grid,
            self.robot_cell(),
            c.coverage_path_clearance_cells,
            c.clearance_relax_cells,
            max_cost,
            &goal,
            &mut self.scratch,
        )
    }

    /// Adopts a path to a coverage goal: maze-cell-centre waypoints, then the goal cell's own
    /// centre (not snapped).
    pub(crate) fn take_coverage_path(&mut self, cells: Vec<usize>) {
        let robot = self.pose.pose.position();
        let mut w = self.path_waypoints(&cells, robot);
        if let Some(&last) = cells.last() {
            w.push(self.grid.center(last));
        }
        self.waypoints = w;
        self.exploration_cells = cells;
        self.pursuit = None;
        self.replanned("covering ground");
    }
}
