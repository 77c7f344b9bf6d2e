//! The server's clients: registered robots and viewers, their sockets, what they sent since
//! the last cycle, and the rate-limited log of ignored datagrams.

use std::net::{IpAddr, SocketAddr, UdpSocket};
use std::time::Duration;

use rato_session::RunStats;
use rato_sim::world::Simulator;
use rato_types::{Actions, Buttons};

use super::inbox::{Inbox, Source};
pub(super) use super::log::Log;
use super::world;
use crate::codec::actions::parse_actions;
use crate::codec::measures::write_measures;
use crate::codec::register::{parse_registration, Registration};
use crate::codec::reply::{write_reply_ok, REPLY_REFUSED};
use crate::codec::viewer::{parse_viewer_command, write_grid, write_lab, ViewerCommand};
use crate::codec::{frame, MAX_ROBOT_DATAGRAM, MAX_VIEWER_DATAGRAM};

/// Registrations kept between two cycles (more are dropped: a flood cannot grow memory).
const MAX_PENDING_REGISTRATIONS: usize = 64;
/// Actions datagrams kept per robot between two cycles.
const MAX_PENDING_ACTIONS: usize = 256;
/// Viewer commands kept per cycle.
const MAX_PENDING_COMMANDS: usize = 256;

struct RobotClient {
    id: u32,
    name: String,
    socket: UdpSocket,
    peer: SocketAddr,
    pending: Vec<Actions>,
    /// Actions arrived since the Measures of the current Time was first sent (lock-step
    /// readiness; repeated Time-0 Measures while stopped do not reset it).
    ready: bool,
    /// `Time` of the last Measures sent.
    last_time: Option<u32>,
    missed: u32,
    /// Missed too many lock-step deadlines: not waited for until it sends again.
    skipped: bool,
    removed: bool,
    /// Statistics frozen when the robot was removed.
    final_stats: Option<RunStats>,
}

struct ViewerClient {
    socket: UdpSocket,
    peer: SocketAddr,
}

/// Viewer commands of one cycle that affect the run state.
#[derive(Debug, Default, Clone, Copy)]
pub(super) struct Commands {
    pub start: bool,
    pub stop: bool,
}

pub(super) struct Clients {
    bind: IpAddr,
    max_viewers: usize,
    robots: Vec<RobotClient>,
    viewers: Vec<ViewerClient>,
    registrations: Vec<(SocketAddr, Registration)>,
    commands: Vec<(usize, ViewerCommand)>,
}

impl Clients {
    pub fn new(bind: IpAddr, max_viewers: usize) -> Self {
        Self {
            bind,
            max_viewers,
            robots: Vec::new(),
            viewers: Vec::new(),
            registrations: Vec::new(),
            commands: Vec::new(),
        }
    }

    pub fn robot_count(&self) -> usize {
        self.robots.iter().filter(|r| !r.removed).count()
    }

    pub fn any_robot(&self) -> bool {
        !self.robots.is_empty()
    }

    /// Every registered robot finished or was removed.
    pub fn all_done(&self, sim: &Simulator) -> bool {
        self.robots
            .iter()
            .all(|r| r.removed || world::finished(sim, r.id))
    }

    /// Lock-step: every robot still expected to answer has sent Actions.
    pub fn all_ready(&self, sim: &Simulator) -> bool {
        self.robots
            .iter()
            .all(|r| r.ready || r.skipped || !Self::expected(r, sim))
    }

    fn expected(r: &RobotClient, sim: &Simulator) -> bool {
        !r.removed && !world::finished(sim, r.id)
    }

    /// After a lock-step timeout: count a miss for every robot that did not answer; returns the
    /// names of those that reached `max_misses` (no longer waited for until they send again).
    pub fn mark_missed(&mut self, sim: &Simulator, max_misses: u32) -> Vec<String> {
        let mut late = Vec::new();
        for r in &mut self.robots {
            if !r.ready && !r.skipped && Self::expected(r, sim) {
                r.missed += 1;
                if r.missed >= max_misses {
                    r.skipped = true;
                    late.push(r.name.clone());
                }
            }
        }
        late
    }

    pub fn queue_registration(&mut self, from: SocketAddr, text: &str, log: &mut Log) {
        match parse_registration(text) {
            Ok(reg) if self.registrations.len() < MAX_PENDING_REGISTRATIONS => {
                self.registrations.push((from, reg));
            }
            Ok(_) => log.ignore(Source::Reception, from, "registration queue full"),
            Err(e) => log.ignore(Source::Reception, from, &e.to_string()),
        }
    }

