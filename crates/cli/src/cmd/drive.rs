//! `ratolab drive`: replay scripted motor commands and print one JSON line of measures per
//! cycle, in the field names of the official conformance traces, so the simulator can be
//! compared with the official one cycle by cycle.

use std::collections::BTreeMap;
use std::path::PathBuf;

use rato_sim::world::Simulator;
use rato_types::{Actions, RobotSpec};
use serde::Serialize;

use crate::error::{CliError, CliResult};
use crate::load::{read_bounded, read_text, MazeArgs};
use crate::output::Stdout;

/// Replay motor commands. Input: JSON lines with `t`, `L`, `R` — the command consumed by cycle
/// `t` (lines of the official traces qualify as they are; other fields, header lines and
/// `null` commands are ignored). Output: one line per cycle from t = 0 with `t`, `collision`,
/// `compass`, `ground`, `ir`, `gps` (lab coordinates, no offset) and `true` ([x, y, degrees]).
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The maze, seed and noise.
    #[command(flatten)]
    pub maze: MazeArgs,
    /// JSON-lines file of commands (`-` for stdin).
    #[arg(long, value_name = "FILE")]
    pub actions: PathBuf,
    /// Run this many cycles (default: up to the last `t` of the actions file).
    #[arg(long)]
    pub cycles: Option<u32>,
}

/// One output line (the conformance traces' own field names).
#[derive(Debug, Serialize)]
struct Line {
    t: u32,
    collision: Option<bool>,
    compass: Option<f64>,
    ground: Option<i32>,
    ir: [Option<f64>; 4],
    gps: Option<[f64; 2]>,
    #[serde(rename = "true")]
    truth: [f64; 3],
}

/// Commands by cycle: `t` → (L, R), each optional.
type Commands = BTreeMap<u32, (Option<f64>, Option<f64>)>;

/// Parse the commands: `t` → (L, R), each optional.
fn parse_commands(name: &str, text: &str) -> Result<Commands, CliError> {
    let mut out = BTreeMap::new();
    for (i, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() {
            continue;
        }
        let value: serde_json::Value = serde_json::from_str(line).map_err(|e| {
            CliError::failed(format!(
                "{name}:{}:{}: error: not JSON: {e}",
                i + 1,
                e.column()
            ))
        })?;
        if value.get("type").is_some() {
            continue; // a header line
        }
        let Some(t) = value.get("t") else { continue };
        let t = t
            .as_u64()
            .and_then(|t| u32::try_from(t).ok())
            .ok_or_else(|| {
                CliError::failed(format!(
                    "{name}:{}:1: error: `t` must be a cycle number, got {t}",
                    i + 1
                ))
            })?;
        let motor = |key: &str| -> Result<Option<f64>, CliError> {
            match value.get(key) {
                None | Some(serde_json::Value::Null) => Ok(None),
                Some(v) => v
                    .as_f64()
                    .filter(|x| x.is_finite())
                    .map(Some)
                    .ok_or_else(|| {
                        CliError::failed(format!(
                            "{name}:{}:1: error: `{key}` must be a number, got {v}",
                            i + 1
                        ))
                    }),
            }
        };
        let (l, r) = (motor("L")?, motor("R")?);
        if l.is_some() || r.is_some() {
            out.insert(t, (l, r));
        }
    }
    Ok(out)
}

fn line_of(sim: &Simulator, id: rato_sim::world::RobotId) -> Line {
    let m = sim.measures(id);
    let truth = sim.robot(id);
    // As the traces' `gps` field: the reading minus the offset rounded to 0.1 (the official
    // simulator adds its unrounded offset before rounding); the outer round clears float noise.
    let off = truth.gps_offset;
    let gps = m
        .gps
        .map(|g| [round1(g.x - round1(off.x)), round1(g.y - round1(off.y))]);
    Line {
        t: m.time,
        collision: m.collision,
        compass: m.compass,
        ground: m.ground,
        ir: m.ir,
        gps,
        truth: [truth.pose.x, truth.pose.y, truth.pose.heading.to_degrees()],
    }
}

fn round1(v: f64) -> f64 {
    (v * 10.0).round() / 10.0
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    let text = if args.actions.as_os_str() == "-" {
        read_bounded(&args.actions, std::io::stdin().lock())?
    } else {
        read_text(&args.actions)?
    };
    let commands = parse_commands(&args.actions.display().to_string(), &text)?;
    let maze = args.maze.load(false)?;
    let cycles = args
        .cycles
        .unwrap_or_else(|| commands.keys().next_back().copied().unwrap_or(0));
    let mut sim = Simulator::from_parts(maze.lab, maze.grid, maze.params, args.maze.seed);
    let id = sim
        .register(&RobotSpec::default())
        .map_err(|e| CliError::failed(format!("error: cannot register robot 1: {e}")))?;
    sim.start();
    let mut out = Stdout::buffered();
    let mut emit = |line: Line| -> CliResult {
        let json =
            serde_json::to_string(&line).map_err(|e| CliError::failed(format!("error: {e}")))?;
        out.line(json)
    };
    emit(line_of(&sim, id))?;
    for t in 1..=cycles {
        if let Some((l, r)) = commands.get(&t) {
            sim.queue_actions(
                id,
                Actions {
                    left_motor: *l,
                    right_motor: *r,
                    ..Actions::default()
                },
            );
        }
        sim.step();
        emit(line_of(&sim, id))?;
    }
    out.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trace_lines_parse_and_headers_are_skipped() {
        let text = "{\"type\":\"header\",\"t\":5}\n{\"t\":0,\"L\":null,\"R\":null}\n\
                    {\"t\":1,\"L\":0.1,\"R\":-0.1,\"ir\":[1,2,3,4]}\n\n{\"t\":3,\"L\":0.15}\n";
        let c = parse_commands("a.jsonl", text).map_err(|e| e.to_string());
        let c = c.unwrap_or_default();
        assert_eq!(c.len(), 2);
        assert_eq!(c.get(&1), Some(&(Some(0.1), Some(-0.1))));
        assert_eq!(c.get(&3), Some(&(Some(0.15), None)));
    }

    #[test]
    fn bad_lines_are_located() {
        let e = parse_commands("a.jsonl", "{\"t\":1,\"L\":0}\n{oops")
            .err()
            .map(|e| e.to_string());
        assert!(e.unwrap_or_default().starts_with("a.jsonl:2:"));
        let e = parse_commands("a.jsonl", "{\"t\":-1,\"L\":0}")
            .err()
            .map(|e| e.to_string());
        assert!(e.unwrap_or_default().contains("cycle number"));
    }
}
