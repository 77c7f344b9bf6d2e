//! `ratolab score`: the course challenges' offline scorers (the official `mapping_score.awk`
//! and `planning_score.awk`, [`rato_sim::course`]) against a lab's reference, and the
//! reference files themselves (`mapping.out`, `planning.out`).

use std::path::PathBuf;

use rato_sim::course::{awk_number, score_mapping, score_planning, CourseReference, PlanningRules};

use crate::error::{CliError, CliResult};
use crate::load::{load_maze_with, read_text, LoadSettings, MazeFiles};
use crate::output::Stdout;

/// Score a C2 map or a C3/C4 path file, or print a lab's reference file.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, clap::Subcommand)]
enum Command {
    /// Score an agent's map (the mapping.out format) against the lab's reference mapping.out:
    /// prints `mapping score:N` as mapping_score.awk does, then the best shift.
    Mapping(MappingArgs),
    /// Score an agent's path file ("x y" per line, from 0 0 back to 0 0) against the lab's
    /// planning.out: prints `Planning score: N` as planning_score.awk does, then the details.
    Planning(PlanningArgs),
    /// Print the reference mapping.out (--scoring 2) or planning.out (--scoring 3) that
    /// `serve` writes at Time 0.
    Reference(ReferenceArgs),
}

/// Where the reference comes from.
#[derive(Debug, clap::Args)]
struct Source {
    /// The challenge's Lab XML.
    #[arg(long, value_name = "FILE", required_unless_present = "reference")]
    lab: Option<PathBuf>,
    /// Its Grid XML (the reference is centred on grid position 1; default: the lab's own).
    #[arg(long, value_name = "FILE", requires = "lab")]
    grid: Option<PathBuf>,
    /// A reference file written by a simulator (mapping.out / planning.out) instead of --lab.
    #[arg(long, value_name = "FILE", conflicts_with = "lab")]
    reference: Option<PathBuf>,
}

#[derive(Debug, clap::Args)]
struct MappingArgs {
    #[command(flatten)]
    source: Source,
    /// The agent's map.
    #[arg(value_name = "AGENT_MAP")]
    map: PathBuf,
}

#[derive(Debug, clap::Args)]
struct PlanningArgs {
    #[command(flatten)]
    source: Source,
    /// The agent's path file.
    #[arg(value_name = "AGENT_PATH")]
    path: PathBuf,
    /// Which scorer: 2021 (nunolau: 2 × steps, at least the optimum) or iris (2023-11 on:
    /// Euclidean length, capped at the visited share).
    #[arg(long, default_value = "2021", value_parser = rules)]
    rules: PlanningRules,
}

#[derive(Debug, clap::Args)]
struct ReferenceArgs {
    /// The challenge's Lab XML.
    #[arg(long, value_name = "FILE")]
    lab: PathBuf,
    /// Its Grid XML (default: the lab's own).
    #[arg(long, value_name = "FILE")]
    grid: Option<PathBuf>,
    /// 2: mapping.out, 3: planning.out.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(2..=3))]
    scoring: u32,
}

fn rules(s: &str) -> Result<PlanningRules, String> {
    PlanningRules::parse(s).ok_or_else(|| "expected 2021 or iris".to_string())
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    match args.command {
        Command::Mapping(a) => mapping(a),
        Command::Planning(a) => planning(a),
        Command::Reference(a) => {
            let r = reference_of(&a.lab, a.grid.as_ref(), a.scoring)?;
            let mut out = Stdout::new();
            out.text(&r.text())?;
            out.finish()
        }
    }
}

/// The reference of `lab` (+ `grid`) for mode 2 or 3, from grid position 1.
fn reference_of(
    lab: &PathBuf,
    grid: Option<&PathBuf>,
    mode: u32,
) -> Result<CourseReference, CliError> {
    let files = MazeFiles {
        lab: Some(lab.clone()),
        grid: grid.cloned(),
        params: None,
    };
    let maze = load_maze_with(&files, &LoadSettings::default())?;
    let start = maze.grid.positions.first().ok_or_else(|| {
        CliError::failed(format!(
            "{}:1:1: error: the grid has no start position",
            grid.unwrap_or(lab).display()
        ))
    })?;
    CourseReference::for_mode(mode, &maze.lab, start.position)
        .ok_or_else(|| CliError::failed(format!("error: scoring mode {mode} has no reference")))
}

/// (name, text) of the reference for `source` in `mode`.
fn reference_text(source: &Source, mode: u32) -> Result<(String, String), CliError> {
    match (&source.reference, &source.lab) {
        (Some(path), _) => Ok((path.display().to_string(), read_text(path)?)),
        (None, Some(lab)) => {
            let r = reference_of(lab, source.grid.as_ref(), mode)?;
            Ok((format!("{} ({})", r.file_name(), lab.display()), r.text()))
        }
        (None, None) => Err(CliError::usage("error: give --lab or --reference")),
    }
}

fn mapping(a: MappingArgs) -> CliResult {
    // The map is scored against the mapping.out (the planning.out of a lab has the same
    // walls and X's, but digits for the beacons).
    let (_, reference) = reference_text(&a.source, 2)?;
    let text = read_text(&a.map)?;
    let s = score_mapping(&reference, &a.map.display().to_string(), &text)
        .map_err(|d| CliError::diagnostics(&[d]))?;
    let mut out = Stdout::new();
    out.line(s.awk_line())?;
    out.line(format_args!(
        "best shift: {} rows, {} columns (raw {} × 0.85^{}); {} characters marked",
        s.shift.0,
        s.shift.1,
        s.raw,
        s.shift.0.abs() + s.shift.1.abs(),
        s.marked
    ))?;
    out.finish()
}

fn planning(a: PlanningArgs) -> CliResult {
    let (name, reference) = reference_text(&a.source, 3)?;
    let text = read_text(&a.path)?;
    let path_name = a.path.display().to_string();
    let s = score_planning(&name, &reference, &path_name, &text, a.rules)
        .map_err(|d| CliError::diagnostics(&[d]))?;
    let mut out = Stdout::new();
    out.line(s.awk_line())?;
    if let Some(f) = &s.failure {
        out.line(format_args!("{path_name}:{}: {}", f.line, f.reason))?;
    }
    out.line(format_args!(
        "rules {}: {} steps, path length {}, optimum {} (order {}), targets visited {}/{}{}",
        s.rules.name(),
        s.steps,
        awk_number(s.path_length),
        awk_number(s.optimum),
        s.order,
        s.targets - s.not_visited.len(),
        s.targets,
        if s.not_visited.is_empty() {
            String::new()
        } else {
            format!(" (not visited: {})", s.not_visited.join(" "))
        }
    ))?;
    out.finish()
}
