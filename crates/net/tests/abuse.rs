//! Abuse of the dedicated ports and of registration (issue 12, items 10 and 11): Actions from
//! another socket never reach a robot; silent viewers and silent robots are dropped after their
//! timeout and free their slot or grid position, clients that quit (closed port) at once; a
//! removed robot's position is free again; only the viewer with control may Start, Stop or
//! remove robots.

mod common;

use std::time::{Duration, Instant};

use common::{attr, robot, time_of, viewer, Raw, Running, STILL};
use rato_net::server::{ServeConfig, ViewerControl};
use rato_sim::format::default_maze;

const T: Duration = Duration::from_secs(2);

fn fast_maze(sim_time: u32) -> rato_sim::format::Maze {
    let mut maze = default_maze();
    maze.params.cycle_time_ms = 10;
    maze.params.sim_time = sim_time;
    maze
}

#[test]
fn actions_from_another_socket_never_reach_the_robot() {
    let config = ServeConfig {
        autostart: Some(1),
        ..ServeConfig::default()
    };
    let server = Running::start(&fast_maze(80), 1, config);
    let (r, port) = robot(server.addr, "owner", 1);
    let intruder = Raw::new();
    let mut leds_seen = false;
    let mut last = 0;
    while let Some((m, from)) = r.recv_starting("<Measures", T) {
        assert_eq!(from, port);
        last = time_of(&m);
        // The intruder spins the robot and ends its run, on every cycle.
        intruder.send(
            port,
            "<Actions LeftMotor=\"0.15\" RightMotor=\"-0.15\" EndLed=\"On\" VisitingLed=\"On\"/>",
        );
        leds_seen |= m.contains("EndLed=\"On\"") || m.contains("VisitingLed=\"On\"");
        r.send(port, STILL);
        if last >= 80 {
            break;
        }
    }
    assert_eq!(last, 80, "the run went on to SimTime");
    assert!(!leds_seen, "no LED of the intruder's was applied");
    assert!(
        intruder.recv(Duration::from_millis(100)).is_none(),
        "nothing is sent to the intruder"
    );
    let report = server.join(Duration::from_secs(5));
    let s = &report.stats[0].run;
    assert_ne!(s.final_state, "Finished", "not finished by the intruder");
    assert!(s.finish_cycle.is_none());
}

#[test]
fn silent_viewers_are_dropped_and_free_their_slots() {
    let config = ServeConfig {
        viewer_timeout: Some(Duration::from_millis(300)),
        max_viewers: 8,
        ..ServeConfig::default()
    };
    let server = Running::start(&fast_maze(100_000), 1, config);
    let silent: Vec<(Raw, _)> = (0..8).map(|_| viewer(server.addr)).collect();
    let late = Raw::new();
    late.send(server.addr, "<View/>");
    assert!(
        late.recv_starting("<Reply", Duration::from_millis(150))
            .is_none(),
        "every slot is taken"
    );
    std::thread::sleep(Duration::from_millis(400));
    late.send(server.addr, "<View/>");
    let (_, lport) = late
        .recv_starting("<Reply", T)
        .expect("a slot is free again");
    late.send(lport, "<LabReq/>");
    assert!(
        late.recv_starting("<Lab ", T).is_some(),
        "the newcomer is served"
    );
    // The dropped viewers get nothing any more.
    let (v0, _) = &silent[0];
    while v0.recv(Duration::from_millis(50)).is_some() {}
    assert!(v0.recv(Duration::from_millis(200)).is_none());
    let report = server.stop();
    assert_eq!(report.timed_out_viewers, 8);
}

