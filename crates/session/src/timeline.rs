//! Time travel over one run: a [`Session`] plus keyframes ([`Checkpoint`]s), the run's whole
//! event trace and the keyframe digests of its replay file.
//!
//! The *horizon* is the furthest cycle computed. [`Timeline::seek`] goes to any cycle up to it:
//! forward by stepping when no later keyframe is closer, otherwise by restoring the last
//! keyframe at or before the cycle and re-simulating the rest; the state is then exactly the
//! uninterrupted run's at that cycle (the session is deterministic). Stepping from a cycle
//! before the horizon recomputes the same future, so the horizon's events and keyframes stay.
//!
//! **Where the keyframes go.** A jump costs the re-simulation from the keyframe before it, and
//! cycles cost very different amounts (the agent's planning: one cycle may cost a thousand
//! quiet ones), so keyframes are spaced by *cost*, not by cycles. With a clock
//! ([`Timeline::set_clock`], ms) each new cycle's step is timed once, when first computed, into
//! a [`CostProfile`]; without one every cycle costs 1 (keyframes then fall every `interval`
//! cycles). A keyframe is taken when the cost since the last one reaches the split cost (at
//! first `interval` cycles or `split_ms`). The keyframes' bytes are measured with a probe of
//! the allocator's live bytes (before and after each checkpoint; the browser's module counts
//! them) and kept under the budget: while over it, the keyframe whose removal leaves the
//! cheapest merged gap is dropped (bottom-up merging: the dearest gap, which bounds a jump's
//! re-simulation, stays as small as the budget allows), and the split cost rises to half that
//! merged gap, so new keyframes come about as often as the kept ones. Copying is paid for too:
//! with a clock the split is at least four times the keyframes' copy time (a fixed-grid
//! agent's copy is tens of MB; the least of the last four copies, so one copy slowed by the
//! machine, e.g. the worker descheduled, does not space the keyframes out for the rest of the
//! run), and a keyframe larger than the budget's share is never taken again. Cycle 0 has a keyframe
//! of its own, never dropped (small: the map is empty): restoring it is much cheaper than
//! rebuilding the run, which re-derives the maze's geometry and the shortest path.
//!
//! **Near the shown cycle** a part of the budget (`near_bytes`) holds keyframes taken during
//! the re-simulations themselves: a jump whose re-simulation costs more than a split also
//! copies the state at about one and two splits of cost before its target, so the next jumps
//! around it (←, dragging, Shift+←) re-simulate at most about one split. The oldest near
//! keyframes are dropped first; none are taken while a keyframe is larger than their share,
//! and the share then goes to the spread keyframes.
//!
//! An agent that cannot be copied ([`rato_types::Agent::snapshot`] `None`, found at cycle 0)
//! gets no keyframes: a jump back rebuilds the run (keeping its shortest path) and
//! re-simulates from cycle 0 ([`Timeline::keyframes_available`] says so).

use crate::checkpoint::Checkpoint;
use crate::event::Event;
use crate::runfile::{KeyDigest, Recorder};
use crate::session::{Session, SessionError};

/// Builds the run from cycle 0 again (for agents that cannot be copied).
pub type Rebuild = Box<dyn Fn() -> Result<Session, SessionError>>;

/// Keyframe settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimelineOptions {
    /// Without a clock: cycles between keyframes at first (the split cost, each cycle costing
    /// 1).
    pub interval: u32,
    /// With a clock: ms of stepping between keyframes at first.
    pub split_ms: f64,
    /// Most bytes of keyframes kept (as the probe measures them), near ones included.
    pub budget_bytes: usize,
    /// The part of the budget for keyframes near the shown cycle (see the module docs).
    pub near_bytes: usize,
    /// Cycles between the replay file's digests (fixed for the run).
    pub digest_interval: u32,
}

impl Default for TimelineOptions {
    fn default() -> Self {
        Self {
            interval: 100,
            split_ms: 8.0,
            budget_bytes: 64 * 1024 * 1024,
            near_bytes: 8 * 1024 * 1024,
            digest_interval: crate::runfile::DEFAULT_KEYFRAME_INTERVAL,
        }
    }
}

