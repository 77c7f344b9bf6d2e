//! The bench file (`--json FILE`): JSON Lines, written as the bench goes so an interrupted bench
//! keeps every run it finished. Each line is an object whose `type` says what it is:
//!
//! - `bench` (first line): the settings ([`Settings`]: agent, noise, seeds, first seed, cycle
//!   cap, every maze with its files) and this file's shard, jobs and run counts ([`Header`]);
//! - `run`: one finished run ([`RunRecord`]), in the order runs finish;
//! - `failed`: a run that could not be done (its maze did not load, the session refused it);
//! - `summary` (last line, only when the bench ended): the table ([`super::table::Summary`]).
//!
//! `ratolab bench merge` reads `bench`, `run` and `failed` lines (summaries are recomputed).

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use rato_session::RunStats;
use serde::{Deserialize, Serialize};

use super::histogram::{Histogram, SparseHistogram};
use super::plan::Shard;
use crate::error::CliError;
use crate::load::Noise;

/// Version of the bench file layout; merge refuses other versions.
pub const FORMAT: u32 = 1;

/// One maze of the benchmark as the files name it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct MazeRef {
    /// Display name (unique within a benchmark).
    pub name: String,
    /// Lab XML or micromouse file, as given (relative to the directory ratolab ran in).
    pub lab: String,
    /// Grid XML, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grid: Option<String>,
    /// Parameters XML, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub params: Option<String>,
}

/// What makes two bench files parts of one benchmark: equal settings, same run list.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    /// Bench file layout version ([`FORMAT`]).
    pub format: u32,
    /// The `ratolab` version that wrote it.
    pub ratolab: String,
    /// Agent registry name.
    pub agent: String,
    /// Noise preset.
    pub noise: Noise,
    /// Seeds per maze.
    pub seeds: u64,
    /// First seed.
    pub first_seed: u64,
    /// Cycle cap per run (`--max-cycles`); `None`: each maze's SimTime.
    pub max_cycles: Option<u32>,
    /// Micromouse mazes without `S` or `G` take the classic default (`--default-start-goal`).
    #[serde(default)]
    pub default_start_goal: bool,
    /// `--scoring N` over every maze (else each maze's own: its manifest's, its parameters').
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scoring: Option<u32>,
    /// Every maze of the benchmark, in run-list order.
    pub mazes: Vec<MazeRef>,
}

/// The first line of a bench file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Header {
    /// The benchmark's settings.
    #[serde(flatten)]
    pub settings: Settings,
    /// The shard this file holds; `None`: every run (a whole bench or a merge).
    pub shard: Option<Shard>,
    /// Worker threads that ran it (affects the CPU-time figures only); `None` for a merge.
    pub jobs: Option<usize>,
    /// Runs of the whole benchmark (every shard).
    pub runs_planned: u64,
    /// Runs this file is meant to hold.
    pub runs_in_file: u64,
}

/// One finished run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// Index in the run list (see [`super::plan`]).
    pub index: u64,
    /// Maze name.
    pub maze: String,
    /// The session's statistics; `lab` is the lab file's path.
    #[serde(flatten)]
    pub stats: RunStats,
    /// `return_cycles / return_cycles_lower_bound` (the disc lower bound), when both exist.
    pub return_ratio: Option<f64>,
    /// Cycle at which the agent entered its `FINISHED` state; `None` if it never did.
    pub finished_cycle: Option<u32>,
    /// Fraction (0–1) of the reachable floor the agent had mapped (not `UNKNOWN`) when the run
    /// ended; `None` when the agent has no map or the start has no free space.
    pub exploration_share: Option<f64>,
    /// The reachable floor, units² (see [`super::area`]).
    pub reachable_area: Option<f64>,
    /// Median wall-clock time of the agent's `step`, µs.
    pub step_us_median: Option<f64>,
    /// 99.9th percentile of the agent's `step` time, µs.
    pub step_us_p999: Option<f64>,
    /// Longest agent `step`, µs.
    pub step_us_max: Option<f64>,
    /// Every `step` time, ns, as a histogram (what merges and per-maze figures are built from).
    pub step_ns: SparseHistogram,
}

impl RunRecord {
    /// The step-time histogram; an error for a malformed one.
    pub fn histogram(&self) -> Result<Histogram, String> {
        Histogram::from_sparse(&self.step_ns)
    }
}

