//! Integration test: `serve --lockstep` on a free loopback port, driven by an independent client written
//! here (raw UDP and string checks, not `rato_net::codec`): registration, viewer, start, a few
//! hundred cycles of Actions and Measures, Say range, several Actions per cycle, refusals.

mod common;

use std::time::Duration;

use common::{attr, check_measures, time_of, Raw, Running};
use rato_net::server::ServeConfig;
use rato_sim::format::default_maze;
use rato_types::{GridPosition, Point};

const SIM_TIME: u32 = 250;
const T: Duration = Duration::from_secs(2);

fn maze() -> rato_sim::format::Maze {
    let mut maze = default_maze();
    maze.params.cycle_time_ms = 20;
    maze.params.sim_time = SIM_TIME;
    // Robots 1 and 3 are 2.8 apart (they hear each other); robot 2 is 20 units away.
    maze.grid.positions = vec![
        GridPosition {
            position: Point::new(5.0, 7.0),
            heading_deg: 0.0,
        },
        GridPosition {
            position: Point::new(25.0, 11.0),
            heading_deg: 0.0,
        },
        GridPosition {
            position: Point::new(7.0, 9.0),
            heading_deg: 0.0,
        },
    ];
    maze
}

const PARAM_ORDER: &[&str] = &[
    "SimTime",
    "CycleTime",
    "CompassNoise",
    "BeaconNoise",
    "ObstacleNoise",
    "MotorsNoise",
    "KeyTime",
    "GPS",
    "GPSLinNoise",
    "GPSDirNoise",
    "BeaconSensor",
    "CompassSensor",
    "ScoreSensor",
    "ShowActions",
    "NBeacons",
    "NRequestsPerCycle",
    "ObstacleRequestable",
    "BeaconRequestable",
    "GroundRequestable",
    "CompassRequestable",
    "CollisionRequestable",
    "ObstacleLatency",
    "BeaconLatency",
    "GroundLatency",
    "CompassLatency",
    "CollisionLatency",
    "BeaconAperture",
    "ReturnTimePenalty",
    "ArrivalTimePenalty",
    "CollisionWallPenalty",
    "CollisionRobotPenalty",
    "TargetReward",
    "HomeReward",
];

fn check_reply_ok(text: &str) {
    assert!(
        text.starts_with("<Reply Status=\"Ok\">\n\t<Parameters SimTime=\"250\" CycleTime=\"20\"")
    );
    assert!(text.ends_with("/>\n</Reply>\n"), "{text:?}");
    let mut last = 0;
    for name in PARAM_ORDER {
        let at = text
            .find(&format!(" {name}=\""))
            .or_else(|| text.find(&format!("\t{name}=\"")));
        let at = at.unwrap_or_else(|| panic!("Parameters lacks {name}"));
        assert!(at > last, "{name} out of order");
        last = at;
    }
    assert_eq!(attr(text, "NBeacons"), Some("1"));
    assert_eq!(attr(text, "BeaconAperture"), Some("3.141593"));
    assert_eq!(attr(text, "MotorsNoise"), Some("1.5"));
}

fn register(raw: &Raw, server: std::net::SocketAddr, text: &str) -> (String, std::net::SocketAddr) {
    raw.send(server, text);
    raw.recv_starting("<Reply", T).expect("a Reply")
}

