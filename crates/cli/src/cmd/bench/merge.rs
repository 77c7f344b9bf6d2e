//! `ratolab bench merge`: bench files (shards of one benchmark, or an interrupted bench) into one
//! table, aggregated exactly as an unsharded bench. Files from different settings and runs held
//! twice are refused; missing runs are reported.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::out_paths;
use super::plan::Plan;
use super::record::{self, BenchFile, FailedRun, Header, RunRecord, Settings, Writer};
use super::report;
use crate::error::{CliError, CliResult};
use crate::output::eprint_line;

/// Merge bench files (`--json` outputs of `ratolab bench`, e.g. one per `--shard`) into one
/// table; the same exit rule as `bench`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Bench files (`--json` outputs of `ratolab bench`).
    #[arg(value_name = "FILE", required = true)]
    pub files: Vec<PathBuf>,
    /// Write the merged bench file (JSON Lines, runs in run-list order).
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Write the table as Markdown.
    #[arg(long, value_name = "FILE")]
    pub markdown: Option<PathBuf>,
    /// Exit 1 when a run did not succeed or is missing.
    #[arg(long)]
    pub fail_on_unsuccessful: bool,
}

/// The first setting in which `b` differs from `a`, for the error message.
fn difference(a: &Settings, b: &Settings) -> String {
    let pair = |what: &str, x: String, y: String| format!("{what} {x} vs {y}");
    if a.format != b.format || a.ratolab != b.ratolab {
        return pair("ratolab", a.ratolab.clone(), b.ratolab.clone());
    }
    if a.agent != b.agent {
        return pair("--agent", a.agent.clone(), b.agent.clone());
    }
    if a.noise != b.noise {
        return pair(
            "--noise",
            format!("{:?}", a.noise),
            format!("{:?}", b.noise),
        );
    }
    if (a.seeds, a.first_seed) != (b.seeds, b.first_seed) {
        let s = |s: &Settings| format!("{} from {}", s.seeds, s.first_seed);
        return pair("--seeds", s(a), s(b));
    }
    if a.max_cycles != b.max_cycles {
        let c = |s: &Settings| s.max_cycles.map_or("none".into(), |c| c.to_string());
        return pair("--max-cycles", c(a), c(b));
    }
    if a.default_start_goal != b.default_start_goal {
        let d = |s: &Settings| s.default_start_goal.to_string();
        return pair("--default-start-goal", d(a), d(b));
    }
    if a.mazes.len() != b.mazes.len() {
        return pair(
            "maze count",
            a.mazes.len().to_string(),
            b.mazes.len().to_string(),
        );
    }
    match a.mazes.iter().zip(&b.mazes).find(|(x, y)| x != y) {
        Some((x, y)) => format!("maze {} ({}) vs {} ({})", x.name, x.lab, y.name, y.lab),
        None => "nothing".into(),
    }
}

/// Where a run came from: `file:line`.
type Origin = (usize, usize);

/// Checks each record against the plan and that no run is held twice; returns the runs and
/// failures in run-list order.
fn collect(
    files: &[(PathBuf, BenchFile)],
    settings: &Settings,
) -> Result<(Vec<RunRecord>, Vec<FailedRun>), CliError> {
    let plan = Plan::new(settings.mazes.len(), settings.seeds, settings.first_seed)
        .map_err(|e| CliError::failed(format!("{}: error: {e}", files[0].0.display())))?;
    let mut seen: BTreeMap<u64, Origin> = BTreeMap::new();
    let mut runs = Vec::new();
    let mut failed = Vec::new();
    for (f, (path, file)) in files.iter().enumerate() {
        let items = file
            .runs
            .iter()
            .map(|(n, r)| (*n, r.index, r.maze.as_str(), r.stats.seed))
            .chain(
                file.failed
                    .iter()
                    .map(|(n, r)| (*n, r.index, r.maze.as_str(), r.seed)),
            );
        for (line, index, maze, seed) in items {
            let at = format!("{}:{line}", path.display());
            let planned = settings
                .mazes
                .iter()
                .position(|m| m.name == maze)
                .and_then(|m| plan.index_of(m, seed));
            if planned != Some(index) {
                return Err(CliError::failed(format!(
                    "{at}: error: run {index} ({maze} seed {seed}) is not in the benchmark's run \
                     list"
                )));
            }
            if let Some(&(g, other)) = seen.get(&index) {
                return Err(CliError::failed(format!(
                    "{at}: error: run {maze} seed {seed} is also in {}:{other} (overlapping \
                     shards, or a file given twice)",
                    files[g].0.display()
                )));
            }
            seen.insert(index, (f, line));
        }
        runs.extend(file.runs.iter().map(|(_, r)| r.clone()));
        failed.extend(file.failed.iter().map(|(_, r)| r.clone()));
    }
    runs.sort_by_key(|r| r.index);
    failed.sort_by_key(|r| r.index);
    Ok((runs, failed))
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    let outputs: Vec<&Path> = args
        .json
        .iter()
        .chain(&args.markdown)
        .map(PathBuf::as_path)
        .collect();
    let inputs: Vec<&Path> = args.files.iter().map(PathBuf::as_path).collect();
    out_paths::check(&outputs, &inputs)?;
    let mut files: Vec<(PathBuf, BenchFile)> = Vec::new();
    for path in &args.files {
        let file = record::read(path)?;
        if file.truncated {
            eprint_line(format!(
                "{}: warning: skipped a truncated last line",
                path.display()
            ));
        }
        if let Some((first, f0)) = files.first() {
            let (a, b): (&Settings, &Settings) = (&f0.header.settings, &file.header.settings);
            if a != b {
                return Err(CliError::failed(format!(
                    "{}: error: not the same benchmark as {} ({})",
                    path.display(),
                    first.display(),
                    difference(a, b)
                )));
            }
        }
        files.push((path.clone(), file));
    }
    let first = files
        .first()
        .map(|(_, f)| f.header.clone())
        .ok_or_else(|| CliError::usage("error: no bench file to merge"))?;
    let (settings, planned) = (first.settings, first.runs_planned);
    let (runs, failed) = collect(&files, &settings)?;
    let summary = report::summarise(&settings, &runs, &failed, planned)?;
    if let Some(path) = &args.markdown {
        report::write_markdown(path, &summary)?;
    }
    if let Some(path) = &args.json {
        let mut w = Writer::create(path)?;
        let header = Header {
            settings: settings.clone(),
            shard: None,
            jobs: None,
            runs_planned: planned,
            runs_in_file: planned,
        };
        w.write("bench", &header)?;
        for r in &runs {
            w.write("run", r)?;
        }
        for f in &failed {
            w.write("failed", f)?;
        }
        w.write("summary", &summary)?;
    }
    report::print(&settings, &summary, &runs, None)?;
    report::exit_status(&summary, args.fail_on_unsuccessful)
}
