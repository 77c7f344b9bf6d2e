//! `ratolab serve`: a CiberRato-compatible simulator on UDP (spec §8), for existing CiberRato
//! agents and the official Viewer. Loopback only unless `--bind` says otherwise.

use std::net::IpAddr;
use std::path::PathBuf;
use std::time::Duration;

use rato_net::server::{ServeConfig, Server, ViewerControl};

use crate::error::{CliError, CliResult};
use crate::load::MazeArgs;
use crate::output::{eprint_line, Stdout};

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
    /// Lock-step: a running cycle advances as soon as every robot has sent its Actions,
    /// however long that takes (the run equals `ratolab run` for the same seed).
    #[arg(long)]
    pub lockstep: bool,
    /// Lock-step deadline: each robot gets a waiting credit of MS (spent by the time the others
    /// wait for it, MS/20 earned back per cycle) so a slow robot cannot stall the others.
    /// Default: no deadline.
    #[arg(long, value_name = "MS")]
    pub lockstep_timeout: Option<u64>,
    /// Lock-step with a viewer registered: at most one cycle per MS so the viewer can follow
    /// (default: the parameters' CycleTime; 0: no pacing).
    #[arg(long, value_name = "MS")]
    pub viewer_pace: Option<u64>,
    /// Remove a robot that sends nothing for this many seconds while the run is going (its
    /// grid position becomes free); 0: never.
    #[arg(long, default_value_t = 30.0, value_name = "SECONDS")]
    pub robot_timeout: f64,
    /// Drop a viewer that sends nothing (not even LabReq) this many seconds after it
    /// registered; 0: never.
    #[arg(long, default_value_t = 10.0, value_name = "SECONDS")]
    pub viewer_timeout: f64,
    /// Which viewers may Start, Stop and remove robots: first (the oldest viewer still
    /// registered), local (viewers on loopback), none, any. Default: first, or none with
    /// --autostart.
    #[arg(long, value_name = "WHO")]
    pub viewer_control: Option<ViewerControl>,
    /// End the run after this many cycles (the robots are told as at SimTime).
    #[arg(long, value_name = "CYCLES")]
    pub max_cycles: Option<u32>,
    /// Write the run statistics here at the end: one object per robot and line, with the
    /// fields of `ratolab run --json` plus `robot_name`.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Print only errors.
    #[arg(long)]
    pub quiet: bool,
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    let maze = args.maze.load(args.quiet)?;
    if args.lockstep_timeout.is_some() && !args.lockstep {
        return Err(CliError::usage(
            "error: --lockstep-timeout needs --lockstep",
        ));
    }
    let config = ServeConfig {
        bind: args.bind,
        port: args.port,
        autostart: args.autostart,
        lockstep: args.lockstep,
        lockstep_timeout: args
            .lockstep_timeout
            .map(|ms| Duration::from_millis(ms.max(1))),
        viewer_pace: args.viewer_pace.map(Duration::from_millis),
        robot_timeout: seconds(args.robot_timeout, "--robot-timeout")?,
        viewer_timeout: seconds(args.viewer_timeout, "--viewer-timeout")?,
        viewer_control: args.viewer_control,
        verbose: !args.quiet,
        max_cycles: args.max_cycles,
        reference_dir: Some(std::path::PathBuf::from(".")),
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
    let mut out = Stdout::new();
    out.line(format_args!("ratolab serve listening on {addr}"))?;
    out.finish()?;
    if !args.quiet {
        eprint_line(format_args!(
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
        ));
    }
    let report = server.run(None);
    if !args.quiet {
        eprint_line(format_args!(
            "serve: done after {} cycles{} ({} steps, {} Measures sent, {} datagrams ignored \
             ({} from a foreign address), {} lock-step timeouts, {} robots and {} viewers timed \
             out, {} viewer commands without control, {:.1} s running)",
            report.cycles,
            if report.capped { " (--max-cycles)" } else { "" },
            report.steps,
            report.measures_sent,
            report.ignored,
            report.foreign,
            report.lockstep_timeouts,
            report.timed_out_robots,
            report.timed_out_viewers,
            report.refused_commands,
            report.running_wall.as_secs_f64()
        ));
    }
    if let Some(path) = &args.json {
        let text = rato_net::stats::to_json_lines(&report.stats)
            .map_err(|e| CliError::failed(format!("error: {e}")))?;
        std::fs::write(path, text)
            .map_err(|e| CliError::failed(format!("{}: error: {e}", path.display())))?;
    }
    Ok(())
}

/// A timeout in seconds from the command line: 0 means never.
fn seconds(value: f64, flag: &str) -> Result<Option<Duration>, CliError> {
    if !value.is_finite() || !(0.0..=1e9).contains(&value) {
        return Err(CliError::usage(format!(
            "error: {flag} must be between 0 and 1e9 seconds"
        )));
    }
    Ok((value > 0.0).then(|| Duration::from_secs_f64(value)))
}
