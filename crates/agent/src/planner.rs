//! The [`Planner`]: search scratch, the planned paths and what they were planned on, and the
//! replan log. Its searches read the [`Belief`]; the behaviour states ask it for paths.

use rato_types::{CellState, Point};

use crate::astar::astar_with_fallback;
use crate::belief::Belief;
use crate::config::AgentConfig;
use crate::flood_fill::nearest_uncovered;
use crate::occupancy::GridShift;
use crate::search::{moves, passable, SearchScratch, Traverse};

/// Cycles between refreshes of the robot → objective distance used by the time-left check.
const TIME_CHECK_REFRESH: u32 = 10;
/// Cycles between refreshes of swift's known objective → start length in the time-left check.
/// It changes only as the map does, far slower than the robot's own distance, and one search
/// of the whole known map every 10 cycles was a third of swift's thinking after the visit
/// (BENCH.md); 50 cycles of staleness is under 1 % of a 12 000-cycle budget.
const KNOWN_RETURN_REFRESH: u32 = 50;

/// The planner's state.
#[derive(Debug, Clone, Default)]
pub struct Planner {
    /// Search buffers, and the search window of this cycle.
    pub scratch: SearchScratch,
    /// Cells of the path being driven (exploration legs, legs back to the target).
    pub exploration_cells: Vec<usize>,
    /// The known objective → start path.
    pub known_cells: Vec<usize>,
    /// The optimistic objective → start path.
    pub unknown_cells: Vec<usize>,
    /// The return path's points (drawn; the PD fallback drives it).
    pub return_waypoints: Vec<Point>,
    /// Map revision the known and optimistic paths were planned on.
    paths_revision: Option<u64>,
    /// (time, moves) of the last robot → objective distance (time-left check).
    to_objective: Option<(u32, usize)>,
    /// swift's objective → start path preferring known cells, with the clearance it was found
    /// with and the grid's wall-removal count then (see `refresh_paths_prefer_known`).
    final_path: Option<(Vec<usize>, usize, u64)>,
    /// Moves of the known way back (swift's one-search test), and when they were measured.
    known_return_moves: usize,
    known_return_at: Option<u32>,
    /// Replans so far.
    pub replans: u64,
    /// Why the agent last replanned.
    pub last_replan_reason: String,
}

impl Planner {
    /// Bounds this cycle's searches to the observed map plus
    /// [`crate::config::PlanningConfig::search_margin_cells`].
    pub fn begin_cycle(&mut self, b: &Belief, c: &AgentConfig) {
        self.scratch.window = c
            .planning
            .search_margin_cells
            .and_then(|m| b.grid.observed_window(m));
    }

    /// The grid grew: the kept paths' cell indices move with it.
    pub fn remap(&mut self, shift: &GridShift) {
        shift.apply_all(&mut self.exploration_cells);
        shift.apply_all(&mut self.known_cells);
        shift.apply_all(&mut self.unknown_cells);
        if let Some((path, _, _)) = self.final_path.as_mut() {
            shift.apply_all(path);
        }
    }

    /// Logs a replan.
    pub fn replanned(&mut self, reason: &str) {
        self.replans += 1;
        if self.last_replan_reason != reason {
            self.last_replan_reason.clear();
            self.last_replan_reason.push_str(reason);
        }
    }

    /// A* with this profile's clearances from `from` to `to`.
    pub fn astar(
        &mut self,
        b: &Belief,
        c: &AgentConfig,
        from: usize,
        to: usize,
        t: Traverse,
    ) -> Option<Vec<usize>> {
        let (cl, relax) = (
            &c.planning.astar_clearance_cells,
            c.planning.clearance_relax_cells,
        );
        astar_with_fallback(&b.grid, from, to, t, cl, relax, &mut self.scratch)
    }

    /// The known path from the robot to `goal`, else the optimistic one, else empty.
    pub fn known_else_optimistic_to(
        &mut self,
        b: &Belief,
        c: &AgentConfig,
        goal: usize,
    ) -> Vec<usize> {
        let from = b.robot_cell();
        [Traverse::Known, Traverse::Optimistic]
            .into_iter()
            .find_map(|t| self.astar(b, c, from, goal, t))
            .unwrap_or_default()
    }

    /// Known path from the robot to the objective.
    pub fn path_to_objective(&mut self, b: &Belief, c: &AgentConfig) -> Vec<usize> {
        let Some(obj) = b.objective else {
            return Vec::new();
        };
        self.astar(b, c, b.robot_cell(), obj, Traverse::Known)
            .unwrap_or_default()
    }

    /// Recomputes the known and optimistic objective → start paths if the map changed.
    pub fn refresh_paths(&mut self, b: &Belief, c: &AgentConfig) {
        let Some(obj) = b.objective else { return };
        if self.paths_revision == Some(b.grid.revision()) {
            return;
        }
        self.paths_revision = Some(b.grid.revision());
        if c.planning.prefer_known_paths {
            self.refresh_paths_prefer_known(b, c, obj);
            return;
        }
        let start = b.start_cell;
        self.known_cells = self
            .astar(b, c, obj, start, Traverse::Known)
            .unwrap_or_default();
        self.unknown_cells = self
            .astar(b, c, obj, start, Traverse::Optimistic)
            .unwrap_or_default();
    }

