//! Session behaviour with the reactive fixture agent (fast): the cycle order, determinism,
//! statistics, events, frames, summaries and errors.

mod common;

use rato_session::{agents, EventKind, ReactiveAgent, Session, SessionError, SessionOptions};
use rato_types::{Agent, SimParams};

fn reactive_session(params: SimParams, seed: u64) -> Session {
    let maze = common::default_maze(params);
    Session::new(maze, seed, vec![Box::new(ReactiveAgent::new())]).unwrap_or_else(|e| panic!("{e}"))
}

fn short(sim_time: u32) -> SimParams {
    SimParams {
        sim_time,
        ..SimParams::default()
    }
}

#[test]
fn starts_at_time_zero_and_steps_one_cycle() {
    let mut s = reactive_session(short(50), 1);
    assert_eq!(s.time(), 0);
    assert!(!s.is_over());
    s.step();
    assert_eq!(s.time(), 1);
    assert_eq!(s.step_n(10), 10);
    assert_eq!(s.time(), 11);
}

#[test]
fn runs_until_sim_time_and_stops() {
    let mut s = reactive_session(short(120), 1);
    s.run_to_end();
    assert!(s.is_over());
    assert_eq!(s.time(), 120);
    s.step();
    assert_eq!(s.time(), 120, "stepping a finished session is a no-op");
    let stats = &s.run_stats()[0];
    assert_eq!(stats.cycles_simulated, 120);
    assert_eq!(stats.agent, "reactive");
    assert_eq!(stats.wall_ms, 0.0);
    assert!(!stats.success);
}

#[test]
fn max_cycles_caps_a_run() {
    let maze = common::default_maze(short(1000));
    let options = SessionOptions {
        max_cycles: Some(30),
        ..SessionOptions::default()
    };
    let mut s =
        Session::from_names(maze, 1, &["reactive"], options).unwrap_or_else(|e| panic!("{e}"));
    s.run_to_end();
    assert_eq!(s.time(), 30);
}

/// Issue 12 item 9: the event trace is kept only when asked, and can be streamed.
#[test]
fn events_are_kept_only_when_asked_and_can_be_streamed() {
    let run = |options: SessionOptions, drain: bool| {
        let maze = common::default_maze(short(600));
        let mut s =
            Session::from_names(maze, 2, &["reactive"], options).unwrap_or_else(|e| panic!("{e}"));
        let mut streamed = Vec::new();
        while !s.is_over() {
            s.step();
            if drain {
                streamed.extend(s.take_events());
            }
        }
        streamed.extend(s.take_events());
        (streamed, s.digest())
    };
    let (all, digest) = run(SessionOptions::default(), false);
    assert!(
        !all.is_empty(),
        "the reactive robot collides and its LEDs change"
    );
    assert_eq!(run(SessionOptions::default(), true), (all, digest));
    let off = SessionOptions {
        record_events: false,
        ..SessionOptions::default()
    };
    assert_eq!(run(off, false), (Vec::new(), digest), "same run, no trace");
}

#[test]
fn the_first_command_moves_the_robot_in_cycle_one() {
    // The agent answers Measures Time 0 in `new`; cycle 1 consumes that answer, so the robot
    // has moved after one step (motor filter: out = 0.5 · 0.12 = 0.06 per wheel).
    let mut s = reactive_session(
        SimParams {
            sim_time: 10,
            ..SimParams::noiseless()
        },
        1,
    );
    let before = s.frame().robots[0].pose;
    s.step();
    let after = s.frame().robots[0].pose;
    assert!(
        (after.x - before.x - 0.06).abs() < 1e-9,
        "moved {} in cycle 1",
        after.x - before.x
    );
}

#[test]
fn same_seed_same_run_other_seed_other_run() {
    let run = |seed| {
        let mut s = reactive_session(short(400), seed);
        s.run_to_end();
        (s.digest(), s.events().to_vec(), s.run_stats())
    };
    let (a, b, c) = (run(5), run(5), run(6));
    assert_eq!(a, b);
    assert_ne!(a.0, c.0, "noise depends on the seed");
}

#[test]
fn digest_changes_every_cycle_of_motion() {
    let mut s = reactive_session(short(20), 1);
    let mut seen = vec![s.digest()];
    for _ in 0..5 {
        s.step();
        seen.push(s.digest());
    }
    seen.dedup();
    assert_eq!(seen.len(), 6);
}