/// A run that could not be done.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FailedRun {
    /// Index in the run list.
    pub index: u64,
    /// Maze name.
    pub maze: String,
    /// Lab file path.
    pub lab: String,
    /// The seed.
    pub seed: u64,
    /// Why (located, as printed).
    pub error: String,
}

/// Any line body with its `type` tag first.
#[derive(Serialize)]
struct Tagged<'a, T: Serialize> {
    #[serde(rename = "type")]
    kind: &'a str,
    #[serde(flatten)]
    body: &'a T,
}

/// One JSON line (with its newline) of `body` tagged `kind`.
pub fn line<T: Serialize>(kind: &str, body: &T) -> Result<String, CliError> {
    let mut s = serde_json::to_string(&Tagged { kind, body })
        .map_err(|e| CliError::failed(format!("error: cannot write JSON: {e}")))?;
    s.push('\n');
    Ok(s)
}

/// A bench file being written: every line goes to disk when written (one `write` call).
pub struct Writer {
    path: PathBuf,
    file: File,
}

impl Writer {
    /// Creates (or truncates) `path`.
    pub fn create(path: &Path) -> Result<Writer, CliError> {
        let file = File::create(path).map_err(|e| CliError::io(path, &e))?;
        Ok(Writer {
            path: path.to_path_buf(),
            file,
        })
    }

    /// Appends one tagged line.
    pub fn write<T: Serialize>(&mut self, kind: &str, body: &T) -> Result<(), CliError> {
        let text = line(kind, body)?;
        self.file
            .write_all(text.as_bytes())
            .and_then(|()| self.file.flush())
            .map_err(|e| CliError::io(&self.path, &e))
    }
}

/// The contents of one bench file.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchFile {
    /// Its first line.
    pub header: Header,
    /// Its runs with their 1-based line numbers.
    pub runs: Vec<(usize, RunRecord)>,
    /// Its failed runs with their line numbers.
    pub failed: Vec<(usize, FailedRun)>,
    /// A truncated last line was skipped (the bench was interrupted while writing it).
    pub truncated: bool,
}

/// Reads a bench file; errors are located `file:line: error: …`.
pub fn read(path: &Path) -> Result<BenchFile, CliError> {
    let text = std::fs::read_to_string(path).map_err(|e| CliError::io(path, &e))?;
    parse(&path.display().to_string(), &text)
}

/// Parses the text of a bench file named `name`.
pub fn parse(name: &str, text: &str) -> Result<BenchFile, CliError> {
    let at = |n: usize, msg: String| CliError::failed(format!("{name}:{n}: error: {msg}"));
    let mut header: Option<Header> = None;
    let mut file_runs = Vec::new();
    let mut failed = Vec::new();
    let mut truncated = false;
    let lines: Vec<&str> = text.split('\n').collect();
    for (i, raw) in lines.iter().enumerate() {
        let n = i + 1;
        if raw.trim().is_empty() {
            continue;
        }
        let value: serde_json::Value = match serde_json::from_str(raw) {
            Ok(v) => v,
            // The last line without its newline: the bench stopped while writing it.
            Err(_) if i + 1 == lines.len() && header.is_some() => {
                truncated = true;
                continue;
            }
            Err(e) => return Err(at(n, format!("not a JSON line: {e}"))),
        };
        let kind = value
            .get("type")
            .and_then(|t| t.as_str())
            .unwrap_or("")
            .to_string();
        if header.is_none() && kind != "bench" {
            return Err(at(
                n,
                "not a ratolab bench file (its first line is not a `bench` line)".into(),
            ));
        }
        let bad = |e: serde_json::Error| at(n, format!("bad `{kind}` line: {e}"));
        match kind.as_str() {
            "bench" if header.is_some() => return Err(at(n, "a second `bench` line".into())),
            "bench" => {
                let format = value.get("format").and_then(serde_json::Value::as_u64);
                if format != Some(u64::from(FORMAT)) {
                    return Err(at(
                        n,
                        format!("bench file format {format:?}, this ratolab reads {FORMAT}"),
                    ));
                }
                header = Some(serde_json::from_value(value).map_err(bad)?);
            }
            "run" => file_runs.push((n, serde_json::from_value(value).map_err(bad)?)),
            "failed" => failed.push((n, serde_json::from_value(value).map_err(bad)?)),
            "summary" => {}
            other => return Err(at(n, format!("unknown line type '{other}'"))),
        }
    }
    let header = header.ok_or_else(|| at(1, "empty bench file".into()))?;
    Ok(BenchFile {
        header,
        runs: file_runs,
        failed,
        truncated,
    })
}