    /// [`Self::refresh_paths`] in one search ([`crate::astar::astar_prefer_known`]): the
    /// optimistic path preferring known cells; when it is all GROUND it is also the known path
    /// (the best way back is proven), else the known path is left empty and the first UNKNOWN
    /// cell of the optimistic one is the next goal.
    fn refresh_paths_prefer_known(&mut self, b: &Belief, c: &AgentConfig, obj: usize) {
        let (cl, relax) = (
            &c.planning.astar_clearance_cells,
            c.planning.clearance_relax_cells,
        );
        let g = &b.grid;
        // Incremental: the current path stays the shortest optimistic one until a cell on it
        // stops being passable (a wall seen within its clearance) or a wall anywhere is undone
        // (which may open a shorter one); cells turning from UNKNOWN to GROUND only make it
        // cheaper. So the search reruns on those events alone, and the proof is re-read from
        // the path's cells every cycle.
        let removals = g.wall_removals();
        let still_valid = self.final_path.as_ref().is_some_and(|(path, r, seen)| {
            *seen == removals
                && !path.is_empty()
                && path.iter().enumerate().all(|(k, &cell)| {
                    let (x, y) = g.xy(cell);
                    let r = if (k as u32) < relax { 0 } else { *r };
                    k + 1 == path.len() || passable(g, x, y, Traverse::Optimistic, r)
                })
        });
        if !still_valid {
            let (s, start) = (&mut self.scratch, b.start_cell);
            self.final_path = cl.iter().find_map(|&r| {
                crate::astar::astar_prefer_known(g, obj, start, r, relax, s)
                    .map(|p| (p, r, removals))
            });
        }
        let path = self
            .final_path
            .as_ref()
            .map(|(p, _, _)| p.clone())
            .unwrap_or_default();
        let proven = !path.is_empty() && path.iter().all(|&c| g.state(c) != CellState::Unknown);
        self.known_cells = if proven { path.clone() } else { Vec::new() };
        self.unknown_cells = path;
    }

    /// Moves of the known objective → start path (0 when there is none).
    fn known_return_length(&mut self, b: &Belief, c: &AgentConfig) -> usize {
        let Some(obj) = b.objective else { return 0 };
        moves(
            &self
                .astar(b, c, obj, b.start_cell, Traverse::Known)
                .unwrap_or_default(),
        )
    }

    /// The time-left check (paper §VII-G): whether the cycles left no longer cover the known
    /// way to the objective and back, at [`crate::config::PlanningConfig::cycles_per_square`].
    pub fn out_of_time(&mut self, b: &Belief, c: &AgentConfig, now: u32) -> bool {
        if b.sim_time == 0 {
            return false;
        }
        let stale = self
            .to_objective
            .is_none_or(|(t, _)| now >= t + TIME_CHECK_REFRESH);
        if stale {
            let n = moves(&self.path_to_objective(b, c));
            self.to_objective = Some((now, n));
            let due = self
                .known_return_at
                .is_none_or(|t| now >= t + KNOWN_RETURN_REFRESH);
            if c.planning.prefer_known_paths && due {
                // The one-search test leaves the known path empty until it is proven: measure
                // the known way back here, at its own slower pace.
                self.known_return_moves = self.known_return_length(b, c);
                self.known_return_at = Some(now);
            }
        }
        let to_obj = self.to_objective.map_or(0, |(_, n)| n);
        let known = if c.planning.prefer_known_paths && self.known_cells.is_empty() {
            self.known_return_moves
        } else {
            moves(&self.known_cells)
        };
        let required = (known + to_obj) as f64 / c.cells_per_square();
        let remaining = b.sim_time.saturating_sub(now) as f64;
        remaining / c.planning.cycles_per_square < required
    }

    /// Ground coverage (fix, see [`crate::config::AgentConfig::coverage`]): the ground sensor has a footprint
    /// (it fires only while the robot centre is within 0.5 of the target centre), so a target
    /// off the maze-cell centres (micromouse: on the central post point of the goal area) is
    /// found only if the robot centre passes over it. The path to the nearest uncovered cell
    /// the robot centre can reach within `max_cost` (`u32::MAX`: anywhere; otherwise only
    /// *enclosed* vertices, small rooms such as a micromouse goal area, count).
    pub fn coverage_path(
        &mut self,
        b: &Belief,
        c: &AgentConfig,
        max_cost: u32,
    ) -> Option<Vec<usize>> {
        if !c.coverage.enabled || b.covered.is_empty() {
            return None;
        }
        let (grid, covered, w) = (&b.grid, &b.covered, b.grid.width());
        let gc = c.coverage.goal_clearance_cells;
        let (vertices, square) = (c.coverage.vertices_only, c.mapping.square_size);
        let near_vertex = |p: Point| {
            let half = square / 2.0;
            let off = |v: f64| (v - half - libm::round((v - half) / square) * square).abs();
            off(p.x) <= 0.25 && off(p.y) <= 0.25
        };
        let local = max_cost != u32::MAX;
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
            b.robot_cell(),
            c.coverage.path_clearance_cells,
            c.planning.clearance_relax_cells,
            max_cost,
            &goal,
            &mut self.scratch,
        )
    }
}
