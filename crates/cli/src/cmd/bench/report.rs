//! What a bench and a merge do once the runs are in: aggregate them ([`summarise`]), print the
//! table, write the Markdown and decide the exit status ([`exit_status`]).

use std::path::Path;

use super::histogram::Histogram;
use super::record::{FailedRun, RunRecord, Settings};
use super::row::{self, median, Summary};
use super::table;
use crate::error::{CliError, CliResult};
use crate::output::{eprint_line, Stdout};

/// Aggregates `runs` (and counts `failed`) per maze, in the order of `settings.mazes`;
/// `runs_in_file` is how many runs the file is meant to hold. An error names a run whose
/// step-time histogram is malformed.
pub fn summarise(
    settings: &Settings,
    runs: &[RunRecord],
    failed: &[FailedRun],
    runs_in_file: u64,
) -> Result<Summary, CliError> {
    let mut total_steps = Histogram::default();
    let mut rows = Vec::new();
    for m in &settings.mazes {
        let of: Vec<&RunRecord> = runs.iter().filter(|r| r.maze == m.name).collect();
        if of.is_empty() {
            continue;
        }
        let mut steps = Histogram::default();
        for r in &of {
            let h = r.histogram().map_err(|e| {
                CliError::failed(format!(
                    "error: run {} ({} seed {}): {e}",
                    r.index, r.maze, r.stats.seed
                ))
            })?;
            steps.merge(&h);
        }
        total_steps.merge(&steps);
        rows.push(row::row(&m.name, &of, &steps));
    }
    let all: Vec<&RunRecord> = runs.iter().collect();
    let total = row::row("total", &all, &total_steps);
    let mut failed_mazes: Vec<String> = Vec::new();
    for m in &settings.mazes {
        if failed.iter().any(|f| f.maze == m.name) {
            failed_mazes.push(m.name.clone());
        }
    }
    let (done, bad) = (runs.len() as u64, failed.len() as u64);
    Ok(Summary {
        mazes: rows,
        total,
        failed_mazes,
        runs_done: done,
        runs_failed: bad,
        runs_in_file,
        complete: done + bad >= runs_in_file,
    })
}

/// Prints the table, the final states, and a line on run times; `jobs` is the worker count
/// (`None` for a merge, whose runs may come from different machines). A missing-runs warning
/// goes to stderr.
pub fn print(
    settings: &Settings,
    summary: &Summary,
    runs: &[RunRecord],
    jobs: Option<usize>,
) -> CliResult {
    let mut out = Stdout::new();
    out.text(&table::text(&summary.mazes, &summary.total))?;
    out.line(table::final_states_line(&summary.total))?;
    let wall = median(runs.iter().map(|r| r.stats.wall_ms).collect());
    let mut line = format!("agent {}, {} runs", settings.agent, runs.len());
    if let Some(med) = wall {
        line.push_str(&format!(", median wall time {med:.1} ms per run"));
    }
    out.line(line)?;
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    out.line(match jobs {
        Some(j) => format!(
            "step µs: wall-clock time of the agent's step per cycle, {j} jobs on {cores} cores \
             (more jobs than idle cores inflate p99.9 and max; --jobs 1 on an idle machine \
             gives the cleanest figures)"
        ),
        None => "step µs: wall-clock time of the agent's step per cycle (merged files)".into(),
    })?;
    out.finish()?;
    if !summary.complete {
        let missing = summary
            .runs_in_file
            .saturating_sub(summary.runs_done + summary.runs_failed);
        eprint_line(format!(
            "warning: {missing} of {} runs are missing (interrupted bench or absent shard)",
            summary.runs_in_file
        ));
    }
    Ok(())
}

/// Writes the Markdown table to `path`.
pub fn write_markdown(path: &Path, summary: &Summary) -> CliResult {
    std::fs::write(path, table::markdown(&summary.mazes, &summary.total))
        .map_err(|e| CliError::io(path, &e))
}

/// The exit rule: `Ok` when every run was done, whatever its outcome; exit 1 when a run could
/// not be done (a maze that does not load, a refused session), or with `fail_on_unsuccessful`
/// when a run did not succeed or is missing.
pub fn exit_status(summary: &Summary, fail_on_unsuccessful: bool) -> CliResult {
    if !summary.failed_mazes.is_empty() {
        return Err(CliError::failed(format!(
            "error: {} run(s) of {} maze(s) could not be done: {}",
            summary.runs_failed,
            summary.failed_mazes.len(),
            summary.failed_mazes.join(", ")
        )));
    }
    if fail_on_unsuccessful {
        let unsuccessful = summary.total.runs - summary.total.successes;
        let missing = summary
            .runs_in_file
            .saturating_sub(summary.runs_done + summary.runs_failed);
        if unsuccessful > 0 || missing > 0 {
            return Err(CliError::failed(format!(
                "error: --fail-on-unsuccessful: {unsuccessful} run(s) did not succeed, \
                 {missing} missing"
            )));
        }
    }
    Ok(())
}
