//! The simulated world: robots, motors, collisions, sensors with seeded noise, scoring, and
//! the shortest disc path — CiberRato's physics as specified in `shared/spec/ciberrato.md`
//! §2–§4 and §9, cycle by cycle in the order of §2.4. No networking and no clock here: the
//! caller drives [`Simulator::step`].
//!
//! Depends on `rato-types` (the data model) and the geometry/RNG crates only; never on an
//! agent, renderer or WASM crate.
//!
//! Fidelity notes (where this port deliberately differs from the official simulator):
//! - [`Simulator::start`] takes effect at once: the next step is a running cycle (the official
//!   simulator handles Start inside a step and runs from the next one; the stopped step in
//!   between only refreshes sensors). [`Simulator::remove`] also takes effect at once.
//! - Registration performs one sensor update, so a robot's time-0 Measures exist at once (the
//!   official first Measures come from the next, stopped, step).
//! - Noise: portable ChaCha8 streams and Box–Muller instead of glibc `rand()` and the polar
//!   method (same distributions, not the same numbers); the GPS offset is the official
//!   first-run value ([`sensor::compass::official_gps_offset`]), changeable with
//!   [`Simulator::set_gps_offset`].
//! - Scoring modes 0 to 3 are implemented (modes 2 and 3 build their `mapping.out` /
//!   `planning.out` at Time 0, [`Simulator::course_reference`]; writing them to disk is the
//!   caller's job); the iris line modes 4–7, the cooperative mode (§9.2),
//!   the iris line sensor (§4.7) and robot beacons are not implemented. Robot–robot collisions
//!   are always on (no `ignoreOthers` switch).
//! - d(·) comes from [`PathGraph`] (see [`shortest_path`] for its method and accuracy), with
//!   the straight-line distance standing in where it finds no path.

pub mod checkpoint;
pub mod control_loop;
pub mod kinematics;
pub mod latency;
mod motion;
pub mod motor;
pub mod noise;
pub mod robot;
pub mod score;
mod sensing;
pub mod sensor;
pub mod shortest_path;
pub mod simulator;
pub mod wall_geometry;
pub mod wall_grid;

pub use checkpoint::{CheckpointMismatch, SimCheckpoint};
pub use shortest_path::{shortest_disc_path, PathGraph, ShortestPath};
pub use simulator::Simulator;

use rato_types::{Leds, Point, Pose, NUM_IR_SENSORS};

/// A robot's id: its 1-based grid position.
pub type RobotId = u32;

/// Simulator state (spec §8.6; INIT is folded into `Stopped`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum SimState {
    /// Not running: sensors update, time stands still (the initial state).
    Stopped,
    /// Running: every step advances time by one cycle.
    Running,
    /// SimTime reached: time stands still at SimTime.
    Finished,
}

/// Robot state (spec §9), with the official display names.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum RobotState {
    /// "Stopped": follows the simulator; the initial state.
    Stopped,
    /// "Running".
    Running,
    /// "Waiting" (cooperative mode only; never entered in modes 0 and 1).
    Waiting,
    /// "Returning": the return home has started (mode 0).
    Returning,
    /// "Finished": EndLed on, or ReturningLed off a target; does not move.
    Finished,
    /// "Removed" by the viewer.
    Removed,
}

impl RobotState {
    /// The official display name (`Stopped`, `Running`, `Waiting`, `Returning`, `Finished`,
    /// `Removed`).
    pub fn name(self) -> &'static str {
        match self {
            RobotState::Stopped => "Stopped",
            RobotState::Running => "Running",
            RobotState::Waiting => "Waiting",
            RobotState::Returning => "Returning",
            RobotState::Finished => "Finished",
            RobotState::Removed => "Removed",
        }
    }
}

/// Why a registration was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RegisterError {
    /// Every grid position is taken.
    #[error("every grid position is taken ({positions} positions)")]
    GridFull {
        /// Number of grid positions.
        positions: usize,
    },
    /// The requested position does not exist.
    #[error("grid position {position} does not exist (the grid has {positions})")]
    NoSuchPosition {
        /// Requested 1-based position.
        position: u32,
        /// Number of grid positions.
        positions: usize,
    },
    /// Another robot holds the requested position.
    #[error("grid position {0} is already taken")]
    PositionTaken(u32),
}

/// The simulator's ground truth about one robot (for renderers, tests and the session).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RobotTruth {
    /// Robot id (grid position).
    pub id: RobotId,
    /// Registered name.
    pub name: String,
    /// True pose (heading in radians, in [−π, π] after the first cycle).
    pub pose: Pose,
    /// Start pose (grid position).
    pub start: Pose,
    /// Collided in the last running cycle (wall or robot).
    pub collided: bool,
    /// The collision was with a wall.
    pub collided_wall: bool,
    /// The collision was with another robot.
    pub collided_robot: bool,
    /// Collision onsets so far.
    pub collisions: u32,
    /// State machine state.
    pub state: RobotState,
    /// LEDs.
    pub leds: Leds,
    /// IR sensor angles relative to the heading, radians.
    pub ir_angles: [f64; NUM_IR_SENSORS],
    /// Last computed IR readings (before latency and requests).
    pub ir_values: [f64; NUM_IR_SENSORS],
    /// Last IR distances, lab units (−1 = nothing seen).
    pub ir_distances: [f64; NUM_IR_SENSORS],
    /// Commanded motor powers (left, right), clamped.
    pub motor_inputs: [f64; 2],
    /// Motor outputs of the last cycle (left, right).
    pub motor_outputs: [f64; 2],
    /// The GPS offset added to GPS readings (subtract it for lab coordinates).
    pub gps_offset: Point,
}

/// Per-run statistics and score of one robot.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct RobotStats {
    /// Current score (mode 0: penalty, lower is better; mode 1: higher is better).
    pub score: i64,
    /// Every target has been visited (VisitingLed on a target).
    pub visited: bool,
    /// Visited flag per target.
    pub visited_targets: Vec<bool>,
    /// Cycle of the first target visit.
    pub arrival_cycle: Option<u32>,
    /// Cycle the return started (ReturningLed on the target, all targets visited).
    pub return_start_cycle: Option<u32>,
    /// Cycle the robot finished (EndLed switched on, or ReturningLed off a target).
    pub finish_cycle: Option<u32>,
    /// Return duration in cycles (finish − return start), when both happened.
    pub return_cycles: Option<u32>,
    /// Collision onsets.
    pub collisions: u32,
    /// EndLed switched on after the return started, with the centre within 1.0 of the start.
    pub returned: bool,
    /// Visited and returned, finishing no later than SimTime.
    pub success: bool,
    /// Shortest disc path (radius 0.5) from the return start position (or, before the return,
    /// from the centre of target 0) to the start; `None` when unreachable or no target.
    pub return_distance_lower_bound: Option<f64>,
    /// `return_distance_lower_bound / 0.15`: the fewest cycles a return can take.
    pub return_cycles_lower_bound: Option<f64>,
    /// Official ArrivalTime (frozen at the first visit).
    pub arrival_time: u32,
    /// Official ReturningTime.
    pub returning_time: u32,
    /// State machine state.
    pub state: RobotState,
}