#[test]
fn collision_events_match_the_statistics() {
    let mut s = reactive_session(short(1800), 3);
    s.run_to_end();
    let n = s
        .events()
        .iter()
        .filter(|e| e.kind == EventKind::Collision)
        .count();
    assert_eq!(n as u32, s.run_stats()[0].collisions);
    for w in s.events().windows(2) {
        assert!(w[0].cycle <= w[1].cycle, "events are in cycle order");
    }
}

#[test]
fn state_change_events_follow_the_agent() {
    let mut s = reactive_session(short(600), 2);
    s.run_to_end();
    let changes: Vec<_> = s
        .events()
        .iter()
        .filter_map(|e| match &e.kind {
            EventKind::State { from, to } => Some((from.clone(), to.clone())),
            _ => None,
        })
        .collect();
    assert!(
        !changes.is_empty(),
        "the reactive agent turns at least once in 600 cycles"
    );
    for w in changes.windows(2) {
        assert_eq!(w[0].1, w[1].0, "state changes chain");
    }
}

#[test]
fn frame_and_summary_describe_the_run() {
    let mut s = reactive_session(short(100), 1);
    s.step_n(40);
    let f = s.frame();
    assert_eq!(f.cycle, 40);
    assert_eq!(f.lab, s.maze().lab);
    assert_eq!(f.starts.len(), s.maze().grid.positions.len());
    assert_eq!(f.robots.len(), 1);
    let r = &f.robots[0];
    assert_eq!(
        r.trail.len(),
        41,
        "one trail point per Measures, Time 0 included"
    );
    assert_eq!(r.ir_angles.len(), 4);
    assert!((r.ir_angles[1] - 60f64.to_radians()).abs() < 1e-12);
    assert_eq!(r.ir_values.len(), 4);
    assert!(
        f.occupancy.is_none()
            && f.goal.is_none()
            && f.paths
                .iter()
                .all(|p| p.kind == rato_types::PathKind::Shortest),
        "the reactive agent has no map and no plans (only the true shortest path is drawn)"
    );
    let sum = s.summary();
    assert_eq!(sum.cycle, 40);
    assert_eq!(sum.sim_time, 100);
    let rs = &sum.robots[0];
    assert_eq!(rs.agent, "reactive");
    assert_eq!(rs.states.len(), 4);
    assert!(rs.states.contains(&rs.state));
    assert!(rs.ir.iter().all(Option::is_some));
    assert_eq!(rs.true_pose, r.pose);
    let json = serde_json::to_value(&sum).unwrap_or_default();
    for key in ["cycle", "sim_time", "robots"] {
        assert!(json.get(key).is_some(), "{key}");
    }
}

#[test]
fn trail_is_capped() {
    let maze = common::default_maze(short(100));
    let options = SessionOptions {
        trail_len: 10,
        ..SessionOptions::default()
    };
    let mut s =
        Session::from_names(maze, 1, &["reactive"], options).unwrap_or_else(|e| panic!("{e}"));
    s.step_n(50);
    assert_eq!(s.frame().robots[0].trail.len(), 10);
}

#[test]
fn history_keeps_every_cycle_of_the_last_few_hundred() {
    let maze = common::default_maze(short(300));
    let options = SessionOptions {
        history_len: 40,
        ..SessionOptions::default()
    };
    let mut s = Session::from_names(maze, 1, &["paper"], options).unwrap_or_else(|e| panic!("{e}"));
    s.step_n(25);
    assert_eq!(
        s.history(0).len(),
        26,
        "cycles 0 (the Time-0 Measures) to 25"
    );
    s.step_n(100);
    let h: Vec<_> = s.history(0).copied().collect();
    assert_eq!(h.len(), 40, "capped");
    let cycles: Vec<u32> = h.iter().map(|x| x.cycle).collect();
    assert_eq!(
        cycles,
        (s.time() - 39..=s.time()).collect::<Vec<_>>(),
        "one per cycle, oldest first"
    );
    // The last sample is what the panels show for the same cycle.
    let sum = s.summary();
    let last = h[h.len() - 1];
    assert_eq!(last.ir, sum.robots[0].ir);
    assert_eq!(last.pose_error, sum.robots[0].pose_error);
    assert!(
        last.pose_error.is_some(),
        "the paper agent reports an estimate"
    );
    assert_eq!(s.history(5).len(), 0, "no such robot");
}

