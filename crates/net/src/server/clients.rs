//! The server's clients: registered robots and viewers, what they sent since the last cycle,
//! registrations, viewer commands, Measures and statuses out (robots leaving: `departure.rs`).

use std::net::{IpAddr, SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

use rato_session::RunStats;
use rato_sim::world::Simulator;
use rato_types::Buttons;

use super::control::ViewerControl;
use super::inbox::{Inbox, Source};
pub(super) use super::log::Log;
use super::robot::RobotClient;
use super::viewers::Viewers;
use super::world;
use crate::codec::actions::parse_actions;
use crate::codec::measures::write_measures;
use crate::codec::register::{parse_registration, Registration};
use crate::codec::reply::{write_reply_ok, REPLY_REFUSED};
use crate::codec::viewer::{parse_viewer_command, write_robot_status, ViewerCommand};
use crate::codec::{frame, MAX_ROBOT_DATAGRAM};

/// Registrations kept between two cycles (more are dropped: a flood cannot grow memory).
const MAX_PENDING_REGISTRATIONS: usize = 64;
/// Viewer commands kept per cycle.
const MAX_PENDING_COMMANDS: usize = 256;

/// Viewer commands of one cycle that affect the run state.
#[derive(Debug, Default, Clone, Copy)]
pub(super) struct Commands {
    pub start: bool,
    pub stop: bool,
}

/// Limits the clients are held to.
pub(super) struct Limits {
    pub bind: IpAddr,
    pub max_viewers: usize,
    pub control: ViewerControl,
    pub viewer_timeout: Option<Duration>,
    pub robot_timeout: Option<Duration>,
    pub lockstep_budget: Option<Duration>,
}

pub(super) struct Clients {
    bind: IpAddr,
    pub(super) robot_timeout: Option<Duration>,
    lockstep_budget: Option<Duration>,
    next_key: u64,
    /// Every robot that registered (active and departed), sorted by (id, key).
    pub robots: Vec<RobotClient>,
    pub viewers: Viewers,
    registrations: Vec<(SocketAddr, Registration)>,
    commands: Vec<(u64, ViewerCommand)>,
    /// Datagrams on a dedicated socket from another address than the registered peer.
    pub foreign: u64,
    /// Robots removed for silence while running.
    pub timed_out_robots: u64,
}

impl Clients {
    pub fn new(limits: &Limits) -> Self {
        Self {
            bind: limits.bind,
            robot_timeout: limits.robot_timeout,
            lockstep_budget: limits.lockstep_budget,
            next_key: 0,
            robots: Vec::new(),
            viewers: Viewers::new(
                limits.bind,
                limits.max_viewers,
                limits.control,
                limits.viewer_timeout,
            ),
            registrations: Vec::new(),
            commands: Vec::new(),
            foreign: 0,
            timed_out_robots: 0,
        }
    }

    pub fn robot_count(&self) -> usize {
        self.robots.iter().filter(|r| r.active()).count()
    }

    /// Every registered robot finished or was removed, and at least one finished (when all
    /// were removed, by a viewer or for silence, the simulator waits for new robots).
    pub fn all_done(&self, sim: &Simulator) -> bool {
        let done = |r: &RobotClient| r.active() && world::finished(sim, r.id);
        self.robots.iter().any(done) && self.robots.iter().all(|r| !r.active() || done(r))
    }

    /// Still expected to answer each cycle: active and not finished.
    pub fn expected(r: &RobotClient, sim: &Simulator) -> bool {
        r.active() && !world::finished(sim, r.id)
    }

    /// A datagram on a dedicated socket must come from that client's registered peer (the
    /// kernel already drops others on a connected socket; this catches the rest).
    fn check_peer(
        &mut self,
        source: Source,
        peer: Option<SocketAddr>,
        from: SocketAddr,
        log: &mut Log,
    ) -> bool {
        match peer {
            Some(p) if p == from => true,
            Some(p) => {
                self.foreign += 1;
                log.ignore(source, from, &format!("not from the registered peer {p}"));
                false
            }
            None => {
                log.ignore(source, from, "client no longer registered");
                false
            }
        }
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

    pub fn queue_actions(&mut self, key: u64, from: SocketAddr, text: &str, log: &mut Log) {
        let source = Source::Robot(key);
        let idx = self.robots.iter().position(|r| r.key == key && r.active());
        let peer = idx.map(|i| self.robots[i].peer);
        if !self.check_peer(source, peer, from, log) {
            return;
        }
        let Some(r) = idx.map(|i| &mut self.robots[i]) else {
            return;
        };
        match parse_actions(text) {
            Ok(a) => {
                if !r.push(a) {
                    log.ignore(source, from, "too many Actions in one cycle");
                }
            }
            Err(e) => log.ignore(source, from, &e.to_string()),
        }
    }

    pub fn queue_command(&mut self, key: u64, from: SocketAddr, text: &str, log: &mut Log) {
        let source = Source::Viewer(key);
        let peer = self.viewers.peer(key);
        if !self.check_peer(source, peer, from, log) {
            return;
        }
        match parse_viewer_command(text) {
            Ok(c) if self.commands.len() < MAX_PENDING_COMMANDS => {
                self.viewers.heard(key);
                self.commands.push((key, c));
            }
            Ok(_) => log.ignore(source, from, "too many viewer commands"),
            Err(e) => log.ignore(source, from, &e.to_string()),
        }
    }

    /// Step 1 of a cycle: every robot's Actions, in arrival order.
    pub fn apply_actions(&mut self, sim: &mut Simulator) {
        for r in &mut self.robots {
            for a in r.pending.drain(..) {
                if r.departed.is_none() {
                    sim.queue_actions(r.id, a);
                }
            }
        }
    }

    /// Step 3: registrations. Robots get a dedicated socket connected to their address and
    /// the Ok Reply from it; a repeated registration from a registered address gets its Reply
    /// again (no second robot); refusals are answered from the receptionist.
    pub fn check_in(
        &mut self,
        sim: &mut Simulator,
        reception: &UdpSocket,
        inbox: &mut Inbox,
        log: &mut Log,
    ) {
        for (from, reg) in std::mem::take(&mut self.registrations) {
            match reg {
                Registration::View => {
                    self.next_key += 1;
                    self.viewers.add(self.next_key, sim, from, inbox, log);
                }
                Registration::Robot { ref name, id, .. } => {
                    let reply = frame(&write_reply_ok(sim.params(), sim.lab().beacons.len()));
                    // The same registration again from the same address: a retry, not a robot.
                    let again = self.robots.iter_mut().find(|r| {
                        r.active() && r.peer == from && r.name == *name && r.requested == id
                    });
                    if let Some(r) = again {
                        r.send(&reply);
                        continue;
                    }
                    let spec = reg.robot_spec().unwrap_or_default();
                    let result = if id == 0 {
                        sim.register(&spec)
                    } else {
                        sim.register_at(&spec, id)
                    };
                    match result {
                        Ok(rid) => match self.add_robot(rid, (name, id), from, inbox, &reply) {
                            Ok(()) => {
                                log.info(format!("robot {name:?} registered as {rid} from {from}"))
                            }
                            Err(e) => {
                                log.info(format!("cannot open a socket for {name}: {e}"));
                                sim.remove(rid);
                                sim.release(rid);
                                let _ = reception.send_to(&frame(REPLY_REFUSED), from);
                            }
                        },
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
        id: u32,
        (name, requested): (&str, u32),
        peer: SocketAddr,
        inbox: &mut Inbox,
        reply: &[u8],
    ) -> std::io::Result<()> {
        self.next_key += 1;
        let key = self.next_key;
        let socket = UdpSocket::bind(SocketAddr::new(self.bind, 0))?;
        socket.connect(peer)?;
        inbox.watch(&socket, Source::Robot(key), MAX_ROBOT_DATAGRAM)?;
        if let Err(e) = socket.send(reply) {
            inbox.unwatch(Source::Robot(key));
            return Err(e);
        }
        let mut r = RobotClient::new(key, id, name, peer, socket);
        r.requested = requested;
        r.credit = self.lockstep_budget.unwrap_or_default();
        self.robots.push(r);
        self.robots.sort_by_key(|r| (r.id, r.key));
        Ok(())
    }

    /// Step 4: viewer commands. LabReq / GridReq are answered for every viewer; Start, Stop
    /// and removals only from a viewer with control (others are logged and ignored); Start /
    /// Stop are returned for the driver (they take effect at the end of the step).
    pub fn view_commands(
        &mut self,
        sim: &mut Simulator,
        inbox: &mut Inbox,
        log: &mut Log,
    ) -> Commands {
        let mut out = Commands::default();
        for (key, cmd) in std::mem::take(&mut self.commands) {
            if matches!(cmd, ViewerCommand::LabReq | ViewerCommand::GridReq) {
                self.viewers.answer(key, &cmd, sim);
                continue;
            }
            if !self.viewers.may_control(key) {
                self.viewers.refused_commands += 1;
                let peer = self.viewers.peer(key);
                let n = self.viewers.refused_commands;
                if n <= 20 || n.is_multiple_of(1000) {
                    log.info(format!(
                        "viewer command #{n} {cmd:?} from {} ignored: no control (--viewer-control)",
                        peer.map_or("?".to_string(), |p| p.to_string())
                    ));
                }
                continue;
            }
            match cmd {
                ViewerCommand::Start => out.start = true,
                ViewerCommand::Stop => out.stop = true,
                ViewerCommand::RemoveRobot(id) => {
                    if let Some(i) = self.robots.iter().position(|r| r.id == id && r.active()) {
                        self.depart(i, sim, inbox);
                        log.info(format!(
                            "robot {id} removed by a viewer (position {id} free)"
                        ));
                    }
                }
                ViewerCommand::Reset => log.info("viewer Reset ignored (not supported)".into()),
                ViewerCommand::LabReq | ViewerCommand::GridReq => {}
            }
        }
        out
    }

    /// Step 6: a Measures to every robot not removed (finished ones included), with `buttons`.
    /// Returns the number sent. A new `Time` resets lock-step readiness.
    pub fn send_measures(&mut self, sim: &Simulator, buttons: Buttons) -> u64 {
        let mut sent = 0;
        for r in self.robots.iter_mut().filter(|r| r.active()) {
            let mut m = sim.measures(r.id);
            m.buttons = buttons;
            if r.send(&frame(&write_measures(&m))) {
                sent += 1;
            }
            if r.last_time != Some(m.time) {
                r.last_time = Some(m.time);
                if r.ready {
                    r.last_heard = Instant::now(); // it owes an answer from now on
                }
                r.ready = false;
                r.ready_at = None;
            }
        }
        sent
    }

    /// Step 7: one status message per robot to every viewer (a departed robot's last status
    /// while its position is not taken again).
    pub fn update_views(&self, sim: &Simulator) {
        if self.viewers.is_empty() {
            return;
        }
        for (i, r) in self.robots.iter().enumerate() {
            let status = match &r.departed {
                None => world::status(sim, r.id, &r.name, false),
                Some(d) => {
                    let newer = self.robots[i + 1..].iter().any(|o| o.id == r.id);
                    if newer {
                        continue;
                    }
                    let mut s = d.status.clone();
                    s.time = sim.time();
                    s
                }
            };
            self.viewers.broadcast(&frame(&write_robot_status(&status)));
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
                let mut s = match &r.departed {
                    Some(d) => d.stats.clone(),
                    None => world::run_stats(sim, r.id, &r.name),
                };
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