    pub fn queue_actions(&mut self, id: u32, from: SocketAddr, text: &str, log: &mut Log) {
        let Some(r) = self.robots.iter_mut().find(|r| r.id == id && !r.removed) else {
            return log.ignore(Source::Robot(id), from, "robot not registered");
        };
        match parse_actions(text) {
            Ok(a) if r.pending.len() < MAX_PENDING_ACTIONS => {
                r.pending.push(a);
                r.ready = true;
                r.missed = 0;
                r.skipped = false;
            }
            Ok(_) => log.ignore(Source::Robot(id), from, "too many Actions in one cycle"),
            Err(e) => log.ignore(Source::Robot(id), from, &e.to_string()),
        }
    }

    pub fn queue_command(&mut self, index: usize, from: SocketAddr, text: &str, log: &mut Log) {
        match parse_viewer_command(text) {
            Ok(c) if self.commands.len() < MAX_PENDING_COMMANDS => self.commands.push((index, c)),
            Ok(_) => log.ignore(Source::Viewer(index), from, "too many viewer commands"),
            Err(e) => log.ignore(Source::Viewer(index), from, &e.to_string()),
        }
    }

    /// Step 1 of a cycle: every robot's Actions, in arrival order.
    pub fn apply_actions(&mut self, sim: &mut Simulator) {
        for r in &mut self.robots {
            for a in r.pending.drain(..) {
                if !r.removed {
                    sim.queue_actions(r.id, a);
                }
            }
        }
    }

    /// Step 3: registrations. Robots get a dedicated socket and the Ok Reply from it; refusals
    /// are answered from the receptionist (no socket is created for them).
    pub fn check_in(
        &mut self,
        sim: &mut Simulator,
        reception: &UdpSocket,
        inbox: &mut Inbox,
        log: &mut Log,
    ) {
        let n_beacons = sim.lab().beacons.len();
        for (from, reg) in std::mem::take(&mut self.registrations) {
            match reg {
                Registration::View => self.add_viewer(sim, from, inbox, log, n_beacons),
                Registration::Robot { ref name, id, .. } => {
                    let spec = reg.robot_spec().unwrap_or_default();
                    let result = if id == 0 {
                        sim.register(&spec)
                    } else {
                        sim.register_at(&spec, id)
                    };
                    match result {
                        Ok(rid) => {
                            if let Err(e) = self.add_robot(sim, rid, name, from, inbox, n_beacons) {
                                log.info(format!("cannot open a socket for {name}: {e}"));
                                sim.remove(rid);
                                let _ = reception.send_to(&frame(REPLY_REFUSED), from);
                            } else {
                                log.info(format!("robot {name:?} registered as {rid} from {from}"));
                            }
                        }
                        Err(e) => {
                            log.refuse(format!("robot {name:?} (Id {id}) refused: {e}"));
                            let _ = reception.send_to(&frame(REPLY_REFUSED), from);
                        }
                    }
                }
                Registration::RobotBeacon { name, .. } => {
                    log.refuse(format!(
                        "RobotBeacon {name:?} refused: moving beacons are not simulated"
                    ));
                    let _ = reception.send_to(&frame(REPLY_REFUSED), from);
                }
            }
        }
    }

    fn add_robot(
        &mut self,
        sim: &Simulator,
        id: u32,
        name: &str,
        peer: SocketAddr,
        inbox: &mut Inbox,
        n_beacons: usize,
    ) -> std::io::Result<()> {
        let socket = UdpSocket::bind(SocketAddr::new(self.bind, 0))?;
        inbox.watch(&socket, Source::Robot(id), MAX_ROBOT_DATAGRAM)?;
        socket.send_to(&frame(&write_reply_ok(sim.params(), n_beacons)), peer)?;
        // A re-used id (after a removal) replaces the old record.
        self.robots.retain(|r| r.id != id);
        self.robots.push(RobotClient {
            id,
            name: name.to_string(),
            socket,
            peer,
            pending: Vec::new(),
            ready: false,
            last_time: None,
            missed: 0,
            skipped: false,
            removed: false,
            final_stats: None,
        });
        self.robots.sort_by_key(|r| r.id);
        Ok(())
    }

