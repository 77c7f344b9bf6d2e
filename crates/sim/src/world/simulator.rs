//! The [`Simulator`]: robots in one lab, stepped one cycle at a time in the order of spec §2.4
//! (actions → motion → collisions → commit → sensors → scores → measures → states).

use super::robot::Robot;
use super::sensor::compass::official_gps_offset;
use super::sensor::ground::target_at;
use super::shortest_path::PathGraph;
use super::wall_geometry::WallSet;
use super::{RegisterError, RobotId, RobotState, RobotStats, RobotTruth, SimState};
use crate::course::{CourseReference, ReferenceKind};
use crate::format::Maze;
use crate::world::score::{next_state, ScoreInput};
use rato_types::{Actions, Grid, Lab, Measures, Point, Pose, RobotSpec, SimParams};
use std::cell::OnceCell;

/// A CiberRato simulation: one lab, its grid, parameters, a seed, and the robots.
#[derive(Debug, Clone)]
pub struct Simulator {
    pub(super) maze: Maze,
    seed: u64,
    pub(super) walls: WallSet,
    pub(super) state: SimState,
    pub(super) time: u32,
    pub(super) robots: Vec<Option<Robot>>,
    pub(super) queued: Vec<Vec<Actions>>,
    pub(super) measures: Vec<Measures>,
    pub(super) said: Vec<(RobotId, String)>,
    pub(super) gps_offset: Point,
    graph: OnceCell<PathGraph>,
}

impl Simulator {
    /// A simulator for `maze` (lab, grid, parameters), seeded with `seed`; state Stopped, no
    /// robots. Wall geometry is precomputed here once.
    pub fn new(maze: &Maze, seed: u64) -> Self {
        Self::from_parts(
            maze.lab.clone(),
            maze.grid.clone(),
            maze.params.clone(),
            seed,
        )
    }

    /// [`new`](Self::new) from the parts.
    pub fn from_parts(lab: Lab, grid: Grid, params: SimParams, seed: u64) -> Self {
        let n = grid.positions.len();
        let walls = WallSet::new(&lab);
        Self {
            maze: Maze { lab, grid, params },
            seed,
            walls,
            state: SimState::Stopped,
            time: 0,
            robots: vec![None; n],
            queued: vec![Vec::new(); n],
            measures: vec![Measures::default(); n],
            said: Vec::new(),
            gps_offset: official_gps_offset(),
            graph: OnceCell::new(),
        }
    }

    /// The maze (lab, grid, parameters) being simulated.
    pub fn maze(&self) -> &Maze {
        &self.maze
    }

    /// The lab.
    pub fn lab(&self) -> &Lab {
        &self.maze.lab
    }

    /// The start grid.
    pub fn grid(&self) -> &Grid {
        &self.maze.grid
    }

    /// The parameters.
    pub fn params(&self) -> &SimParams {
        &self.maze.params
    }

    /// The run seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Replace the GPS offset (default: the official first-run offset, see
    /// [`official_gps_offset`]). Applies to readings from the next cycle on.
    pub fn set_gps_offset(&mut self, offset: Point) {
        self.gps_offset = offset;
    }

    /// Register a robot at the next free grid position.
    pub fn register(&mut self, spec: &RobotSpec) -> Result<RobotId, RegisterError> {
        let free = self.robots.iter().position(|r| r.is_none());
        match free {
            Some(i) => self.register_at(spec, i as u32 + 1),
            None => Err(RegisterError::GridFull {
                positions: self.robots.len(),
            }),
        }
    }