/// Most bins of a [`CostProfile`] (4 bytes each): beyond, bins are merged in pairs.
const MAX_BINS: usize = 1 << 18;

/// What each cycle of the run cost to compute (ms with a clock, else 1 a cycle), in bins of a
/// power-of-two number of cycles (1 until the run passes [`MAX_BINS`] cycles): bounded memory
/// for a run of any length.
#[derive(Debug, Clone, Default)]
pub struct CostProfile {
    bins: Vec<f32>,
    /// log2 of the cycles per bin.
    shift: u32,
    /// Cycles recorded (cycle k, 1-based, is the step that produced cycle k).
    cycles: u32,
}

impl CostProfile {
    /// Records the cost of the next cycle.
    pub fn push(&mut self, cost: f64) {
        let bin = (self.cycles >> self.shift) as usize;
        if bin == self.bins.len() {
            if self.bins.len() == MAX_BINS {
                self.bins = self.bins.chunks(2).map(|p| p.iter().sum()).collect();
                self.shift += 1;
            }
            self.bins.push(0.0);
        }
        let bin = (self.cycles >> self.shift) as usize;
        if let Some(b) = self.bins.get_mut(bin) {
            *b += cost as f32;
        }
        self.cycles += 1;
    }

    /// The cost of stepping from cycle `from` to cycle `to` (cycles `from + 1 ..= to`; a bin
    /// cut by a bound counts in proportion).
    pub fn between(&self, from: u32, to: u32) -> f64 {
        let (from, to) = (from.min(self.cycles), to.min(self.cycles));
        if to <= from {
            return 0.0;
        }
        // Step k (producing cycle k) is entry k − 1: the steps are entries a .. b.
        let per = 1u32 << self.shift;
        let (a, b) = (from, to);
        let (first, last) = ((a >> self.shift) as usize, ((b - 1) >> self.shift) as usize);
        let mut sum = 0.0;
        for (i, &c) in self.bins.iter().enumerate().take(last + 1).skip(first) {
            let (start, stop) = (i as u32 * per, ((i as u32 + 1) * per).min(self.cycles));
            let (lo, hi) = (start.max(a), stop.min(b));
            sum += f64::from(c) * f64::from(hi - lo) / f64::from(stop - start);
        }
        sum
    }

    /// The latest cycle `c ≤ to` with `between(c, to) ≥ cost` (`None`: not before `from`).
    pub fn back_from(&self, to: u32, cost: f64, from: u32) -> Option<u32> {
        let mut c = to;
        let mut sum = 0.0;
        while c > from {
            sum += self.between(c - 1, c);
            c -= 1;
            if sum >= cost {
                return Some(c);
            }
        }
        None
    }
}

struct Keyframe {
    checkpoint: Checkpoint,
    bytes: usize,
    /// Cost of the steps from the previous spread keyframe (or cycle 0) to this one.
    cost_before: f64,
}

impl Keyframe {
    fn time(&self) -> u32 {
        self.checkpoint.time()
    }
}

/// With a clock, the stepping cost between two keyframes is at least this many times what a
/// keyframe takes to copy (the least of the last [`COPY_WINDOW`] copies).
const COPY_SHARE: f64 = 4.0;

/// Copies whose least time is the copy's cost: a clock also counts what the machine did
/// meanwhile (another process, a page fault), which only ever adds.
const COPY_WINDOW: usize = 4;

