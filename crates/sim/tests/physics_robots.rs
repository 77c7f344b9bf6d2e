//! Several robots in one lab (robot–robot collisions, IR seeing other robots, messages,
//! registration, removal), a scripted competitive run through the score's states, and the
//! shortest disc path on the default lab.

mod common;

use common::{grid_of, open_lab};
use rato_sim::format::default_maze;
use rato_sim::world::wall_geometry::WallSet;
use rato_sim::{shortest_disc_path, RegisterError, RobotState, Simulator};
use rato_types::{Actions, Grid, GridPosition, Lab, Leds, Point, RobotSpec, SimParams, Target};

fn open_sim(starts: &[(f64, f64, f64)], params: SimParams) -> Simulator {
    Simulator::from_parts(open_lab(), grid_of(starts), params, 11)
}

#[test]
fn head_on_robots_both_collide_and_never_overlap() {
    let mut s = open_sim(
        &[(10.0, 7.0, 0.0), (13.0, 7.0, 180.0)],
        SimParams::noiseless(),
    );
    let a = s.register(&RobotSpec::default()).expect("a");
    let b = s.register(&RobotSpec::default()).expect("b");
    s.start();
    let mut hit = false;
    for _ in 0..40 {
        s.queue_actions(a, Actions::drive(0.1, 0.1));
        s.queue_actions(b, Actions::drive(0.1, 0.1));
        s.step();
        let (ra, rb) = (s.robot(a), s.robot(b));
        assert!(ra.pose.position().distance(rb.pose.position()) >= 1.0 - 1e-12);
        if ra.collided_robot {
            assert!(rb.collided_robot, "both move towards each other");
            hit = true;
        }
    }
    assert!(hit);
    assert_eq!(s.robot(a).collisions, 1);
    // No targets: P starts at 100; robot collisions cost CollisionRobotPenalty (2) in mode 0.
    assert_eq!(s.stats(a).score, 100 + 2);
}

#[test]
fn a_standing_robot_is_not_responsible() {
    let mut s = open_sim(
        &[(10.0, 7.0, 0.0), (11.5, 7.0, 0.0)],
        SimParams::noiseless(),
    );
    let a = s.register(&RobotSpec::default()).expect("a");
    let b = s.register(&RobotSpec::default()).expect("b");
    s.start();
    for _ in 0..20 {
        s.queue_actions(a, Actions::drive(0.1, 0.1));
        s.step();
    }
    assert!(s.robot(a).collided_robot);
    assert!(!s.robot(b).collided_robot, "v = 0 is never responsible");
}

#[test]
fn ir_sees_other_robots_and_messages_reach_within_8() {
    let mut s = open_sim(
        &[(10.0, 7.0, 0.0), (12.0, 7.0, 0.0), (20.0, 7.0, 0.0)],
        SimParams::noiseless(),
    );
    let ids: Vec<u32> = (0..3)
        .map(|_| s.register(&RobotSpec::default()).expect("reg"))
        .collect();
    s.step(); // a stopped cycle refreshes every robot's sensors
              // Sensor at x = 10.5, other disc's near edge at 11.5: d = 1.0.
    assert_eq!(s.measures(ids[0]).ir[0], Some(1.0));
    let say = Actions {
        say: Some("hello".into()),
        ..Actions::default()
    };
    s.queue_actions(ids[0], say);
    s.step();
    assert_eq!(s.said(), vec![(ids[0], "hello".to_string())]);
    let heard = |id: u32| {
        s.measures(id)
            .messages
            .iter()
            .map(|m| m.from)
            .collect::<Vec<_>>()
    };
    assert_eq!(heard(ids[0]), vec![ids[0]], "a robot hears itself");
    assert_eq!(heard(ids[1]), vec![ids[0]]);
    assert!(heard(ids[2]).is_empty(), "10 units away");
}

#[test]
fn registration_limits_and_removal() {
    let mut s = open_sim(&[(5.0, 7.0, 0.0), (9.0, 7.0, 0.0)], SimParams::noiseless());
    assert_eq!(s.register_at(&RobotSpec::default(), 2), Ok(2));
    assert_eq!(
        s.register_at(&RobotSpec::default(), 2),
        Err(RegisterError::PositionTaken(2))
    );
    assert!(matches!(
        s.register_at(&RobotSpec::default(), 3),
        Err(RegisterError::NoSuchPosition { .. })
    ));
    assert_eq!(s.register(&RobotSpec::default()), Ok(1));
    assert!(matches!(
        s.register(&RobotSpec::default()),
        Err(RegisterError::GridFull { .. })
    ));
    s.remove(2);
    s.start();
    s.queue_actions(2, Actions::drive(0.1, 0.1));
    s.step();
    assert_eq!(s.robot(2).state, RobotState::Removed);
    assert_eq!(s.robot(2).pose.x, 9.0);
    assert_eq!(s.robot_ids(), vec![1, 2]);
}

