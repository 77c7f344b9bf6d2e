//! The cycle driver: waits (real time, or lock-step paced for viewers), then runs one
//! official step; ends at SimTime, when every robot is done, or at the cycle cap.

use std::net::{SocketAddr, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::RecvTimeoutError;
use std::sync::Arc;
use std::time::{Duration, Instant};

use rato_sim::format::Maze;
use rato_sim::world::{SimState, Simulator};

use super::clients::{Clients, Limits, Log};
use super::inbox::{Inbox, Packet, Source};
use super::world;
use super::ServeConfig;
use crate::codec::{self, MAX_ROBOT_DATAGRAM};
use crate::stats::ServedStats;

/// What a served run produced.
#[derive(Debug, Clone, PartialEq)]
pub struct ServeReport {
    /// One statistics object per robot that registered, in id order (`ratolab run --json`
    /// plus the robot's name).
    pub stats: Vec<ServedStats>,
    /// Simulator cycles run (the final `Time`).
    pub cycles: u32,
    /// Steps executed by the driver (running and stopped).
    pub steps: u64,
    /// Measures datagrams sent.
    pub measures_sent: u64,
    /// Datagrams ignored as garbage, oversized, malformed or unexpected.
    pub ignored: u64,
    /// Lock-step (with a deadline only): times a cycle started without a robot's Actions
    /// because its waiting credit was spent.
    pub lockstep_timeouts: u64,
    /// Datagrams on a robot's or viewer's socket from another address than its registered
    /// peer (the kernel drops most of them already: the sockets are connected).
    pub foreign: u64,
    /// Robots removed because they sent nothing for the robot timeout while running.
    pub timed_out_robots: u64,
    /// Viewers dropped because they never sent a command within the viewer timeout.
    pub timed_out_viewers: u64,
    /// Viewer Start / Stop / removal commands ignored for lack of control.
    pub refused_commands: u64,
    /// The run ended at [`ServeConfig::max_cycles`].
    pub capped: bool,
    /// [`truth_digest`](super::truth_digest) of the simulator at the end.
    pub truth_digest: u64,
    /// Wall-clock time from the first running cycle to the end.
    pub running_wall: Duration,
}

pub(super) struct Driver {
    pub(super) sim: Simulator,
    seed: u64,
    pub(super) config: ServeConfig,
    reception: UdpSocket,
    pub(super) inbox: Inbox,
    pub(super) clients: Clients,
    pub(super) log: Log,
    start_requested: bool,
    stop_requested: bool,
    autostarted: bool,
    steps: u64,
    measures_sent: u64,
    pub(super) lockstep_timeouts: u64,
    /// Set from outside to end the run (checked between cycles and while waiting).
    stop: Option<Arc<AtomicBool>>,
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
        let limits = Limits {
            bind: config.bind,
            max_viewers: config.max_viewers,
            control: config.control(),
            viewer_timeout: config.viewer_timeout,
            robot_timeout: config.robot_timeout,
            lockstep_budget: config.lockstep_timeout.filter(|_| config.lockstep),
        };
        Ok(Driver {
            sim: Simulator::new(maze, seed),
            seed,
            clients: Clients::new(&limits),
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
            stop: None,
        })
    }

    pub fn local_addr(&self) -> std::io::Result<SocketAddr> {
        self.reception.local_addr()
    }

    fn cycle_time(&self) -> Duration {
        Duration::from_millis(u64::from(self.sim.params().cycle_time_ms.max(1)))
    }

    /// Lock-step pacing while a viewer is registered.
    fn viewer_pace(&self) -> Duration {
        self.config.viewer_pace.unwrap_or_else(|| self.cycle_time())
    }

    /// Announce the limits in effect on stderr.
    fn announce(&self) {
        let secs = |d: Option<Duration>| {
            d.map_or("never".to_string(), |d| format!("{:.1} s", d.as_secs_f64()))
        };
        let mut line = format!(
            "limits: robots silent while running removed after {}, silent viewers dropped after {}, \
             viewer control: {}",
            secs(self.config.robot_timeout),
            secs(self.config.viewer_timeout),
            self.config.control().name()
        );
        if self.config.lockstep {
            match self.config.lockstep_timeout {
                None => line.push_str("; lock-step exact (waits for every robot)"),
                Some(b) => line.push_str(&format!(
                    "; lock-step waiting credit {} ms per robot (+{} ms per cycle)",
                    b.as_millis(),
                    (b / super::lockstep::REFILL_DIVISOR).as_millis()
                )),
            }
            let pace = self.viewer_pace();
            if !pace.is_zero() {
                line.push_str(&format!(
                    "; with a viewer at most one cycle per {} ms",
                    pace.as_millis()
                ));
            }
        }
        self.log.info(line);
    }

    /// The stop flag was set.
    pub(super) fn stopped(&self) -> bool {
        self.stop.as_ref().is_some_and(|s| s.load(Ordering::SeqCst))
    }

    pub fn run(mut self, stop: Option<Arc<AtomicBool>>) -> ServeReport {
        self.stop = stop;
        self.announce();
        let mut next_tick = Instant::now() + self.cycle_time();
        let mut last_step = Instant::now();
        let mut running_since: Option<Instant> = None;
        let mut capped = false;
        loop {
            if self.stopped() {
                break;
            }
            if self.lockstep_advances() {
                self.wait_lockstep();
                if !self.clients.viewers.is_empty() {
                    self.pump_until(last_step + self.viewer_pace());
                }
                next_tick = Instant::now() + self.cycle_time();
            } else {
                self.pump_until(next_tick);
                next_tick += self.cycle_time();
                let now = Instant::now();
                if next_tick + self.cycle_time() < now {
                    next_tick = now; // fell behind: no burst of catch-up cycles
                }
            }
            last_step = Instant::now();
            self.step();
            if running_since.is_none() && self.sim.state() == SimState::Running {
                running_since = Some(Instant::now());
            }
            if self.sim.state() == SimState::Finished {
                break; // SimTime: this step's Measures already had both buttons off
            }
            if self.config.max_cycles.is_some_and(|m| self.sim.time() >= m) {
                capped = true;
                self.end_early("cycle cap reached (--max-cycles)");
                break;
            }
            if self.clients.all_done(&self.sim) {
                self.end_early("every robot finished or was removed");
                break;
            }
        }
        let running_wall = running_since.map(|t| t.elapsed()).unwrap_or_default();
        self.inbox.shutdown();
        let names = self.clients.robots.iter().map(|r| r.name.clone());
        let stats = self
            .clients
            .run_stats(&self.sim, self.seed, &self.config.lab_label, running_wall)
            .into_iter()
            .zip(names)
            .map(|(run, robot_name)| ServedStats::new(run, robot_name))
            .collect();
        ServeReport {
            stats,
            cycles: self.sim.time(),
            steps: self.steps,
            measures_sent: self.measures_sent,
            ignored: self.log.ignored,
            lockstep_timeouts: self.lockstep_timeouts,
            foreign: self.clients.foreign,
            timed_out_robots: self.clients.timed_out_robots,
            timed_out_viewers: self.clients.viewers.timed_out,
            refused_commands: self.clients.viewers.refused_commands,
            capped,
            truth_digest: world::truth_digest(&self.sim),
            running_wall,
        }
    }

    /// The run ends before SimTime: tell every robot as at SimTime (a Measures with both
    /// buttons off; the official clients and `connect` end on it, instead of waiting for their
    /// idle timeout).
    fn end_early(&mut self, why: &str) {
        self.log
            .info(format!("run over at cycle {}: {why}", self.sim.time()));
        self.measures_sent += self
            .clients
            .send_measures(&self.sim, world::buttons(SimState::Finished));
        self.clients.update_views(&self.sim);
    }

    pub(super) fn drain_inbox(&mut self) {
        while let Ok(p) = self.inbox.rx.try_recv() {
            self.dispatch(p);
        }
    }

    /// Receive and sort packets until `deadline`.
    fn pump_until(&mut self, deadline: Instant) {
        loop {
            let now = Instant::now();
            if now >= deadline {
                // Take what is already queued without waiting.
                return self.drain_inbox();
            }
            match self.inbox.rx.recv_timeout(deadline - now) {
                Ok(p) => self.dispatch(p),
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => return,
            }
        }
    }

    pub(super) fn dispatch(&mut self, p: Packet) {
        let text = match p.payload {
            super::inbox::Payload::Bytes(b) => match codec::unframe(&b, usize::MAX) {
                Ok(t) => t,
                Err(e) => return self.log.ignore(p.source, p.from, &e.to_string()),
            },
            super::inbox::Payload::Oversized(n) => {
                let msg = format!("oversized datagram ({n} bytes)");
                return self.log.ignore(p.source, p.from, &msg);
            }
            super::inbox::Payload::PeerGone => return self.clients.peer_gone(p.source),
        };
        match p.source {
            Source::Reception => self
                .clients
                .queue_registration(p.from, &text, &mut self.log),
            Source::Robot(key) => self
                .clients
                .queue_actions(key, p.from, &text, &mut self.log),
            Source::Viewer(key) => self
                .clients
                .queue_command(key, p.from, &text, &mut self.log),
        }
    }

    /// One cycle in the official order (§2.4).
    /// Lock-step and a running cycle is due: running with at least one active robot (with
    /// none, time stands still as while stopped, until a robot registers).
    fn lockstep_advances(&self) -> bool {
        self.config.lockstep
            && self.sim.state() == SimState::Running
            && self.clients.robot_count() > 0
    }

    fn step(&mut self) {
        self.steps += 1;
        // Decided before this step's registrations: a newcomer gets its Measures first.
        self.clients
            .remove_gone(&mut self.sim, &mut self.inbox, &mut self.log);
        let advance = !self.config.lockstep || self.lockstep_advances();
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
        let cmds = self
            .clients
            .view_commands(&mut self.sim, &mut self.inbox, &mut self.log);
        self.clients.viewers.expire(&mut self.inbox, &mut self.log);
        if self.sim.state() == SimState::Running && !self.config.lockstep {
            self.clients
                .expire_silent(&mut self.sim, &mut self.inbox, &mut self.log);
        }
        self.start_requested |= cmds.start;
        self.stop_requested |= cmds.stop;
        if advance {
            self.sim.step();
        }
        // Start / Stop take effect at the end of the step (the official `nextState`).
        if self.start_requested && self.sim.state() == SimState::Stopped {
            self.sim.start();
            self.clients.reset_silence();
            self.log.info("started".into());
            if self.sim.time() == 0 {
                self.write_references();
            }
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

    /// Modes 2 and 3: each robot's reference file, in robot order (the last one written wins,
    /// as in the official simulator, where every robot writes the same file name).
    fn write_references(&mut self) {
        let Some(dir) = self.config.reference_dir.clone() else {
            return;
        };
        for id in self.sim.robot_ids() {
            let Some(r) = self.sim.course_reference(id) else {
                continue;
            };
            let path = dir.join(r.file_name());
            match std::fs::write(&path, r.text()) {
                Ok(()) => self.log.info(format!("wrote {}", path.display())),
                // As the official "Could not create mapping file": reported, the run goes on.
                Err(e) => eprintln!("serve: error: could not write {}: {e}", path.display()),
            }
        }
    }

    fn send_measures(&mut self) {
        self.measures_sent += self
            .clients
            .send_measures(&self.sim, world::buttons(self.sim.state()));
    }
}
