//! The lock-step wait of a running cycle.
//!
//! Exact (no budget): the cycle waits until every active robot has sent Actions since its last
//! Measures, however long; only [`ServeConfig::robot_timeout`](super::ServeConfig) removes a
//! robot that went silent. With a budget B: each robot holds a credit (at most B); the cycle
//! waits for a robot while its credit lasts, the wait is charged to it, and it earns back B/20
//! per cycle. A robot whose credit runs out is not waited for in that cycle (its previous
//! command persists, as in real time), so one slow robot cannot stall the others.

use std::sync::mpsc::RecvTimeoutError;
use std::time::{Duration, Instant};

use super::clients::Clients;
use super::driver::Driver;

/// Credit earned back per cycle: the budget divided by this.
pub const REFILL_DIVISOR: u32 = 20;
/// Longest single wait on the inbox (silence and the stop flag are re-checked this often).
const SLICE: Duration = Duration::from_millis(100);

impl Driver {
    /// Wait until every expected robot is ready (or given up for this cycle).
    pub(super) fn wait_lockstep(&mut self) {
        let start = Instant::now();
        for r in &mut self.clients.robots {
            r.given_up = false;
        }
        self.drain_inbox();
        loop {
            self.clients
                .expire_silent(&mut self.sim, &mut self.inbox, &mut self.log);
            self.clients
                .remove_gone(&mut self.sim, &mut self.inbox, &mut self.log);
            let budget = self.config.lockstep_timeout;
            let now = Instant::now();
            let mut next_deadline: Option<Instant> = None;
            let mut waiting = false;
            for r in &mut self.clients.robots {
                if r.ready || r.given_up || !Clients::expected(r, &self.sim) {
                    continue;
                }
                if budget.is_some() {
                    let deadline = start + r.credit;
                    if now >= deadline {
                        r.given_up = true;
                        self.lockstep_timeouts += 1;
                        if self.lockstep_timeouts <= 20
                            || self.lockstep_timeouts.is_multiple_of(1000)
                        {
                            self.log.info(format!(
                                "lock-step: robot {:?} ({}) used up its waiting credit; cycle {} \
                                 starts without its Actions (timeout #{})",
                                r.name,
                                r.id,
                                self.sim.time() + 1,
                                self.lockstep_timeouts
                            ));
                        }
                        continue;
                    }
                    next_deadline = Some(next_deadline.map_or(deadline, |d| d.min(deadline)));
                }
                waiting = true;
            }
            if !waiting || self.stopped() {
                break;
            }
            let until = next_deadline.map_or(now + SLICE, |d| d.min(now + SLICE));
            match self
                .inbox
                .rx
                .recv_timeout(until.saturating_duration_since(now))
            {
                Ok(p) => self.dispatch(p),
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => return,
            }
        }
        if let Some(budget) = self.config.lockstep_timeout {
            let end = Instant::now();
            let refill = budget / REFILL_DIVISOR;
            for r in &mut self.clients.robots {
                let waited = r
                    .ready_at
                    .unwrap_or(end)
                    .min(end)
                    .saturating_duration_since(start);
                r.credit = (r.credit.saturating_sub(waited) + refill).min(budget);
            }
        }
    }
}
