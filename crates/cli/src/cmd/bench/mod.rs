//! `ratolab bench`: one agent over many mazes × seeds, in parallel across cores (rayon), with
//! progress on stderr (indicatif), every finished run streamed to the bench file, then the
//! per-maze table and the totals. `ratolab bench merge` joins shard files.
//!
//! Modules: [`manifest`] (which mazes), [`plan`] (the run list and its shards), [`execute`]
//! (the parallel runs), [`runner`] (one run, with [`timing`] and [`area`] for the step times and
//! the exploration share, [`histogram`] to aggregate the former), [`record`] (the JSON Lines
//! bench file), [`row`] / [`table`] / [`report`] (aggregation and output), [`merge`],
//! [`out_paths`] (checked before the first run), [`progress`].

mod area;
mod compare;
mod execute;
mod histogram;
mod manifest;
mod merge;
mod out_paths;
mod plan;
mod progress;
mod record;
mod report;
mod row;
mod runner;
mod table;
mod timing;

use std::path::{Path, PathBuf};

use rato_session::agents;

use crate::error::{CliError, CliResult};
use crate::load::Noise;
use manifest::Entry;
use plan::{Plan, Shard, MAX_SEEDS};
use record::{Header, MazeRef, Settings, Writer};

/// The exit rule, shown by `--help`.
const EXIT_HELP: &str = "\
Exit status: 0 when every run was done, whatever its outcome (an unsuccessful run is a
result); 1 when a maze file could not be loaded or run, an output could not be written, or,
with --fail-on-unsuccessful, a run did not succeed; 2 for bad arguments.";

/// Benchmark an agent: every maze × seed, then a table per maze (success rate, collisions,
/// median exploration and return cycles, return lower bound, return / lower bound and its 90th
/// percentile, cycles to FINISHED, share of the reachable floor mapped, the agent's step time,
/// score) and the totals.
#[derive(Debug, clap::Args)]
#[command(
    args_conflicts_with_subcommands = true,
    subcommand_negates_reqs = true,
    after_help = EXIT_HELP
)]
pub struct Args {
    /// `merge`: join bench files.
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Lab or micromouse files, or folders of them (scanned recursively).
    #[arg(value_name = "PATH", required_unless_present = "manifest")]
    pub paths: Vec<PathBuf>,
    /// A JSON manifest `[{"name", "lab", "grid"?, "params"?}]` (repeatable); paths are relative
    /// to the manifest's folder. Maze names must be unique.
    #[arg(long, value_name = "FILE")]
    pub manifest: Vec<PathBuf>,
    /// Seeds per maze (seeds FIRST..FIRST+N−1), at most 1 000 000.
    #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u64).range(1..=MAX_SEEDS))]
    pub seeds: u64,
    /// First seed (FIRST+N−1 must not pass 18446744073709551615).
    #[arg(long, default_value_t = 1)]
    pub first_seed: u64,
    /// Agent name (one of `ratolab run --list-agents`). Repeat it (up to 4) to compare agents:
    /// each one's table, then the tables side by side with the differences to the first
    /// agent, per maze (not with --json, --markdown or --shard).
    #[arg(long, default_value = agents::DEFAULT_AGENT)]
    pub agent: Vec<String>,
    /// Noise preset applied over each maze's parameters.
    #[arg(long, value_enum, default_value_t = Noise::Maze)]
    pub noise: Noise,
    /// A micromouse maze without `S` or `G` starts in the bottom-left cell with the goal at the
    /// maze centre (as `run --default-start-goal`), e.g. the training mazes.
    #[arg(long)]
    pub default_start_goal: bool,
    /// Stop each run after this many cycles (default: the maze's SimTime).
    #[arg(long, value_name = "CYCLES", value_parser = clap::value_parser!(u32).range(1..))]
    pub max_cycles: Option<u32>,
    /// Run only shard K of N (1 ≤ K ≤ N): the runs whose index in the maze-major run list is
    /// K−1 modulo N. Join the shards' --json files with `ratolab bench merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<Shard>,
    /// Write the bench file: JSON Lines, a `bench` line, one line per run as it finishes
    /// (an interrupted bench keeps them), then a `summary` line.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Write the table as Markdown.
    #[arg(long, value_name = "FILE")]
    pub markdown: Option<PathBuf>,
    /// Worker threads (default: one per core). More jobs than idle cores inflate the step-time
    /// tails (p99.9, max); use 1 on an idle machine for the cleanest step times.
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..))]
    pub jobs: Option<u16>,
    /// Exit 1 when any run did not succeed (for CI).
    #[arg(long)]
    pub fail_on_unsuccessful: bool,
    /// Scoring mode 0–3 for every maze (as `run --scoring`; default: each maze's own, from its
    /// manifest item or parameters).
    #[arg(long, value_name = "N", value_parser = crate::load::scoring_mode)]
    pub scoring: Option<u32>,
}

