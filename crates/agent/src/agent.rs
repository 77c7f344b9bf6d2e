//! [`PathfinderAgent`]: one cycle of the seed agent (spec §1.3): read and filter the sensors,
//! update the pose, map, run the state machine, apply the reverse reflex and the position
//! correction, then drive the motors.
//!
//! The agent works in its own frame: the start is the origin and the axes are the lab's (the
//! compass is absolute). CiberRato never tells it its start pose; its debug view is in that
//! frame too, and the session moves it into the lab frame.

use rato_types::{
    Actions, Agent, AgentDebug, AgentStatus, Measures, Point, Pose, RobotSpec, SimParams,
};

use crate::config::AgentConfig;
use crate::controller::{clip, reverse_reflex};
use crate::correction::Correction;
use crate::mapping;
use crate::occupancy::OccupancyGrid;
use crate::pose::PoseEstimator;
use crate::search::SearchScratch;
use crate::sensing::IrFilters;
use crate::state::AgentState;

/// Index of the left (+60°), front, right (−60°) and back sensors in the paper's order.
pub(crate) const LEFT: usize = 0;
pub(crate) const FRONT: usize = 1;
pub(crate) const RIGHT: usize = 2;

/// Contact cycles remembered for the intermittent-contact guard.
pub(crate) const CONTACT_MEMORY: usize = 16;

/// Most simulator cycles one Measures is taken to stand for (see [`crate::pose`]).
const MAX_MISSED_CYCLES: u32 = 20;

/// An in-place look-around used when an exploration goal lies in the robot's own maze cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Probe {
    pub cycles_left: u32,
    /// Whether unknown cells of the robot's maze cell get a wall observation when it ends.
    pub mark: bool,
}

/// The seed paper's pathfinder agent.
#[derive(Debug, Clone)]
pub struct PathfinderAgent {
    pub(crate) config: AgentConfig,
    pub(crate) filters: IrFilters,
    pub(crate) pose: PoseEstimator,
    pub(crate) grid: OccupancyGrid,
    pub(crate) scratch: SearchScratch,
    pub(crate) pd: crate::controller::Pd,
    pub(crate) correction: Correction,
    pub(crate) state: AgentState,
    pub(crate) sim_time: u32,
    pub(crate) time: u32,
    /// Time of the previous Measures (missed-cycle accounting).
    pub(crate) last_measures_time: Option<u32>,
    pub(crate) bumped: bool,
    /// Consecutive cycles with the bumper on.
    pub(crate) bump_streak: u32,
    /// Recent cycles with the bumper on (newest last, at most [`CONTACT_MEMORY`]).
    pub(crate) contact_times: std::collections::VecDeque<u32>,
    pub(crate) ground: i32,
    /// Consecutive Measures with the ground sensor on a target.
    pub(crate) ground_streak: u32,
    pub(crate) objective: Option<usize>,
    pub(crate) objective_point: Option<Point>,
    pub(crate) start_cell: usize,
    /// Waypoints being followed (agent frame).
    pub(crate) waypoints: Vec<Point>,
    pub(crate) exploration_cells: Vec<usize>,
    pub(crate) known_cells: Vec<usize>,
    pub(crate) unknown_cells: Vec<usize>,
    pub(crate) paths_revision: Option<u64>,
    pub(crate) to_objective: Option<(u32, usize)>,
    /// swift's objective → start path preferring known cells, with the clearance it was found
    /// with and the grid's wall-removal count then (see `refresh_paths_prefer_known`).
    pub(crate) final_path: Option<(Vec<usize>, usize, u64)>,
    /// Moves of the known way back, refreshed with `to_objective` (swift's one-search test).
    pub(crate) known_return_moves: usize,
    pub(crate) return_waypoints: Vec<Point>,
    pub(crate) settle: u32,
    pub(crate) probe: Option<Probe>,
    /// Consecutive flood fills that found nothing (unreachable-target confirmation).
    pub(crate) empty_floods: u32,
    /// Trips through weak walls since the last ordinary exploration goal.
    pub(crate) hopeful_trips: u32,
    /// Stuck guard: where and when the robot last made progress.
    pub(crate) anchor: (Point, u32),
    pub(crate) replans: u64,
    /// Ground coverage: cells the ground sensor has swept (see [`crate::coverage`]).
    pub(crate) covered: Vec<bool>,
    pub(crate) last_replan_reason: String,
    /// Estimated headings of the last cycles (newest last), as long as the longest IR filter.
    pub(crate) recent_headings: std::collections::VecDeque<f64>,
    pub(crate) leds: Leds,
    /// The any-angle path being followed on a leg over known cells (profile `swift`).
    pub(crate) pursuit: Option<crate::pursuit::Pursuit>,
    /// Cycle of the last contact replan of a pursuit leg.
    pub(crate) contact_replan: u32,
    /// Points visited round the target spot on the way back to it (see `look_round_target`).
    pub(crate) target_probes: u32,
    /// Contacts during the current pursuit leg; at [`crate::decisions`]' limit the leg falls
    /// back to cell-centre waypoints and the PD follower.
    pub(crate) leg_contacts: u32,
}

