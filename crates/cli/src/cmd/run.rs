//! `ratolab run`: one headless run of one agent on one lab.

use std::path::PathBuf;
use std::time::Instant;

use rato_session::{agents, Session, SessionError, SessionOptions};

use crate::error::{CliError, CliResult};
use crate::load::MazeArgs;
use crate::output::Stdout;

/// One headless run: load the lab, run the agent to the end, print its statistics.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The maze, seed and noise.
    #[command(flatten)]
    pub maze: MazeArgs,
    /// Agent name (see `--list-agents`).
    #[arg(long, default_value = agents::DEFAULT_AGENT)]
    pub agent: String,
    /// Print one JSON object with the run statistics.
    #[arg(long)]
    pub json: bool,
    /// Write the run's event trace (state changes, targets, collisions, LEDs, replans) to FILE
    /// as JSON lines.
    #[arg(long, value_name = "FILE")]
    pub events: Option<PathBuf>,
    /// Print the agent names and exit.
    #[arg(long)]
    pub list_agents: bool,
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    let mut out = Stdout::new();
    if args.list_agents {
        for name in agents::names() {
            out.line(name)?;
        }
        return out.finish();
    }
    let maze = args.maze.load(false)?;
    let started = Instant::now();
    let mut session = Session::from_names(
        maze,
        args.maze.seed,
        &[args.agent.as_str()],
        SessionOptions::default(),
    )
    .map_err(|e| match e {
        SessionError::UnknownAgent(_) => CliError::usage(format!("error: {e}")),
        _ => CliError::failed(format!("error: {e}")),
    })?;
    session.run_to_end();
    let wall_ms = started.elapsed().as_secs_f64() * 1e3;
    let mut stats = session
        .run_stats()
        .into_iter()
        .next()
        .ok_or_else(|| CliError::failed("error: the session has no robot"))?;
    stats.wall_ms = wall_ms;
    if let Some(lab) = &args.maze.lab {
        stats.lab = lab.display().to_string();
    }
    if let Some(path) = &args.events {
        let mut text = String::new();
        for e in session.events() {
            let line =
                serde_json::to_string(e).map_err(|e| CliError::failed(format!("error: {e}")))?;
            text.push_str(&line);
            text.push('\n');
        }
        std::fs::write(path, text).map_err(|e| CliError::io(path, &e))?;
    }
    if args.json {
        let text =
            serde_json::to_string(&stats).map_err(|e| CliError::failed(format!("error: {e}")))?;
        out.line(text)?;
        return out.finish();
    }
    let opt = |v: Option<u32>| v.map_or("-".to_string(), |c| c.to_string());
    out.line(format_args!("lab            {}", stats.lab))?;
    out.line(format_args!(
        "agent          {} (seed {})",
        stats.agent, stats.seed
    ))?;
    out.line(format_args!(
        "outcome        {} (visited {}, returned {}), final state {}",
        if stats.success { "success" } else { "failure" },
        stats.visited,
        stats.returned,
        stats.final_state
    ))?;
    out.line(format_args!("collisions     {}", stats.collisions))?;
    out.line(format_args!(
        "cycles         arrival {}, return start {}, finish {}, simulated {}",
        opt(stats.arrival_cycle),
        opt(stats.return_start_cycle),
        opt(stats.finish_cycle),
        stats.cycles_simulated
    ))?;
    let lb = stats
        .return_distance_lower_bound
        .map_or("-".to_string(), |d| format!("{d:.2} units"));
    out.line(format_args!(
        "return         {} cycles; lower bound {} = {} cycles",
        opt(stats.return_cycles),
        lb,
        opt(stats.return_cycles_lower_bound)
    ))?;
    out.line(format_args!("score          {}", stats.score))?;
    out.line(format_args!("wall time      {:.1} ms", stats.wall_ms))?;
    Ok(())
}
