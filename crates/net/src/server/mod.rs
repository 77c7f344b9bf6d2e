//! `ratolab serve`: a CiberRato-compatible simulator server (spec §8).
//!
//! A receptionist socket on the well-known port takes `Robot` and `View` registrations; every
//! accepted client gets its own socket, and every later message to it comes from there. Each
//! cycle follows the official step order (§2.4): queued Actions of every robot in arrival
//! order, registrations, viewer commands, the simulator step, a Measures to every robot, a
//! `<Robot>` status per robot to every viewer.
//!
//! Timing: real time (one cycle every `CycleTime` ms, as the official Qt timer), or
//! [`ServeConfig::lockstep`]: while running, a cycle starts once every active robot has sent
//! Actions since its last Measures, however long that takes (exact: a run is bit-identical to
//! the in-process session of the same seed); [`ServeConfig::lockstep_timeout`] gives each robot
//! a waiting credit instead, so a slow robot cannot stall the others. In lock-step mode a
//! stopped simulator, or one without active robots, is not stepped (the last Measures is
//! re-sent every CycleTime), so no noise is drawn before the start; with a viewer registered, cycles are paced to at most one
//! per [`ServeConfig::viewer_pace`].
//!
//! Abuse: robot and viewer sockets are `connect`ed to their registered peer (the kernel drops
//! datagrams from anyone else); robots silent while running and viewers that never speak are
//! dropped after a timeout, clients whose port closed at once, and a removed robot's grid
//! position is freed; only the viewers
//! [`ViewerControl`] allows may Start, Stop or remove robots.

mod clients;
mod control;
mod departure;
mod driver;
mod inbox;
mod lockstep;
mod log;
mod robot;
mod viewers;
mod world;

use std::net::{IpAddr, Ipv4Addr, SocketAddr, UdpSocket};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Duration;

use rato_sim::format::Maze;

pub use control::ViewerControl;
pub use driver::ServeReport;
pub use world::truth_digest;

/// Server options. `Default` is the official simulator's behaviour on loopback, plus the
/// abuse limits (timeouts, viewer control) described on each field.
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
    /// Lock-step deadline. `None` (default): wait for every active robot however long (exact).
    /// `Some(budget)`: each robot has a waiting credit of `budget`; a cycle waits for a robot
    /// only while its credit lasts, the time waited is charged to it and it earns back
    /// `budget / 20` per cycle, so on average no robot holds a cycle longer than `budget / 20`.
    pub lockstep_timeout: Option<Duration>,
    /// With a viewer registered, lock-step runs at most one cycle per this interval, so the
    /// viewer can follow. `None` (default): the parameters' CycleTime; zero: no pacing.
    pub viewer_pace: Option<Duration>,
    /// A robot that sends nothing for this long while the simulation runs (and has not
    /// finished) is removed and its grid position freed. Before the start robots may wait
    /// silently, as the official clients do. Default 30 s; `None`: never.
    pub robot_timeout: Option<Duration>,
    /// A viewer that sends nothing (not even LabReq) this long after registering is dropped.
    /// Default 10 s; `None`: never.
    pub viewer_timeout: Option<Duration>,
    /// Which viewers may Start, Stop and remove robots. `None` (default): the first viewer
    /// ([`ViewerControl::First`]), or none ([`ViewerControl::None`]) with `autostart`.
    pub viewer_control: Option<ViewerControl>,
    /// Most viewers accepted at once (later `View` registrations are ignored). Default 8.
    pub max_viewers: usize,
    /// Print a line per registration and start/stop on stderr. Default true.
    pub verbose: bool,
    /// End the run after this many cycles, telling the clients as at SimTime (a last
    /// Measures with both buttons off). Default none.
    pub max_cycles: Option<u32>,
    /// The `lab` field of the statistics (e.g. the lab file path); empty = the lab's Name.
    pub lab_label: String,
    /// Scoring modes 2 and 3: the folder where the reference `mapping.out` / `planning.out`
    /// is written when the run starts (Time 0), as the official simulator writes it to its
    /// working directory. `None` (default): not written.
    pub reference_dir: Option<std::path::PathBuf>,
}

impl ServeConfig {
    /// The viewer control in effect ([`ServeConfig::viewer_control`] with its default).
    pub fn control(&self) -> ViewerControl {
        self.viewer_control.unwrap_or(if self.autostart.is_some() {
            ViewerControl::None
        } else {
            ViewerControl::First
        })
    }
}

impl Default for ServeConfig {
    fn default() -> Self {
        Self {
            bind: IpAddr::V4(Ipv4Addr::LOCALHOST),
            port: 6000,
            autostart: None,
            lockstep: false,
            lockstep_timeout: None,
            viewer_pace: None,
            robot_timeout: Some(Duration::from_secs(30)),
            viewer_timeout: Some(Duration::from_secs(10)),
            viewer_control: None,
            max_viewers: 8,
            verbose: true,
            max_cycles: None,
            lab_label: String::new(),
            reference_dir: None,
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