/// A run that can be scrubbed back and forth (see the module docs).
pub struct Timeline {
    session: Session,
    rebuild: Rebuild,
    probe: Option<fn() -> usize>,
    clock: Option<fn() -> f64>,
    options: TimelineOptions,
    /// Cost since the last keyframe at which the next one is taken (at least
    /// [`Timeline::copy_floor`]).
    split: f64,
    /// The last keyframes' copy times (ms, with a clock; newest last, at most
    /// [`COPY_WINDOW`]).
    copy_ms: Vec<f64>,
    /// Cost of the steps since the newest spread keyframe (or cycle 0).
    since: f64,
    /// The keyframes spread over the run, ascending.
    keyframes: Vec<Keyframe>,
    /// Keyframes taken by re-simulations, oldest first.
    near: Vec<Keyframe>,
    /// The keyframe of cycle 0 (`None`: the agents cannot be copied, or a budget of 0).
    origin: Option<Keyframe>,
    costs: CostProfile,
    snapshots: bool,
    horizon: u32,
    events: Vec<Event>,
    recorder: Recorder,
    /// A re-placement of the keyframes in progress ([`Timeline::refine`]).
    refiner: Option<Refiner>,
    /// The horizon the keyframes were last re-placed for.
    balanced: Option<u32>,
}

/// A session of its own stepping from cycle 0 through the cycles where the keyframes go.
struct Refiner {
    session: Session,
    /// Ascending.
    cuts: Vec<u32>,
    /// The next of `cuts` to reach.
    next: usize,
}

/// [`Timeline::refine`] re-places the keyframes only when that makes the dearest gap smaller
/// than this share of it.
const REFINE_GAIN: f64 = 0.9;