    /// Register a robot at grid position `position` (1-based). Its first Measures (time 0) are
    /// available at once, as after the official simulator's next stopped step.
    pub fn register_at(
        &mut self,
        spec: &RobotSpec,
        position: u32,
    ) -> Result<RobotId, RegisterError> {
        let n = self.robots.len();
        let idx = position
            .checked_sub(1)
            .map(|i| i as usize)
            .filter(|&i| i < n);
        let Some(idx) = idx else {
            return Err(RegisterError::NoSuchPosition {
                position,
                positions: n,
            });
        };
        if self.robots[idx].is_some() {
            return Err(RegisterError::PositionTaken(position));
        }
        let gp = self.maze.grid.positions[idx];
        // cbPosition::setDegDirection: (d·π)/180, not normalised.
        let start = Pose::new(
            gp.position.x,
            gp.position.y,
            (gp.heading_deg * std::f64::consts::PI) / 180.0,
        );
        let robot = Robot::new(
            position,
            &spec.name,
            start,
            spec.ir_angles_deg,
            &self.maze.params,
            &self.maze.lab,
            self.seed,
        );
        self.robots[idx] = Some(robot);
        self.update_sensors_of(idx);
        self.measures[idx] = self.build_measures(idx);
        Ok(position)
    }

    /// Remove a robot (the viewer's `Removed="Yes"`): it stops moving, sensing and scoring.
    pub fn remove(&mut self, id: RobotId) {
        if let Some(r) = self.slot_mut(id) {
            r.removed = true;
            r.state = RobotState::Removed;
        }
    }

    /// Free the grid position of a [`remove`](Self::remove)d robot so that a later registration
    /// can take it (the official simulator never frees it; `ratolab serve` does). Afterwards
    /// `id` is unregistered: read its truth and statistics before. No-op unless it was removed.
    pub fn release(&mut self, id: RobotId) {
        let Some(i) = id.checked_sub(1).map(|i| i as usize) else {
            return;
        };
        if self
            .robots
            .get(i)
            .is_some_and(|r| r.as_ref().is_some_and(|r| r.removed))
        {
            self.robots[i] = None;
            self.queued[i].clear();
            self.measures[i] = Measures::default();
        }
    }

    /// Start (or resume) the run: the next [`step`](Self::step) is a running cycle. Only from
    /// Stopped. (The official simulator handles Start inside a step and runs from the next
    /// one; the stopped step in between only refreshes the sensors.)
    pub fn start(&mut self) {
        if self.state == SimState::Stopped {
            self.state = SimState::Running;
            self.update_robot_states();
        }
    }

    /// Pause the run: following steps only refresh sensors. Only from Running.
    pub fn stop(&mut self) {
        if self.state == SimState::Running {
            self.state = SimState::Stopped;
            self.update_robot_states();
        }
    }

    /// Simulator state.
    pub fn state(&self) -> SimState {
        self.state
    }

    /// Current cycle (`Time` of the last Measures).
    pub fn time(&self) -> u32 {
        self.time
    }

    /// Queue an Actions message for robot `id`; every queued message is applied, in order,
    /// at the start of the next step (for each field the last value wins).
    pub fn queue_actions(&mut self, id: RobotId, actions: Actions) {
        if let Some(q) = id
            .checked_sub(1)
            .and_then(|i| self.queued.get_mut(i as usize))
        {
            q.push(actions);
        }
    }

    /// One cycle, in the order of spec §2.4.
    pub fn step(&mut self) {
        let max_req = self.maze.params.n_requests_per_cycle;
        for (i, slot) in self.robots.iter_mut().enumerate() {
            let queued = std::mem::take(&mut self.queued[i]);
            if let Some(r) = slot {
                r.reset_cycle_inputs();
                for a in &queued {
                    r.apply(a, max_req);
                }
            }
        }
        if self.state == SimState::Running {
            self.time += 1;
            self.next_positions();
            self.check_collisions();
            self.commit();
            self.update_sensors();
            self.update_scores();
        } else {
            self.update_sensors();
        }
        self.said = self
            .robots
            .iter()
            .flatten()
            .filter(|r| !r.removed && !r.say.is_empty())
            .map(|r| (r.id, r.say.clone()))
            .collect();
        for i in 0..self.robots.len() {
            if self.robots[i].as_ref().is_some_and(|r| !r.removed) {
                self.measures[i] = self.build_measures(i);
            }
        }
        if self.maze.params.sim_time > 0 && self.time >= self.maze.params.sim_time {
            self.state = SimState::Finished;
        }
        self.update_robot_states();
    }

