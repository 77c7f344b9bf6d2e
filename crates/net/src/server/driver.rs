//! The cycle driver: waits (real time or lock-step), then runs one official step.

use std::net::{SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::RecvTimeoutError;
use std::sync::Arc;
use std::time::{Duration, Instant};

use rato_session::RunStats;
use rato_sim::format::Maze;
use rato_sim::world::{SimState, Simulator};

use super::clients::{Clients, Log};
use super::inbox::{Inbox, Packet, Source};
use super::world;
use super::ServeConfig;
use crate::codec::{self, MAX_ROBOT_DATAGRAM};

/// What a served run produced.
#[derive(Debug, Clone, PartialEq)]
pub struct ServeReport {
    /// One statistics object per robot that registered, in id order (`ratolab run --json`).
    pub stats: Vec<RunStats>,
    /// Simulator cycles run (the final `Time`).
    pub cycles: u32,
    /// Steps executed by the driver (running and stopped).
    pub steps: u64,
    /// Measures datagrams sent.
    pub measures_sent: u64,
    /// Datagrams ignored as garbage, oversized, malformed or unexpected.
    pub ignored: u64,
    /// Lock-step waits that ended by timeout.
    pub lockstep_timeouts: u64,
    /// Wall-clock time from the first running cycle to the end.
    pub running_wall: Duration,
}

pub(super) struct Driver {
    sim: Simulator,
    seed: u64,
    config: ServeConfig,
    reception: UdpSocket,
    inbox: Inbox,
    clients: Clients,
    log: Log,
    start_requested: bool,
    stop_requested: bool,
    autostarted: bool,
    steps: u64,
    measures_sent: u64,
    lockstep_timeouts: u64,
}

impl Driver {
    pub fn new(
        maze: &Maze,
        seed: u64,
        config: ServeConfig,
        reception: UdpSocket,
    ) -> std::io::Result<Driver> {
        let mut inbox = Inbox::new();
        inbox.watch(&reception, Source::Reception, MAX_ROBOT_DATAGRAM)?;
        let log = Log::new(config.verbose);
        Ok(Driver {
            sim: Simulator::new(maze, seed),
            seed,
            clients: Clients::new(config.bind, config.max_viewers),
            config,
            reception,
            inbox,
            log,
            start_requested: false,
            stop_requested: false,
            autostarted: false,
            steps: 0,
            measures_sent: 0,
            lockstep_timeouts: 0,
        })
    }

    pub fn local_addr(&self) -> std::io::Result<SocketAddr> {
        self.reception.local_addr()
    }

    fn cycle_time(&self) -> Duration {
        Duration::from_millis(u64::from(self.sim.params().cycle_time_ms.max(1)))
    }

    pub fn run(mut self, stop: Option<Arc<AtomicBool>>) -> ServeReport {
        let mut next_tick = Instant::now() + self.cycle_time();
        let mut running_since: Option<Instant> = None;
        loop {
            if stop.as_ref().is_some_and(|s| s.load(Ordering::SeqCst)) {
                break;
            }
            let running = self.sim.state() == SimState::Running;
            if self.config.lockstep && running {
                self.wait_lockstep();
                next_tick = Instant::now() + self.cycle_time();
            } else {
                self.pump_until(next_tick);
                next_tick += self.cycle_time();
                let now = Instant::now();
                if next_tick + self.cycle_time() < now {
                    next_tick = now; // fell behind: no burst of catch-up cycles
                }
            }
            self.step();
            if running_since.is_none() && self.sim.state() == SimState::Running {
                running_since = Some(Instant::now());
            }
            if self.is_over() {
                break;
            }
        }
        let running_wall = running_since.map(|t| t.elapsed()).unwrap_or_default();
        self.inbox.shutdown();
        let stats =
            self.clients
                .run_stats(&self.sim, self.seed, &self.config.lab_label, running_wall);
        ServeReport {
            stats,
            cycles: self.sim.time(),
            steps: self.steps,
            measures_sent: self.measures_sent,
            ignored: self.log.ignored,
            lockstep_timeouts: self.lockstep_timeouts,
            running_wall,
        }
    }

    fn is_over(&self) -> bool {
        if self.sim.state() == SimState::Finished {
            return true;
        }
        if self.config.max_cycles.is_some_and(|m| self.sim.time() >= m) {
            return true;
        }
        self.clients.any_robot() && self.clients.all_done(&self.sim)
    }

    /// Receive and sort packets until `deadline`.
    fn pump_until(&mut self, deadline: Instant) {
        loop {
            let now = Instant::now();
            if now >= deadline {
                // Take what is already queued without waiting.
                while let Ok(p) = self.inbox.rx.try_recv() {
                    self.dispatch(p);
                }
                return;
            }
            match self.inbox.rx.recv_timeout(deadline - now) {
                Ok(p) => self.dispatch(p),
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => return,
            }
        }
    }

    /// Lock-step wait: until every active robot has sent Actions since its last Measures.
    fn wait_lockstep(&mut self) {
        let deadline = Instant::now() + self.config.lockstep_timeout;
        while let Ok(p) = self.inbox.rx.try_recv() {
            self.dispatch(p);
        }
        while !self.clients.all_ready(&self.sim) {
            let now = Instant::now();
            if now >= deadline {
                self.lockstep_timeouts += 1;
                let late = self
                    .clients
                    .mark_missed(&self.sim, self.config.lockstep_max_misses);
                for name in late {
                    self.log.info(format!(
                        "robot {name:?} missed {} lock-step deadlines: no longer waited for",
                        self.config.lockstep_max_misses
                    ));
                }
                return;
            }
            match self.inbox.rx.recv_timeout(deadline - now) {
                Ok(p) => self.dispatch(p),
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => return,
            }
        }
    }

    fn dispatch(&mut self, p: Packet) {
        let text = match p.payload {
            super::inbox::Payload::Bytes(b) => match codec::unframe(&b, usize::MAX) {
                Ok(t) => t,
                Err(e) => return self.log.ignore(p.source, p.from, &e.to_string()),
            },
            super::inbox::Payload::Oversized(n) => {
                let msg = format!("oversized datagram ({n} bytes)");
                return self.log.ignore(p.source, p.from, &msg);
            }
        };
        match p.source {
            Source::Reception => self
                .clients
                .queue_registration(p.from, &text, &mut self.log),
            Source::Robot(id) => self.clients.queue_actions(id, p.from, &text, &mut self.log),
            Source::Viewer(i) => self.clients.queue_command(i, p.from, &text, &mut self.log),
        }
    }

    /// One cycle in the official order (§2.4).
    fn step(&mut self) {
        self.steps += 1;
        self.clients.apply_actions(&mut self.sim);
        // Autostart counts the robots registered in earlier cycles: each has had its first
        // (Stop="On") Measures, as a robot of the official simulator has before a Start.
        if let Some(n) = self.config.autostart {
            if !self.autostarted && self.clients.robot_count() >= n.max(1) {
                self.autostarted = true;
                self.start_requested = true;
                self.log.info(format!(
                    "autostart: {} robot(s) registered",
                    self.clients.robot_count()
                ));
            }
        }
        let reception = &self.reception;
        self.clients
            .check_in(&mut self.sim, reception, &mut self.inbox, &mut self.log);
        let cmds = self.clients.view_commands(&mut self.sim, &mut self.log);
        self.start_requested |= cmds.start;
        self.stop_requested |= cmds.stop;
        let state = self.sim.state();
        if state == SimState::Running || !self.config.lockstep {
            self.sim.step();
        }
        // Start / Stop take effect at the end of the step (the official `nextState`).
        if self.start_requested && self.sim.state() == SimState::Stopped {
            self.sim.start();
            self.log.info("started".into());
        }
        if self.stop_requested && self.sim.state() == SimState::Running {
            self.sim.stop();
            self.log.info("stopped".into());
        }
        self.start_requested = false;
        self.stop_requested = false;
        self.send_measures();
        self.clients.update_views(&self.sim);
    }

    fn send_measures(&mut self) {
        self.measures_sent += self
            .clients
            .send_measures(&self.sim, world::buttons(self.sim.state()));
    }
}