#[test]
fn silent_robots_are_removed_once_running_and_free_their_positions() {
    let config = ServeConfig {
        autostart: Some(5),
        robot_timeout: Some(Duration::from_millis(300)),
        ..ServeConfig::default()
    };
    let server = Running::start(&fast_maze(100_000), 1, config);
    // Five registrations that never answer hold every grid position ...
    let silent: Vec<_> = (1..=5).map(|id| robot(server.addr, "squat", id)).collect();
    let late = Raw::new();
    late.send(server.addr, "<Robot Name=\"late\" Id=\"3\"/>");
    let (refusal, _) = late.recv_starting("<Reply", T).expect("answer");
    assert!(refusal.contains("Refused"), "{refusal}");
    // ... until the run has started and they stayed silent for the timeout.
    let t0 = Instant::now();
    let (reply, port) = loop {
        std::thread::sleep(Duration::from_millis(100));
        late.send(server.addr, "<Robot Name=\"late\" Id=\"3\"/>");
        if let Some((r, p)) = late.recv_starting("<Reply", Duration::from_millis(200)) {
            if r.contains("Ok") {
                break (r, p);
            }
        }
        assert!(
            t0.elapsed() < Duration::from_secs(5),
            "position 3 never freed"
        );
    };
    assert!(reply.starts_with("<Reply Status=\"Ok\""));
    let (m, _) = late.recv_starting("<Measures", T).expect("measures");
    assert!(m.contains("Start=\"On\""), "joined the running simulation");
    late.send(port, STILL);
    drop(silent);
    let report = server.stop();
    assert_eq!(report.timed_out_robots, 5);
    assert_eq!(report.stats.len(), 6);
    let at3: Vec<_> = report
        .stats
        .iter()
        .filter(|s| s.robot_name == "squat" || s.robot_name == "late")
        .map(|s| (s.robot_name.as_str(), s.run.final_state.as_str()))
        .collect();
    assert_eq!(at3.iter().filter(|(_, st)| *st == "Removed").count(), 5);
}

#[test]
fn a_repeated_registration_is_answered_again_not_registered_twice() {
    let server = Running::start(&fast_maze(100_000), 1, ServeConfig::default());
    let r = Raw::new();
    r.send(server.addr, "<Robot Name=\"twice\" Id=\"0\"/>");
    r.send(server.addr, "<Robot Name=\"twice\" Id=\"0\"/>");
    let (_, p1) = r.recv_starting("<Reply", T).expect("first reply");
    let (_, p2) = r.recv_starting("<Reply", T).expect("second reply");
    assert_eq!(p1, p2, "the same robot port");
    let report = server.stop();
    assert_eq!(report.stats.len(), 1);
}

/// Whether the viewer sees robot `id` with State="Removed" within `limit`.
fn sees_removed(v: &Raw, id: u32, limit: Duration) -> bool {
    let t0 = Instant::now();
    while t0.elapsed() < limit {
        if let Some((s, _)) = v.recv_starting("<Robot ", Duration::from_millis(100)) {
            if attr(&s, "Id") == Some(&id.to_string()) && s.contains("State=\"Removed\"") {
                return true;
            }
        }
    }
    false
}

/// Whether the robot sees a Measures with Time > 0 within 2 s (answering each one).
fn runs(r: &Raw, port: std::net::SocketAddr) -> bool {
    let t0 = Instant::now();
    while t0.elapsed() < T {
        if let Some((m, _)) = r.recv_starting("<Measures", Duration::from_millis(100)) {
            r.send(port, STILL);
            if time_of(&m) > 0 {
                return true;
            }
        }
    }
    false
}