    /// What robot `id` is sent after the last cycle (requests, latency and switches honoured).
    /// Default measures for an unknown id.
    pub fn measures(&self, id: RobotId) -> Measures {
        id.checked_sub(1)
            .and_then(|i| self.measures.get(i as usize))
            .cloned()
            .unwrap_or_default()
    }

    /// Ground truth about robot `id`. Panics on an id that was never registered (a caller bug);
    /// see [`try_robot`](Self::try_robot) for ids from outside.
    pub fn robot(&self, id: RobotId) -> RobotTruth {
        self.try_robot(id)
            .unwrap_or_else(|| panic!("robot {id} is not registered"))
    }

    /// Ground truth about robot `id`, or `None` for an id that was never registered.
    pub fn try_robot(&self, id: RobotId) -> Option<RobotTruth> {
        let r = self.slot(id)?;
        Some(RobotTruth {
            id: r.id,
            name: r.name.clone(),
            pose: r.pose,
            start: r.start,
            collided: r.collided(),
            collided_wall: r.collision_wall,
            collided_robot: r.collision_robot,
            collisions: r.score.collisions,
            state: r.state,
            leds: r.leds,
            ir_angles: r.ir_angles,
            ir_values: r.ir_values,
            ir_distances: r.ir_distances,
            motor_inputs: [r.motors[0].input(), r.motors[1].input()],
            motor_outputs: [r.motors[0].output(), r.motors[1].output()],
            gps_offset: self.gps_offset,
        })
    }

    /// The reference `mapping.out` (mode 2) or `planning.out` (mode 3) robot `id`'s start
    /// produced at Time 0, as the official simulator writes it then; `None` in other modes,
    /// before the start, or for an unknown id.
    pub fn course_reference(&self, id: RobotId) -> Option<&CourseReference> {
        self.slot(id)?.score.reference.as_deref()
    }

    /// Statistics and score of robot `id`. Panics on an id that was never registered; see
    /// [`try_stats`](Self::try_stats).
    pub fn stats(&self, id: RobotId) -> RobotStats {
        self.try_stats(id)
            .unwrap_or_else(|| panic!("robot {id} is not registered"))
    }

    /// Statistics and score of robot `id`, or `None` for an id that was never registered.
    pub fn try_stats(&self, id: RobotId) -> Option<RobotStats> {
        let r = self.slot(id)?;
        let s = &r.score;
        let lower = if s.return_start_cycle.is_some() && s.dist_at_arrival.is_finite() {
            Some(s.dist_at_arrival)
        } else {
            *r.target_to_start.get_or_init(|| {
                let t = self.maze.lab.targets.first()?;
                self.path_distance_from(t.center, r.start.position())
            })
        };
        let visited = !s.visited.is_empty() && s.all_visited();
        let sim_time = self.maze.params.sim_time;
        let in_time = s
            .finish_cycle
            .is_some_and(|f| sim_time == 0 || f <= sim_time);
        Some(RobotStats {
            score: s.score,
            visited,
            visited_targets: s.visited.clone(),
            arrival_cycle: s.arrival_cycle,
            return_start_cycle: s.return_start_cycle,
            finish_cycle: s.finish_cycle,
            return_cycles: s
                .finish_cycle
                .zip(s.return_start_cycle)
                .map(|(f, b)| f.saturating_sub(b)),
            collisions: s.collisions,
            returned: s.returned,
            success: visited && s.returned && in_time,
            return_distance_lower_bound: lower,
            return_cycles_lower_bound: lower.map(|d| d / rato_types::MAX_MOTOR_POWER),
            arrival_time: s.arrival_time,
            returning_time: s.returning_time,
            state: r.state,
        })
    }

    /// Messages said in the last cycle, robot id order (for the network layer).
    pub fn said(&self) -> Vec<(RobotId, String)> {
        self.said.clone()
    }