    fn add_viewer(
        &mut self,
        sim: &Simulator,
        peer: SocketAddr,
        inbox: &mut Inbox,
        log: &mut Log,
        n_beacons: usize,
    ) {
        if self.viewers.len() >= self.max_viewers {
            return log.ignore(Source::Reception, peer, "viewer limit reached");
        }
        let index = self.viewers.len();
        let opened = UdpSocket::bind(SocketAddr::new(self.bind, 0)).and_then(|socket| {
            inbox.watch(&socket, Source::Viewer(index), MAX_VIEWER_DATAGRAM)?;
            socket.send_to(&frame(&write_reply_ok(sim.params(), n_beacons)), peer)?;
            Ok(socket)
        });
        match opened {
            Ok(socket) => {
                self.viewers.push(ViewerClient { socket, peer });
                log.info(format!("viewer registered from {peer}"));
            }
            Err(e) => log.info(format!(
                "cannot open a socket for the viewer at {peer}: {e}"
            )),
        }
    }

    /// Step 4: viewer commands. LabReq / GridReq are answered at once; robot removals applied;
    /// Start / Stop returned for the driver (they take effect at the end of the step).
    pub fn view_commands(&mut self, sim: &mut Simulator, log: &mut Log) -> Commands {
        let mut out = Commands::default();
        for (index, cmd) in std::mem::take(&mut self.commands) {
            if let ViewerCommand::RemoveRobot(id) = cmd {
                self.remove_robot(sim, id, log);
                continue;
            }
            let Some(v) = self.viewers.get(index) else {
                continue;
            };
            match cmd {
                ViewerCommand::Start => out.start = true,
                ViewerCommand::Stop => out.stop = true,
                ViewerCommand::LabReq => {
                    let _ = v.socket.send_to(&frame(&write_lab(sim.lab())), v.peer);
                }
                ViewerCommand::GridReq => {
                    let _ = v.socket.send_to(&frame(&write_grid(sim.grid())), v.peer);
                }
                ViewerCommand::RemoveRobot(_) => {}
                ViewerCommand::Reset => log.info("viewer Reset ignored (not supported)".into()),
            }
        }
        out
    }

    fn remove_robot(&mut self, sim: &mut Simulator, id: u32, log: &mut Log) {
        if let Some(r) = self.robots.iter_mut().find(|r| r.id == id && !r.removed) {
            sim.remove(id);
            r.final_stats = Some(world::run_stats(sim, id, &r.name));
            r.removed = true;
            r.pending.clear();
            log.info(format!("robot {id} removed by a viewer"));
        }
    }

    /// Step 6: a Measures to every robot not removed (finished ones included). Returns the
    /// number sent. A new `Time` resets lock-step readiness: Actions are awaited anew.
    pub fn send_measures(&mut self, sim: &Simulator, buttons: Buttons) -> u64 {
        let mut sent = 0;
        for r in &mut self.robots {
            if r.removed {
                continue;
            }
            let mut m = sim.measures(r.id);
            m.buttons = buttons;
            if r.socket
                .send_to(&frame(&write_measures(&m)), r.peer)
                .is_ok()
            {
                sent += 1;
            }
            if r.last_time != Some(m.time) {
                r.last_time = Some(m.time);
                r.ready = false;
            }
        }
        sent
    }

    /// Step 7: one status message per robot to every viewer.
    pub fn update_views(&self, sim: &Simulator) {
        if self.viewers.is_empty() {
            return;
        }
        for r in &self.robots {
            let msg = frame(&crate::codec::viewer::write_robot_status(&world::status(
                sim, r.id, &r.name, r.removed,
            )));
            for v in &self.viewers {
                let _ = v.socket.send_to(&msg, v.peer);
            }
        }
    }

    /// The statistics of every robot that registered, in id order.
    pub fn run_stats(
        &self,
        sim: &Simulator,
        seed: u64,
        lab: &str,
        wall: Duration,
    ) -> Vec<RunStats> {
        self.robots
            .iter()
            .map(|r| {
                let mut s = r
                    .final_stats
                    .clone()
                    .unwrap_or_else(|| world::run_stats(sim, r.id, &r.name));
                s.seed = seed;
                if !lab.is_empty() {
                    s.lab = lab.to_string();
                }
                s.wall_ms = wall.as_secs_f64() * 1000.0;
                s
            })
            .collect()
    }
}
