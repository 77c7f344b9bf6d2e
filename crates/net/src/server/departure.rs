//! Robots leaving: removed by a viewer, silent while running, or quit (closed port). Their
//! statistics and last status are frozen, their grid position freed, their socket closed.

use std::time::Instant;

use rato_sim::world::Simulator;

use super::clients::{Clients, Log};
use super::inbox::{Inbox, Source};
use super::robot::Departed;
use super::world;

impl Clients {
    /// Remove robot number `i`: freeze its statistics and status, free its grid position,
    /// close its socket.
    pub(super) fn depart(&mut self, i: usize, sim: &mut Simulator, inbox: &mut Inbox) {
        let r = &mut self.robots[i];
        sim.remove(r.id);
        let stats = world::run_stats(sim, r.id, &r.name);
        let status = world::status(sim, r.id, &r.name, true);
        sim.release(r.id);
        inbox.unwatch(Source::Robot(r.key));
        r.socket = None;
        r.pending.clear();
        r.departed = Some(Departed { stats, status });
    }

    /// The reader of `source` saw its peer's port closed.
    pub fn peer_gone(&mut self, source: Source) {
        match source {
            Source::Robot(key) => {
                if let Some(r) = self.robots.iter_mut().find(|r| r.key == key) {
                    r.gone = true;
                }
            }
            Source::Viewer(key) => self.viewers.gone(key),
            Source::Reception => {}
        }
    }

    /// Remove the robots whose client quit (its port is closed) before finishing; a finished
    /// robot's client may leave. Returns how many were removed.
    pub fn remove_gone(&mut self, sim: &mut Simulator, inbox: &mut Inbox, log: &mut Log) -> usize {
        let mut removed = 0;
        for i in 0..self.robots.len() {
            let r = &self.robots[i];
            if r.gone && Self::expected(r, sim) {
                let (name, id) = (r.name.clone(), r.id);
                self.depart(i, sim, inbox);
                removed += 1;
                log.info(format!(
                    "robot {name:?} ({id}) quit (its port is closed): removed, position {id} free"
                ));
            }
        }
        removed
    }

    /// The run (re)started: silence is counted from now.
    pub fn reset_silence(&mut self) {
        let now = Instant::now();
        for r in &mut self.robots {
            r.last_heard = now;
        }
    }

    /// While running: remove the robots that owe an answer and sent nothing for the robot
    /// timeout (finished robots may stay silent; a robot that answered the current Measures
    /// is waiting for the server, not silent). Returns how many were removed.
    pub fn expire_silent(
        &mut self,
        sim: &mut Simulator,
        inbox: &mut Inbox,
        log: &mut Log,
    ) -> usize {
        let Some(limit) = self.robot_timeout else {
            return 0;
        };
        let now = Instant::now();
        let mut removed = 0;
        for i in 0..self.robots.len() {
            let r = &self.robots[i];
            if Self::expected(r, sim) && !r.ready && now.duration_since(r.last_heard) >= limit {
                let (name, id) = (r.name.clone(), r.id);
                self.depart(i, sim, inbox);
                self.timed_out_robots += 1;
                removed += 1;
                log.info(format!(
                    "robot {name:?} ({id}) sent nothing for {:.1} s while running: removed, \
                     position {id} free (--robot-timeout)",
                    limit.as_secs_f64()
                ));
            }
        }
        removed
    }
}
