//! The statistics file of a served run: one JSON object per robot and line, with the fields
//! and values of `ratolab run --json` plus the robot's registered name.

use rato_session::RunStats;
use serde::{Deserialize, Serialize};

/// One robot of a served run: `ratolab run --json`'s fields, plus `robot_name`.
///
/// What the CiberRato protocol does not carry is reported as a status-less agent is by
/// `ratolab run`: `agent` is empty (a simulator does not know which program drives a robot)
/// and `final_state` is the simulator's robot state (`Finished`, `Removed`, `Running`, …).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ServedStats {
    /// The `ratolab run --json` fields.
    #[serde(flatten)]
    pub run: RunStats,
    /// The `Name` the robot registered with.
    pub robot_name: String,
}

impl ServedStats {
    /// The statistics of a robot named `robot_name` (`run.agent` is cleared: not known).
    pub fn new(mut run: RunStats, robot_name: String) -> Self {
        run.agent.clear();
        Self { run, robot_name }
    }
}

/// One compact JSON object per robot, each on its own line.
pub fn to_json_lines(stats: &[ServedStats]) -> Result<String, serde_json::Error> {
    let mut out = String::new();
    for s in stats {
        out.push_str(&serde_json::to_string(s)?);
        out.push('\n');
    }
    Ok(out)
}

/// Parse a statistics file written by [`to_json_lines`] (blank lines are skipped).
pub fn from_json_lines(text: &str) -> Result<Vec<ServedStats>, serde_json::Error> {
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(serde_json::from_str)
        .collect()
}