#[test]
fn several_robots_share_the_lab() {
    let maze = common::default_maze(short(200));
    let mut s = Session::from_names(
        maze,
        1,
        &["reactive", "reactive", "reactive"],
        SessionOptions::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    s.run_to_end();
    let f = s.frame();
    assert_eq!(f.robots.len(), 3);
    assert_eq!(
        s.summary().robots.iter().map(|r| r.id).collect::<Vec<_>>(),
        vec![1, 2, 3]
    );
    assert_eq!(s.run_stats().len(), 3);
    assert_ne!(f.robots[0].pose, f.robots[1].pose);
}

#[test]
fn errors_are_reported_not_panicked() {
    let maze = common::default_maze(short(10));
    assert!(matches!(
        Session::new(maze.clone(), 1, Vec::new()),
        Err(SessionError::NoAgents)
    ));
    let too_many: Vec<Box<dyn Agent>> = (0..maze.grid.positions.len() + 1)
        .map(|_| Box::new(ReactiveAgent::new()) as Box<dyn Agent>)
        .collect();
    assert!(matches!(
        Session::new(maze.clone(), 1, too_many),
        Err(SessionError::Register { .. })
    ));
    let err = Session::from_names(maze, 1, &["nobody"], SessionOptions::default()).err();
    assert!(matches!(err, Some(SessionError::UnknownAgent(_))));
}

#[test]
fn every_registered_agent_runs_a_few_cycles() {
    for name in agents::names() {
        let maze = common::default_maze(short(30));
        let mut s = Session::from_names(maze, 1, &[name], SessionOptions::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        s.run_to_end();
        assert_eq!(s.time(), 30, "{name}");
        assert!(
            !s.summary().robots[0].state.is_empty(),
            "{name} reports a state"
        );
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(8))]

    /// Any seed reproduces its run bit for bit, and the trace agrees with the statistics.
    #[test]
    fn any_seed_reproduces_its_run(seed in proptest::prelude::any::<u64>()) {
        let run = || {
            let mut s = reactive_session(short(150), seed);
            s.run_to_end();
            s
        };
        let (a, b) = (run(), run());
        proptest::prop_assert_eq!(a.digest(), b.digest());
        proptest::prop_assert_eq!(a.events(), b.events());
        proptest::prop_assert_eq!(a.summary(), b.summary());
        let collisions = a.events().iter().filter(|e| e.kind == EventKind::Collision).count();
        proptest::prop_assert_eq!(collisions as u32, a.run_stats()[0].collisions);
    }
}

#[test]
fn frame_marks_the_goal_and_the_true_shortest_path_and_drops_stale_plans() {
    let maze = common::default_maze(short(3000));
    let mut s = Session::from_names(maze, 1, &["swift"], SessionOptions::default())
        .unwrap_or_else(|e| panic!("{e}"));
    s.step_n(30);
    let f = s.frame();
    let shortest: Vec<_> = f
        .paths
        .iter()
        .filter(|p| p.kind == rato_types::PathKind::Shortest)
        .collect();
    assert_eq!(shortest.len(), 1, "one ground-truth shortest path");
    let target = s.maze().lab.targets[0].center;
    let end = *shortest[0].points.last().expect("points");
    assert!(end.distance(target) < 0.2, "it ends on the target: {end:?}");
    let goal = f.goal.expect("an exploring agent has a goal");
    let planned = f
        .paths
        .iter()
        .filter(|p| p.kind != rato_types::PathKind::Shortest)
        .any(|p| p.points.last() == Some(&goal));
    assert!(planned, "the goal is the end of a planned path");
    s.run_to_end();
    let f = s.frame();
    assert!(f.goal.is_none(), "no goal once over");
    assert!(
        f.paths
            .iter()
            .all(|p| p.kind == rato_types::PathKind::Shortest),
        "no stale plans once over"
    );
    let r = &s.summary().robots[0];
    assert_eq!(
        r.return_ratio.is_some(),
        r.success,
        "a return ratio once returned"
    );
}