/// Subcommands of `bench`.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Merge bench files (shards of one benchmark) into one table.
    #[command(after_help = EXIT_HELP)]
    Merge(merge::Args),
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    if let Some(Command::Merge(m)) = args.command {
        return merge::run(m);
    }
    for a in &args.agent {
        agents::by_name(a).map_err(|e| CliError::usage(format!("error: {e}")))?;
    }
    if args.agent.len() > 4 {
        return Err(CliError::usage("error: at most 4 --agent to compare"));
    }
    if args.agent.len() > 1
        && (args.json.is_some() || args.markdown.is_some() || args.shard.is_some())
    {
        return Err(CliError::usage(
            "error: --json, --markdown and --shard take one --agent (run one bench per agent to keep their files)",
        ));
    }
    let mut entries: Vec<Entry> = Vec::new();
    for m in &args.manifest {
        entries.extend(manifest::from_manifest(m)?);
    }
    entries.extend(manifest::from_paths(&args.paths)?);
    if entries.is_empty() {
        return Err(CliError::failed("error: no maze to benchmark"));
    }
    manifest::check_unique(&entries)?;
    let plan = Plan::new(entries.len(), args.seeds, args.first_seed)
        .map_err(|e| CliError::usage(format!("error: {e}")))?;
    // Outputs before any maze is loaded or run: a bench that cannot write does not start.
    let outputs: Vec<&Path> = args
        .json
        .iter()
        .chain(&args.markdown)
        .map(PathBuf::as_path)
        .collect();
    let mut inputs: Vec<&Path> = args.manifest.iter().map(PathBuf::as_path).collect();
    inputs.extend(args.paths.iter().map(PathBuf::as_path));
    out_paths::check(&outputs, &inputs)?;
    let settings = Settings {
        format: record::FORMAT,
        ratolab: env!("CARGO_PKG_VERSION").to_string(),
        agent: args.agent.first().cloned().unwrap_or_default(),
        noise: args.noise,
        seeds: args.seeds,
        first_seed: args.first_seed,
        max_cycles: args.max_cycles,
        default_start_goal: args.default_start_goal,
        scoring: args.scoring,
        mazes: entries.iter().map(maze_ref).collect(),
    };
    let indices = plan.indices(args.shard);
    let jobs = args.jobs.map_or_else(
        || std::thread::available_parallelism().map_or(1, usize::from),
        usize::from,
    );
    let header = Header {
        settings: settings.clone(),
        shard: args.shard,
        jobs: Some(jobs),
        runs_planned: plan.total(),
        runs_in_file: indices.len() as u64,
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| CliError::failed(format!("error: thread pool: {e}")))?;
    if args.agent.len() > 1 {
        return compare_agents(&args, &entries, &plan, &indices, settings, &pool, jobs);
    }
    let mut writer = args.json.as_deref().map(Writer::create).transpose()?;
    if let Some(w) = &mut writer {
        w.write("bench", &header)?;
    }
    let mazes = execute::prepare(&entries, &plan, &indices, &settings, &pool);
    let execute::Outcome {
        runs,
        failed,
        write_error,
    } = execute::execute(&mazes, &plan, &indices, &settings, &pool, &mut writer)?;
    let summary = report::summarise(&settings, &runs, &failed, header.runs_in_file)?;
    // Files first, then the table: a closed stdout loses nothing.
    if let Some(w) = &mut writer {
        w.write("summary", &summary)?;
    }
    if let Some(path) = &args.markdown {
        report::write_markdown(path, &summary)?;
    }
    report::print(&settings, &summary, &runs, Some(jobs))?;
    if let Some(e) = write_error {
        return Err(e);
    }
    report::exit_status(&summary, args.fail_on_unsuccessful)
}

/// Several agents on the same mazes and seeds: each one's table, then the side-by-side table.
fn compare_agents(
    args: &Args,
    entries: &[Entry],
    plan: &Plan,
    indices: &[u64],
    base: Settings,
    pool: &rayon::ThreadPool,
    jobs: usize,
) -> CliResult {
    let mut summaries = Vec::new();
    let mut worst: CliResult = Ok(());
    for agent in &args.agent {
        let settings = Settings {
            agent: agent.clone(),
            ..base.clone()
        };
        let mazes = execute::prepare(entries, plan, indices, &settings, pool);
        let outcome = execute::execute(&mazes, plan, indices, &settings, pool, &mut None)?;
        let summary = report::summarise(
            &settings,
            &outcome.runs,
            &outcome.failed,
            indices.len() as u64,
        )?;
        report::print(&settings, &summary, &outcome.runs, Some(jobs))?;
        if worst.is_ok() {
            worst = report::exit_status(&summary, args.fail_on_unsuccessful);
        }
        summaries.push((agent.clone(), summary));
    }
    let mut out = crate::output::Stdout::new();
    out.line(format!(
        "side by side ({} seeds per maze; Δ = agent − {}):",
        args.seeds, args.agent[0]
    ))?;
    out.text(&compare::text(&summaries))?;
    out.finish()?;
    worst
}

/// How the bench file names a maze.
pub(crate) fn maze_ref(e: &Entry) -> MazeRef {
    let shown = |p: &Option<PathBuf>| p.as_ref().map(|p| p.display().to_string());
    MazeRef {
        name: e.name.clone(),
        lab: shown(&e.files.lab).unwrap_or_default(),
        grid: shown(&e.files.grid),
        params: shown(&e.files.params),
    }
}