/// Runs longer than this are not re-placed (the bisection looks at every cycle's cost).
const MAX_REFINE_CYCLES: u32 = 200_000;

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
        let mut t = Timeline {
            horizon: session.time(),
            session,
            rebuild,
            probe,
            clock: None,
            split: f64::from(options.interval.max(1)),
            copy_ms: Vec::new(),
            since: 0.0,
            options,
            keyframes: Vec::new(),
            near: Vec::new(),
            origin: None,
            costs: CostProfile::default(),
            snapshots: true,
            events,
            recorder,
            refiner: None,
            balanced: None,
        };
        if options.budget_bytes > 0 {
            t.origin = t.checkpoint();
        }
        Ok(t)
    }

    /// Times each new cycle with `clock` (ms; e.g. `performance.now`), so keyframes are spaced
    /// by what re-simulating costs (see the module docs). Call before the first step.
    pub fn set_clock(&mut self, clock: fn() -> f64) {
        self.clock = Some(clock);
        self.split = self.options.split_ms.max(f64::MIN_POSITIVE);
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

    /// Whether the agents can be copied (otherwise jumps back re-simulate from cycle 0), as
    /// the keyframe of cycle 0 found (true with a budget of 0, which takes none).
    pub fn keyframes_available(&self) -> bool {
        self.snapshots
    }

    /// Keyframes held (cycle 0's, spread and near ones).
    pub fn keyframe_count(&self) -> usize {
        self.keyframes.len() + self.near.len() + usize::from(self.origin.is_some())
    }

    /// Near keyframes held (taken by re-simulations).
    pub fn near_count(&self) -> usize {
        self.near.len()
    }

    /// Bytes of the keyframes held (as measured by the probe), cycle 0's and near ones
    /// included.
    pub fn keyframe_bytes(&self) -> usize {
        bytes(&self.keyframes) + bytes(&self.near) + self.origin.as_ref().map_or(0, |k| k.bytes)
    }

    /// The cycles of the spread keyframes, ascending.
    pub fn keyframe_cycles(&self) -> Vec<u32> {
        self.keyframes.iter().map(Keyframe::time).collect()
    }

    /// The widest gap between spread keyframes (cycle 0 and the horizon included), cycles.
    pub fn interval(&self) -> u32 {
        self.gaps().map(|(a, b)| b - a).max().unwrap_or(0)
    }

    /// The dearest gap between spread keyframes (cycle 0 and the horizon included): ms of
    /// stepping with a clock, else cycles. A jump re-simulates at most that.
    pub fn max_gap_cost(&self) -> f64 {
        self.gaps()
            .map(|(a, b)| self.costs.between(a, b))
            .fold(0.0, f64::max)
    }

    /// What each cycle cost when first computed.
    pub fn costs(&self) -> &CostProfile {
        &self.costs
    }

    fn gaps(&self) -> impl Iterator<Item = (u32, u32)> + '_ {
        let cycles = std::iter::once(0)
            .chain(self.keyframes.iter().map(Keyframe::time))
            .chain(std::iter::once(self.horizon));
        cycles.clone().zip(cycles.skip(1))
    }

    /// Changes the keyframe budget (thinning at once if the keyframes held pass it); 0 keeps
    /// none (a throwaway run that is never scrubbed).
    pub fn set_budget(&mut self, bytes: usize) {
        self.options.budget_bytes = bytes;
        self.options.near_bytes = self.options.near_bytes.min(bytes);
        if bytes == 0 {
            self.origin = None;
        }
        self.thin();
        self.thin_near();
    }

    /// One cycle from the shown one (no-op once the run is over).
    pub fn step(&mut self) {
        if self.session.is_over() {
            return;
        }
        let t = self.session.time() + 1;
        if t <= self.horizon {
            // The known future, recomputed: its events and keyframes are held already.
            self.session.step();
            self.session.take_events();
            return;
        }
        let t0 = self.clock.map(|c| c());
        self.session.step();
        let cost = match (self.clock, t0) {
            (Some(c), Some(t0)) => (c() - t0).max(0.0),
            _ => 1.0,
        };
        let events = self.session.take_events();
        let t = self.session.time();
        // Cycles the step skipped (none in practice) cost nothing.
        while self.costs.cycles + 1 < t {
            self.costs.push(0.0);
        }
        self.costs.push(cost);
        self.since += cost;
        self.horizon = t;
        self.refiner = None; // the gaps changed: the next refinement looks again
        self.events.extend(events);
        self.recorder.observe(&self.session);
        if self.since >= self.split.max(self.copy_floor()) {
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
            .chain(&self.near)
            .chain(&self.origin)
            .filter(|k| k.time() <= target)
            .max_by_key(|k| k.time());
        let base_cycle = base.map_or(0, Keyframe::time);
        if target < now || base_cycle > now {
            let restored = base.is_some_and(|k| self.session.restore(&k.checkpoint).is_ok());
            if !restored {
                let mut fresh = (self.rebuild)()?;
                // The same maze: its shortest path need not be searched again.
                fresh.shortest = std::mem::take(&mut self.session.shortest);
                fresh.take_events();
                self.session = fresh;
            }
        }
        // A long re-simulation leaves near keyframes about one and two splits before the
        // target, for the jumps around it that usually follow.
        let from = self.session.time();
        let mut stops = Vec::new();
        // (Not when a keyframe is larger than their share: it would be dropped at once.)
        if self.snapshots && self.options.near_bytes > 0 && self.near_fits() {
            let split = self.split_near();
            if let Some(one) = self.costs.back_from(target, split, from + 1) {
                if let Some(two) = self.costs.back_from(one, split, from + 1) {
                    stops.push(two);
                }
                stops.push(one);
            }
        }
        for stop in stops {
            self.run_to(stop);
            self.take_near();
        }
        self.run_to(target);
        Ok(self.session.time())
    }

    /// Re-places the spread keyframes while the page is idle, for at most about `slice` of
    /// cost (ms with a clock, else cycles) a call; returns whether there is more to do.
    /// Keyframes are taken as the run is first computed, where its cost had reached a split
    /// then, and merged under the budget: the gaps they leave range over one to two merged
    /// costs, and the dearest bounds a jump. This computes where the same number of keyframes
    /// would make the dearest gap least (the run's cost profile cut greedily under a bound
    /// found by bisection), then steps a session of its own (the shown one is not touched)
    /// from cycle 0 and takes a keyframe at each of those cycles, dropping the old ones it
    /// passes (and, while over the budget, the cheapest merge, as when stepping). Only where
    /// keyframes are, never a result, changes; done once per horizon, and only when it makes
    /// the dearest gap at least [`REFINE_GAIN`] smaller.
    pub fn refine(&mut self, slice: f64) -> Result<bool, SessionError> {
        if !self.snapshots || self.options.budget_bytes == 0 || self.keyframes.len() < 3 {
            self.refiner = None;
            self.balanced = Some(self.horizon); // nothing to re-place
            return Ok(false);
        }
        if self.refiner.is_none() {
            if self.balanced == Some(self.horizon) {
                return Ok(false);
            }
            self.balanced = Some(self.horizon);
            let Some(cuts) = self.balanced_cuts() else {
                return Ok(false);
            };
            let mut session = (self.rebuild)()?;
            session.shortest = self.session.shortest.clone();
            session.take_events();
            if let Some(k) = &self.origin {
                if session.restore(&k.checkpoint).is_err() {
                    return Ok(false);
                }
            }
            self.refiner = Some(Refiner {
                session,
                cuts,
                next: 0,
            });
        }
        let (clock, t0) = (self.clock, self.clock.map(|c| c()));
        let mut spent = 0.0;
        loop {
            let Some(r) = self.refiner.as_mut() else {
                return Ok(false);
            };
            let Some(&cut) = r.cuts.get(r.next) else {
                self.refiner = None;
                return Ok(false);
            };
            while r.session.time() < cut && !r.session.is_over() && spent < slice {
                r.session.step();
                spent = match (clock, t0) {
                    (Some(c), Some(t0)) => c() - t0,
                    _ => spent + 1.0,
                };
            }
            r.session.take_events();
            if r.session.time() != cut {
                if r.session.time() < cut && !r.session.is_over() {
                    return Ok(true); // the slice is spent
                }
                self.refiner = None;
                return Ok(false);
            }
            r.next += 1;
            let placed = &r.cuts[..r.next];
            let Some(k) = copy(&r.session, self.probe) else {
                self.refiner = None;
                return Ok(false);
            };
            // The old keyframes up to here are superseded by the new ones.
            self.keyframes
                .retain(|x| x.time() > cut || placed.binary_search(&x.time()).is_ok());
            if !self.keyframes.iter().any(|x| x.time() == cut) {
                let at = self.keyframes.partition_point(|x| x.time() < cut);
                self.keyframes.insert(at, k);
            }
            self.recost();
            self.thin_after(cut);
            if spent >= slice {
                return Ok(true);
            }
        }
    }

    /// Whether the keyframes were re-placed ([`Timeline::refine`] has nothing more to do) for
    /// the furthest cycle.
    pub fn refined(&self) -> bool {
        self.balanced == Some(self.horizon) && self.refiner.is_none()
    }

    /// The cycles where the spread keyframes held would make the dearest gap least, if that
    /// is at least [`REFINE_GAIN`] smaller than now.
    fn balanced_cuts(&self) -> Option<Vec<u32>> {
        let end = self.horizon;
        if end > MAX_REFINE_CYCLES {
            return None;
        }
        let step: Vec<f64> = (1..=end).map(|c| self.costs.between(c - 1, c)).collect();
        // Greedy: the longest gaps under `bound`, each at least one cycle.
        let cut = |bound: f64| {
            let (mut cuts, mut acc) = (Vec::new(), 0.0);
            let mut start = 0u32;
            for (i, &x) in step.iter().enumerate() {
                let c = i as u32; // the step from cycle c to c + 1
                if acc + x > bound && c > start {
                    cuts.push(c);
                    start = c;
                    acc = 0.0;
                }
                acc += x;
            }
            cuts
        };
        let n = self.keyframes.len();
        let now = self.max_gap_cost();
        let (mut lo, mut hi) = (0.0, now);
        if cut(hi).len() > n {
            return None;
        }
        for _ in 0..40 {
            let mid = (lo + hi) / 2.0;
            if cut(mid).len() <= n {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        (hi < REFINE_GAIN * now).then(|| cut(hi))
    }

    /// Recomputes the spread keyframes' `cost_before` and the cost since the newest one from
    /// the cost profile (after one was inserted).
    fn recost(&mut self) {
        let mut start = 0;
        for k in &mut self.keyframes {
            let t = k.time();
            k.cost_before = self.costs.between(start, t);
            start = t;
        }
        self.since = self.costs.between(start, self.horizon);
    }

    /// The near keyframes' split cost: the first split (one near keyframe per split of cost).
    fn split_near(&self) -> f64 {
        if self.clock.is_some() {
            self.options.split_ms
        } else {
            f64::from(self.options.interval.max(1))
        }
    }

    /// Steps the session (inside the computed part) to `target`.
    fn run_to(&mut self, target: u32) {
        while self.session.time() < target && !self.session.is_over() {
            self.session.step();
        }
        self.session.take_events();
    }

    /// A checkpoint of the session and the live bytes it took; `None` (and no more keyframes
    /// for this run) when an agent cannot be copied.
    fn checkpoint(&mut self) -> Option<Keyframe> {
        if !self.snapshots {
            return None;
        }
        let Some(k) = copy(&self.session, self.probe) else {
            self.snapshots = false;
            self.keyframes.clear();
            self.near.clear();
            self.origin = None;
            self.refiner = None;
            return None;
        };
        Some(k)
    }

    fn take_keyframe(&mut self) {
        if self.options.budget_bytes == 0 {
            return;
        }
        let t0 = self.clock.map(|c| c());
        let Some(mut k) = self.checkpoint() else {
            return;
        };
        if let (Some(c), Some(t0)) = (self.clock, t0) {
            // Copying is stepping time lost: keyframes cost at most 1/COPY_SHARE of it (a
            // fixed-grid agent's copy is tens of MB, dearer than hundreds of its cycles).
            if self.copy_ms.len() == COPY_WINDOW {
                self.copy_ms.remove(0);
            }
            self.copy_ms.push((c() - t0).max(0.0));
        }
        if k.bytes > self.spread_cap_with(Some(k.bytes)) {
            // One keyframe never fits: stop taking them (jumps re-simulate from cycle 0).
            self.split = f64::INFINITY;
            return;
        }
        k.cost_before = std::mem::take(&mut self.since);
        self.keyframes.push(k);
        self.thin();
    }

    /// The least stepping cost between keyframes that copying allows: [`COPY_SHARE`] times the
    /// least of the last copies' times (0 without a clock).
    fn copy_floor(&self) -> f64 {
        self.copy_ms
            .iter()
            .copied()
            .reduce(f64::min)
            .map_or(0.0, |ms| COPY_SHARE * ms)
    }

    /// Whether a keyframe fits in the near share (the newest spread keyframe's size): else no
    /// near keyframes are taken (one would be dropped at once) and the share goes to the spread
    /// ones (a fixed-grid agent's 21 MB keyframes: two spread keyframes under 64 MB, not one).
    fn near_fits(&self) -> bool {
        self.keyframes
            .last()
            .is_none_or(|k| k.bytes <= self.options.near_bytes)
    }

    /// The bytes the spread keyframes may hold: the budget less cycle 0's and the near share
    /// (while near keyframes fit in it).
    fn spread_cap(&self) -> usize {
        self.spread_cap_with(self.keyframes.last().map(|k| k.bytes))
    }

    /// [`Timeline::spread_cap`] with a newest spread keyframe of `newest` bytes.
    fn spread_cap_with(&self, newest: Option<usize>) -> usize {
        let near = if newest.is_none_or(|b| b <= self.options.near_bytes) {
            self.options.near_bytes.min(self.options.budget_bytes)
        } else {
            0
        };
        self.options
            .budget_bytes
            .saturating_sub(near)
            .saturating_sub(self.origin.as_ref().map_or(0, |k| k.bytes))
    }

    fn take_near(&mut self) {
        let t = self.session.time();
        if self
            .keyframes
            .iter()
            .chain(&self.near)
            .any(|k| k.time() == t)
        {
            return;
        }
        if let Some(k) = self.checkpoint() {
            self.near.push(k);
            self.thin_near();
        }
    }

    /// Drops the oldest near keyframes while they pass their part of the budget.
    fn thin_near(&mut self) {
        let cap = self.options.near_bytes.min(self.options.budget_bytes);
        while bytes(&self.near) > cap && !self.near.is_empty() {
            self.near.remove(0);
        }
    }

    /// While the spread keyframes pass their part of the budget, drops the one whose removal
    /// leaves the cheapest merged gap (see the module docs).
    fn thin(&mut self) {
        self.thin_after(0);
    }

    /// [`Timeline::thin`] dropping only keyframes after cycle `after` while there are any (a
    /// re-placement keeps the new keyframes before its frontier).
    fn thin_after(&mut self, after: u32) {
        if self
            .origin
            .as_ref()
            .is_some_and(|k| k.bytes > self.options.budget_bytes)
        {
            self.origin = None; // cycle 0 is then rebuilt
        }
        if !self.near_fits() {
            self.near.clear(); // their share is the spread keyframes' now
        }
        let cap = self.spread_cap();
        while bytes(&self.keyframes) > cap && !self.keyframes.is_empty() {
            // The newest keyframe stays (dropping it would only bring the next one sooner),
            // unless it is the only one.
            // (A re-placement may drop the newest too: the old keyframes past its frontier go
            // first, then any but the newest.)
            let k = &self.keyframes;
            let (mut best, mut best_cost) = (0, f64::INFINITY);
            let after = if k.iter().any(|x| x.time() > after) {
                after
            } else {
                0
            };
            let last = if after > 0 {
                k.len()
            } else {
                k.len().saturating_sub(1)
            };
            for i in 0..last {
                if k[i].time() <= after {
                    continue;
                }
                let next = k.get(i + 1).map_or(self.since, |n| n.cost_before);
                let merged = k[i].cost_before + next;
                if merged < best_cost {
                    (best, best_cost) = (i, merged);
                }
            }
            let gone = self.keyframes.remove(best);
            match self.keyframes.get_mut(best) {
                Some(next) => next.cost_before += gone.cost_before,
                None => self.since += gone.cost_before,
            }
            if best_cost.is_finite() {
                self.split = self.split.max(best_cost / 2.0);
            }
        }
    }
}

/// A checkpoint of `session` and the live bytes it took (as `probe` counts them).
fn copy(session: &Session, probe: Option<fn() -> usize>) -> Option<Keyframe> {
    let before = probe.map_or(0, |p| p());
    let checkpoint = session.checkpoint()?;
    let bytes = probe.map_or(0, |p| p().saturating_sub(before));
    Some(Keyframe {
        checkpoint,
        bytes,
        cost_before: 0.0,
    })
}

fn bytes(keyframes: &[Keyframe]) -> usize {
    keyframes.iter().map(|k| k.bytes).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cost_profile_sums_ranges_and_stays_bounded() {
        let mut p = CostProfile::default();
        for k in 1..=10u32 {
            p.push(f64::from(k)); // cycle k costs k
        }
        assert_eq!(p.between(0, 10), 55.0);
        assert_eq!(p.between(3, 5), 4.0 + 5.0);
        assert_eq!(p.between(5, 3), 0.0);
        assert_eq!(p.between(8, 99), 9.0 + 10.0);
        // The latest cycle with at least 15 of cost up to cycle 10: 10 + 9 from cycle 8.
        assert_eq!(p.back_from(10, 15.0, 0), Some(8));
        assert_eq!(p.back_from(10, 1000.0, 0), None);
        assert_eq!(p.back_from(10, 15.0, 9), None);
        // Past MAX_BINS cycles, bins pair up: memory stays bounded, sums stay right.
        let mut long = CostProfile::default();
        let n = MAX_BINS as u32 * 2 + 10;
        for _ in 0..n {
            long.push(1.0);
        }
        assert!(long.bins.len() <= MAX_BINS);
        assert_eq!(long.between(0, n), f64::from(n));
        assert!((long.between(1001, 2001) - 1000.0).abs() < 1e-6);
    }
}