#[test]
fn stop_start_and_sim_time() {
    let params = SimParams {
        sim_time: 5,
        ..SimParams::noiseless()
    };
    let mut s = open_sim(&[(5.0, 7.0, 0.0)], params);
    let id = s.register(&RobotSpec::default()).expect("reg");
    assert!(s.measures(id).buttons.stop);
    s.start();
    s.queue_actions(id, Actions::drive(0.1, 0.1));
    s.step();
    s.stop();
    let x = s.robot(id).pose.x;
    s.step();
    assert_eq!(
        (s.time(), s.robot(id).pose.x),
        (1, x),
        "stopped: time and pose stand still"
    );
    assert_eq!(s.robot(id).state, RobotState::Stopped);
    s.start();
    for _ in 0..10 {
        s.step();
    }
    assert_eq!(s.time(), 5);
    assert_eq!(s.state(), rato_sim::SimState::Finished);
    let m = s.measures(id);
    assert!(!m.buttons.start && !m.buttons.stop);
}

/// Drive a robot with a simple scripted controller: turn to face `goal`, then go.
fn go_to(s: &mut Simulator, id: u32, goal: Point, extra: Actions) {
    for _ in 0..400 {
        let p = s.robot(id).pose;
        let d = goal.distance(p.position());
        if d < 0.05 {
            break;
        }
        let want = (goal.y - p.y).atan2(goal.x - p.x);
        let mut err = want - p.heading;
        while err > std::f64::consts::PI {
            err -= 2.0 * std::f64::consts::PI;
        }
        while err < -std::f64::consts::PI {
            err += 2.0 * std::f64::consts::PI;
        }
        let turn = (err * 0.5).clamp(-0.1, 0.1);
        let fwd = if err.abs() > 0.3 {
            0.0
        } else {
            (d * 0.3).min(0.1)
        };
        let mut a = extra.clone();
        a.left_motor = Some(fwd - turn);
        a.right_motor = Some(fwd + turn);
        s.queue_actions(id, a);
        s.step();
    }
    s.queue_actions(id, Actions::stop());
    for _ in 0..6 {
        s.step();
    }
}

#[test]
fn scripted_competitive_run_visits_returns_and_scores_low() {
    let base = open_sim(&[(4.0, 7.0, 0.0)], SimParams::noiseless());
    let mut lab = base.lab().clone();
    lab.targets.push(Target {
        center: Point::new(14.0, 7.0),
        radius: 1.0,
    });
    let mut s = Simulator::from_parts(lab, base.grid().clone(), SimParams::noiseless(), 1);
    let id = s.register(&RobotSpec::default()).expect("reg");
    s.start();
    let st = s.stats(id);
    assert_eq!(st.score, 200);
    assert!((st.return_distance_lower_bound.expect("reachable") - 10.0).abs() < 1e-9);
    go_to(&mut s, id, Point::new(14.0, 7.0), Actions::default());
    let on = |l: Leds| Actions {
        visiting_led: Some(l.visiting),
        returning_led: Some(l.returning),
        ..Actions::default()
    };
    s.queue_actions(
        id,
        on(Leds {
            visiting: true,
            ..Leds::default()
        }),
    );
    s.step();
    assert_eq!(s.stats(id).score, 200, "S = 100 + P with P = 100");
    assert!(s.stats(id).arrival_cycle.is_some());
    s.queue_actions(
        id,
        on(Leds {
            visiting: false,
            returning: true,
            ..Leds::default()
        }),
    );
    s.step();
    assert_eq!(s.robot(id).state, RobotState::Returning);
    assert_eq!(s.stats(id).score, 100);
    go_to(&mut s, id, Point::new(4.0, 7.0), Actions::default());
    s.queue_actions(
        id,
        Actions {
            end_led: Some(true),
            ..Actions::default()
        },
    );
    s.step();
    let st = s.stats(id);
    assert_eq!(s.robot(id).state, RobotState::Finished);
    assert!(st.visited && st.returned && st.success, "{st:?}");
    assert!(st.score <= 1, "home: score {}", st.score);
    assert!(
        st.return_cycles.expect("return") as f64 >= st.return_cycles_lower_bound.expect("bound")
    );
}