/// LED commands of this cycle.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Leds {
    pub visiting: Option<bool>,
    pub returning: Option<bool>,
    pub end: Option<bool>,
}

impl PathfinderAgent {
    /// A fresh agent with the given constants, in STOPPED at its own origin.
    pub fn new(config: AgentConfig) -> Self {
        let grid = OccupancyGrid::around_start(
            config.grid_half_width_units,
            config.grid_half_height_units,
            config.cells_per_unit,
            config.wall_margin,
        );
        let start_cell = grid.index_of(Point::new(1e-9, 1e-9)).unwrap_or(0);
        Self {
            filters: IrFilters::new(config.ir_filter_sizes, config.ir_infinite_distance),
            pose: PoseEstimator::new(),
            grid,
            scratch: SearchScratch::default(),
            pd: Default::default(),
            correction: Correction::default(),
            state: AgentState::Stopped,
            sim_time: 0,
            time: 0,
            last_measures_time: None,
            bumped: false,
            bump_streak: 0,
            contact_times: Default::default(),
            ground: -1,
            ground_streak: 0,
            objective: None,
            objective_point: None,
            start_cell,
            waypoints: Vec::new(),
            exploration_cells: Vec::new(),
            known_cells: Vec::new(),
            unknown_cells: Vec::new(),
            paths_revision: None,
            to_objective: None,
            known_return_moves: 0,
            final_path: None,
            return_waypoints: Vec::new(),
            settle: 0,
            probe: None,
            empty_floods: 0,
            hopeful_trips: 0,
            anchor: (Point::default(), 0),
            replans: 0,
            covered: Vec::new(),
            last_replan_reason: String::new(),
            recent_headings: Default::default(),
            leds: Leds::default(),
            pursuit: None,
            contact_replan: 0,
            leg_contacts: 0,
            target_probes: 0,
            config,
        }
    }

    /// The constants in use.
    pub fn config(&self) -> &AgentConfig {
        &self.config
    }

    /// The current state.
    pub fn state(&self) -> AgentState {
        self.state
    }

    /// The estimated pose in the agent's own frame (start at the origin).
    pub fn estimated_pose(&self) -> Pose {
        self.pose.pose
    }

    /// The occupancy grid (agent frame).
    pub fn grid(&self) -> &OccupancyGrid {
        &self.grid
    }

    pub(crate) fn front(&self) -> Option<f64> {
        self.filters.distance(FRONT)
    }

    pub(crate) fn robot_cell(&self) -> usize {
        self.grid
            .index_of(self.pose.pose.position())
            .unwrap_or(self.start_cell)
    }

    /// Whether the heading turned more than [`AgentConfig::raw_mapping_turn_deg`] over the IR
    /// filter window (records this cycle's heading).
    fn turning_fast(&mut self) -> bool {
        let window = self
            .config
            .ir_filter_sizes
            .iter()
            .copied()
            .max()
            .unwrap_or(1);
        self.recent_headings.push_back(self.pose.pose.heading);
        while self.recent_headings.len() > window.max(1) {
            self.recent_headings.pop_front();
        }
        let Some(limit) = self.config.raw_mapping_turn_deg else {
            return false;
        };
        let now = self.pose.pose.heading;
        self.recent_headings.iter().any(|&h| {
            let d = libm::remainder(now - h, std::f64::consts::TAU);
            d.abs().to_degrees() > limit
        })
    }

    /// The waypoints of a cell path seen from `robot` ([`crate::path::waypoints`] with this
    /// profile's square size and corner rule).
    pub(crate) fn path_waypoints(&self, cells: &[usize], robot: Point) -> Vec<Point> {
        crate::path::waypoints(
            &self.grid,
            cells,
            robot,
            self.config.square_size,
            self.config.corner_clearance,
        )
    }

