//! The state machine (paper §VII-D…J, spec §1.8–1.9): one decision per cycle, returning the
//! motor powers; LED commands go to `self.leds`.
//!
//! Replanning triggers while exploring: the path is empty, the front distance is under the
//! obstacle limit, or the bumper is on. The known and optimistic paths of EXPLORING_FINAL_PATH
//! are recomputed only when a map cell changed state (same decisions as every cycle, for a
//! fraction of the cost).

use rato_types::{CellState, Point};

use crate::agent::{PathfinderAgent, Probe};
use crate::astar::astar_with_fallback;
use crate::controller::{rotate_toward, Pd};
use crate::flood_fill::nearest_unknown_with_fallback;
use crate::path::snap;
use crate::search::{moves, passable, Traverse};
use crate::state::AgentState;

/// Cycles between refreshes of the robot → objective distance used by the time-left check.
const TIME_CHECK_REFRESH: u32 = 10;

/// Consecutive bumped cycles after which a return leg replans from where the robot is.
const BUMP_STREAK_REPLAN: u32 = 8;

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
const LEG_CONTACT_LIMIT: u32 = 2;

/// Trips through weak walls (Traverse::Hopeful) allowed between two ordinary exploration goals.
const MAX_HOPEFUL_TRIPS: u32 = 2;

impl PathfinderAgent {
    /// Runs the current state's logic for one cycle.
    pub(crate) fn decide(&mut self) -> (f64, f64) {
        match self.state {
            AgentState::Stopped => (0.0, 0.0),
            AgentState::ExploringObjective => self.exploring_objective(),
            AgentState::ExploringFinalPath => self.exploring_final_path(),
            AgentState::ReturnToObjective => self.return_to_objective(),
            AgentState::PrepareToReturn => self.prepare_to_return(),
            AgentState::ReturnToStart => self.return_to_start(),
            AgentState::Finished | AgentState::TargetUnreachable => {
                self.leds.end = Some(true);
                (0.0, 0.0)
            }
        }
    }

    fn on_target(&self) -> bool {
        self.ground >= 0
    }

    /// The stuck guard: no 0.5 units of progress for `stuck_cycles` in an exploring state starts
    /// a look-around in place (more wall evidence), after which planning resumes.
    fn stuck(&mut self) -> bool {
        if self.config.probe_cycles > 0 && self.no_progress() {
            self.replanned("stuck: probing");
            self.probe = Some(Probe {
                cycles_left: self.config.probe_cycles,
                mark: false,
            });
            return true;
        }
        false
    }

    /// No 0.5 units of progress for `stuck_cycles` (0 disables); restarts the count when true.
    fn no_progress(&mut self) -> bool {
        let pos = self.pose.pose.position();
        if pos.distance(self.anchor.0) > 0.5 || self.probe.is_some() {
            self.anchor = (pos, self.time);
            return false;
        }
        let limit = self.config.stuck_cycles;
        if limit > 0 && self.time >= self.anchor.1 + limit {
            self.anchor = (pos, self.time);
            return true;
        }
        false
    }

    /// The stuck guard of the return legs: true (replan the path from where the robot is) after
    /// no progress for `stuck_cycles` — a robot wedged against a wall end by a stale waypoint
    /// list then gets a fresh one, with the corner rule of [`crate::path::waypoints`].
    fn stuck_returning(&mut self) -> bool {
        if !self.config.blocked_path_guard {
            return false;
        }
        let wedged = self.bump_streak >= BUMP_STREAK_REPLAN
            || self
                .config
                .contact_guard
                .is_some_and(|(window, count)| self.contacts_within(window) >= count);
        if !(wedged || self.no_progress()) {
            return false;
        }
        self.bump_streak = 0;
        self.replanned("stuck: replanning");
        true
    }

    /// Cycles with the bumper on among the last `window` (intermittent contacts count too).
    fn contacts_within(&self, window: u32) -> u32 {
        let since = self.time.saturating_sub(window);
        self.contact_times.iter().filter(|&&t| t > since).count() as u32
    }

