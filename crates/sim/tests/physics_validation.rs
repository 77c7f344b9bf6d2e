//! The validation values of spec §14 and other physics checks on hand-built labs: the motor
//! step response, the IR readings in a 2-unit corridor (≈2.1 on the ±60° sensors, 2.5 facing
//! a wall 0.9 away), the ground boundary at Radius − 0.5, latency, requests, switches.

mod common;

use common::{corridor, grid_of, open_lab};
use rato_sim::Simulator;
use rato_types::{Actions, Grid, Lab, Point, RobotSpec, SimParams, Target};

fn sim(lab: Lab, g: Grid, params: SimParams) -> (Simulator, u32) {
    let mut s = Simulator::from_parts(lab, g, params, 3);
    let id = s.register(&RobotSpec::default()).expect("register");
    (s, id)
}

#[test]
fn step_response_covers_the_filtered_distance() {
    let (mut s, id) = sim(
        open_lab(),
        grid_of(&[(2.0, 7.0, 0.0)]),
        SimParams::noiseless(),
    );
    s.start();
    let mut expected = 2.0;
    for k in 1..=40 {
        s.queue_actions(id, Actions::drive(0.15, 0.15));
        s.step();
        expected += 0.15 * (1.0 - 0.5f64.powi(k));
        let p = s.robot(id).pose;
        assert!(
            (p.x - expected).abs() < 1e-12,
            "k={k}: {} vs {expected}",
            p.x
        );
        assert_eq!((p.y, p.heading), (7.0, 0.0));
    }
    // Commands persist: with no new Actions the robot keeps going at full speed.
    let x = s.robot(id).pose.x;
    s.step();
    assert!((s.robot(id).pose.x - x - 0.15).abs() < 1e-9);
}

#[test]
fn corridor_ir_readings() {
    let (s, id) = sim(
        corridor(),
        grid_of(&[(10.0, 2.0, 0.0)]),
        SimParams::noiseless(),
    );
    let m = s.measures(id);
    assert_eq!(m.ir[0], Some(2.5), "front sensor 0.4 from the end wall");
    assert_eq!(
        m.ir[1],
        Some(2.1),
        "left sensor, its +30° ray meets the wall after 0.467"
    );
    assert_eq!(m.ir[2], Some(2.1), "right sensor");
    let d = s.robot(id).ir_distances;
    assert!((d[1] - (0.9 - 0.5 * 60f64.to_radians().sin())).abs() < 1e-12);
    // Back sensor: its ±30° rays meet the side walls 0.9 / sin 30° = 1.8 away.
    assert_eq!(m.ir[3], Some(0.6));
}

#[test]
fn ground_boundary_at_radius_minus_half() {
    let mut lab = open_lab();
    lab.targets.push(Target {
        center: Point::new(10.0, 7.0),
        radius: 1.0,
    });
    for (x, expect) in [
        (10.5, 0),
        (10.5 + 1e-9, -1),
        (9.5, 0),
        (10.0, 0),
        (11.0, -1),
    ] {
        let (s, id) = sim(
            lab.clone(),
            grid_of(&[(x, 7.0, 0.0)]),
            SimParams::noiseless(),
        );
        assert_eq!(s.measures(id).ground, Some(expect), "x = {x}");
    }
}

#[test]
fn collision_is_strict_and_freezes_position_not_heading() {
    // Robot 0.6 from the right border, pushing into it while turning.
    let (mut s, id) = sim(
        open_lab(),
        grid_of(&[(27.3, 7.0, 0.0)]),
        SimParams::noiseless(),
    );
    s.start();
    let mut collided_at = None;
    for t in 1..=10 {
        s.queue_actions(id, Actions::drive(0.15, 0.14));
        s.step();
        let r = s.robot(id);
        assert!(
            28.0 - r.pose.x >= 0.5,
            "t={t}: centre {} too close",
            r.pose.x
        );
        if r.collided && collided_at.is_none() {
            collided_at = Some(t);
        }
    }
    let r = s.robot(id);
    assert!(collided_at.is_some());
    assert!(
        r.pose.heading < 0.0,
        "heading keeps turning while pinned: {}",
        r.pose.heading
    );
    assert_eq!(r.collisions, 1, "one onset");
    assert_eq!(s.measures(id).collision, Some(true));
}

