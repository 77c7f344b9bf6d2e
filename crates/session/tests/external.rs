//! External robots (the browser's user agents): answered from outside the session, they run
//! exactly as the same agent stepped in-process; their drawing is kept in their own frame,
//! shown in the lab frame and recorded in the trace; bad answers and drawings are refused.

mod common;

use rato_session::{EventKind, ExternalError, Participant, ReactiveAgent, Session, SessionOptions};
use rato_types::{Agent, DrawCommand, DrawShape, Point, SimParams};

fn params() -> SimParams {
    SimParams {
        sim_time: 400,
        ..SimParams::default()
    }
}

fn external_session(options: SessionOptions) -> Session {
    let spec = ReactiveAgent::new().spec();
    let p = vec![Participant::External {
        name: "user".into(),
        spec,
    }];
    Session::with_participants(common::default_maze(params()), 7, p, options)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Drives external robot 0 with `agent` until the run is over.
fn drive(s: &mut Session, agent: &mut ReactiveAgent) {
    loop {
        let m = s.pending_measures(0).cloned().expect("robot 0 is external");
        let a = agent.step(&m);
        s.answer(0, a).expect("answer accepted");
        if s.is_over() {
            break;
        }
        s.step();
    }
}

#[test]
fn an_external_agent_runs_exactly_as_in_process() {
    let options = SessionOptions {
        record_io: true,
        ..SessionOptions::default()
    };
    let inner = vec![(
        "reactive".to_string(),
        Box::new(ReactiveAgent::new()) as Box<dyn Agent>,
    )];
    let mut reference =
        Session::with_options(common::default_maze(params()), 7, inner, options.clone())
            .unwrap_or_else(|e| panic!("{e}"));
    reference.run_to_end();

    let mut s = external_session(options);
    let mut agent = ReactiveAgent::new();
    agent.start(&params());
    drive(&mut s, &mut agent);
    assert_eq!(s.time(), reference.time());
    assert_eq!(s.digest(), reference.digest());
    assert_eq!(
        s.run_stats()[0].collisions,
        reference.run_stats()[0].collisions
    );
    // The same Measures in and Actions out, cycle by cycle (the last answer is one more).
    let (ours, theirs) = (s.io(0), reference.io(0));
    assert_eq!(&ours[..theirs.len()], theirs);
}

#[test]
fn a_session_with_an_external_robot_has_no_checkpoints() {
    // Its agent's state lives outside the session (a page's JavaScript or Python): going back
    // in time means re-running it from the start with the same answers.
    let s = external_session(SessionOptions::default());
    assert!(s.checkpoint().is_none());
}

#[test]
fn a_silent_external_robot_keeps_its_last_command() {
    let mut s = external_session(SessionOptions::default());
    let x0 = s.summary().robots[0].true_pose.x;
    s.answer(0, rato_types::Actions::drive(0.1, 0.1))
        .expect("answer");
    s.step_n(5); // no answers: the motors keep 0.1
    let moved = s.summary().robots[0].true_pose.x - x0;
    assert!(moved.abs() > 0.2, "the robot kept moving ({moved})");
}

#[test]
fn drawing_is_kept_in_the_agent_frame_shown_in_the_lab_frame_and_traced() {
    let mut s = external_session(SessionOptions::default());
    let start = s.simulator().robot(1).start;
    let red = [255, 0, 0, 255];
    let cell = DrawShape::Cell {
        x: 2.0,
        y: 0.0,
        color: red,
    };
    s.draw(
        0,
        vec![DrawCommand::Add {
            shape: cell.clone(),
        }],
    )
    .expect("draw");
    let f = s.frame();
    assert_eq!(
        f.drawing,
        vec![DrawShape::Cell {
            x: start.x + 2.0,
            y: start.y,
            color: red
        }]
    );
    s.step();
    s.draw(0, vec![DrawCommand::Clear]).expect("clear");
    assert!(s.frame().drawing.is_empty());
    let traced: Vec<_> = s
        .events()
        .iter()
        .filter_map(|e| match &e.kind {
            EventKind::Draw { commands } => Some((e.cycle, commands.clone())),
            _ => None,
        })
        .collect();
    assert_eq!(
        traced,
        vec![
            (0, vec![DrawCommand::Add { shape: cell }]),
            (1, vec![DrawCommand::Clear])
        ]
    );
}

#[test]
fn bad_drawings_and_answers_are_refused_with_a_reason() {
    let mut s = external_session(SessionOptions::default());
    let bad = DrawShape::Line {
        points: vec![Point::new(0.0, 0.0), Point::new(f64::NAN, 1.0)],
        color: [0; 4],
    };
    let err = s
        .draw(0, vec![DrawCommand::Add { shape: bad }])
        .unwrap_err();
    assert!(err.to_string().contains("draw.line"), "{err}");
    let many: Vec<_> = (0..rato_types::draw::MAX_SHAPES + 1)
        .map(|i| DrawCommand::Add {
            shape: DrawShape::Cell {
                x: i as f64,
                y: 0.0,
                color: [0; 4],
            },
        })
        .collect();
    let err = s.draw(0, many).unwrap_err();
    assert!(err.to_string().contains("draw.clear()"), "{err}");
    assert!(
        s.frame().drawing.is_empty(),
        "a refused batch draws nothing"
    );
    assert_eq!(
        s.answer(3, rato_types::Actions::stop()),
        Err(ExternalError::NoRobot(3))
    );

    let inner = vec![(
        "reactive".to_string(),
        Box::new(ReactiveAgent::new()) as Box<dyn Agent>,
    )];
    let mut built_in = Session::with_options(
        common::default_maze(params()),
        1,
        inner,
        SessionOptions::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        built_in.answer(0, rato_types::Actions::stop()),
        Err(ExternalError::NotExternal(0))
    );
    assert!(built_in.pending_measures(0).is_none());
}
