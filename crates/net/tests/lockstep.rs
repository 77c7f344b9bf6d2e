//! Lock-step serving: RatoLab's agent through `connect` against `serve --lockstep` has the
//! same outcome and statistics as the in-process session of the same seed; lock-step waits for
//! a slow robot however long (exact) unless a deadline is given, and then a robot that answers
//! only now and then cannot stall the others; a robot that vanishes is removed after the robot
//! timeout.

mod common;

use std::time::{Duration, Instant};

use common::{robot, time_of, Running, STILL};
use rato_net::client::{connect, ConnectConfig};
use rato_net::server::ServeConfig;
use rato_session::{agents, RunStats, Session, SessionOptions};
use rato_sim::format::default_maze;

/// Everything but what the network cannot know (the agent's own state name, its registry
/// name) or measures differently (wall time).
fn outcome(s: &RunStats) -> RunStats {
    RunStats {
        agent: String::new(),
        final_state: String::new(),
        wall_ms: 0.0,
        lab: String::new(),
        ..s.clone()
    }
}

#[test]
fn connect_against_lockstep_serve_matches_the_in_process_run() {
    for seed in [1u64, 2] {
        let maze = default_maze();
        let mut session = Session::from_names(
            maze.clone(),
            seed,
            &[agents::DEFAULT_AGENT],
            SessionOptions::default(),
        )
        .expect("session");
        session.run_to_end();
        let want = session.run_stats().remove(0);

        let config = ServeConfig {
            lockstep: true,
            autostart: Some(1),
            ..ServeConfig::default()
        };
        let server = Running::start(&maze, seed, config);
        let mut agent = agents::by_name(agents::DEFAULT_AGENT).expect("agent");
        let client = ConnectConfig {
            server: server.addr,
            ..ConnectConfig::default()
        };
        let t0 = Instant::now();
        let report = connect(agent.as_mut(), &client).expect("connect");
        let wall = t0.elapsed();
        let served = server.join(Duration::from_secs(10));
        assert_eq!(served.stats.len(), 1);
        let got = &served.stats[0].run;
        assert_eq!(
            outcome(got),
            outcome(&want),
            "seed {seed}: network run differs from in-process"
        );
        assert_eq!(got.seed, seed);
        assert_eq!(served.stats[0].robot_name, "pathfinder");
        assert_eq!(report.stale_dropped, 0, "lock-step: nothing goes stale");
        assert_eq!(report.cycles_skipped, 0);
        assert_eq!(
            served.lockstep_timeouts, 0,
            "the client answered every cycle"
        );
        assert!(
            got.success,
            "seed {seed}: the agent completes the default maze"
        );
        if want.finish_cycle.is_some() {
            assert!(report.finished, "the client saw its EndLed");
        }
        eprintln!(
            "seed {seed}: {} cycles in {:.2} s over UDP ({:.0} cycles/s), success {}",
            got.cycles_simulated,
            wall.as_secs_f64(),
            f64::from(got.cycles_simulated) / wall.as_secs_f64(),
            got.success
        );
    }
}

#[test]
fn lockstep_waits_for_a_slow_robot_however_long() {
    let mut maze = default_maze();
    maze.params.sim_time = 12;
    let config = ServeConfig {
        lockstep: true,
        autostart: Some(1),
        ..ServeConfig::default()
    };
    let server = Running::start(&maze, 2, config);
    let (a, pa) = robot(server.addr, "slow", 1);
    let mut gap = Duration::ZERO;
    let mut times = Vec::new();
    let mut at = Instant::now();
    while let Some((m, _)) = a.recv_starting("<Measures", Duration::from_secs(4)) {
        let t = time_of(&m);
        if times.last() == Some(&t) {
            continue; // Time 0 re-sent while stopped
        }
        if t == 6 {
            gap = at.elapsed();
        }
        times.push(t);
        if t == 12 {
            break;
        }
        if t == 5 {
            // Thinks for 1.5 s, past the 1 s deadline lock-step used to have.
            std::thread::sleep(Duration::from_millis(1500));
        }
        at = Instant::now();
        a.send(pa, STILL);
    }
    assert_eq!(times, (0..=12).collect::<Vec<_>>(), "every cycle once");
    assert!(
        gap < Duration::from_millis(900),
        "Time 6 came right after the answer: {gap:?}"
    );
    let report = server.join(Duration::from_secs(5));
    assert_eq!(report.lockstep_timeouts, 0, "no deadline by default");
}

