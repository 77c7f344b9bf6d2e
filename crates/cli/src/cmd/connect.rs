//! `ratolab connect`: RatoLab's agent as a client of a CiberRato simulator (the official one or
//! `ratolab serve`).

use std::net::{SocketAddr, ToSocketAddrs};
use std::time::Duration;

use rato_net::client::{connect, ConnectConfig};
use rato_session::agents;

use crate::error::{CliError, CliResult};
use crate::output::{eprint_line, Stdout};

/// Drive a robot of a CiberRato simulator with a RatoLab agent.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Simulator host.
    #[arg(long, default_value = "127.0.0.1")]
    pub host: String,
    /// Simulator registration port.
    #[arg(long, default_value_t = 6000)]
    pub port: u16,
    /// Robot name (default: the agent's own).
    #[arg(long)]
    pub name: Option<String>,
    /// Grid position (1-based; 0 = the first free one).
    #[arg(long, default_value_t = 0)]
    pub pos: u32,
    /// Agent name (see `ratolab run --list-agents`).
    #[arg(long, default_value = agents::DEFAULT_AGENT)]
    pub agent: String,
    /// Keep re-sending the registration for up to this many seconds (the official simulator
    /// can take 15 s to answer the first one).
    #[arg(long, default_value_t = 60)]
    pub connect_timeout: u64,
    /// Give up when no Measures arrives for this many seconds.
    #[arg(long, default_value_t = 10)]
    pub idle_timeout: u64,
    /// Print one JSON object with the client's report on stdout (robot and agent names, the
    /// agent's final state, Measures read, agent steps, stale Measures dropped, cycles the agent
    /// never saw, …).
    #[arg(long)]
    pub json: bool,
    /// Print only errors.
    #[arg(long)]
    pub quiet: bool,
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    let mut agent =
        agents::by_name(&args.agent).map_err(|e| CliError::usage(format!("error: {e}")))?;
    let server: SocketAddr = (args.host.as_str(), args.port)
        .to_socket_addrs()
        .ok()
        .and_then(|mut a| a.next())
        .ok_or_else(|| {
            CliError::usage(format!("error: cannot resolve {}:{}", args.host, args.port))
        })?;
    let config = ConnectConfig {
        server,
        name: args.name.clone(),
        position: args.pos,
        idle_timeout: Duration::from_secs(args.idle_timeout.max(1)),
        connect_timeout: Duration::from_secs(args.connect_timeout.max(1)),
        verbose: !args.quiet,
        ..ConnectConfig::default()
    };
    let robot_name = args.name.clone().unwrap_or_else(|| agent.spec().name);
    let report =
        connect(agent.as_mut(), &config).map_err(|e| CliError::failed(format!("error: {e}")))?;
    if args.json {
        let json = serde_json::json!({
            "robot_name": robot_name,
            "agent": args.agent,
            "agent_state": report.agent_state,
            "finished": report.finished,
            "timed_out": report.timed_out,
            "last_time": report.last_time,
            "measures": report.measures,
            "agent_steps": report.agent_steps,
            "stale_dropped": report.stale_dropped,
            "cycles_skipped": report.cycles_skipped,
            "ignored": report.ignored,
        });
        let mut out = Stdout::new();
        out.line(json)?;
        out.finish()?;
    }
    if !args.quiet {
        eprint_line(format_args!(
            "connect: {} after Time {} ({} Measures, {} agent steps, {} stale Measures dropped, \
             {} cycles not seen, {} ignored){}",
            if report.finished { "finished" } else { "ended" },
            report.last_time,
            report.measures,
            report.agent_steps,
            report.stale_dropped,
            report.cycles_skipped,
            report.ignored,
            if report.timed_out {
                ", simulator went silent"
            } else {
                ""
            }
        ));
    }
    Ok(())
}
