//! Issue 14 item 2 (jump latency): keyframes are spaced by what re-simulating costs, not by
//! cycles. An agent whose cycles 300 to 420 cost fifty times the others (as the pathfinder's
//! planning phases do) gets its keyframes there, so the dearest gap a jump re-simulates is
//! near the run's cost over the keyframes kept; seeks still land exactly. Re-placed while
//! idle (`Timeline::refine`), the dearest gap is about the run's cost over the gaps.
//!
//! The clock and the byte probe are a virtual clock and counter (statics): one `#[test]`.

mod common;

use std::sync::atomic::{AtomicU64, Ordering};

use rato_session::timeline::TimelineOptions;
use rato_session::{ReactiveAgent, Session, SessionOptions, Timeline};
use rato_sim::format::Maze;
use rato_types::{Actions, Agent, AgentStatus, Measures, RobotSpec, SimParams};

/// Virtual ms: what the agents' steps cost so far.
static CLOCK: AtomicU64 = AtomicU64::new(0);
/// Virtual live bytes: each probe call adds 1000 (a keyframe "takes" 1000 bytes).
static PROBE: AtomicU64 = AtomicU64::new(0);

fn clock() -> f64 {
    CLOCK.load(Ordering::Relaxed) as f64
}

fn probe() -> usize {
    PROBE.fetch_add(1000, Ordering::Relaxed) as usize + 1000
}

const DEAR: std::ops::RangeInclusive<u32> = 300..=420;

/// The reactive fixture, whose steps cost 1 virtual ms, 50 in the cycles of [`DEAR`].
#[derive(Clone)]
struct Costly(ReactiveAgent);

impl Agent for Costly {
    fn spec(&self) -> RobotSpec {
        self.0.spec()
    }
    fn start(&mut self, params: &SimParams) {
        self.0.start(params)
    }
    fn step(&mut self, m: &Measures) -> Actions {
        let cost = if DEAR.contains(&m.time) { 50 } else { 1 };
        CLOCK.fetch_add(cost, Ordering::Relaxed);
        self.0.step(m)
    }
    fn snapshot(&self) -> Option<Box<dyn Agent>> {
        Some(Box::new(self.clone()))
    }
    fn status(&self) -> Option<AgentStatus> {
        self.0.status()
    }
}

fn maze() -> Maze {
    common::generated_5x4(3, 900)
}

fn build(maze: &Maze) -> Session {
    let agent: Box<dyn Agent> = Box::new(Costly(ReactiveAgent::new()));
    Session::with_options(
        maze.clone(),
        9,
        vec![("costly".into(), agent)],
        SessionOptions::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn keyframes_follow_the_cost_and_seeks_stay_exact() {
    let maze = maze();
    let mut reference = build(&maze);
    let mut digests = vec![reference.digest()];
    while !reference.is_over() {
        reference.step();
        digests.push(reference.digest());
    }
    let end = reference.time();
    assert_eq!(end, 900);

    let options = TimelineOptions {
        split_ms: 20.0,
        budget_bytes: 12_000, // twelve keyframes
        near_bytes: 0,
        ..TimelineOptions::default()
    };
    let rebuilt = maze.clone();
    let mut t = Timeline::new(Box::new(move || Ok(build(&rebuilt))), options, Some(probe))
        .unwrap_or_else(|e| panic!("{e}"));
    t.set_clock(clock);
    t.step_n(end);
    assert_eq!(t.horizon(), end);
    let total = t.costs().between(0, end);
    let dear = 50.0 * DEAR.count() as f64;
    assert_eq!(total, dear + (end as f64 - DEAR.count() as f64));
    assert_eq!(t.keyframe_count(), 12, "{:?}", t.keyframe_cycles()); // with cycle 0's
                                                                     // Twelve keyframes spaced by cycles would leave 75 dear cycles (3750 ms) in one gap.
    let worst = t.max_gap_cost();
    assert!(
        worst <= 2.0 * total / 13.0,
        "dearest gap {worst} ms of {total} ({:?})",
        t.keyframe_cycles()
    );
    let inside = t
        .keyframe_cycles()
        .iter()
        .filter(|c| DEAR.contains(c))
        .count();
    assert!(inside >= 8, "keyframes {:?}", t.keyframe_cycles());
    for target in [350, 10, 899, 301, 300, 421, 0, 600, 351] {
        assert_eq!(t.seek(target).unwrap_or_else(|e| panic!("{e}")), target);
        assert_eq!(
            t.session().digest(),
            digests[target as usize],
            "seek {target}"
        );
    }

    // Re-placed while idle: the same keyframes where they make the dearest gap least (about
    // the run's cost over the gaps), under the same budget; seeks as exact.
    let mut slices = 0;
    while t.refine(40.0).unwrap_or_else(|e| panic!("{e}")) {
        slices += 1;
        assert!(slices < 10_000, "refinement ends");
    }
    assert!(slices > 0);
    let spread = t.keyframe_cycles().len();
    let refined = t.max_gap_cost();
    let even = total / (spread + 1) as f64;
    assert!(
        refined < worst && refined <= even + 50.0,
        "dearest gap {worst} -> {refined} ms, even {even} ({:?})",
        t.keyframe_cycles()
    );
    assert_eq!(t.keyframe_count(), 12);
    assert!(t.keyframe_bytes() <= 12_000);
    assert!(
        !t.refine(40.0).unwrap_or_else(|e| panic!("{e}")),
        "once per horizon"
    );
    for target in [350, 10, 899, 301, 300, 421, 0, 600, 351] {
        assert_eq!(t.seek(target).unwrap_or_else(|e| panic!("{e}")), target);
        assert_eq!(
            t.session().digest(),
            digests[target as usize],
            "seek {target} (refined)"
        );
    }
}
