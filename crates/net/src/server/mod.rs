//! `ratolab serve`: a CiberRato-compatible simulator server (spec §8).
//!
//! A receptionist socket on the well-known port takes `Robot` and `View` registrations; every
//! accepted client gets its own socket, and every later message to it comes from there. Each
//! cycle follows the official step order (§2.4): queued Actions of every robot in arrival
//! order, registrations, viewer commands, the simulator step, a Measures to every robot, a
//! `<Robot>` status per robot to every viewer.
//!
//! Timing: real time (one cycle every `CycleTime` ms, as the official Qt timer), or
//! [`ServeConfig::lockstep`]: while running, a cycle starts as soon as every active robot has
//! sent Actions since its last Measures (or after [`ServeConfig::lockstep_timeout`]). In
//! lock-step mode a stopped simulator is not stepped (the Time-0 Measures is re-sent every
//! CycleTime), so no noise is drawn before the start and a run is bit-identical to the
//! in-process session of the same seed.

mod clients;
mod driver;
mod inbox;
mod log;
mod world;

use std::net::{IpAddr, Ipv4Addr, SocketAddr, UdpSocket};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;

use rato_sim::format::Maze;

pub use driver::ServeReport;

/// Server options. `Default` is the official simulator's behaviour on loopback.
#[derive(Debug, Clone, PartialEq)]
pub struct ServeConfig {
    /// Address to bind. Default 127.0.0.1 (loopback only).
    pub bind: IpAddr,
    /// Receptionist port. Default 6000; 0 picks a free port.
    pub port: u16,
    /// Start the simulation once this many robots are registered (no viewer needed).
    pub autostart: Option<usize>,
    /// Lock-step cycles instead of real time.
    pub lockstep: bool,
    /// Longest wait for a robot's Actions in lock-step mode. Default 1 s.
    pub lockstep_timeout: Duration,
    /// After this many consecutive lock-step timeouts a robot is no longer waited for (until
    /// it sends again). Default 3.
    pub lockstep_max_misses: u32,
    /// Most viewers accepted at once (later `View` registrations are ignored). Default 8.
    pub max_viewers: usize,
    /// Print a line per registration and start/stop on stderr. Default true.
    pub verbose: bool,
    /// Stop serving after this many cycles (a safety cap for tests). Default none.
    pub max_cycles: Option<u32>,
    /// The `lab` field of the statistics (e.g. the lab file path); empty = the lab's Name.
    pub lab_label: String,
}

impl Default for ServeConfig {
    fn default() -> Self {
        Self {
            bind: IpAddr::V4(Ipv4Addr::LOCALHOST),
            port: 6000,
            autostart: None,
            lockstep: false,
            lockstep_timeout: Duration::from_secs(1),
            lockstep_max_misses: 3,
            max_viewers: 8,
            verbose: true,
            max_cycles: None,
            lab_label: String::new(),
        }
    }
}

/// A bound server, ready to [`Server::run`].
pub struct Server {
    driver: driver::Driver,
}

impl Server {
    /// Build the simulator for `maze` and `seed` and bind the receptionist socket.
    pub fn bind(maze: &Maze, seed: u64, config: ServeConfig) -> std::io::Result<Server> {
        let socket = UdpSocket::bind(SocketAddr::new(config.bind, config.port))?;
        Ok(Server {
            driver: driver::Driver::new(maze, seed, config, socket)?,
        })
    }

    /// The receptionist's address (useful with port 0).
    pub fn local_addr(&self) -> std::io::Result<SocketAddr> {
        self.driver.local_addr()
    }

    /// Serve until the simulation is over (SimTime reached, or every registered robot finished
    /// or removed), [`ServeConfig::max_cycles`] is reached, or `stop` is set.
    pub fn run(self, stop: Option<Arc<AtomicBool>>) -> ServeReport {
        self.driver.run(stop)
    }
}
