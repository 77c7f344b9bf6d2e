//! Issue 14 item 3 (core part): `.ratorun` replay files — a recorded run round-trips through
//! JSON and re-simulates to the same digests; a file that is truncated, edited, of another
//! format or of a future version is refused with a message naming the problem; `verify`
//! names the first diverging keyframe when the agent's constants changed.

mod common;

use rato_agent::{AgentConfig, PathfinderAgent};
use rato_session::runfile::{Recorder, RunFile, VERSION};
use rato_session::{Session, SessionOptions};
use rato_types::{Agent, SimParams};

fn short_default(sim_time: u32) -> rato_sim::format::Maze {
    common::default_maze(SimParams {
        sim_time,
        ..SimParams::default().with_noise_scale(2.0)
    })
}

/// Runs `session` to the end, recording a digest every `interval` cycles.
fn record(mut session: Session, interval: u32, max_cycles: Option<u32>) -> RunFile {
    let mut rec = Recorder::new(&session, interval);
    while !session.is_over() {
        session.step();
        rec.observe(&session);
    }
    rec.finish(&session, "×2", max_cycles)
}

fn reactive_run() -> RunFile {
    let options = SessionOptions {
        max_cycles: Some(333),
        ..SessionOptions::default()
    };
    let s = Session::from_names(short_default(600), 42, &["reactive"], options)
        .unwrap_or_else(|e| panic!("{e}"));
    record(s, 50, Some(333))
}

fn parse_err(text: &str) -> String {
    match RunFile::parse("run.ratorun", text) {
        Ok(_) => panic!("accepted: {}", &text[..text.len().min(200)]),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_recorded_run_round_trips_and_reproduces() {
    let run = reactive_run();
    assert_eq!(run.cycles, 333);
    let cycles: Vec<u32> = run.keyframes.iter().map(|k| k.cycle).collect();
    assert_eq!(cycles, [0, 50, 100, 150, 200, 250, 300, 333]);
    let text = run.to_json();
    let back = RunFile::parse("run.ratorun", &text).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back, run);
    let v = back.verify("run.ratorun").unwrap_or_else(|e| panic!("{e}"));
    assert!(v.reproduced(), "{v:?}");
    assert_eq!(v.keyframes_checked, 8);
    assert_eq!(v.config_difference, None);
    // The embedded maze is the run's maze exactly (noise scale included).
    let maze = back.maze("run.ratorun").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(maze, short_default(600));
}

#[test]
fn bad_files_are_refused_with_the_reason() {
    let text = reactive_run().to_json();
    let truncated = parse_err(&text[..text.len() / 2]);
    assert!(
        truncated.starts_with("run.ratorun:") && truncated.contains("truncated"),
        "{truncated}"
    );
    assert!(parse_err("not json").contains("not a JSON replay file"));
    assert!(parse_err("[1, 2]").contains("not an object"));
    let other = text.replacen("\"ratorun\"", "\"ratomaze\"", 1);
    assert!(parse_err(&other).contains("format is \"ratomaze\""));
    let future = text.replacen(
        &format!("\"version\": {VERSION}"),
        &format!("\"version\": {}", VERSION + 1),
        1,
    );
    let e = parse_err(&future);
    assert!(
        e.contains("newer than this build") && e.contains("update RatoLab"),
        "{e}"
    );
    let typo = text.replacen("\"seed\": 42", "\"seed\": \"42\"", 1);
    let e = parse_err(&typo);
    assert!(
        e.contains("malformed replay file") && e.contains("line"),
        "{e}"
    );
    let unknown = text.replacen("\"profile\": \"reactive\"", "\"profile\": \"nope\"", 1);
    assert!(parse_err(&unknown).contains("agent profile 'nope'"));
    let shuffled = text.replacen("\"cycle\": 100", "\"cycle\": 10", 1);
    assert!(parse_err(&shuffled).contains("cycle 10 does not follow cycle 50"));
    let off = text.replacen("\"cycle\": 100", "\"cycle\": 101", 1);
    assert!(parse_err(&off).contains("not a multiple of keyframe_interval"));
    let bad_lab = text.replacen("<Lab ", "<Lba ", 1);
    let run = RunFile::parse("run.ratorun", &bad_lab).unwrap_or_else(|e| panic!("{e}"));
    let e = run
        .verify("run.ratorun")
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(e.contains("run.ratorun#lab_xml:"), "{e}");
}

#[test]
fn an_edited_seed_diverges_at_a_named_keyframe() {
    let text = reactive_run().to_json();
    let edited = text.replacen("\"seed\": 42", "\"seed\": 43", 1);
    let run = RunFile::parse("run.ratorun", &edited).unwrap_or_else(|e| panic!("{e}"));
    let v = run.verify("run.ratorun").unwrap_or_else(|e| panic!("{e}"));
    let d = v
        .divergence
        .clone()
        .unwrap_or_else(|| panic!("not detected: {v:?}"));
    assert!(d.cycle > 0 && d.actual.is_some() && d.actual.as_deref() != Some(&d.expected[..]));
}

#[test]
fn verify_detects_a_changed_agent_constant() {
    // A build whose `swift` had another wall margin recorded this run.
    let mut config = AgentConfig::profile("swift").unwrap_or_else(|| panic!("no swift"));
    config.mapping.wall_margin *= 2.0;
    let agent: Box<dyn Agent> = Box::new(PathfinderAgent::new(config.clone()));
    let options = SessionOptions {
        max_cycles: Some(400),
        ..SessionOptions::default()
    };
    let s = Session::with_options(
        short_default(600),
        3,
        vec![("swift".into(), agent)],
        options,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let mut run = record(s, 100, Some(400));
    run.agent.config = format!("{config:#?}");
    let v = run.verify("old.ratorun").unwrap_or_else(|e| panic!("{e}"));
    assert!(!v.reproduced());
    let d = v
        .divergence
        .clone()
        .unwrap_or_else(|| panic!("not detected: {v:?}"));
    assert!(d.cycle > 0);
    let diff = v.config_difference.unwrap_or_default();
    assert!(diff.contains("wall_margin"), "{diff}");
}
