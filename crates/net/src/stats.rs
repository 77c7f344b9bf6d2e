//! The statistics file of a served run: the JSON of `ratolab run --json`, one object per robot
//! and per line.

use rato_session::RunStats;

/// One compact JSON object per robot, each on its own line.
pub fn to_json_lines(stats: &[RunStats]) -> Result<String, serde_json::Error> {
    let mut out = String::new();
    for s in stats {
        out.push_str(&serde_json::to_string(s)?);
        out.push('\n');
    }
    Ok(out)
}

/// Parse a statistics file written by [`to_json_lines`] (blank lines are skipped).
pub fn from_json_lines(text: &str) -> Result<Vec<RunStats>, serde_json::Error> {
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(serde_json::from_str)
        .collect()
}
