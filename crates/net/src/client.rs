//! `ratolab connect`: RatoLab's agent as a CiberRato client (spec §8).
//!
//! Registers on the receptionist port with the agent's name and IR sensor angles, takes the
//! Parameters of the Reply, then talks only to the Reply's source port. The agent gets the
//! first Measures (Time 0) and then each new cycle once: it is not called again while the
//! simulator waits for Start (Time stays 0) or is paused (Stop on), exactly as the in-process
//! session calls it. The client ends after the agent turned EndLed on and the simulator echoed
//! it, or when the run is over (both buttons off after Time 0).

use std::net::{IpAddr, Ipv4Addr, Ipv6Addr, SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

use rato_types::{Agent, SimParams};
use thiserror::Error;

use crate::codec::actions::write_actions;
use crate::codec::measures::parse_measures;
use crate::codec::register::write_robot_registration;
use crate::codec::reply::{parse_reply, Reply};
use crate::codec::{frame, unframe, RECV_BUFFER};

/// Client options.
#[derive(Debug, Clone, PartialEq)]
pub struct ConnectConfig {
    /// Simulator address (receptionist). Default 127.0.0.1:6000.
    pub server: SocketAddr,
    /// Robot name; the agent's own name when `None`.
    pub name: Option<String>,
    /// Grid position asked for (1-based; 0 = first free). Default 0.
    pub position: u32,
    /// Wait for the Reply before re-sending the registration. Default 1 s.
    pub reply_timeout: Duration,
    /// Registration attempts. Default 5.
    pub attempts: u32,
    /// Give up when no Measures arrives for this long. Default 10 s.
    pub idle_timeout: Duration,
}

impl Default for ConnectConfig {
    fn default() -> Self {
        Self {
            server: SocketAddr::new(IpAddr::V4(Ipv4Addr::LOCALHOST), 6000),
            name: None,
            position: 0,
            reply_timeout: Duration::from_secs(1),
            attempts: 5,
            idle_timeout: Duration::from_secs(10),
        }
    }
}

/// Why a connection failed.
#[derive(Debug, Error)]
pub enum ConnectError {
    /// A socket error.
    #[error("network error: {0}")]
    Io(#[from] std::io::Error),
    /// No Reply after every attempt.
    #[error("no reply from the simulator at {0}")]
    NoReply(SocketAddr),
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
    /// Measures received.
    pub measures: u64,
    /// Times the agent was called.
    pub agent_steps: u64,
    /// Datagrams that could not be parsed (skipped).
    pub ignored: u64,
    /// The last Measures `Time`.
    pub last_time: u32,
    /// The agent turned EndLed on and the simulator showed it.
    pub finished: bool,
    /// The run ended because Measures stopped arriving.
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
    let (params, robot_port) = register(&socket, &registration, config)?;
    agent.start(&params);

    let mut report = ConnectReport {
        params,
        robot_port,
        measures: 0,
        agent_steps: 0,
        ignored: 0,
        last_time: 0,
        finished: false,
        timed_out: false,
    };
    // Time of the last Measures given to the agent: the agent sees the first Measures (its
    // Time 0, whatever the buttons say, as in the in-process session), then each new Time once,
    // except while the simulator is paused (Stop on).
    let mut given: Option<u32> = None;
    let mut end_sent = false;
    let mut buf = vec![0u8; RECV_BUFFER];
    let mut last_rx = Instant::now();
    socket.set_read_timeout(Some(Duration::from_millis(100)))?;
    loop {
        let (n, from) = match socket.recv_from(&mut buf) {
            Ok(x) => x,
            Err(e) if is_timeout(&e) => {
                if last_rx.elapsed() >= config.idle_timeout {
                    report.timed_out = true;
                    report.finished = end_sent;
                    return Ok(report);
                }
                continue;
            }
            Err(e) => return Err(e.into()),
        };
        if from != robot_port {
            report.ignored += 1;
            continue;
        }
        let Ok(m) = unframe(&buf[..n], RECV_BUFFER).and_then(|t| parse_measures(&t)) else {
            report.ignored += 1;
            continue;
        };
        last_rx = Instant::now();
        report.measures += 1;
        report.last_time = m.time;
        if end_sent && m.leds.end {
            report.finished = true;
            return Ok(report);
        }
        if !m.buttons.start && !m.buttons.stop && m.time > 0 {
            return Ok(report); // the simulation is over (FINISHED)
        }
        let first = given.is_none();
        if !first && (given == Some(m.time) || m.buttons.stop) {
            continue; // waiting for Start, or paused
        }
        given = Some(m.time);
        let actions = agent.step(&m);
        report.agent_steps += 1;
        end_sent |= actions.end_led == Some(true);
        socket.send_to(&frame(&write_actions(&actions)), robot_port)?;
    }
}

fn is_timeout(e: &std::io::Error) -> bool {
    matches!(
        e.kind(),
        std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
    )
}

/// Send the registration until a Reply arrives; the Reply's source is the robot's port.
fn register(
    socket: &UdpSocket,
    registration: &[u8],
    config: &ConnectConfig,
) -> Result<(SimParams, SocketAddr), ConnectError> {
    let mut buf = vec![0u8; RECV_BUFFER];
    socket.set_read_timeout(Some(Duration::from_millis(50)))?;
    for _ in 0..config.attempts.max(1) {
        socket.send_to(registration, config.server)?;
        let deadline = Instant::now() + config.reply_timeout;
        while Instant::now() < deadline {
            let (n, from) = match socket.recv_from(&mut buf) {
                Ok(x) => x,
                Err(e) if is_timeout(&e) => continue,
                // ICMP "connection refused" from a server not yet listening: retry.
                Err(e) if e.kind() == std::io::ErrorKind::ConnectionRefused => continue,
                Err(e) => return Err(e.into()),
            };
            if from.ip() != config.server.ip() {
                continue;
            }
            match unframe(&buf[..n], RECV_BUFFER).and_then(|t| parse_reply(&t)) {
                Ok(Reply::Ok(params, _)) => return Ok((*params, from)),
                Ok(Reply::Refused) => return Err(ConnectError::Refused),
                Err(_) => continue, // e.g. a Measures racing the Reply: keep waiting
            }
        }
    }
    Err(ConnectError::NoReply(config.server))
}
