//! The viewer side (spec §8.5): Stop pauses and Start resumes the run, a robot removed by the
//! viewer stops receiving Measures and shows State="Removed"; with GPS, beacon and score sensors
//! on, their elements appear in the order of §8.4; the run ends when every robot is done.

mod common;

use std::time::Duration;

use common::{attr, time_of, Raw, Running};
use rato_net::server::ServeConfig;
use rato_sim::format::default_maze;

const T: Duration = Duration::from_secs(2);

#[test]
fn stop_start_remove_and_optional_sensors() {
    let mut maze = default_maze();
    maze.params.cycle_time_ms = 10;
    maze.params.sim_time = 2000;
    maze.params.gps = true;
    maze.params.beacon_sensor = true;
    maze.params.score_sensor = true;
    let server = Running::start(&maze, 9, ServeConfig::default());
    let viewer = Raw::new();
    viewer.send(server.addr, "<View/>");
    let (_, vport) = viewer.recv_starting("<Reply", T).expect("viewer");
    let r1 = Raw::new();
    r1.send(server.addr, "<Robot Name=\"a\" Id=\"1\"/>");
    let (_, p1) = r1.recv_starting("<Reply", T).expect("r1");
    let r2 = Raw::new();
    r2.send(server.addr, "<Robot Name=\"b\" Id=\"2\"/>");
    let (_, p2) = r2.recv_starting("<Reply", T).expect("r2");
    let viewer_rx = Raw {
        sock: viewer.sock.try_clone().expect("clone"),
    };
    let hv = std::thread::spawn(move || {
        let mut all = Vec::new();
        while let Some((s, _)) = viewer_rx.recv_starting("<Robot ", T) {
            all.push(s);
        }
        all
    });
    let h2 = std::thread::spawn(move || {
        let mut times = Vec::new();
        while let Some((m, _)) = r2.recv_starting("<Measures", T) {
            times.push(time_of(&m));
            r2.send(p2, "<Actions LeftMotor=\"0\" RightMotor=\"0\"/>");
        }
        times
    });

    viewer.send(vport, "<Start/>");
    let mut phase = 0; // 0 running, 1 stopped, 2 resumed, 3 robot 2 removed, 4 finishing
    let (mut paused_at, mut paused_count, mut removed_at) = (0, 0, 0);
    let mut last = 0;
    while let Some((m, _)) = r1.recv_starting("<Measures", T) {
        let t = time_of(&m);
        let lines: Vec<&str> = m.lines().collect();
        // IR ×4, then BeaconSensor, GPS, Score (spec §8.4 order), then </Sensors>.
        assert!(
            lines[6].starts_with("\t\t<BeaconSensor Id=\"0\" Value=\""),
            "{m}"
        );
        assert!(
            lines[7].starts_with("\t\t<GPS X=\"") && lines[7].ends_with("\" />"),
            "{m}"
        );
        assert!(
            lines[8].starts_with("\t\t<Score Score=\"") && lines[8].contains(" VisitedMask=\"0\""),
            "{m}"
        );
        assert_eq!(lines[9], "\t</Sensors>");
        match phase {
            0 if t >= 20 => {
                viewer.send(vport, "<Stop/>");
                phase = 1;
                paused_at = 0;
            }
            1 if m.contains("<Buttons Start=\"Off\" Stop=\"On\"/>") => {
                if paused_at == 0 {
                    paused_at = t;
                }
                assert_eq!(t, paused_at, "time stands still while stopped");
                paused_count += 1;
                if paused_count == 10 {
                    viewer.send(vport, "<Start/>");
                    phase = 2;
                }
            }
            2 if t > paused_at + 5 => {
                viewer.send(vport, "<Robot Id=\"2\" Removed=\"Yes\"/>");
                removed_at = t;
                phase = 3;
            }
            3 if t > removed_at + 5 => {
                r1.send(
                    p1,
                    "<Actions LeftMotor=\"0\" RightMotor=\"0\" EndLed=\"On\"/>",
                );
                phase = 4;
            }
            _ => {}
        }
        assert!(t == last || t == last + 1, "{last} -> {t}");
        last = t;
        if phase == 4 && m.contains("EndLed=\"On\"") {
            break;
        }
    }
    assert_eq!(phase, 4, "went through every phase");
    assert!(paused_count >= 10);
    let report = server.join(Duration::from_secs(5));
    assert!(
        report.cycles < 2000,
        "ended when every robot was done ({} cycles)",
        report.cycles
    );
    let t2 = h2.join().expect("robot 2");
    let statuses = hv.join().expect("viewer");
    let removed_in = statuses
        .iter()
        .find(|s| attr(s, "Id") == Some("2") && s.contains("State=\"Removed\""))
        .and_then(|s| attr(s, "Time").and_then(|t| t.parse::<u32>().ok()))
        .expect("the viewer saw robot 2 Removed");
    assert!(
        removed_in > removed_at,
        "removal applied after the command was sent"
    );
    assert_eq!(
        t2.iter().max(),
        Some(&(removed_in - 1)),
        "no Measures from the removal cycle on"
    );
    let finished = statuses
        .iter()
        .any(|s| attr(s, "Id") == Some("1") && s.contains("State=\"Finished\""));
    assert!(finished, "viewer saw robot 1 Finished");
    assert_eq!(report.stats.len(), 2);
    assert_eq!(report.stats[1].run.final_state, "Removed");
    assert_eq!(report.stats[0].run.final_state, "Finished");
}
