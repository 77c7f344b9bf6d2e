//! Time travel over one run: a [`Session`] plus keyframes ([`Checkpoint`]s every `interval`
//! cycles), the run's whole event trace and the keyframe digests of its replay file.
//!
//! The *horizon* is the furthest cycle computed. [`Timeline::seek`] goes to any cycle up to it:
//! forward by stepping when no later keyframe is closer, otherwise by restoring the last
//! keyframe at or before the cycle and re-simulating the rest; the state is then exactly the
//! uninterrupted run's at that cycle (the session is deterministic). Stepping from a cycle
//! before the horizon recomputes the same future, so the horizon's events and keyframes stay.
//!
//! Memory: the keyframes' bytes are measured with a probe of the allocator's live bytes
//! (before and after each checkpoint; the browser's module counts them) and kept under a
//! budget: when a new keyframe would pass it, the interval doubles and the keyframes off the
//! new interval are dropped, so a run of any length fits and the farthest re-simulation is one
//! (doubled) interval. Cycle 0 needs no keyframe: the run is rebuilt. An agent that cannot be
//! copied ([`rato_types::Agent::snapshot`] `None`, found at the first keyframe) gets no
//! keyframes: a jump back rebuilds the run and re-simulates from cycle 0
//! ([`Timeline::keyframes_available`] says so).

use crate::checkpoint::Checkpoint;
use crate::event::Event;
use crate::runfile::{KeyDigest, Recorder};
use crate::session::{Session, SessionError};

/// Builds the run from cycle 0 again (for agents that cannot be copied).
pub type Rebuild = Box<dyn Fn() -> Result<Session, SessionError>>;

/// Keyframe settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TimelineOptions {
    /// Cycles between keyframes at first (doubles when the budget is reached).
    pub interval: u32,
    /// Most bytes of keyframes kept (as the probe measures them).
    pub budget_bytes: usize,
    /// Cycles between the replay file's digests (fixed for the run).
    pub digest_interval: u32,
}

impl Default for TimelineOptions {
    fn default() -> Self {
        Self {
            interval: 100,
            budget_bytes: 64 * 1024 * 1024,
            digest_interval: crate::runfile::DEFAULT_KEYFRAME_INTERVAL,
        }
    }
}

struct Keyframe {
    checkpoint: Checkpoint,
    bytes: usize,
}

/// A run that can be scrubbed back and forth (see the module docs).
pub struct Timeline {
    session: Session,
    rebuild: Rebuild,
    probe: Option<fn() -> usize>,
    options: TimelineOptions,
    interval: u32,
    keyframes: Vec<Keyframe>,
    bytes: usize,
    snapshots: bool,
    horizon: u32,
    events: Vec<Event>,
    recorder: Recorder,
}

impl Timeline {
    /// A timeline over `session` (at cycle 0, built by `rebuild`); `probe` returns the live
    /// heap bytes (without one the keyframes count 0 bytes and the budget is not enforced).
    pub fn new(
        rebuild: Rebuild,
        options: TimelineOptions,
        probe: Option<fn() -> usize>,
    ) -> Result<Timeline, SessionError> {
        let mut session = rebuild()?;
        let recorder = Recorder::new(&session, options.digest_interval);
        let events = session.take_events();
        // No keyframe at cycle 0: `rebuild` gives that state as cheaply as a copy would.
        Ok(Timeline {
            horizon: session.time(),
            session,
            rebuild,
            probe,
            options,
            interval: options.interval.max(1),
            keyframes: Vec::new(),
            bytes: 0,
            snapshots: true,
            events,
            recorder,
        })
    }

    /// The session at the shown cycle.
    pub fn session(&self) -> &Session {
        &self.session
    }

    /// The furthest cycle computed.
    pub fn horizon(&self) -> u32 {
        self.horizon
    }

    /// Every event of the run up to the horizon.
    pub fn events(&self) -> &[Event] {
        &self.events
    }

    /// The replay file's digests so far (up to the horizon).
    pub fn digests(&self) -> &[KeyDigest] {
        self.recorder.keyframes()
    }