#[test]
fn with_a_deadline_a_robot_answering_every_third_measures_cannot_stall_the_other() {
    let mut maze = default_maze();
    maze.params.sim_time = 150;
    let config = ServeConfig {
        lockstep: true,
        autostart: Some(2),
        lockstep_timeout: Some(Duration::from_millis(200)),
        ..ServeConfig::default()
    };
    let server = Running::start(&maze, 4, config);
    let (a, pa) = robot(server.addr, "prompt", 1);
    let (b, pb) = robot(server.addr, "lazy", 2);
    let hb = std::thread::spawn(move || {
        let mut n = 0;
        while let Some((m, _)) = b.recv_starting("<Measures", Duration::from_secs(2)) {
            if m.contains("Start=\"On\"") {
                n += 1;
                if n % 3 == 0 {
                    b.send(pb, STILL);
                }
            }
            if time_of(&m) >= 150 {
                break;
            }
        }
    });
    let t0 = Instant::now();
    let mut last = 0;
    while let Some((m, _)) = a.recv_starting("<Measures", Duration::from_secs(3)) {
        last = time_of(&m);
        if last >= 150 {
            break;
        }
        a.send(pa, STILL);
    }
    let wall = t0.elapsed();
    hb.join().expect("robot b");
    assert_eq!(last, 150, "robot a ran to SimTime");
    // Before: 2 of every 3 cycles waited the full 200 ms (20 s). Now the lazy robot's credit
    // (200 ms, +10 ms a cycle) bounds the total wait for it to about 0.2 + 150 × 0.01 s.
    assert!(wall < Duration::from_secs(6), "took {wall:?}");
    let report = server.join(Duration::from_secs(5));
    assert!(
        report.lockstep_timeouts >= 50,
        "{}",
        report.lockstep_timeouts
    );
    assert_ne!(report.stats[0].run.final_state, "Removed");
    assert_ne!(
        report.stats[1].run.final_state, "Removed",
        "slow, not silent"
    );
}

#[test]
fn a_vanished_robot_is_removed_after_the_robot_timeout() {
    let mut maze = default_maze();
    maze.params.sim_time = 150;
    let config = ServeConfig {
        lockstep: true,
        autostart: Some(2),
        robot_timeout: Some(Duration::from_millis(300)),
        ..ServeConfig::default()
    };
    let server = Running::start(&maze, 4, config);
    let (a, pa) = robot(server.addr, "stays", 1);
    let (b, pb) = robot(server.addr, "vanishes", 2);
    // Robot b answers 10 cycles in a thread, then goes silent (its socket stays open: a
    // closed one is noticed at once, see `abuse.rs`).
    let hb = std::thread::spawn(move || {
        while let Some((m, _)) = b.recv_starting("<Measures", Duration::from_secs(2)) {
            if m.contains("Start=\"On\"") {
                b.send(pb, STILL);
                if time_of(&m) >= 10 {
                    break;
                }
            }
        }
        b
    });
    let t0 = Instant::now();
    let mut last = 0;
    while let Some((m, _)) = a.recv_starting("<Measures", Duration::from_secs(3)) {
        if m.contains("Start=\"On\"") || time_of(&m) > 0 {
            last = time_of(&m);
            if last >= 150 {
                break;
            }
            a.send(pa, "<Actions LeftMotor=\"-0.05\" RightMotor=\"0.05\"/>");
        }
    }
    hb.join().expect("robot b");
    assert_eq!(last, 150, "robot a ran to SimTime");
    assert!(
        t0.elapsed() < Duration::from_secs(10),
        "took {:?}",
        t0.elapsed()
    );
    let report = server.join(Duration::from_secs(5));
    assert_eq!(report.timed_out_robots, 1);
    assert_eq!(report.stats[1].robot_name, "vanishes");
    assert_eq!(report.stats[1].run.final_state, "Removed");
    assert!(report.stats[1].run.cycles_simulated <= 12);
}

#[test]
fn lockstep_without_robots_stands_still_until_a_newcomer_registers() {
    let mut maze = default_maze();
    maze.params.sim_time = 1000;
    let config = ServeConfig {
        lockstep: true,
        autostart: Some(1),
        robot_timeout: Some(Duration::from_millis(300)),
        ..ServeConfig::default()
    };
    let server = Running::start(&maze, 4, config);
    let (a, pa) = robot(server.addr, "leaves", 1);
    let mut left_at = 0;
    while let Some((m, _)) = a.recv_starting("<Measures", Duration::from_secs(2)) {
        left_at = time_of(&m);
        if left_at >= 5 {
            break; // goes silent: removed after 300 ms
        }
        a.send(pa, STILL);
    }
    std::thread::sleep(Duration::from_millis(800));
    let (b, pb) = robot(server.addr, "arrives", 2);
    let mut times = Vec::new();
    while let Some((m, _)) = b.recv_starting("<Measures", Duration::from_secs(2)) {
        let t = time_of(&m);
        if times.last() != Some(&t) {
            times.push(t);
        }
        if t >= left_at + 10 {
            break;
        }
        b.send(pb, STILL);
    }
    let report = server.stop();
    assert_eq!(report.timed_out_robots, 1);
    assert!(
        times.first().is_some_and(|&t| t <= left_at + 1),
        "time stood still without robots: left at {left_at}, newcomer saw {times:?}"
    );
    let want: Vec<u32> = (times[0]..=left_at + 10).collect();
    assert_eq!(times, want, "then every cycle once");
}
