//! Lock-step serving: RatoLab's agent through `connect` against `serve --lockstep` has the
//! same outcome and statistics as the in-process session of the same seed; a robot that
//! vanishes does not stop the others.

mod common;

use std::time::{Duration, Instant};

use common::{time_of, Raw, Running};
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
        let got = &served.stats[0];
        assert_eq!(
            outcome(got),
            outcome(&want),
            "seed {seed}: network run differs from in-process"
        );
        assert_eq!(got.seed, seed);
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
fn a_vanished_robot_does_not_stop_the_others() {
    let mut maze = default_maze();
    maze.params.sim_time = 150;
    let config = ServeConfig {
        lockstep: true,
        autostart: Some(2),
        lockstep_timeout: Duration::from_millis(300),
        ..ServeConfig::default()
    };
    let server = Running::start(&maze, 4, config);
    let a = Raw::new();
    a.send(server.addr, "<Robot Name=\"stays\" Id=\"1\"/>");
    let (_, pa) = a
        .recv_starting("<Reply", Duration::from_secs(2))
        .expect("reply a");
    let b = Raw::new();
    b.send(server.addr, "<Robot Name=\"vanishes\" Id=\"2\"/>");
    let (_, pb) = b
        .recv_starting("<Reply", Duration::from_secs(2))
        .expect("reply b");
    // Robot b answers 10 cycles in a thread, then its socket is closed.
    let hb = std::thread::spawn(move || {
        while let Some((m, _)) = b.recv_starting("<Measures", Duration::from_secs(2)) {
            if m.contains("Start=\"On\"") {
                b.send(pb, "<Actions LeftMotor=\"0\" RightMotor=\"0\"/>");
                if time_of(&m) >= 10 {
                    break;
                }
            }
        }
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
    // Three 300 ms timeouts, then b is no longer waited for (not 140 of them).
    assert!(
        t0.elapsed() < Duration::from_secs(10),
        "took {:?}",
        t0.elapsed()
    );
    let report = server.join(Duration::from_secs(5));
    // 3 for robot b; a heavily loaded machine may add a few for a slow robot a.
    assert!(
        (3..=8).contains(&report.lockstep_timeouts),
        "{}",
        report.lockstep_timeouts
    );
}