#[test]
fn returning_led_off_target_ends_the_run() {
    let mut s = open_sim(&[(4.0, 7.0, 0.0)], SimParams::noiseless());
    let id = s.register(&RobotSpec::default()).expect("reg");
    s.start();
    s.queue_actions(
        id,
        Actions {
            returning_led: Some(true),
            ..Actions::default()
        },
    );
    s.step();
    let st = s.stats(id);
    assert_eq!(st.state, RobotState::Finished);
    assert!(!st.success && !st.returned);
}

#[test]
fn shortest_path_on_the_default_lab() {
    let maze = default_maze();
    // The corridor at y = 7 is open (the `straight` trace drives it): a straight path.
    let straight = shortest_disc_path(&maze.lab, Point::new(5.0, 7.0), Point::new(25.0, 7.0), 0.5);
    assert!((straight.expect("reachable").length - 20.0).abs() < 1e-12);
    // From grid position 5 (9, 3) to the target needs detours around the maze walls.
    let (from, to) = (Point::new(9.0, 3.0), Point::new(25.0, 7.0));
    let p = shortest_disc_path(&maze.lab, from, to, 0.5).expect("target reachable");
    let euclid = from.distance(to);
    assert!(
        p.length > euclid + 0.1,
        "a detour: {} vs {euclid}",
        p.length
    );
    assert!(p.length < 3.0 * euclid, "{}", p.length);
    assert_eq!(p.points.first(), Some(&from));
    assert_eq!(p.points.last(), Some(&to));
    // Every vertex keeps the official clearance from the walls.
    let ws = WallSet::new(&maze.lab);
    for q in &p.points {
        assert!(
            ws.distance(glam::DVec2::new(q.x, q.y)) >= 0.4995 - 1e-9,
            "{q:?}"
        );
    }
    for w in p.points.windows(2) {
        let (a, b) = (
            glam::DVec2::new(w[0].x, w[0].y),
            glam::DVec2::new(w[1].x, w[1].y),
        );
        let mut length = 0.0;
        for k in 0..=100 {
            let q = a.lerp(b, k as f64 / 100.0);
            assert!(
                ws.distance(q) >= 0.49,
                "segment {a} → {b} passes {q} too close"
            );
        }
        length += a.distance(b);
        assert!(length > 0.0);
    }
    let total: f64 = p.points.windows(2).map(|w| w[0].distance(w[1])).sum();
    assert!((total - p.length).abs() < 1e-9, "length is the polyline's");
    // The path length is symmetric (up to the corner sampling).
    let back = shortest_disc_path(&maze.lab, to, from, 0.5).expect("back");
    assert!(
        (back.length - p.length).abs() < 0.05,
        "{} vs {}",
        back.length,
        p.length
    );
    eprintln!(
        "default lab: start → target {:.3} units, {} points",
        p.length,
        p.points.len()
    );
}

#[test]
fn control_mode_credits_loop_cells_and_penalises_collisions() {
    let params = SimParams {
        scoring_mode: 1,
        collision_wall_penalty: 5,
        score_sensor: true,
        ..SimParams::noiseless()
    };
    let lab = Lab {
        name: "room".into(),
        width: 6.0,
        height: 4.0,
        ..Lab::default()
    };
    let grid = Grid {
        positions: vec![GridPosition {
            position: Point::new(1.0, 1.0),
            heading_deg: 0.0,
        }],
    };
    let mut s = Simulator::from_parts(lab, grid, params, 1);
    let id = s.register(&RobotSpec::default()).expect("reg");
    s.start();
    // Drive east: cell (1, 0) is the loop's next cell (+10), then (2, 0) (+10), then the wall.
    for _ in 0..60 {
        s.queue_actions(id, Actions::drive(0.15, 0.15));
        s.step();
    }
    let st = s.stats(id);
    assert_eq!(st.collisions, 1);
    assert_eq!(st.score, 10 + 10 - 5, "{st:?}");
    assert_eq!(s.measures(id).score.map(|r| r.score), Some(15));
    // EndLed throws the lap credit away and finishes.
    s.queue_actions(
        id,
        Actions {
            end_led: Some(true),
            ..Actions::default()
        },
    );
    s.step();
    assert_eq!(s.stats(id).score, -5);
    assert_eq!(s.robot(id).state, RobotState::Finished);
}