#[test]
fn only_the_first_viewer_controls_the_run_and_removal_frees_the_position() {
    let server = Running::start(&fast_maze(100_000), 1, ServeConfig::default());
    let (first, fport) = viewer(server.addr);
    let (second, sport) = viewer(server.addr);
    second.send(sport, "<LabReq/>");
    assert!(
        second.recv_starting("<Lab ", T).is_some(),
        "watching is allowed"
    );
    let (r, rport) = robot(server.addr, "a", 1);
    // The second viewer's Start is ignored.
    second.send(sport, "<Start/>");
    for _ in 0..10 {
        let (m, _) = r.recv_starting("<Measures", T).expect("measures");
        assert_eq!(time_of(&m), 0, "not started by the second viewer");
    }
    second.send(sport, "<Robot Id=\"1\" Removed=\"Yes\"/>");
    assert!(
        !sees_removed(&first, 1, Duration::from_millis(300)),
        "not removed by the second viewer"
    );
    // The first viewer starts the run and removes the robot; position 1 is free again.
    first.send(fport, "<Start/>");
    assert!(runs(&r, rport), "the first viewer started the run");
    first.send(fport, "<Robot Id=\"1\" Removed=\"Yes\"/>");
    assert!(sees_removed(&first, 1, T));
    let (_, newport) = robot(server.addr, "b", 1);
    assert_ne!(newport, rport);
    let report = server.stop();
    assert_eq!(report.refused_commands, 2);
    assert_eq!(report.stats.len(), 2);
    assert_eq!(report.stats[0].robot_name, "a");
    assert_eq!(report.stats[0].run.final_state, "Removed");
    assert_eq!(report.stats[1].robot_name, "b");
}

#[test]
fn with_autostart_no_viewer_controls_by_default_and_local_lets_loopback_viewers() {
    let config = ServeConfig {
        autostart: Some(1),
        ..ServeConfig::default()
    };
    assert_eq!(config.control(), ViewerControl::None);
    let server = Running::start(&fast_maze(60), 1, config);
    let (v, vport) = viewer(server.addr);
    let (r, rport) = robot(server.addr, "a", 1);
    let mut last = 0;
    while let Some((m, _)) = r.recv_starting("<Measures", T) {
        last = time_of(&m);
        if last == 10 {
            v.send(vport, "<Stop/>");
        }
        r.send(rport, STILL);
        if last >= 60 {
            break;
        }
    }
    assert_eq!(last, 60, "the viewer's Stop was ignored");
    let report = server.join(Duration::from_secs(5));
    assert_eq!(report.refused_commands, 1);

    let local = ServeConfig {
        viewer_control: Some(ViewerControl::Local),
        ..ServeConfig::default()
    };
    let server = Running::start(&fast_maze(100_000), 1, local);
    let (_first, _) = viewer(server.addr);
    let (second, sport) = viewer(server.addr);
    let (r, rport) = robot(server.addr, "a", 1);
    second.send(sport, "<Start/>");
    assert!(runs(&r, rport), "a loopback viewer may start the run");
    assert_eq!(server.stop().refused_commands, 0);
}

#[test]
fn clients_that_quit_are_dropped_at_once_and_a_new_viewer_gets_control() {
    let server = Running::start(&fast_maze(100_000), 1, ServeConfig::default());
    let (first, fport) = viewer(server.addr);
    first.send(fport, "<LabReq/>");
    let (quitter, _) = robot(server.addr, "quits", 1);
    let (stays, sport) = robot(server.addr, "stays", 2);
    drop(quitter);
    drop(first); // the official Viewer closed
    let (again, aport) = viewer(server.addr);
    // Position 1 is free again long before any timeout (30 s for robots) ...
    let t0 = Instant::now();
    let (r, rport) = loop {
        let raw = Raw::new();
        raw.send(server.addr, "<Robot Name=\"back\" Id=\"1\"/>");
        if let Some((reply, p)) = raw.recv_starting("<Reply", Duration::from_millis(200)) {
            if reply.contains("Ok") {
                break (raw, p);
            }
        }
        assert!(
            t0.elapsed() < Duration::from_secs(3),
            "position 1 never freed"
        );
    };
    // ... and the reopened viewer has control once the old one is dropped.
    let started = (0..20).any(|_| {
        again.send(aport, "<Start/>");
        stays.send(sport, STILL);
        runs(&r, rport)
    });
    assert!(started, "the reopened viewer started the run");
    let report = server.stop();
    assert_eq!(report.stats.len(), 3);
    assert_eq!(report.stats[0].run.final_state, "Removed");
    assert_eq!(report.timed_out_robots, 0, "not by the timeout");
}
