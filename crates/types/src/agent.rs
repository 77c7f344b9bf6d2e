//! The agent contract: what every robot brain implements, whatever drives it (the in-process
//! session, the CiberRato UDP client, a replay test).

use crate::actions::Actions;
use crate::debug::{AgentDebug, AgentStatus};
use crate::measures::Measures;
use crate::params::SimParams;
use crate::NUM_IR_SENSORS;

/// How a robot registers with the simulator (CiberRato's `<Robot>` registration).
#[derive(Debug, Clone, PartialEq)]
pub struct RobotSpec {
    /// Robot name.
    pub name: String,
    /// IR sensor angles in degrees, CCW from the robot's heading; CiberRato's default order is
    /// 0, 60, −60, 180.
    pub ir_angles_deg: [f64; NUM_IR_SENSORS],
}

impl Default for RobotSpec {
    fn default() -> Self {
        Self {
            name: "rato".into(),
            ir_angles_deg: [0.0, 60.0, -60.0, 180.0],
        }
    }
}

/// What an agent hands in for a course challenge (spec §9.4, §9.5): the files the official
/// offline scorers read, built from the agent's own knowledge (never the simulator's).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct CourseOutput {
    /// C2 (scoring mode 2): its map in the `mapping.out` format — (4·cellsW − 1) ×
    /// (4·cellsH − 1) characters (55 × 27 for the course labs), top row first, centred on its
    /// start cell (`I`), `X` free cells and gaps, `|` / `-` walls, spaces unknown.
    pub map: Option<String>,
    /// C3/C4 (scoring mode 3): its path file — one `x y` per line in lab units relative to its
    /// start (y up), steps of one cell (2 units), from `0 0` back to `0 0`.
    pub path: Option<String>,
}

/// A robot brain. It sees only [`Measures`], never the simulator's truth.
///
/// Implementations must be deterministic: the same sequence of `Measures` gives the same
/// sequence of `Actions` (no clocks, no global RNG, no `HashMap` iteration).
pub trait Agent {
    /// How this agent registers (name, IR sensor angles).
    fn spec(&self) -> RobotSpec;

    /// Called once with the parameters the simulator replied with at registration.
    fn start(&mut self, params: &SimParams);

    /// One cycle: read the measures of cycle `m.time`, return the actions for the next cycle.
    fn step(&mut self, m: &Measures) -> Actions;

    /// The agent's read-only debug view, if it has one (for renderers and tests), in the agent's
    /// own frame: its start at the origin, the lab's axes (CiberRato never tells an agent its
    /// start pose). Whoever knows the start moves it into the lab frame with
    /// [`AgentDebug::shifted`].
    fn debug(&self) -> Option<AgentDebug> {
        None
    }

    /// A copy of the agent's complete state, for checkpoints and time travel: stepping the copy
    /// with the same Measures gives the same Actions, bit for bit, as stepping `self`. `None`
    /// (the default) when the agent cannot be copied; callers then re-simulate from the start.
    fn snapshot(&self) -> Option<Box<dyn Agent>> {
        None
    }

    /// A cheap status (state name, estimated pose, replan count), asked for every cycle by the
    /// session for its event trace. The default derives it from [`Agent::debug`]; agents with a
    /// large map should override it.
    fn status(&self) -> Option<AgentStatus> {
        self.debug().as_ref().map(AgentStatus::from)
    }

    /// The agent's course-challenge files so far ([`CourseOutput`]; the challenge is
    /// `SimParams::scoring_mode`, given to [`Agent::start`]). `None` (the default): an agent
    /// that does not take part in the course challenges.
    fn course_output(&self) -> Option<CourseOutput> {
        None
    }
}