    /// Ids of the registered robots, ascending (removed ones included).
    pub fn robot_ids(&self) -> Vec<RobotId> {
        self.robots.iter().flatten().map(|r| r.id).collect()
    }

    /// The shortest-path graph of this lab (built on first use).
    pub fn path_graph(&self) -> &PathGraph {
        self.graph
            .get_or_init(|| PathGraph::new(&self.maze.lab, rato_types::ROBOT_RADIUS))
    }

    /// Shortest disc-path distance between two points of this lab, if reachable.
    pub fn path_distance_from(&self, from: Point, to: Point) -> Option<f64> {
        self.path_graph().distance(from, to)
    }

    pub(super) fn slot(&self, id: RobotId) -> Option<&Robot> {
        id.checked_sub(1)
            .and_then(|i| self.robots.get(i as usize))
            .and_then(|r| r.as_ref())
    }

    fn slot_mut(&mut self, id: RobotId) -> Option<&mut Robot> {
        id.checked_sub(1)
            .and_then(|i| self.robots.get_mut(i as usize))
            .and_then(|r| r.as_mut())
    }

    fn update_scores(&mut self) {
        let now = self.time;
        let (graph, lab, params) = (&self.graph, &self.maze.lab, &self.maze.params);
        for r in self.robots.iter_mut().flatten() {
            let start = r.start.position();
            let pos = r.pose.position();
            let inp = ScoreInput {
                state: r.state,
                leds: r.leds,
                received_returning: r.received_returning,
                collided_wall: r.collision_wall,
                collided_robot: r.collision_robot,
                target: target_at(&lab.targets, pos),
                now,
                sim_time: params.sim_time,
                cell: ((pos.x / 2.0) as i64, (pos.y / 2.0) as i64),
                params,
            };
            // Built only when a score term needs a path distance (the return phase). Where the
            // graph finds no path (a point the sampled graph cannot reach), the straight-line
            // distance stands in: a lower bound that keeps the score finite.
            let mut dist = || {
                let g = graph.get_or_init(|| PathGraph::new(lab, rato_types::ROBOT_RADIUS));
                g.distance(start, pos)
                    .unwrap_or_else(|| start.distance(pos))
            };
            r.score.update(&inp, &mut dist);
        }
    }

    fn update_robot_states(&mut self) {
        let sim_stopped = self.state == SimState::Stopped;
        let now = self.time;
        let mode = self.maze.params.scoring_mode;
        let first_running = self.state == SimState::Running && now == 0;
        for i in 0..self.robots.len() {
            let Some(r) = self.robots[i].as_mut() else {
                continue;
            };
            let pos = r.pose.position();
            let on_target_all =
                target_at(&self.maze.lab.targets, pos).is_some() && r.score.all_visited();
            let before = r.state;
            let after = next_state(
                mode,
                before,
                &mut r.unstopped,
                sim_stopped,
                r.removed,
                r.leds,
                on_target_all,
            );
            r.state = after;
            if before != after {
                if after == RobotState::Returning {
                    r.score.return_start_cycle = Some(now);
                }
                if after == RobotState::Finished {
                    r.score.finish_cycle = Some(now);
                    r.score.returned = before == RobotState::Returning
                        && r.leds.end
                        && pos.distance(r.start.position()) <= 1.0;
                }
            }
            let starts = before == RobotState::Stopped && after == RobotState::Running;
            if mode == 1 && starts && first_running {
                let path = super::control_loop::control_loop(&self.walls, pos);
                r.score.control_path = path;
                r.score.next_path_index = 1;
            }
            if (2..=3).contains(&mode) && starts && first_running {
                let kind = if mode == 2 {
                    ReferenceKind::Mapping
                } else {
                    ReferenceKind::Planning
                };
                let reference = CourseReference::build(kind, &self.maze.lab, &self.walls, pos);
                r.score.reference = Some(std::sync::Arc::new(reference));
            }
        }
    }
}