    pub(crate) fn set_state(&mut self, s: AgentState) {
        if s != self.state {
            self.state = s;
            if self.config.reset_derivative {
                self.pd.reset();
            }
        }
    }

    pub(crate) fn replanned(&mut self, reason: &str) {
        self.replans += 1;
        if self.last_replan_reason != reason {
            self.last_replan_reason.clear();
            self.last_replan_reason.push_str(reason);
        }
    }
}

impl Agent for PathfinderAgent {
    fn spec(&self) -> RobotSpec {
        RobotSpec {
            name: "pathfinder".into(),
            ir_angles_deg: self.config.ir_angles_deg,
        }
    }

    fn start(&mut self, params: &SimParams) {
        self.sim_time = params.sim_time;
    }

    fn step(&mut self, m: &Measures) -> Actions {
        self.time = m.time;
        self.bumped = m.collision == Some(true);
        self.bump_streak = if self.bumped { self.bump_streak + 1 } else { 0 };
        if self.bumped {
            if self.contact_times.len() == CONTACT_MEMORY {
                self.contact_times.pop_front();
            }
            self.contact_times.push_back(m.time);
        }
        self.ground = m.ground.unwrap_or(-1);
        self.ground_streak = if self.ground >= 0 {
            self.ground_streak + 1
        } else {
            0
        };
        self.filters.update(&m.ir);
        // Cycles since the previous Measures: more than one when a real-time client missed
        // some (the simulator kept applying the last command), capped against absurd jumps.
        let cycles = self
            .last_measures_time
            .map_or(1, |t| m.time.saturating_sub(t).clamp(1, MAX_MISSED_CYCLES));
        self.last_measures_time = Some(m.time);
        self.pose.update_over(
            cycles,
            self.bumped,
            m.compass.filter(|c| c.is_finite()).map(f64::to_radians),
        );
        let distances = if self.turning_fast() {
            [0, 1, 2, 3].map(|i| self.filters.latest(i))
        } else {
            [0, 1, 2, 3].map(|i| self.filters.distance(i))
        };
        mapping::integrate(&mut self.grid, self.pose.pose, &distances, &self.config);
        self.cover();
        self.scratch.window = self
            .config
            .search_margin_cells
            .and_then(|m| self.grid.observed_window(m));

        if self.state == AgentState::Stopped && (m.buttons.start || m.time > 0) {
            self.set_state(AgentState::ExploringObjective);
        }
        self.leds = Leds::default();
        let (mut l, mut r) = self.decide();
        if self.state.is_moving() && self.probe.is_none() {
            let back = self.filters.nearest(3);
            let front = self.filters.nearest(FRONT);
            if let Some(rev) = reverse_reflex(front, back, self.bumped, &self.config) {
                (l, r) = rev;
            }
        }
        let (left, right) = (self.filters.distance(LEFT), self.filters.distance(RIGHT));
        let square = self.config.square_size;
        self.correction.update(
            &mut self.pose.pose,
            left,
            right,
            square,
            &self.config.correction,
        );
        if let (Some(lc), true) = (self.config.lattice, self.state.is_moving()) {
            let d = [0, 1, 2, 3].map(|i| self.filters.distance(i));
            crate::lattice::update(
                &mut self.pose.pose,
                &d,
                &self.config.ir_angles_deg,
                square,
                &lc,
            );
        }

        let max = self.config.max_speed;
        let (l, r) = (clip(l, max), clip(r, max));
        self.pose.commanded(l, r, self.state.is_moving());
        Actions {
            left_motor: Some(l),
            right_motor: Some(r),
            end_led: self.leds.end,
            returning_led: self.leds.returning,
            visiting_led: self.leds.visiting,
            ..Actions::default()
        }
    }

    fn snapshot(&self) -> Option<Box<dyn Agent>> {
        Some(Box::new(self.clone()))
    }

    fn debug(&self) -> Option<AgentDebug> {
        Some(crate::debug_view::build(self))
    }

    fn status(&self) -> Option<AgentStatus> {
        Some(AgentStatus {
            state: self.state.name().to_string(),
            estimated_pose: Some(self.pose.pose),
            replans: self.replans,
            last_replan_reason: self.last_replan_reason.clone(),
        })
    }
}
