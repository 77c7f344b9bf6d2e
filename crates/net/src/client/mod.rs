//! `ratolab connect`: RatoLab's agent as a CiberRato client (spec §8).
//!
//! Registers on the receptionist port with the agent's name and IR sensor angles (retried
//! until [`ConnectConfig::connect_timeout`], see [`register`]), takes the Parameters of the
//! Reply, then talks only to the Reply's source port (the socket is connected to it, so the
//! kernel drops datagrams from anyone else). Each time it reads, it drains the socket and
//! acts on the newest Measures only, as CiberRato clients do: Measures that queued up while the
//! agent was thinking are stale and dropped (counted in [`ConnectReport::stale_dropped`]). The
//! agent gets the first Measures (Time 0) and then each new cycle once: it is not called again
//! while the simulator waits for Start (Time stays 0) or is paused (Stop on), exactly as the
//! in-process session calls it. The client ends after the agent turned EndLed on and the
//! simulator echoed it, or when the run is over (both buttons off after Time 0).

mod newest;
mod register;

use std::net::{IpAddr, Ipv4Addr, Ipv6Addr, SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

use rato_types::{Agent, SimParams};
use thiserror::Error;

use crate::codec::actions::write_actions;
use crate::codec::frame;
use crate::codec::register::write_robot_registration;

/// Client options.
#[derive(Debug, Clone, PartialEq)]
pub struct ConnectConfig {
    /// Simulator address (receptionist). Default 127.0.0.1:6000.
    pub server: SocketAddr,
    /// Robot name; the agent's own name when `None`.
    pub name: Option<String>,
    /// Grid position asked for (1-based; 0 = first free). Default 0.
    pub position: u32,
    /// First wait for the Reply before re-sending the registration (then doubling, up to
    /// 4 s). Default 0.5 s.
    pub reply_timeout: Duration,
    /// Give up registering after this long. Default 60 s (the official simulator can take
    /// 15 s to answer its first registration).
    pub connect_timeout: Duration,
    /// Give up when no Measures arrives for this long. Default 10 s.
    pub idle_timeout: Duration,
    /// Print on stderr while waiting for the simulator. Default false.
    pub verbose: bool,
}

impl Default for ConnectConfig {
    fn default() -> Self {
        Self {
            server: SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), 6000),
            name: None,
            position: 0,
            reply_timeout: Duration::from_millis(500),
            connect_timeout: Duration::from_secs(60),
            idle_timeout: Duration::from_secs(10),
            verbose: false,
        }
    }
}

/// Why a connection failed.
#[derive(Debug, Error)]
pub enum ConnectError {
    /// A socket error.
    #[error("network error: {0}")]
    Io(#[from] std::io::Error),
    /// No Reply within the connect timeout.
    #[error("no reply from the simulator at {0} within {1:?} (--connect-timeout)")]
    NoReply(SocketAddr, Duration),
    /// The simulator refused the robot (grid full or position taken).
    #[error("the simulator refused the registration")]
    Refused,
}

/// How the client's run went.
#[derive(Debug, Clone, PartialEq)]
pub struct ConnectReport {
    /// The simulator's parameters from the Reply.
    pub params: SimParams,
    /// The robot's dedicated simulator port.
    pub robot_port: SocketAddr,
    /// Measures received (read from the socket, stale ones included).
    pub measures: u64,
    /// Times the agent was called.
    pub agent_steps: u64,
    /// Measures dropped unread by the agent because one of a later `Time` had already arrived.
    pub stale_dropped: u64,
    /// Running cycles the agent never saw: the sum of the `Time` gaps between two calls
    /// (dropped stale Measures and Measures lost on the way).
    pub cycles_skipped: u64,
    /// Datagrams that could not be parsed (skipped).
    pub ignored: u64,
    /// The last Measures `Time`.
    pub last_time: u32,
    /// The agent's state name at the end, if it reports one.
    pub agent_state: Option<String>,
    /// The agent turned EndLed on and the simulator showed it.
    pub finished: bool,
    /// The run ended because Measures stopped arriving (or the simulator's port closed).
    pub timed_out: bool,
}

/// Register `agent` with the simulator and drive it until the run ends.
pub fn connect(
    agent: &mut dyn Agent,
    config: &ConnectConfig,
) -> Result<ConnectReport, ConnectError> {
    let local: IpAddr = match config.server.ip() {
        IpAddr::V4(_) => Ipv4Addr::UNSPECIFIED.into(),
        IpAddr::V6(_) => Ipv6Addr::UNSPECIFIED.into(),
    };
    let socket = UdpSocket::bind(SocketAddr::new(local, 0))?;
    let mut spec = agent.spec();
    if let Some(name) = &config.name {
        spec.name.clone_from(name);
    }
    let registration = frame(&write_robot_registration(&spec, config.position));
    let (params, robot_port) = register::register(&socket, &registration, config)?;
    // Only the robot's port may talk to us from now on (the kernel drops the rest).
    socket.connect(robot_port)?;
    agent.start(&params);

    let mut report = ConnectReport {
        params,
        robot_port,
        measures: 0,
        agent_steps: 0,
        stale_dropped: 0,
        cycles_skipped: 0,
        ignored: 0,
        last_time: 0,
        agent_state: None,
        finished: false,
        timed_out: false,
    };
    // Time of the last Measures given to the agent: the agent sees the first Measures (its
    // Time 0, whatever the buttons say, as in the in-process session), then each new Time once,
    // except while the simulator is paused (Stop on).
    let mut given: Option<u32> = None;
    let mut end_sent = false;
    let mut reader = newest::Newest::new(&socket)?;
    let mut last_rx = Instant::now();
    loop {
        let m = match reader.next(given, &mut report)? {
            Some(m) => m,
            None => {
                if reader.closed || last_rx.elapsed() >= config.idle_timeout {
                    report.timed_out = true;
                    report.finished = end_sent;
                    report.agent_state = agent.status().map(|s| s.state.to_string());
                    return Ok(report);
                }
                continue;
            }
        };
        last_rx = Instant::now();
        report.last_time = m.time;
        if end_sent && m.leds.end {
            report.finished = true;
            report.agent_state = agent.status().map(|s| s.state.to_string());
            return Ok(report);
        }
        if !m.buttons.start && !m.buttons.stop && m.time > 0 {
            report.agent_state = agent.status().map(|s| s.state.to_string());
            return Ok(report); // the simulation is over (FINISHED)
        }
        let first = given.is_none();
        if !first && (given == Some(m.time) || m.buttons.stop) {
            continue; // waiting for Start, or paused
        }
        if let Some(g) = given {
            report.cycles_skipped += u64::from(m.time.saturating_sub(g).saturating_sub(1));
        }
        given = Some(m.time);
        let actions = agent.step(&m);
        report.agent_steps += 1;
        end_sent |= actions.end_led == Some(true);
        match socket.send(&frame(&write_actions(&actions))) {
            Ok(_) => {}
            // The simulator's port closed (ICMP): the next read reports it.
            Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => {}
            Err(e) => return Err(e.into()),
        }
    }
}

pub(crate) fn is_timeout(e: &std::io::Error) -> bool {
    matches!(
        e.kind(),
        std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
    )
}
