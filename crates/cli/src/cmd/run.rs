//! `ratolab run`: one headless run of one agent on one lab.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::time::Instant;

use rato_session::{agents, runfile, Event, Recorder, Session, SessionError, SessionOptions};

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
    /// as JSON lines, as the run goes (without it no trace is kept).
    #[arg(long, value_name = "FILE")]
    pub events: Option<PathBuf>,
    /// Write the run as a `.ratorun` replay file (the maze embedded, seed, agent and its
    /// configuration, noise, statistics, a digest every 200 cycles; see `ratolab replay`).
    #[arg(long, value_name = "FILE")]
    pub record: Option<PathBuf>,
    /// Stop after N cycles even if SimTime is later (default: SimTime; 100 000 when SimTime
    /// is 0, untimed). SimTime itself is at most 10 000 000.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..))]
    pub max_cycles: Option<u32>,
    /// Print the agent names and exit.
    #[arg(long)]
    pub list_agents: bool,
    /// Scoring modes 2 and 3: write the reference mapping.out / planning.out and the agent's
    /// own map / path file into DIR after the run, and print the official offline score.
    #[arg(long, value_name = "DIR")]
    pub course_out: Option<PathBuf>,
}

/// The `--events` file, written as the run goes (one JSON line per event).
struct EventFile<'a> {
    path: &'a Path,
    out: BufWriter<File>,
}

impl<'a> EventFile<'a> {
    fn create(path: &'a Path) -> Result<Self, CliError> {
        let file = File::create(path).map_err(|e| CliError::io(path, &e))?;
        Ok(Self {
            path,
            out: BufWriter::new(file),
        })
    }

    fn write(&mut self, events: &[Event]) -> CliResult {
        for e in events {
            serde_json::to_writer(&mut self.out, e)
                .map_err(|e| CliError::failed(format!("{}: error: {e}", self.path.display())))?;
            writeln!(self.out).map_err(|e| CliError::io(self.path, &e))?;
        }
        Ok(())
    }

    fn finish(mut self) -> CliResult {
        self.out.flush().map_err(|e| CliError::io(self.path, &e))
    }
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    let mut out = Stdout::new();
    if args.list_agents {
        // The registry's own table: name, then its one-line summary (the default first).
        for name in agents::names() {
            let summary = agents::summary(name).unwrap_or_default();
            out.line(format_args!("{name:12} {summary}"))?;
        }
        return out.finish();
    }
    let maze = args.maze.load(false)?;
    // Created before the run, so an unwritable path fails before any cycle is spent.
    let mut events = match &args.events {
        Some(path) => Some(EventFile::create(path)?),
        None => None,
    };
    // Checked before the run too, so an unwritable path costs no cycle.
    let record = match &args.record {
        Some(path) => Some((
            path,
            File::create(path).map_err(|e| CliError::io(path, &e))?,
        )),
        None => None,
    };
    let options = SessionOptions {
        max_cycles: args.max_cycles,
        record_events: events.is_some(),
        ..SessionOptions::default()
    };
    let started = Instant::now();
    let mut session = Session::from_names(maze, args.maze.seed, &[args.agent.as_str()], options)
        .map_err(|e| match e {
            SessionError::UnknownAgent(_) => CliError::usage(format!("error: {e}")),
            _ => CliError::failed(format!("error: {e}")),
        })?;
    let mut recorder = record
        .is_some()
        .then(|| Recorder::new(&session, runfile::DEFAULT_KEYFRAME_INTERVAL));
    while !session.is_over() {
        session.step();
        if let Some(file) = &mut events {
            file.write(&session.take_events())?;
        }
        if let Some(r) = &mut recorder {
            r.observe(&session);
        }
    }
    let wall_ms = started.elapsed().as_secs_f64() * 1e3;
    if let Some(file) = events {
        file.finish()?;
    }
    if let (Some((path, mut file)), Some(r)) = (record, recorder) {
        let run = r.finish(&session, args.maze.noise.name(), args.max_cycles);
        file.write_all(run.to_json().as_bytes())
            .and_then(|()| file.write_all(b"\n"))
            .map_err(|e| CliError::io(path, &e))?;
    }
    if let Some(dir) = &args.course_out {
        super::course_out::write(&session, dir)?;
    }
    let mut stats = session
        .run_stats()
        .into_iter()
        .next()
        .ok_or_else(|| CliError::failed("error: the session has no robot"))?;
    stats.wall_ms = wall_ms;
    if let Some(lab) = &args.maze.lab {
        stats.lab = lab.display().to_string();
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