    fn replan_trigger(&self) -> Option<&'static str> {
        if self.waypoints.is_empty() {
            Some("path empty")
        } else if self.bumped {
            Some("bumper")
        } else if self.front().is_some_and(|d| d < self.config.obstacle_limit) {
            Some("wall ahead")
        } else {
            None
        }
    }

    fn exploring_objective(&mut self) -> (f64, f64) {
        if self.on_target() {
            let cell = self.robot_cell();
            self.objective = Some(cell);
            self.objective_point = Some(self.pose.pose.position());
            self.waypoints.clear();
            self.probe = None;
            self.leds.visiting = Some(true);
            self.set_state(AgentState::ExploringFinalPath);
            return (0.0, 0.0);
        }
        self.stuck();
        if let Some(out) = self.probing() {
            return out;
        }
        self.blocked_ahead();
        if let Some(reason) = self.replan_trigger() {
            self.replanned(reason);
            let local = self.config.coverage_local_cells;
            if local > 0 {
                if let Some(cells) = self.coverage_path(local) {
                    self.take_coverage_path(cells);
                    return self.follow();
                }
            }
            let c = &self.config;
            let hopeful_left = self.hopeful_trips < MAX_HOPEFUL_TRIPS;
            let mode =
                if self.empty_floods >= self.config.unreachable_confirm_probes && hopeful_left {
                    Traverse::Hopeful
                } else {
                    Traverse::Optimistic
                };
            // With walls only on the lattice, only UNKNOWN cells inside a maze cell's core are
            // worth a trip: wall-slot cells are settled by seeing the faces.
            let (grid, square, cores) = (&self.grid, c.square_size, c.wall_lines_only);
            let goal_ok =
                |i: usize| !cores || !crate::mapping::near_lattice_line(grid.center(i), square);
            // A turn charge among nearly equal goals (flood_fill::Preference) was measured
            // worse (96.6 % against 99.4 % success for tuned; BENCH.md): nearest goal only.
            let found = nearest_unknown_with_fallback(
                &self.grid,
                mode,
                self.robot_cell(),
                c.explore_min_cost_cells,
                &c.flood_clearance_cells,
                c.clearance_relax_cells,
                &goal_ok,
                None,
                &mut self.scratch,
            );
            let found = match found {
                None => self
                    .coverage_path(u32::MAX)
                    .map(|cells| (cells, usize::MAX)),
                f => f,
            };
            match found {
                Some((cells, usize::MAX)) => {
                    self.take_coverage_path(cells);
                }
                None if self.empty_floods <= self.config.unreachable_confirm_probes => {
                    // Possibly a spurious wall ring (over-marked arcs): look around in place,
                    // which adds ground evidence, then try again.
                    self.empty_floods += 1;
                    self.waypoints.clear();
                    self.replanned("nothing to explore: looking around");
                    self.probe = Some(Probe {
                        cycles_left: self.config.probe_cycles.max(1),
                        mark: false,
                    });
                    return (0.0, 0.0);
                }
                None => {
                    self.waypoints.clear();
                    self.exploration_cells.clear();
                    self.replanned("nothing left to explore");
                    self.set_state(AgentState::TargetUnreachable);
                    self.leds.end = Some(true);
                    return (0.0, 0.0);
                }
                Some((cells, _)) => {
                    // A trip through weakly evidenced walls is counted (reset only by an
                    // ordinary goal), so an outer wall seen only from afar cannot send the robot
                    // round the perimeter forever.
                    if mode == Traverse::Hopeful {
                        self.hopeful_trips += 1;
                    } else {
                        self.hopeful_trips = 0;
                    }
                    self.empty_floods = 0;
                    self.take_exploration_path(cells)
                }
            }
        }
        self.follow()
    }

    /// Adopts a fine path to an exploration goal; an empty waypoint list (the goal lies in the
    /// robot's own maze cell) starts a probe instead of standing still.
    fn take_exploration_path(&mut self, cells: Vec<usize>) {
        let robot = self.pose.pose.position();
        self.waypoints = self.path_waypoints(&cells, robot);
        self.exploration_cells = cells;
        self.pursuit = None;
        if self.config.pursuit.is_some_and(|p| p.explore) && !self.waypoints.is_empty() {
            let path = self.pulled(&self.waypoints.clone());
            self.pursuit = Some(crate::pursuit::Pursuit::new(path));
        }
        if self.waypoints.is_empty() && self.config.probe_cycles > 0 {
            self.replanned("goal in own cell: probing");
            self.probe = Some(Probe {
                cycles_left: self.config.probe_cycles,
                mark: true,
            });
        }
    }

    /// Rotating in place to look at an exploration goal in the robot's own maze cell. When the
    /// look-around ends, UNKNOWN cells of that maze cell it could not see get a wall observation
    /// (unobservable from here, so assumed blocked) and planning resumes.
    fn probing(&mut self) -> Option<(f64, f64)> {
        let p = self.probe.as_mut()?;
        if p.cycles_left > 0 {
            p.cycles_left -= 1;
            let v = self.config.max_speed;
            return Some((-v, v));
        }
        let mark = p.mark;
        self.probe = None;
        self.waypoints.clear();
        if !mark {
            return Some((0.0, 0.0));
        }
        let centre = snap(self.pose.pose.position(), self.config.square_size);
        let half = self.config.square_size / 2.0;
        let cs = self.grid.cell_size();
        let n = (self.config.square_size / cs).round() as i32;
        for j in 0..n {
            for i in 0..n {
                let q = Point::new(
                    centre.x - half + (i as f64 + 0.5) * cs,
                    centre.y - half + (j as f64 + 0.5) * cs,
                );
                if let Some(idx) = self.grid.index_of(q) {
                    if self.grid.state(idx) == CellState::Unknown {
                        self.grid.add_wall(idx);
                    }
                }
            }
        }
        self.waypoints.clear();
        Some((0.0, 0.0))
    }

    /// Recomputes the known and optimistic objective → start paths if the map changed.
    fn refresh_paths(&mut self) {
        let Some(obj) = self.objective else { return };
        if self.paths_revision == Some(self.grid.revision()) {
            return;
        }
        self.paths_revision = Some(self.grid.revision());
        if self.config.prefer_known_paths {
            self.refresh_paths_prefer_known(obj);
            return;
        }
        let (cl, relax) = (
            &self.config.astar_clearance_cells,
            self.config.clearance_relax_cells,
        );
        let (g, s, start) = (&self.grid, &mut self.scratch, self.start_cell);
        self.known_cells =
            astar_with_fallback(g, obj, start, Traverse::Known, cl, relax, s).unwrap_or_default();
        self.unknown_cells = astar_with_fallback(g, obj, start, Traverse::Optimistic, cl, relax, s)
            .unwrap_or_default();
    }

    /// [`Self::refresh_paths`] in one search ([`crate::astar::astar_prefer_known`]): the
    /// optimistic path preferring known cells; when it is all GROUND it is also the known path
    /// (the best way back is proven), else the known path is left empty and the first UNKNOWN
    /// cell of the optimistic one is the next goal.
    fn refresh_paths_prefer_known(&mut self, obj: usize) {
        let (cl, relax) = (
            &self.config.astar_clearance_cells,
            self.config.clearance_relax_cells,
        );
        // Incremental: the current path stays the shortest optimistic one until a cell on it
        // stops being passable (a wall seen within its clearance) or a wall anywhere is undone
        // (which may open a shorter one); cells turning from UNKNOWN to GROUND only make it
        // cheaper. So the search reruns on those events alone, and the proof is re-read from
        // the path's cells every cycle.
        let removals = self.grid.wall_removals();
        let still_valid = self.final_path.as_ref().is_some_and(|(path, r, seen)| {
            *seen == removals
                && !path.is_empty()
                && path.iter().enumerate().all(|(k, &c)| {
                    let (x, y) = self.grid.xy(c);
                    let r = if (k as u32) < relax { 0 } else { *r };
                    k + 1 == path.len() || passable(&self.grid, x, y, Traverse::Optimistic, r)
                })
        });
        if !still_valid {
            let (g, s, start) = (&self.grid, &mut self.scratch, self.start_cell);
            self.final_path = cl.iter().find_map(|&r| {
                crate::astar::astar_prefer_known(g, obj, start, r, relax, s)
                    .map(|p| (p, r, removals))
            });
        }
        let g = &self.grid;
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
    fn known_return_length(&mut self) -> usize {
        let Some(obj) = self.objective else { return 0 };
        let (cl, relax) = (
            &self.config.astar_clearance_cells,
            self.config.clearance_relax_cells,
        );
        let (g, s, start) = (&self.grid, &mut self.scratch, self.start_cell);
        moves(
            &astar_with_fallback(g, obj, start, Traverse::Known, cl, relax, s).unwrap_or_default(),
        )
    }

    /// Known path from the robot to the objective.
    fn path_to_objective(&mut self) -> Vec<usize> {
        let Some(obj) = self.objective else {
            return Vec::new();
        };
        let (cl, relax) = (
            &self.config.astar_clearance_cells,
            self.config.clearance_relax_cells,
        );
        let from = self.robot_cell();
        astar_with_fallback(
            &self.grid,
            from,
            obj,
            Traverse::Known,
            cl,
            relax,
            &mut self.scratch,
        )
        .unwrap_or_default()
    }

    fn out_of_time(&mut self) -> bool {
        if self.sim_time == 0 {
            return false;
        }
        let stale = self
            .to_objective
            .is_none_or(|(t, _)| self.time >= t + TIME_CHECK_REFRESH);
        if stale {
            let n = moves(&self.path_to_objective());
            self.to_objective = Some((self.time, n));
            if self.config.prefer_known_paths {
                // The one-search test leaves the known path empty until it is proven: measure
                // the known way back here, at the time check's own pace.
                self.known_return_moves = self.known_return_length();
            }
        }
        let to_obj = self.to_objective.map_or(0, |(_, n)| n);
        let known = if self.config.prefer_known_paths && self.known_cells.is_empty() {
            self.known_return_moves
        } else {
            moves(&self.known_cells)
        };
        let required = (known + to_obj) as f64 / self.config.cells_per_square();
        let remaining = self.sim_time.saturating_sub(self.time) as f64;
        remaining / self.config.cycles_per_square < required
    }

    fn go_to_objective(&mut self, reason: &str) {
        self.replanned(reason);
        if let (Some(obj), Some(_)) = (self.objective, self.config.pursuit) {
            let end = self.objective_point;
            self.waypoints.clear();
            self.probe = None;
            self.leg_contacts = 0;
            self.pursue(obj, end);
            self.set_state(AgentState::ReturnToObjective);
            return;
        }
        let cells = self.path_to_objective();
        let robot = self.pose.pose.position();
        self.waypoints = self.path_waypoints(&cells, robot);
        self.exploration_cells = cells;
        self.probe = None;
        self.set_state(AgentState::ReturnToObjective);
    }

    fn exploring_final_path(&mut self) -> (f64, f64) {
        self.leds.visiting = Some(false);
        self.refresh_paths();
        if self.out_of_time() {
            self.go_to_objective("out of time");
            return self.follow();
        }
        let best =
            !self.known_cells.is_empty() && moves(&self.known_cells) <= moves(&self.unknown_cells);
        if best || (self.known_cells.is_empty() && self.unknown_cells.is_empty()) {
            self.settle += 1;
            if self.settle >= self.config.settle_cycles {
                self.go_to_objective("best path known");
                return self.follow();
            }
            return (0.0, 0.0);
        }
        self.settle = 0;
        self.stuck();
        if let Some(out) = self.probing() {
            return out;
        }
        self.blocked_ahead();
        if let Some(reason) = self.replan_trigger() {
            self.replanned(reason);
            let goal = self
                .unknown_cells
                .iter()
                .copied()
                .find(|&c| self.grid.state(c) == CellState::Unknown);
            if let Some(goal) = goal {
                let (cl, relax) = (
                    &self.config.astar_clearance_cells,
                    self.config.clearance_relax_cells,
                );
                let from = self.robot_cell();
                let found = astar_with_fallback(
                    &self.grid,
                    from,
                    goal,
                    Traverse::Optimistic,
                    cl,
                    relax,
                    &mut self.scratch,
                );
                match found {
                    Some(cells) => self.take_exploration_path(cells),
                    None => self.waypoints.clear(),
                }
            }
        }
        self.follow()
    }

    fn return_to_objective(&mut self) -> (f64, f64) {
        if self.on_target() && self.config.pursuit.is_some() {
            // Brake first: at speed the robot would coast out of the target area, and the
            // simulator counts a return only if the ReturningLed comes on inside it.
            let (l, r) = self.pose.outputs();
            if (l + r).abs() / 2.0 > ARRIVAL_SPEED {
                return (0.0, 0.0);
            }
            self.replanned("on target: any-angle return planned");
            self.leg_contacts = 0;
            self.pursue(self.start_cell, Some(Point::new(0.0, 0.0)));
            self.return_waypoints = self
                .pursuit
                .as_ref()
                .map(|p| p.path().to_vec())
                .unwrap_or_default();
            self.set_state(AgentState::PrepareToReturn);
            return self.prepare_to_return();
        }
        if self.config.pursuit.is_some() && self.leg_contacts < LEG_CONTACT_LIMIT {
            let obj = self.objective.unwrap_or(self.start_cell);
            let end = self.objective_point;
            self.look_round_target();
            return self.pursue_leg(obj, end);
        }
        if self.on_target() {
            let (cl, relax) = (
                &self.config.astar_clearance_cells,
                self.config.clearance_relax_cells,
            );
            let obj = self.objective.unwrap_or_else(|| self.robot_cell());
            let cells = astar_with_fallback(
                &self.grid,
                obj,
                self.start_cell,
                Traverse::Known,
                cl,
                relax,
                &mut self.scratch,
            )
            .unwrap_or_default();
            let robot = self.pose.pose.position();
            self.return_waypoints = self.path_waypoints(&cells, robot);
            self.known_cells = cells;
            self.waypoints = self.return_waypoints.clone();
            self.set_state(AgentState::PrepareToReturn);
            return self.prepare_to_return();
        }
        if let Some(obj) = self.objective {
            if self.blocked_ahead() || self.stuck_returning() {
                self.replan_known_to(obj);
            }
        }
        if self.waypoints.is_empty() {
            if let Some(p) = self.objective_point {
                return self.pd.follow(self.pose.pose, p, &self.config);
            }
        }
        self.follow()
    }

    fn prepare_to_return(&mut self) -> (f64, f64) {
        if self.config.pursuit.is_some() && !self.on_target() {
            // Drifted off the target while turning: back to it before the ReturningLed.
            self.replanned("off target: back to it");
            self.pursuit = None;
            self.set_state(AgentState::ReturnToObjective);
            return (0.0, 0.0);
        }
        let pc = self.config.pursuit.unwrap_or_default();
        let robot = self.pose.pose.position();
        let aim = match self.pursuit.as_mut() {
            Some(p) => p.goal(robot, &pc),
            None => self.waypoints.first().copied(),
        };
        let Some(first) = aim else {
            self.leds.returning = Some(true);
            self.set_state(AgentState::ReturnToStart);
            return (0.0, 0.0);
        };
        let (l, r, done) = rotate_toward(self.pose.pose, first, &self.config);
        // swift: the ground sensor must have fired in the last two Measures too (a real-time
        // client may act on a stale one while the robot still drifts).
        let settled = self.config.pursuit.is_none() || self.ground_streak >= 2;
        if done && settled {
            self.leds.returning = Some(true);
            self.set_state(AgentState::ReturnToStart);
        }
        (l, r)
    }

    fn return_to_start(&mut self) -> (f64, f64) {
        self.leds.returning = Some(true);
        let home = Point::new(0.0, 0.0);
        if self.pose.pose.position().distance(home) < self.config.home_reached {
            self.waypoints.clear();
            self.set_state(AgentState::Finished);
            self.leds.end = Some(true);
            return (0.0, 0.0);
        }
        if self.config.pursuit.is_some() && self.leg_contacts < LEG_CONTACT_LIMIT {
            return self.pursue_leg(self.start_cell, Some(home));
        }
        if self.blocked_ahead() || self.stuck_returning() {
            self.replan_known_to(self.start_cell);
            self.return_waypoints = self.waypoints.clone();
        }
        if self.waypoints.is_empty() {
            return self.pd.follow(self.pose.pose, home, &self.config);
        }
        self.follow()
    }

    /// Plans the any-angle path over known cells (else optimistic ones) from the robot to
    /// `goal`, ending at `end` (default: the goal cell's centre), and follows it from now on.
    fn pursue(&mut self, goal: usize, end: Option<Point>) {
        if self.config.pursuit.is_none() {
            return;
        }
        let cells = self.known_else_optimistic_to(goal);
        let robot = self.pose.pose.position();
        let points = if self.config.wall_lines_only {
            self.path_waypoints(&cells, robot)
        } else {
            crate::path::centres(&self.grid, &cells)
        };
        let mut path = self.pulled(&points);
        if let (Some(e), Some(last)) = (end, path.last_mut()) {
            *last = e;
        }
        if path.len() < 2 {
            path = vec![robot, end.unwrap_or(self.grid.center(goal))];
        }
        self.exploration_cells = cells;
        self.pursuit = Some(crate::pursuit::Pursuit::new(path));
    }

    /// The any-angle path from the robot through `points` (maze-cell centres in a lattice maze,
    /// else grid-cell centres), pulled taut ([`crate::smooth::pull`]).
    fn pulled(&self, points: &[Point]) -> Vec<Point> {
        let pc = self.config.pursuit.unwrap_or_default();
        let robot = self.pose.pose.position();
        let posts = self.config.wall_lines_only.then_some(crate::smooth::Posts {
            square: self.config.square_size,
            clearance: pc.post_clearance,
        });
        // In a lattice maze the fallback points are maze-cell centres joined by lattice moves
        // (safe to drive between, whatever the evidence grid says about wall ends).
        let points = if posts.is_some() {
            let mut centres = vec![crate::path::snap(robot, self.config.square_size)];
            centres.extend_from_slice(points);
            crate::smooth::with_midpoints(&crate::smooth::orthogonal(&self.grid, &centres))
        } else {
            points.to_vec()
        };
        crate::smooth::pull(&self.grid, &points, robot, pc.clearance, posts)
    }

    /// At the end of the leg back to the target without the ground sensor firing (the pose
    /// error put the robot beside the spot where it fired): visit points round that spot, one
    /// after the other, until it fires.
    fn look_round_target(&mut self) {
        let (Some(spot), Some(p)) = (self.objective_point, self.pursuit.as_ref()) else {
            return;
        };
        let robot = self.pose.pose.position();
        if !p.end().is_some_and(|e| e.distance(robot) < TARGET_REACHED) {
            return;
        }
        self.target_probes += 1;
        let k = self.target_probes;
        let ring = 1 + (k - 1) / TARGET_PROBE_POINTS;
        let a =
            (k % TARGET_PROBE_POINTS) as f64 * std::f64::consts::TAU / TARGET_PROBE_POINTS as f64;
        let r = (TARGET_PROBE_RADIUS * ring as f64).min(1.0);
        let aim = Point::new(spot.x + r * libm::cos(a), spot.y + r * libm::sin(a));
        self.replanned("target not under the robot: looking round it");
        self.pursuit = Some(crate::pursuit::Pursuit::new(vec![robot, aim]));
    }

    /// One cycle of a pursuit leg toward `goal` (`end`): replans after a contact (at most every
    /// few cycles) or when stuck, and drives the pursuit follower.
    fn pursue_leg(&mut self, goal: usize, end: Option<Point>) -> (f64, f64) {
        let pc = self.config.pursuit.unwrap_or_default();
        let contact = self.bumped && self.time >= self.contact_replan + CONTACT_REPLAN_CYCLES;
        if self.pursuit.is_none() || contact || self.stuck_returning() {
            if contact {
                self.contact_replan = self.time;
                self.leg_contacts += 1;
                if self.leg_contacts >= LEG_CONTACT_LIMIT {
                    // Tight spot: the rest of this leg on cell-centre waypoints.
                    self.replanned("contacts: back to cell-centre waypoints");
                    self.pursuit = None;
                    self.replan_known_to(goal);
                    if self.state == AgentState::ReturnToStart {
                        self.return_waypoints = self.waypoints.clone();
                    }
                    return self.follow();
                }
                self.replanned("contact: any-angle path replanned");
            }
            self.pursue(goal, end);
            if self.state == AgentState::ReturnToStart {
                self.return_waypoints = self
                    .pursuit
                    .as_ref()
                    .map(|p| p.path().to_vec())
                    .unwrap_or_default();
            }
        }
        let (pose, out) = (self.pose.pose, self.pose.outputs());
        // The leg to the target slows down at its end (the target is small); home is reached
        // at speed.
        let arrive = self.state == AgentState::ReturnToObjective;
        self.pursuit
            .as_mut()
            .and_then(|p| p.command(pose, out, &pc, arrive))
            .unwrap_or((0.0, 0.0))
    }

    /// An exploration leg driven by the pursuit (profile `swift`): the waypoints stay the leg's
    /// record (replan triggers look at them) and are emptied when the pulled path's end is
    /// reached. `None` when no exploration pursuit is active.
    fn follow_exploration_pursuit(&mut self) -> Option<(f64, f64)> {
        let exploring = matches!(
            self.state,
            AgentState::ExploringObjective | AgentState::ExploringFinalPath
        );
        if !exploring || self.waypoints.is_empty() {
            return None;
        }
        let pc = self.config.pursuit?;
        let (pose, out) = (self.pose.pose, self.pose.outputs());
        let p = self.pursuit.as_mut()?;
        if p.end()?.distance(pose.position()) < self.config.waypoint_reached {
            self.waypoints.clear();
            self.pursuit = None;
            return None;
        }
        p.command(pose, out, &pc, false)
    }

    /// Follows the waypoint list with the PD controller, popping reached waypoints.
    pub(crate) fn follow(&mut self) -> (f64, f64) {
        let pos = self.pose.pose.position();
        if let Some(cmd) = self.follow_exploration_pursuit() {
            return cmd;
        }
        while let Some(&w) = self.waypoints.first() {
            if pos.distance(w) < self.config.waypoint_reached {
                self.waypoints.remove(0);
                if self.config.reset_derivative {
                    self.pd = Pd::default();
                }
            } else {
                break;
            }
        }
        match self.waypoints.first() {
            Some(&w) if self.wall_between(w) => {
                // Never drive on into a wall the front sensor sees across the waypoint: turn
                // in place (or wait for the replan) instead.
                let (l, r) = self.pd.follow(self.pose.pose, w, &self.config);
                let spin = (r - l) / 2.0;
                (-spin, spin)
            }
            Some(&w) => self.pd.follow(self.pose.pose, w, &self.config),
            None => (0.0, 0.0),
        }
    }
}
