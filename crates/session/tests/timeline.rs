//! Issue 14 item 2 (core part): a [`Timeline`] seeks to any cycle of the run so far and shows
//! exactly the uninterrupted run's state there; keeps the whole event trace and the replay
//! digests; keeps its keyframes under the byte budget (measured by a counting allocator, as
//! the browser's module does); and works, re-simulating from cycle 0, for an agent that
//! cannot be copied.
//!
//! One `#[test]` only: the allocator's counter is process-wide, so nothing may run beside it.

mod common;

use std::alloc::System;

use cap::Cap;
use rato_session::timeline::{Rebuild, TimelineOptions};
use rato_session::{Event, ReactiveAgent, Recorder, Session, SessionOptions, Timeline};
use rato_sim::format::Maze;
use rato_types::{Actions, Agent, AgentDebug, AgentStatus, Measures, RobotSpec, SimParams};

#[global_allocator]
static ALLOC: Cap<System> = Cap::new(System, usize::MAX);

fn live() -> usize {
    ALLOC.allocated()
}

fn maze() -> Maze {
    common::generated_5x4(11, 900)
}

/// The reactive fixture with its copy switched off, like a user's JavaScript agent.
struct NoCopy(ReactiveAgent);

impl Agent for NoCopy {
    fn spec(&self) -> RobotSpec {
        self.0.spec()
    }
    fn start(&mut self, params: &SimParams) {
        self.0.start(params)
    }
    fn step(&mut self, m: &Measures) -> Actions {
        self.0.step(m)
    }
    fn debug(&self) -> Option<AgentDebug> {
        self.0.debug()
    }
    fn status(&self) -> Option<AgentStatus> {
        self.0.status()
    }
}

fn build(maze: &Maze, copyable: bool) -> Session {
    let agent: Box<dyn Agent> = if copyable {
        Box::new(ReactiveAgent::new())
    } else {
        Box::new(NoCopy(ReactiveAgent::new()))
    };
    Session::with_options(
        maze.clone(),
        5,
        vec![("reactive".into(), agent)],
        SessionOptions::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

fn rebuild(maze: &Maze, copyable: bool) -> Rebuild {
    let maze = maze.clone();
    Box::new(move || Ok(build(&maze, copyable)))
}

/// Cycle, digest, frame and summary: what a view of the session shows.
type Observed = (u32, u64, String, String);

fn observed(s: &Session) -> Observed {
    (
        s.time(),
        s.digest(),
        format!("{:?}", s.frame()),
        format!("{:?}", s.summary()),
    )
}

/// The uninterrupted run: observations at every cycle, its events and its replay digests.
fn reference(maze: &Maze) -> (Vec<Observed>, Vec<Event>, Recorder) {
    let mut s = build(maze, true);
    let mut rec = Recorder::new(&s, 50);
    let mut seen = vec![observed(&s)];
    while !s.is_over() {
        s.step();
        rec.observe(&s);
        seen.push(observed(&s));
    }
    (seen, s.events().to_vec(), rec)
}

/// Returns the keyframes' bytes and count at the end.
fn exercise(
    maze: &Maze,
    copyable: bool,
    options: TimelineOptions,
    probe: Option<fn() -> usize>,
) -> (usize, usize) {
    let (seen, events, rec) = reference(maze);
    let end = (seen.len() - 1) as u32;
    let mut t =
        Timeline::new(rebuild(maze, copyable), options, probe).unwrap_or_else(|e| panic!("{e}"));
    t.step_n(end / 2);
    assert_eq!(t.keyframes_available(), copyable);
    // Jumps back and forth inside the computed part, then past it (clamped to the horizon).
    for target in [10, 0, 433, 12, 200, 201, 199, 300, 1, end / 2, 5_000] {
        let shown = t.seek(target).unwrap_or_else(|e| panic!("{e}"));
        let want = target.min(end / 2);
        assert_eq!(shown, want);
        assert_eq!(observed(t.session()), seen[want as usize], "seek {target}");
    }
    // Playing on from an earlier cycle recomputes the same future and then extends it.
    t.seek(100).unwrap_or_else(|e| panic!("{e}"));
    while !t.session().is_over() {
        t.step();
    }
    assert_eq!(t.horizon(), end);
    assert_eq!(observed(t.session()), seen[end as usize]);
    assert_eq!(t.events(), &events[..], "the whole trace, each event once");
    assert_eq!(t.digests(), rec.keyframes());
    for target in [end, 3, end - 1, 77] {
        t.seek(target).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            observed(t.session()),
            seen[target as usize],
            "seek {target}"
        );
    }
    // Re-placing the keyframes (as the idle worker does) leaves the shown run, the trace and
    // every cycle as they were.
    let shown = t.session().time();
    let mut slices = 0;
    while t.refine(25.0).unwrap_or_else(|e| panic!("{e}")) {
        slices += 1;
        assert!(slices < 100_000, "refinement ends");
    }
    assert!(t.refined());
    assert_eq!(observed(t.session()), seen[shown as usize]);
    assert_eq!(t.events(), &events[..]);
    for target in [5, end - 2, 150, end] {
        t.seek(target).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            observed(t.session()),
            seen[target as usize],
            "seek {target} after refine"
        );
    }
    if options.budget_bytes < usize::MAX && copyable {
        assert!(
            t.keyframe_bytes() <= options.budget_bytes,
            "{} bytes of keyframes over the budget {}",
            t.keyframe_bytes(),
            options.budget_bytes
        );
        assert!(
            t.interval() > options.interval,
            "the budget thinned the keyframes"
        );
        assert!(t.keyframe_count() >= 2);
    }
    if options.near_bytes > 0 && copyable {
        assert!(t.near_count() > 0, "the re-simulations left near keyframes");
        assert!(t.keyframe_count() > t.near_count());
    }
    (t.keyframe_bytes(), t.keyframe_count())
}

#[test]
fn timeline_seeks_exactly_within_budget_and_without_copies() {
    let maze = maze();
    let base = TimelineOptions {
        interval: 40,
        budget_bytes: usize::MAX,
        near_bytes: 0,
        digest_interval: 50,
        ..TimelineOptions::default()
    };
    let (bytes, count) = exercise(&maze, true, base, Some(live));
    assert_eq!(count, 900 / 40 + 1, "cycle 0's and one every 40 cycles");
    // A budget of a fifth of that: thinned at least twice.
    let one = bytes / count;
    assert!(one > 1000, "a keyframe measured {one} bytes");
    let small = TimelineOptions {
        budget_bytes: bytes / 5,
        ..base
    };
    exercise(&maze, true, small, Some(live));
    exercise(&maze, false, base, Some(live));
    // Near keyframes (three keyframes' bytes of them) beside the spread ones.
    let near = TimelineOptions {
        near_bytes: one * 3,
        budget_bytes: bytes / 2,
        ..base
    };
    exercise(&maze, true, near, Some(live));
}