#[test]
fn serve_speaks_the_ciberrato_protocol() {
    let config = ServeConfig {
        lockstep: true,
        ..ServeConfig::default()
    };
    let server = Running::start(&maze(), 7, config);
    let reception = server.addr;

    // A viewer: Reply with Parameters, then the lab as polygons and the grid.
    let viewer = Raw::new();
    let (reply, vport) = register(&viewer, reception, "<View/>");
    check_reply_ok(&reply);
    assert_ne!(vport, reception, "the viewer gets a dedicated port");
    viewer.send(vport, "<LabReq/>");
    let (lab, _) = viewer.recv_starting("<Lab ", T).expect("lab");
    assert!(lab.starts_with("<Lab Name=\"Default LAB\" Height=\"14\" Width=\"28\">\n"));
    assert!(lab.contains("\t<Beacon X=\"25\" Y=\"7\" Height=\"4\"/>\n"));
    assert!(
        lab.contains("\t<Wall Height=\"4\">\n\t\t<Corner X="),
        "walls as polygons"
    );
    assert!(!lab.contains("<Row"), "rows are expanded");
    assert!(lab.ends_with("</Lab>\n"));
    viewer.send(vport, "<GridReq/>\0");
    let (grid, _) = viewer.recv_starting("<Grid>", T).expect("grid");
    assert_eq!(
        grid,
        "<Grid>\n\t<Position X=\"5\" Y=\"7\" Dir=\"0\"/>\n\t<Position X=\"25\" Y=\"11\" \
         Dir=\"0\"/>\n\t<Position X=\"7\" Y=\"9\" Dir=\"0\"/>\n</Grid>\n"
    );

    // Three robots: 1 with IR angles and a trailing NUL, 2 as "first free", 3 by id.
    let r1 = Raw::new();
    let (reply, p1) = register(
        &r1,
        reception,
        "<Robot Id=\"1\" Name=\"one\">\n\t<IRSensor Id=\"0\" Angle=\"0\"/>\n\t<IRSensor Id=\"1\" \
         Angle=\"90\"/>\n\t<IRSensor Id=\"2\" Angle=\"-90\"/>\n\t<IRSensor Id=\"3\" Angle=\"180\"/>\n\
         </Robot>\0",
    );
    check_reply_ok(&reply);
    let r2 = Raw::new();
    let (_, p2) = register(&r2, reception, "<Robot Name=\"two\" Id=\"0\"/>");
    let r3 = Raw::new();
    let (_, p3) = register(&r3, reception, "<Robot Name=\"three\" Id=\"3\"/>");
    assert!(
        p1 != p2 && p2 != p3 && p1 != reception,
        "one port per client"
    );

    // Beyond the grid, a taken position, a full grid: refused.
    let extra = Raw::new();
    for text in [
        "<Robot Name=\"x\" Id=\"4\"/>",
        "<Robot Name=\"x\" Id=\"2\"/>",
        "<Robot Name=\"x\" Id=\"0\"/>",
    ] {
        let (reply, _) = register(&extra, reception, text);
        assert_eq!(reply, "<Reply Status=\"Refused\"></Reply>\n");
    }

    // Before Start: Time 0, Stop on; each robot answers its first Measures (lock-step).
    let robots = [(&r1, p1), (&r2, p2), (&r3, p3)];
    for (raw, port) in robots {
        let (m, from) = raw.recv_starting("<Measures", T).expect("first Measures");
        assert_eq!(from, port, "Measures come from the robot's own port");
        check_measures(&m);
        assert_eq!(time_of(&m), 0);
        assert!(m.contains("<Buttons Start=\"Off\" Stop=\"On\"/>"), "{m}");
        raw.send(port, "<Actions LeftMotor=\"0\" RightMotor=\"0\"/>");
    }
    // The viewer is drained in a thread (socket buffers are finite).
    let viewer_rx = Raw {
        sock: viewer.sock.try_clone().expect("clone"),
    };
    let hv = std::thread::spawn(move || {
        let mut got = Vec::new();
        while let Some((m, _)) = viewer_rx.recv_starting("<Robot ", T) {
            got.push(m);
        }
        got
    });
    viewer.send(vport, "<Start/>");

    // Lock-step: the cycle waits for all three robots, so robot 1's two Actions datagrams of
    // cycle 20 (sent before robots 2 and 3 answer) are certainly applied in the same step.
    let mut heard: [Vec<(u32, String, String)>; 3] = Default::default();
    for t in 1..=SIM_TIME {
        for (k, (raw, _)) in robots.iter().enumerate() {
            let m = loop {
                let (m, _) = raw
                    .recv_starting("<Measures", T)
                    .expect("a Measures every cycle");
                if time_of(&m) > 0 {
                    break m;
                }
            };
            assert_eq!(
                time_of(&m),
                t,
                "robot {}: no Measures missed or repeated",
                k + 1
            );
            let (_, msgs) = check_measures(&m);
            heard[k].extend(msgs.into_iter().map(|(f, b)| (t, f, b)));
            if t == SIM_TIME {
                assert!(
                    m.contains("<Buttons Start=\"Off\" Stop=\"Off\"/>"),
                    "FINISHED: {m}"
                );
            } else {
                assert!(m.contains("<Buttons Start=\"On\" Stop=\"Off\"/>"), "{m}");
            }
            if k == 0 && t > 20 {
                assert!(
                    m.contains("VisitingLed=\"Off\""),
                    "the later VisitingLed wins"
                );
            }
        }
        if t == 20 {
            // Several Actions in one cycle, in arrival order: the later Say and LED win.
            r1.send(
                p1,
                "<Actions VisitingLed=\"On\"><Say><![CDATA[first]]></Say></Actions>",
            );
            r1.send(
                p1,
                "<Actions VisitingLed=\"Off\"><Say><![CDATA[second]]></Say></Actions>\0",
            );
            // Each socket has its own reader thread: give robot 1's reader time to queue both
            // datagrams before robots 2 and 3 complete the cycle (arrival order at the server).
            std::thread::sleep(Duration::from_millis(50));
        } else {
            r1.send(p1, "<Actions LeftMotor=\"0.02\" RightMotor=\"0.03\"/>");
        }
        r2.send(p2, "<Actions LeftMotor=\"0\" RightMotor=\"0\"/>\0");
        r3.send(p3, "<Actions LeftMotor=\"-0.01\" RightMotor=\"0.01\"/>");
    }
    let said = vec![(21, "1".to_string(), "second".to_string())];
    assert_eq!(
        heard[0], said,
        "the speaker hears its own (last) message, in the next Measures only"
    );
    assert_eq!(heard[2], said, "robot 3, 2.8 away, hears it");
    assert!(heard[1].is_empty(), "robot 2, 20 away, does not");

    // The viewer got one Robot status per robot and cycle.
    let statuses = hv.join().expect("viewer");
    for s in &statuses {
        assert!(
            s.contains(" State=\"") && s.contains("\t<Position X=\""),
            "{s}"
        );
        assert!(s.ends_with("\"/>\n</Robot>\n"));
    }
    assert!(
        statuses.len() >= 3 * SIM_TIME as usize,
        "{} status messages",
        statuses.len()
    );
    let report = server.join(Duration::from_secs(5));
    assert_eq!(report.cycles, SIM_TIME);
    assert_eq!(report.stats.len(), 3);
}
