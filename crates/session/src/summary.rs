//! The small summary object the panels read (serde): one entry per robot.

use rato_types::{Leds, Pose, NUM_IR_SENSORS};
use serde::{Deserialize, Serialize};

/// A snapshot of the session for panels and the CLI.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Current cycle.
    pub cycle: u32,
    /// SimTime in cycles (0 = untimed).
    pub sim_time: u32,
    /// The parameters' scoring mode (spec §9: 0 the 2016 competitive penalty, 1 RMI C1 control).
    pub scoring_mode: u32,
    /// The session is over (see `Session::is_over`).
    pub over: bool,
    /// One entry per robot, robot 1 first.
    pub robots: Vec<RobotSummary>,
}

/// One robot in a [`Summary`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotSummary {
    /// Robot id (grid position, 1-based).
    pub id: u32,
    /// Agent registry name.
    pub agent: String,
    /// The agent's current state name (empty if it reports none).
    pub state: String,
    /// All the agent's state names, display order.
    pub states: Vec<String>,
    /// The simulator's robot state (`Stopped`, `Running`, `Returning`, `Finished`, …).
    pub sim_state: String,
    /// LEDs as the simulator sees them.
    pub leds: Leds,
    /// The competitive score (a penalty: lower is better).
    pub score: f64,
    /// Collision onsets so far.
    pub collisions: u32,
    /// IR readings of the last Measures (`None`: not sent).
    pub ir: [Option<f64>; NUM_IR_SENSORS],
    /// Compass of the last Measures, degrees.
    pub compass: Option<f64>,
    /// Ground sensor of the last Measures.
    pub ground: Option<i32>,
    /// Bumper of the last Measures.
    pub bumper: Option<bool>,
    /// The agent's estimated pose (lab frame), if it reports one.
    pub estimated_pose: Option<Pose>,
    /// The true pose.
    pub true_pose: Pose,
    /// Distance between estimated and true position, units.
    pub pose_error: Option<f64>,
    /// Heading error (estimated − true), degrees in (−180, 180].
    pub heading_error_deg: Option<f64>,
    /// Every target visited.
    pub visited: bool,
    /// Visited and returned before SimTime.
    pub success: bool,
    /// The robot's run is over (simulator state FINISHED).
    pub finished: bool,
    /// Return cycles over their physical lower bound (`RunStats::return_ratio`), once returned.
    pub return_ratio: Option<f64>,
}
