//! Each state transition of the pathfinder agent, driven by hand-built Measures sequences (a
//! closed-loop rectangular room from `support`, or single hand-written Measures).

mod support;

use rato_agent::{AgentConfig, AgentState, PathfinderAgent};
use rato_types::{Agent, Buttons, Measures, Point, SimParams};
use support::World;

/// Runs until a terminal state or `max` cycles; returns the states visited, in order.
fn run(agent: &mut PathfinderAgent, world: &mut World, max: u32) -> Vec<AgentState> {
    let mut states = vec![agent.state()];
    let mut m = world.measures();
    m.time = 0;
    m.buttons.start = false;
    let mut a = agent.step(&m);
    for _ in 0..max {
        m = world.step(&a);
        a = agent.step(&m);
        if states.last() != Some(&agent.state()) {
            states.push(agent.state());
        }
        if agent.state().is_terminal() {
            break;
        }
    }
    states
}

fn corridor_with_target() -> World {
    // One maze row of 4 cells (2 units each) centred on y = 0; start cell centre (0, 0),
    // target disc (radius 1) on the last cell centre (6, 0).
    let mut w = World::room(-0.9, 6.9, -0.9, 0.9);
    w.target = Some((Point::new(6.0, 0.0), 1.0));
    w
}

#[test]
fn stopped_waits_for_the_start_button() {
    let mut a = PathfinderAgent::new(AgentConfig::paper());
    let w = World::room(-0.9, 0.9, -0.9, 0.9);
    let mut m = w.measures();
    m.buttons = Buttons::default();
    for _ in 0..3 {
        let act = a.step(&m);
        assert_eq!(a.state(), AgentState::Stopped);
        assert_eq!((act.left_motor, act.right_motor), (Some(0.0), Some(0.0)));
    }
    m.buttons.start = true;
    a.step(&m);
    assert_eq!(a.state(), AgentState::ExploringObjective);
}

#[test]
fn a_corridor_run_passes_every_state_in_order_with_the_right_leds() {
    let mut a = PathfinderAgent::new(AgentConfig::paper());
    a.start(&SimParams::default());
    let mut w = corridor_with_target();
    let mut states = vec![a.state()];
    let mut leds = Vec::new();
    let mut m = w.measures();
    let mut act = a.step(&m);
    for _ in 0..1500 {
        if act.visiting_led == Some(true) {
            leds.push(("visiting", a.state()));
        }
        if act.returning_led == Some(true) && !leds.iter().any(|l| l.0 == "returning") {
            leds.push(("returning", a.state()));
        }
        if act.end_led == Some(true) {
            leds.push(("end", a.state()));
            break;
        }
        m = w.step(&act);
        act = a.step(&m);
        if states.last() != Some(&a.state()) {
            states.push(a.state());
        }
    }
    use AgentState::*;
    assert_eq!(
        states,
        [
            Stopped,
            ExploringObjective,
            ExploringFinalPath,
            ReturnToObjective,
            PrepareToReturn,
            ReturnToStart,
            Finished
        ]
    );
    assert_eq!(
        leds,
        [
            ("visiting", ExploringFinalPath),
            ("returning", ReturnToStart),
            ("end", Finished)
        ]
    );
    assert_eq!(w.collisions, 0);
    let home = Point::new(w.x, w.y).distance(Point::new(0.0, 0.0));
    assert!(home < 0.4, "ended {home} from the start");
}

#[test]
fn running_out_of_time_returns_to_the_objective() {
    let mut a = PathfinderAgent::new(AgentConfig::paper());
    // The target is seen around cycle 40; with SimTime 60 the return cannot wait.
    a.start(&SimParams {
        sim_time: 60,
        ..SimParams::default()
    });
    let mut w = corridor_with_target();
    let mut m = w.measures();
    let mut act = a.step(&m);
    let mut saw_final = false;
    for _ in 0..200 {
        m = w.step(&act);
        act = a.step(&m);
        saw_final |= a.state() == AgentState::ExploringFinalPath;
        if a.state() != AgentState::ExploringObjective
            && a.state() != AgentState::ExploringFinalPath
        {
            break;
        }
    }
    assert!(saw_final);
    assert_eq!(a.state(), AgentState::ReturnToObjective);
    assert_eq!(a.status().unwrap().last_replan_reason, "out of time");
}

