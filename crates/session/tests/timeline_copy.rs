//! Issue 14 (jump latency) and the web app's play speed: copying a keyframe is paid for. An
//! agent whose copy costs a hundred of its cycles (a fixed-grid agent's state is tens of MB)
//! gets a keyframe at most every four copies' worth of stepping, instead of one per split: the
//! copies cost at most a quarter of the run. Seeks stay exact. One copy slowed by the machine
//! (the clock also counts a descheduled worker) does not space the keyframes out for the rest
//! of the run: the copy's cost is the least of the last few copies.
//!
//! The clock and the byte probe are a virtual clock and counter (statics): one `#[test]`.

mod common;

use std::sync::atomic::{AtomicU64, Ordering};

use rato_session::timeline::TimelineOptions;
use rato_session::{ReactiveAgent, Session, SessionOptions, Timeline};
use rato_sim::format::Maze;
use rato_types::{Actions, Agent, AgentStatus, Measures, RobotSpec, SimParams};

/// Virtual ms: what the agents' steps and copies cost so far.
static CLOCK: AtomicU64 = AtomicU64::new(0);
/// Virtual live bytes: each probe call adds 1000.
static PROBE: AtomicU64 = AtomicU64::new(0);
/// Copies made so far.
static COPIES: AtomicU64 = AtomicU64::new(0);

const STEP_MS: u64 = 1;
const COPY_MS: u64 = 100;
/// What a copy costs (virtual ms): COPY_MS, then 1 in the slowed-copy part.
static COPY_COST: AtomicU64 = AtomicU64::new(COPY_MS);
/// The copy (by number, as COPIES counts) that the machine slows down, u64::MAX for none.
static SLOWED: AtomicU64 = AtomicU64::new(u64::MAX);
const SLOWED_MS: u64 = 5000;

fn clock() -> f64 {
    CLOCK.load(Ordering::Relaxed) as f64
}

fn probe() -> usize {
    PROBE.fetch_add(1000, Ordering::Relaxed) as usize + 1000
}

/// The reactive fixture: a step costs 1 virtual ms, a copy 100.
#[derive(Clone)]
struct DearCopy(ReactiveAgent);

impl Agent for DearCopy {
    fn spec(&self) -> RobotSpec {
        self.0.spec()
    }
    fn start(&mut self, params: &SimParams) {
        self.0.start(params)
    }
    fn step(&mut self, m: &Measures) -> Actions {
        CLOCK.fetch_add(STEP_MS, Ordering::Relaxed);
        self.0.step(m)
    }
    fn snapshot(&self) -> Option<Box<dyn Agent>> {
        let n = COPIES.fetch_add(1, Ordering::Relaxed);
        let cost = if n == SLOWED.load(Ordering::Relaxed) {
            SLOWED_MS
        } else {
            COPY_COST.load(Ordering::Relaxed)
        };
        CLOCK.fetch_add(cost, Ordering::Relaxed);
        Some(Box::new(self.clone()))
    }
    fn status(&self) -> Option<AgentStatus> {
        self.0.status()
    }
}

fn maze() -> Maze {
    common::generated_5x4(3, 2000)
}

fn build(maze: &Maze) -> Session {
    let agent: Box<dyn Agent> = Box::new(DearCopy(ReactiveAgent::new()));
    Session::with_options(
        maze.clone(),
        9,
        vec![("dear-copy".into(), agent)],
        SessionOptions::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn keyframes_cost_at_most_a_quarter_of_the_stepping() {
    let maze = maze();
    let mut reference = build(&maze);
    let mut digests = vec![reference.digest()];
    while !reference.is_over() {
        reference.step();
        digests.push(reference.digest());
    }
    let end = reference.time();
    assert_eq!(end, 2000);

    let options = TimelineOptions {
        split_ms: 8.0,
        budget_bytes: 1_000_000,
        near_bytes: 0,
        ..TimelineOptions::default()
    };
    let rebuilt = maze.clone();
    let mut t = Timeline::new(Box::new(move || Ok(build(&rebuilt))), options, Some(probe))
        .unwrap_or_else(|e| panic!("{e}"));
    t.set_clock(clock);
    let copies_before = COPIES.load(Ordering::Relaxed);
    t.step_n(end);
    let copies = COPIES.load(Ordering::Relaxed) - copies_before;
    // One split of 8 ms would copy every 8 cycles (250 copies, 25 000 ms of copying for
    // 2 000 ms of stepping); a split of four copies' cost copies every 400 cycles.
    let stepping = (end as u64 * STEP_MS) as f64;
    assert!(
        (copies * COPY_MS) as f64 <= stepping / 4.0 + COPY_MS as f64,
        "{copies} copies for {stepping} ms of stepping ({:?})",
        t.keyframe_cycles()
    );
    assert!(copies >= 2, "keyframes are still taken: {copies}");
    for target in [1999, 10, 0, 1234, 401] {
        assert_eq!(t.seek(target).unwrap_or_else(|e| panic!("{e}")), target);
        assert_eq!(
            t.session().digest(),
            digests[target as usize],
            "seek {target}"
        );
    }

    // Cheap copies (1 ms), the third of them slowed to 5 s: keyframes still come every split
    // after it (a split of four times that one copy would leave none for the rest of the run).
    COPY_COST.store(1, Ordering::Relaxed);
    let rebuilt = maze.clone();
    let mut t = Timeline::new(Box::new(move || Ok(build(&rebuilt))), options, Some(probe))
        .unwrap_or_else(|e| panic!("{e}"));
    t.set_clock(clock);
    SLOWED.store(COPIES.load(Ordering::Relaxed) + 2, Ordering::Relaxed);
    t.step_n(end);
    let cycles = t.keyframe_cycles();
    assert!(
        cycles.len() > 100 && cycles.last().is_some_and(|&c| c > end - 50),
        "keyframes after the slowed copy: {cycles:?}"
    );
    for target in [1999, 10, 1234] {
        assert_eq!(t.seek(target).unwrap_or_else(|e| panic!("{e}")), target);
        assert_eq!(
            t.session().digest(),
            digests[target as usize],
            "seek {target}"
        );
    }

    // Keyframes (1000 bytes each here) larger than the near share: none are taken near the
    // shown cycle, and the share goes to the spread keyframes (four of 1000 under 5000 with
    // cycle 0's, not three).
    let options = TimelineOptions {
        split_ms: 8.0,
        budget_bytes: 5000,
        near_bytes: 500,
        ..TimelineOptions::default()
    };
    let rebuilt = maze.clone();
    let mut t = Timeline::new(Box::new(move || Ok(build(&rebuilt))), options, Some(probe))
        .unwrap_or_else(|e| panic!("{e}"));
    t.set_clock(clock);
    t.step_n(end);
    for target in [1500, 700, 1999, 3] {
        assert_eq!(t.seek(target).unwrap_or_else(|e| panic!("{e}")), target);
        assert_eq!(
            t.session().digest(),
            digests[target as usize],
            "seek {target}"
        );
    }
    assert_eq!(t.near_count(), 0);
    assert_eq!(t.keyframe_cycles().len(), 4, "{:?}", t.keyframe_cycles());
    assert!(t.keyframe_bytes() <= 5000, "{} bytes", t.keyframe_bytes());
}
