//! External robots (the browser's user agents): answered from outside the session, they run
//! exactly as the same agent stepped in-process; their answers are logged, so a rebuilt or
//! restored session replays them (time travel); their drawing is kept in their own frame,
//! shown in the lab frame and recorded in the trace; bad answers are refused.

mod common;

use rato_session::{
    AnswerLog, EventKind, ExternalError, Participant, ReactiveAgent, Session, SessionOptions,
};
use rato_types::{Actions, Agent, DrawCommand, DrawShape, Point, SimParams};

fn params() -> SimParams {
    SimParams {
        sim_time: 400,
        ..SimParams::default()
    }
}

fn external_session(options: SessionOptions, log: AnswerLog) -> Session {
    let p = vec![Participant::External {
        name: "user".into(),
        spec: ReactiveAgent::new().spec(),
        log,
    }];
    Session::with_participants(common::default_maze(params()), 7, p, options)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Drives external robot 0 with `agent` until the run is over or `until` cycles.
fn drive(s: &mut Session, agent: &mut ReactiveAgent, until: u32) {
    while s.time() < until {
        if let Some(m) = s.pending_measures(0).cloned() {
            let a = agent.step(&m);
            s.answer(0, a, Vec::new()).expect("answer accepted");
        }
        if s.is_over() {
            break;
        }
        s.step();
    }
}

fn reference() -> Session {
    let options = SessionOptions {
        record_io: true,
        ..SessionOptions::default()
    };
    let inner = vec![(
        "reactive".to_string(),
        Box::new(ReactiveAgent::new()) as Box<dyn Agent>,
    )];
    let mut r = Session::with_options(common::default_maze(params()), 7, inner, options)
        .unwrap_or_else(|e| panic!("{e}"));
    r.run_to_end();
    r
}

#[test]
fn an_external_agent_runs_exactly_as_in_process() {
    let reference = reference();
    let options = SessionOptions {
        record_io: true,
        ..SessionOptions::default()
    };
    let mut s = external_session(options, AnswerLog::default());
    let mut agent = ReactiveAgent::new();
    agent.start(&params());
    drive(&mut s, &mut agent, u32::MAX);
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
fn a_rebuilt_or_restored_session_replays_the_logged_answers() {
    let log = AnswerLog::default();
    let mut live = external_session(SessionOptions::default(), log.clone());
    let mut agent = ReactiveAgent::new();
    agent.start(&params());
    drive(&mut live, &mut agent, 150);
    let early = live
        .checkpoint()
        .expect("an external robot's slot can be copied");
    drive(&mut live, &mut agent, 300);
    assert_eq!(log.len(), 300, "one answer per cycle 0..300");
    // Rebuilt from cycle 0: it answers from the log by itself, up to the live run.
    let mut again = external_session(SessionOptions::default(), log.clone());
    assert!(again.pending_measures(0).is_none(), "cycle 0 is in the log");
    again.step_n(300);
    assert_eq!(again.digest(), live.digest());
    assert!(
        again.pending_measures(0).is_some(),
        "past the log it waits for the agent"
    );
    // Restored to cycle 150 (taken before that cycle's answer): the same.
    let mut back = external_session(SessionOptions::default(), log);
    back.restore(&early).expect("restore");
    assert_eq!(back.time(), 150);
    back.step_n(150);
    assert_eq!(back.digest(), live.digest());
}

#[test]
fn a_silent_external_robot_keeps_its_last_command() {
    let mut s = external_session(SessionOptions::default(), AnswerLog::default());
    let x0 = s.summary().robots[0].true_pose.x;
    s.answer(0, Actions::drive(0.1, 0.1), Vec::new())
        .expect("answer");
    assert_eq!(
        s.answer(0, Actions::stop(), Vec::new()),
        Err(ExternalError::NotPending(0)),
        "one answer per cycle"
    );
    s.step_n(5); // no answers: the motors keep 0.1
    let moved = s.summary().robots[0].true_pose.x - x0;
    assert!(moved.abs() > 0.2, "the robot kept moving ({moved})");
}

#[test]
fn drawing_is_kept_in_the_agent_frame_shown_in_the_lab_frame_and_traced() {
    let mut s = external_session(SessionOptions::default(), AnswerLog::default());
    let start = s.simulator().robot(1).start;
    let red = [255, 0, 0, 255];
    let cell = DrawShape::Cell {
        x: 2.0,
        y: 0.0,
        color: red,
    };
    s.answer(0, Actions::stop(), vec![DrawCommand::Add(cell.clone())])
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
    s.answer(0, Actions::stop(), vec![DrawCommand::Clear])
        .expect("clear");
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
            (0, vec![DrawCommand::Add(cell)]),
            (1, vec![DrawCommand::Clear])
        ]
    );
}