#[test]
fn a_closed_room_ends_in_target_unreachable_without_collision() {
    for (x1, y1) in [(0.9, 0.9), (4.9, 0.9), (2.9, 2.9)] {
        let mut a = PathfinderAgent::new(AgentConfig::paper());
        a.start(&SimParams::default());
        let mut w = World::room(-0.9, x1, -0.9, y1);
        let states = run(&mut a, &mut w, 3000);
        assert_eq!(
            a.state(),
            AgentState::TargetUnreachable,
            "room to ({x1}, {y1}): {states:?}"
        );
        assert_eq!(w.collisions, 0, "room to ({x1}, {y1})");
        assert_eq!(a.debug().unwrap().state, "TARGET_UNREACHABLE");
    }
}

#[test]
fn reverse_reflex_and_bumper_replan() {
    let mut a = PathfinderAgent::new(AgentConfig::paper());
    let near = Measures {
        time: 1,
        compass: Some(0.0),
        ir: [Some(0.5), Some(10.0), Some(0.5), Some(0.5)],
        buttons: Buttons {
            start: true,
            stop: false,
        },
        ..Measures::default()
    };
    for _ in 0..3 {
        let act = a.step(&near);
        assert_eq!((act.left_motor, act.right_motor), (Some(-0.1), Some(-0.1)));
    }
    let mut bumped = near.clone();
    bumped.ir = [Some(0.5), Some(0.5), Some(0.5), Some(0.5)];
    bumped.collision = Some(true);
    let mut b = PathfinderAgent::new(AgentConfig::paper());
    b.step(&bumped);
    let act = b.step(&bumped);
    assert_eq!((act.left_motor, act.right_motor), (Some(-0.1), Some(-0.1)));
    assert_eq!(b.status().unwrap().last_replan_reason, "bumper");
}

#[test]
fn odd_measures_never_panic() {
    let mut a = PathfinderAgent::new(AgentConfig::paper());
    let odd = [
        Measures::default(),
        Measures {
            time: 1,
            compass: Some(f64::NAN),
            ir: [Some(f64::NAN), None, Some(-3.0), Some(1e9)],
            ..Measures::default()
        },
        Measures {
            time: 2,
            compass: None,
            ground: Some(7),
            collision: None,
            ..Measures::default()
        },
        Measures {
            time: 3,
            compass: Some(1e12),
            ir: [Some(f64::INFINITY); 4],
            ..Measures::default()
        },
    ];
    for m in odd.iter().cycle().take(40) {
        let act = a.step(m);
        assert!(act.left_motor.is_some_and(f64::is_finite));
        assert!(act.right_motor.is_some_and(f64::is_finite));
    }
}

#[test]
fn the_debug_view_is_in_the_agents_own_frame() {
    let mut w = corridor_with_target();
    let mut a = PathfinderAgent::new(AgentConfig::paper());
    let mut m = w.measures();
    for _ in 0..300 {
        let x = a.step(&m);
        m = w.step(&x);
    }
    let d = a.debug().unwrap();
    assert_eq!(d.start, Some(Point::new(0.0, 0.0)));
    assert_eq!(d.estimated_pose, a.estimated_pose());
    let s = a.status().unwrap();
    assert_eq!(s.estimated_pose, Some(a.estimated_pose()));
    // The session moves it into the lab frame; the map keeps its cells.
    let by = Point::new(5.0, 7.0);
    let moved = d.clone().shifted(by);
    assert_eq!(moved.start, Some(by));
    assert!((moved.estimated_pose.x - d.estimated_pose.x - 5.0).abs() < 1e-9);
    let (o, mo) = (d.occupancy.unwrap(), moved.occupancy.unwrap());
    assert_eq!(o.cells, mo.cells);
    assert!((mo.origin.y - o.origin.y - 7.0).abs() < 1e-9);
}