#[test]
fn compass_latency_reports_defaults_first() {
    let params = SimParams {
        compass_latency: 2,
        ..SimParams::noiseless()
    };
    let (mut s, id) = sim(open_lab(), grid_of(&[(5.0, 7.0, 90.0)]), params);
    // Registration made the first update: still the default.
    assert_eq!(s.measures(id).compass, Some(0.0));
    s.step();
    assert_eq!(s.measures(id).compass, Some(0.0));
    s.step();
    assert_eq!(s.measures(id).compass, Some(90.0));
}

#[test]
fn requests_limit_and_requestable_sensors() {
    let params = SimParams {
        obstacle_requestable: true,
        n_requests_per_cycle: 2,
        ..SimParams::noiseless()
    };
    let (mut s, id) = sim(corridor(), grid_of(&[(10.0, 2.0, 0.0)]), params);
    assert_eq!(
        s.measures(id).ir,
        [None; 4],
        "requestable and not requested"
    );
    let a = Actions {
        sensor_requests: vec!["IRSensor0".into(), "IRSensor0".into(), "IRSensor1".into()],
        ..Actions::default()
    };
    s.queue_actions(id, a);
    s.step();
    let m = s.measures(id);
    assert_eq!(m.ir[0], Some(2.5));
    assert_eq!(m.ir[1], None, "the duplicate used up the limit of 2");
    assert!(
        m.compass.is_some() && m.collision.is_some(),
        "not requestable: always sent"
    );
    s.step();
    assert_eq!(s.measures(id).ir[0], None, "requests last one cycle");
}

#[test]
fn switches_gps_beacon_compass() {
    let mut lab = corridor();
    lab.beacons.push(rato_types::Beacon {
        position: Point::new(5.0, 2.0),
        height: 2.0,
    });
    let params = SimParams {
        gps: true,
        beacon_sensor: true,
        compass_sensor: false,
        ..SimParams::noiseless()
    };
    let (s, id) = sim(lab, grid_of(&[(10.0, 2.0, 0.0)]), params);
    let m = s.measures(id);
    assert_eq!(m.compass, None);
    let off = s.robot(id).gps_offset;
    let gps = m.gps.expect("gps on");
    assert!((gps.x - off.x - 10.0).abs() < 0.07 && (gps.y - off.y - 2.0).abs() < 0.07);
    assert_eq!(m.beacons.len(), 1);
    assert_eq!(m.beacons[0].value, Some(180.0), "beacon straight behind");
}

#[test]
fn absurd_inputs_never_panic_or_hang() {
    let spec = RobotSpec {
        name: "x".into(),
        ir_angles_deg: [1e300, f64::NAN, -1e20, f64::INFINITY],
    };
    for heading in [1e300, f64::NAN, -7.2e9] {
        let mut s = Simulator::from_parts(
            corridor(),
            grid_of(&[(10.0, 2.0, heading)]),
            SimParams::default(),
            9,
        );
        let id = s.register(&spec).expect("register");
        s.start();
        for cmd in [f64::NAN, f64::INFINITY, -1e308, 0.1] {
            s.queue_actions(id, Actions::drive(cmd, -cmd));
            s.step();
        }
        let r = s.robot(id);
        assert!(r.motor_inputs.iter().all(|m| m.abs() <= 0.15));
        let _ = s.stats(id);
    }
    // A start outside the lab and an empty lab.
    let empty = Lab {
        width: 0.0,
        height: 0.0,
        ..Lab::default()
    };
    let mut s = Simulator::from_parts(empty, grid_of(&[(5.0, 5.0, 0.0)]), SimParams::default(), 1);
    let id = s.register(&RobotSpec::default()).expect("register");
    s.start();
    s.step();
    assert!(s.robot(id).collided);
    assert_eq!(s.stats(id).return_distance_lower_bound, None);
}