    /// The digest recorder (for [`crate::Recorder::finish`] at the horizon).
    pub fn recorder(&self) -> &Recorder {
        &self.recorder
    }

    /// Whether the agents can be copied (otherwise jumps back re-simulate from cycle 0); true
    /// until the first keyframe was tried.
    pub fn keyframes_available(&self) -> bool {
        self.snapshots
    }

    /// Keyframes held.
    pub fn keyframe_count(&self) -> usize {
        self.keyframes.len()
    }

    /// Bytes of the keyframes held (as measured by the probe).
    pub fn keyframe_bytes(&self) -> usize {
        self.bytes
    }

    /// The current keyframe interval (the initial one, doubled at each thinning).
    pub fn interval(&self) -> u32 {
        self.interval
    }

    /// Changes the keyframe budget (thinning at once if the keyframes held pass it); 0 keeps
    /// none (a throwaway run that is never scrubbed).
    pub fn set_budget(&mut self, bytes: usize) {
        self.options.budget_bytes = bytes;
        self.thin();
    }

    /// One cycle from the shown one (no-op once the run is over).
    pub fn step(&mut self) {
        if self.session.is_over() {
            return;
        }
        self.session.step();
        let events = self.session.take_events();
        let t = self.session.time();
        if t <= self.horizon {
            return; // the known future, recomputed: its events and keyframes are held already
        }
        self.horizon = t;
        self.events.extend(events);
        self.recorder.observe(&self.session);
        if t.is_multiple_of(self.interval) {
            self.take_keyframe();
        }
    }

    /// Answers external robot `index` at the shown cycle ([`Session::answer`]; its events join
    /// the trace with the next step).
    pub fn answer(
        &mut self,
        index: usize,
        actions: rato_types::Actions,
        draw: Vec<rato_types::DrawCommand>,
    ) -> Result<(), crate::ExternalError> {
        self.session.answer(index, actions, draw)
    }

    /// Up to `n` cycles; returns how many ran.
    pub fn step_n(&mut self, n: u32) -> u32 {
        let mut ran = 0;
        while ran < n && !self.session.is_over() {
            self.step();
            ran += 1;
        }
        ran
    }

    /// Shows cycle `cycle` (clamped to the horizon); returns the cycle shown.
    pub fn seek(&mut self, cycle: u32) -> Result<u32, SessionError> {
        let target = cycle.min(self.horizon);
        let now = self.session.time();
        let base = self
            .keyframes
            .iter()
            .rev()
            .find(|k| k.checkpoint.time() <= target);
        let base_cycle = base.map_or(0, |k| k.checkpoint.time());
        if target < now || base_cycle > now {
            match base {
                Some(k) => {
                    let restored = self.session.restore(&k.checkpoint);
                    if restored.is_err() {
                        self.session = (self.rebuild)()?;
                    }
                }
                None => self.session = (self.rebuild)()?,
            }
        }
        while self.session.time() < target && !self.session.is_over() {
            self.session.step();
        }
        self.session.take_events();
        Ok(self.session.time())
    }

    fn take_keyframe(&mut self) {
        if !self.snapshots {
            return;
        }
        let before = self.probe.map_or(0, |p| p());
        let Some(checkpoint) = self.session.checkpoint() else {
            self.snapshots = false;
            self.keyframes.clear();
            self.bytes = 0;
            return;
        };
        let bytes = self.probe.map_or(0, |p| p().saturating_sub(before));
        self.bytes += bytes;
        self.keyframes.push(Keyframe { checkpoint, bytes });
        self.thin();
    }

    /// Doubles the interval and drops the keyframes off it while over the budget.
    fn thin(&mut self) {
        while self.bytes > self.options.budget_bytes && !self.keyframes.is_empty() {
            self.interval = self.interval.saturating_mul(2);
            let interval = self.interval;
            self.keyframes
                .retain(|k| k.checkpoint.time().is_multiple_of(interval));
            self.bytes = self.keyframes.iter().map(|k| k.bytes).sum();
        }
    }
}