#[test]
fn drawing_commands_survive_json_and_the_render_frame_survives_postcard() {
    let json = r#"[{"add":{"cell":{"x":1.0,"y":2.0,"color":[1,2,3,255]}}},"clear",{"add":{"line":{"points":[{"x":0.0,"y":0.0},{"x":1.0,"y":1.0}],"color":[0,0,0,255]}}}]"#;
    let cmds: Vec<DrawCommand> = serde_json::from_str(json).expect("the page's JSON shape");
    assert_eq!(cmds.len(), 3);
    assert_eq!(serde_json::to_string(&cmds).expect("json"), json);
    let mut s = external_session(SessionOptions::default(), AnswerLog::default());
    s.answer(0, Actions::stop(), cmds).expect("draw");
    let f = s.frame();
    let bytes = postcard::to_allocvec(&f).expect("postcard");
    let back: rato_types::Frame = postcard::from_bytes(&bytes).expect("the renderer reads it");
    assert_eq!(back.drawing, f.drawing);
    assert_eq!(back.drawing.len(), 1);
}

#[test]
fn bad_drawings_and_answers_are_refused_with_a_reason() {
    let mut s = external_session(SessionOptions::default(), AnswerLog::default());
    let bad = DrawShape::Line {
        points: vec![Point::new(0.0, 0.0), Point::new(f64::NAN, 1.0)],
        color: [0; 4],
    };
    let err = s
        .answer(0, Actions::stop(), vec![DrawCommand::Add(bad)])
        .unwrap_err();
    assert!(err.to_string().contains("draw.line"), "{err}");
    let many: Vec<_> = (0..rato_types::draw::MAX_SHAPES + 1)
        .map(|i| {
            DrawCommand::Add(DrawShape::Cell {
                x: i as f64,
                y: 0.0,
                color: [0; 4],
            })
        })
        .collect();
    let err = s.answer(0, Actions::stop(), many).unwrap_err();
    assert!(err.to_string().contains("draw.clear()"), "{err}");
    assert!(
        s.frame().drawing.is_empty(),
        "a refused answer draws nothing"
    );
    assert!(s.pending_measures(0).is_some(), "and is still owed");
    assert_eq!(
        s.answer(3, Actions::stop(), Vec::new()),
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
        built_in.answer(0, Actions::stop(), Vec::new()),
        Err(ExternalError::NotExternal(0))
    );
    assert!(built_in.pending_measures(0).is_none());
}

#[test]
fn the_answer_log_is_capped_and_says_so() {
    // A log of 40 answers' worth: the 41st answer is refused, nothing of it applied.
    let one = rato_session::Answer {
        actions: Actions::drive(0.1, 0.1),
        draw: Vec::new(),
    }
    .bytes();
    let options = SessionOptions {
        answer_log_bytes: 40 * one,
        ..SessionOptions::default()
    };
    let log = AnswerLog::default();
    let mut s = external_session(options, log.clone());
    for _ in 0..40 {
        s.answer(0, Actions::drive(0.1, 0.1), Vec::new())
            .expect("within the cap");
        s.step();
    }
    let err = s
        .answer(0, Actions::drive(0.1, 0.1), Vec::new())
        .expect_err("over the cap");
    assert_eq!(
        err,
        ExternalError::LogFull {
            cycles: 40,
            limit: 40 * one
        }
    );
    assert!(
        err.to_string()
            .contains("answer log is full after 40 answered cycles"),
        "{err}"
    );
    assert_eq!(log.len(), 40);
    assert!(log.bytes() <= 40 * one);
    // The pending cycle stays unanswered (nothing was queued): the robot keeps its command.
    assert!(s.pending_measures(0).is_some());
    // Drawing counts: a long line costs its points.
    let line = rato_session::Answer {
        actions: Actions::default(),
        draw: vec![DrawCommand::Add(DrawShape::Line {
            points: vec![Point::new(0.0, 0.0); 1000],
            color: [0, 0, 0, 255],
        })],
    };
    assert!(line.bytes() >= 1000 * std::mem::size_of::<Point>());
    assert_eq!(rato_session::external::MAX_LOG_BYTES, 64 << 20);
}
