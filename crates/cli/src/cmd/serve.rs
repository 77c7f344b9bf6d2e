//! `ratolab serve`: a CiberRato-compatible simulator on UDP (spec §8), for existing CiberRato
//! agents and the official Viewer. Loopback only unless `--bind` says otherwise.

use std::net::IpAddr;
use std::path::PathBuf;
use std::time::Duration;

use rato_net::server::{ServeConfig, Server};

use crate::error::{CliError, CliResult};
use crate::load::MazeArgs;

/// Serve a lab to CiberRato clients (robots on the port, viewers too).
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The maze, seed and noise.
    #[command(flatten)]
    pub maze: MazeArgs,
    /// Receptionist UDP port (0 picks a free one and prints it).
    #[arg(long, default_value_t = 6000)]
    pub port: u16,
    /// Address to bind (default loopback only; 0.0.0.0 exposes the simulator to the network).
    #[arg(long, default_value = "127.0.0.1")]
    pub bind: IpAddr,
    /// Start once N robots are registered (no viewer needed).
    #[arg(long, value_name = "N")]
    pub autostart: Option<usize>,
    /// Lock-step: a running cycle advances as soon as every robot has sent its Actions.
    #[arg(long)]
    pub lockstep: bool,
    /// Lock-step: longest wait for a robot's Actions, milliseconds.
    #[arg(long, default_value_t = 1000, value_name = "MS")]
    pub lockstep_timeout: u64,
    /// Stop after this many cycles even if the run is not over.
    #[arg(long, value_name = "CYCLES")]
    pub max_cycles: Option<u32>,
    /// Write the run statistics here at the end (one `ratolab run --json` object per robot
    /// and line).
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Print only errors.
    #[arg(long)]
    pub quiet: bool,
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    let maze = args.maze.load(args.quiet)?;
    let config = ServeConfig {
        bind: args.bind,
        port: args.port,
        autostart: args.autostart,
        lockstep: args.lockstep,
        lockstep_timeout: Duration::from_millis(args.lockstep_timeout.max(1)),
        verbose: !args.quiet,
        max_cycles: args.max_cycles,
        lab_label: args
            .maze
            .lab
            .as_ref()
            .map(|p| p.display().to_string())
            .unwrap_or_default(),
        ..ServeConfig::default()
    };
    let server = Server::bind(&maze, args.maze.seed, config).map_err(|e| {
        CliError::failed(format!(
            "error: cannot bind {}:{}: {e}",
            args.bind, args.port
        ))
    })?;
    let addr = server
        .local_addr()
        .map_err(|e| CliError::failed(format!("error: {e}")))?;
    // The first line on stdout is the address (tests and scripts read the port from it).
    println!("ratolab serve listening on {addr}");
    if !args.quiet {
        eprintln!(
            "serve: {} ({} grid positions, CycleTime {} ms, SimTime {}){}",
            if maze.lab.name.is_empty() {
                "lab"
            } else {
                maze.lab.name.as_str()
            },
            maze.grid.positions.len(),
            maze.params.cycle_time_ms,
            maze.params.sim_time,
            if args.lockstep { ", lock-step" } else { "" }
        );
    }
    let report = server.run(None);
    if !args.quiet {
        eprintln!(
            "serve: done after {} cycles ({} steps, {} Measures sent, {} datagrams ignored, {} \
             lock-step timeouts, {:.1} s running)",
            report.cycles,
            report.steps,
            report.measures_sent,
            report.ignored,
            report.lockstep_timeouts,
            report.running_wall.as_secs_f64()
        );
    }
    if let Some(path) = &args.json {
        let text = rato_net::stats::to_json_lines(&report.stats)
            .map_err(|e| CliError::failed(format!("error: {e}")))?;
        std::fs::write(path, text)
            .map_err(|e| CliError::failed(format!("{}: error: {e}", path.display())))?;
    }
    Ok(())
}
