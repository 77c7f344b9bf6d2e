//! Doing the runs of a bench: load the mazes the shard needs, run them in parallel, stream
//! every record to the bench file as it arrives.

use std::any::Any;
use std::panic::AssertUnwindSafe;
use std::sync::mpsc;

use rayon::prelude::*;

use super::area::ReachableArea;
use super::manifest::Entry;
use super::plan::Plan;
use super::progress::Progress;
use super::record::{FailedRun, RunRecord, Settings, Writer};
use super::runner::{self, Prepared, RunSettings};
use crate::error::CliError;
use crate::load::{load_maze_with, LoadSettings};
use crate::output::eprint_line;

/// What the runs gave: records and failures in run-list order, and the first write error (the
/// runs went on without the file, so the table can still be printed).
pub struct Outcome {
    /// Runs done.
    pub runs: Vec<RunRecord>,
    /// Runs that could not be done.
    pub failed: Vec<FailedRun>,
    /// The first error writing the bench file.
    pub write_error: Option<CliError>,
}

/// Loads the mazes the shard runs (each once, with its reachable area) in parallel; a maze
/// that does not load is its located error. Indexed like `entries`.
pub fn prepare(
    entries: &[Entry],
    plan: &Plan,
    indices: &[u64],
    settings: &Settings,
    pool: &rayon::ThreadPool,
) -> Vec<Option<Result<Prepared, String>>> {
    let load = LoadSettings {
        quiet: true,
        default_start_goal: settings.default_start_goal,
        ..LoadSettings::default()
    };
    let mut wanted = vec![false; entries.len()];
    for &i in indices {
        wanted[plan.run(i).maze] = true;
    }
    pool.install(|| {
        entries
            .par_iter()
            .zip(wanted)
            .map(|(e, wanted)| {
                wanted.then(|| {
                    let mut maze = load_maze_with(&e.files, &load).map_err(|e| e.to_string())?;
                    settings.noise.apply(&mut maze.params);
                    if let Some(mode) = settings.scoring.or(e.scoring) {
                        maze.params.scoring_mode = mode;
                    }
                    Ok(Prepared {
                        name: e.name.clone(),
                        lab: super::maze_ref(e).lab,
                        area: ReachableArea::of(&maze),
                        maze,
                    })
                })
            })
            .collect()
    })
}

/// Runs the shard in parallel; every record goes to the bench file as it arrives.
pub fn execute(
    mazes: &[Option<Result<Prepared, String>>],
    plan: &Plan,
    indices: &[u64],
    settings: &Settings,
    pool: &rayon::ThreadPool,
    writer: &mut Option<Writer>,
) -> Result<Outcome, CliError> {
    let mut failed = Vec::new();
    let mut todo = Vec::new();
    for &index in indices {
        let run = plan.run(index);
        match &mazes[run.maze] {
            Some(Ok(_)) => todo.push(index),
            Some(Err(e)) => {
                if !failed
                    .iter()
                    .any(|f: &FailedRun| f.maze == settings.mazes[run.maze].name)
                {
                    eprint_line(format!("{}: skipped:\n{e}", settings.mazes[run.maze].name));
                }
                failed.push(failed_run(settings, index, run.seed, run.maze, e.clone()));
            }
            None => {}
        }
    }
    if let Some(w) = writer.as_mut() {
        for f in &failed {
            w.write("failed", f)?;
        }
    }
    let run_settings = RunSettings {
        agent: &settings.agent,
        max_cycles: settings.max_cycles,
    };
    let mut bar = Progress::new(indices.len() as u64);
    for _ in &failed {
        bar.inc(false);
    }
    let (tx, rx) = mpsc::channel::<(u64, Result<RunRecord, String>)>();
    let mut runs = Vec::with_capacity(todo.len());
    let mut write_error = None;
    std::thread::scope(|scope| {
        scope.spawn(|| {
            pool.install(|| {
                todo.par_iter().for_each_with(tx, |tx, &index| {
                    let run = plan.run(index);
                    if let Some(Ok(maze)) = &mazes[run.maze] {
                        // A panicking agent or simulator loses one run, not the bench.
                        let result = std::panic::catch_unwind(AssertUnwindSafe(|| {
                            runner::run_one(index, maze, run.seed, run_settings)
                        }))
                        .unwrap_or_else(|panic| Err(panic_message(&maze.lab, run.seed, &*panic)));
                        // The receiver lives until every sender is gone.
                        tx.send((index, result)).ok();
                    }
                });
            });
        });
        for (index, result) in rx {
            let run = plan.run(index);
            let (kind, ok) = match result {
                Ok(r) => {
                    let w = writer.as_mut().map(|w| w.write("run", &r));
                    runs.push(r);
                    (w, true)
                }
                Err(e) => {
                    eprint_line(format!("error: {e}"));
                    let f = failed_run(settings, index, run.seed, run.maze, e);
                    let w = writer.as_mut().map(|w| w.write("failed", &f));
                    failed.push(f);
                    (w, false)
                }
            };
            if let Some(Err(e)) = kind {
                if write_error.is_none() {
                    eprint_line(&e);
                    *writer = None;
                    write_error = Some(e);
                }
            }
            bar.inc(ok);
        }
    });
    bar.finish();
    runs.sort_by_key(|r| r.index);
    failed.sort_by_key(|f| f.index);
    Ok(Outcome {
        runs,
        failed,
        write_error,
    })
}

fn failed_run(settings: &Settings, index: u64, seed: u64, maze: usize, error: String) -> FailedRun {
    let m = &settings.mazes[maze];
    FailedRun {
        index,
        maze: m.name.clone(),
        lab: m.lab.clone(),
        seed,
        error,
    }
}

/// The error of a run that panicked (a bug in the agent or the simulator).
fn panic_message(lab: &str, seed: u64, panic: &(dyn Any + Send)) -> String {
    let what = panic
        .downcast_ref::<&str>()
        .map(|s| (*s).to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into());
    format!("{lab}: seed {seed}: the run panicked (a bug): {what}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_the_run_s_error() {
        let caught = std::panic::catch_unwind(|| panic!("index {} out of range", 7));
        let msg = caught.err().map(|p| panic_message("m.txt", 3, &*p));
        assert_eq!(
            msg.as_deref(),
            Some("m.txt: seed 3: the run panicked (a bug): index 7 out of range")
        );
        let caught = std::panic::catch_unwind(|| std::panic::panic_any(5u8));
        let msg = caught.err().map(|p| panic_message("m.txt", 3, &*p));
        assert!(msg.is_some_and(|m| m.ends_with("unknown panic")));
    }
}
