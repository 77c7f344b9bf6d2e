//! `ratolab bench`: one agent over many mazes × seeds, in parallel across cores (rayon), with a
//! progress bar on a terminal (indicatif), printing the per-maze table and the totals.

mod manifest;
mod table;

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use rato_session::{agents, RunStats, Session, SessionOptions};
use rayon::prelude::*;
use serde::Serialize;

use crate::error::{CliError, CliResult};
use crate::load::{load_maze, Noise};
use manifest::Entry;
use table::Row;

/// Benchmark an agent: every maze × seed, then a table per maze (success rate, collisions,
/// median exploration and return cycles, return lower bound, return / lower bound, score) and
/// the totals.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Lab or micromouse files, or folders of them (scanned recursively).
    #[arg(value_name = "PATH", required_unless_present = "manifest")]
    pub paths: Vec<PathBuf>,
    /// A JSON manifest `[{"name", "lab", "grid"?, "params"?}]` (repeatable); paths are relative
    /// to the manifest's folder.
    #[arg(long, value_name = "FILE")]
    pub manifest: Vec<PathBuf>,
    /// Seeds per maze (seeds FIRST..FIRST+N−1).
    #[arg(long, default_value_t = 20)]
    pub seeds: u64,
    /// First seed.
    #[arg(long, default_value_t = 1)]
    pub first_seed: u64,
    /// Agent name.
    #[arg(long, default_value = agents::DEFAULT_AGENT)]
    pub agent: String,
    /// Noise preset applied over each maze's parameters.
    #[arg(long, value_enum, default_value_t = Noise::Maze)]
    pub noise: Noise,
    /// Write every run and the table as JSON.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Write the table as Markdown.
    #[arg(long, value_name = "FILE")]
    pub markdown: Option<PathBuf>,
    /// Worker threads (default: one per core).
    #[arg(long)]
    pub jobs: Option<usize>,
}

/// One run's record in the JSON output.
#[derive(Debug, Serialize)]
struct RunRecord<'a> {
    maze: &'a str,
    #[serde(flatten)]
    stats: &'a RunStats,
}

/// The JSON output.
#[derive(Debug, Serialize)]
struct Report<'a> {
    agent: &'a str,
    seeds: u64,
    first_seed: u64,
    noise: Noise,
    mazes: &'a [Row],
    total: &'a Row,
    failed_mazes: &'a [String],
    runs: Vec<RunRecord<'a>>,
}

fn progress(total: u64) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(total);
    if let Ok(style) =
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs  {elapsed} (eta {eta}) {msg}")
    {
        bar.set_style(style);
    }
    bar
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    agents::by_name(&args.agent).map_err(|e| CliError::usage(format!("error: {e}")))?;
    if args.seeds == 0 {
        return Err(CliError::usage("error: --seeds must be at least 1"));
    }
    let mut entries: Vec<Entry> = Vec::new();
    for m in &args.manifest {
        entries.extend(manifest::from_manifest(m)?);
    }
    entries.extend(manifest::from_paths(&args.paths)?);
    if entries.is_empty() {
        return Err(CliError::failed("error: no maze to benchmark"));
    }
    // Load every maze once; a maze that does not load is reported and left out.
    let mut mazes = Vec::new();
    let mut failed = Vec::new();
    for e in &entries {
        match load_maze(&e.files, true) {
            Ok(mut maze) => {
                args.noise.apply(&mut maze.params);
                mazes.push((e.name.clone(), maze));
            }
            Err(err) => {
                eprintln!("{}: skipped:\n{err}", e.name);
                failed.push(e.name.clone());
            }
        }
    }
    let jobs: Vec<(usize, u64)> = (0..mazes.len())
        .flat_map(|m| (0..args.seeds).map(move |k| (m, args.first_seed + k)))
        .collect();
    let bar = progress(jobs.len() as u64);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()
        .map_err(|e| CliError::failed(format!("error: thread pool: {e}")))?;
    let agent = args.agent.as_str();
    let results: Vec<Result<RunStats, String>> = pool.install(|| {
        jobs.par_iter()
            .map(|&(m, seed)| {
                let (name, maze) = &mazes[m];
                let started = Instant::now();
                let mut session = Session::from_names(
                    maze.clone(),
                    seed,
                    &[agent],
                    SessionOptions {
                        trail_len: 0,
                        ..SessionOptions::default()
                    },
                )
                .map_err(|e| format!("{name} seed {seed}: {e}"))?;
                session.run_to_end();
                let mut stats = session
                    .run_stats()
                    .into_iter()
                    .next()
                    .ok_or_else(|| format!("{name}: no robot"))?;
                stats.wall_ms = started.elapsed().as_secs_f64() * 1e3;
                stats.lab = name.clone();
                bar.inc(1);
                Ok(stats)
            })
            .collect()
    });
    bar.finish_and_clear();
    let mut runs: Vec<(usize, RunStats)> = Vec::new();
    for (r, &(m, _)) in results.into_iter().zip(&jobs) {
        match r {
            Ok(s) => runs.push((m, s)),
            Err(e) => {
                eprintln!("error: {e}");
                if !failed.contains(&mazes[m].0) {
                    failed.push(mazes[m].0.clone());
                }
            }
        }
    }
    let rows: Vec<Row> = mazes
        .iter()
        .enumerate()
        .map(|(i, (name, _))| {
            let of: Vec<&RunStats> = runs
                .iter()
                .filter(|(m, _)| *m == i)
                .map(|(_, s)| s)
                .collect();
            table::row(name, &of)
        })
        .collect();
    let all: Vec<&RunStats> = runs.iter().map(|(_, s)| s).collect();
    let total = table::row("total", &all);
    print!("{}", table::text(&rows, &total));
    println!("{}", table::final_states_line(&total));
    let wall: Vec<f64> = all.iter().map(|s| s.wall_ms).collect();
    if let Some(med) = table::median(wall) {
        println!(
            "agent {agent}, {} runs, median wall time {med:.1} ms per run",
            all.len()
        );
    }
    if let Some(path) = &args.markdown {
        std::fs::write(path, table::markdown(&rows, &total)).map_err(|e| CliError::io(path, &e))?;
    }
    if let Some(path) = &args.json {
        let report = Report {
            agent,
            seeds: args.seeds,
            first_seed: args.first_seed,
            noise: args.noise,
            mazes: &rows,
            total: &total,
            failed_mazes: &failed,
            runs: runs
                .iter()
                .map(|(m, s)| RunRecord {
                    maze: &mazes[*m].0,
                    stats: s,
                })
                .collect(),
        };
        let text = serde_json::to_string_pretty(&report)
            .map_err(|e| CliError::failed(format!("error: {e}")))?;
        std::fs::write(path, text).map_err(|e| CliError::io(path, &e))?;
    }
    if failed.is_empty() {
        Ok(())
    } else {
        Err(CliError::failed(format!(
            "error: {} maze(s) could not be run: {}",
            failed.len(),
            failed.join(", ")
        )))
    }
}
