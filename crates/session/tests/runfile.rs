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
    run.agent.config = serde_json::to_value(&config).unwrap_or_else(|e| panic!("{e}"));
    let v = run.verify("old.ratorun").unwrap_or_else(|e| panic!("{e}"));
    assert!(!v.reproduced());
    let d = v
        .divergence
        .clone()
        .unwrap_or_else(|| panic!("not detected: {v:?}"));
    assert!(d.cycle > 0);
    let diff = v.config_difference.unwrap_or_default();
    assert_eq!(diff, "mapping.wall_margin: file 0.3, this build 0.15");
}

/// A short `swift` run (its configuration has every group filled in).
fn swift_run() -> RunFile {
    let options = SessionOptions {
        max_cycles: Some(150),
        ..SessionOptions::default()
    };
    let s = Session::from_names(short_default(600), 7, &["swift"], options)
        .unwrap_or_else(|e| panic!("{e}"));
    record(s, 50, Some(150))
}

#[test]
fn the_agent_configuration_is_json_that_reads_back_exactly() {
    let run = swift_run();
    assert_eq!(run.version, VERSION);
    let swift = AgentConfig::profile("swift").unwrap_or_else(|| panic!("no swift"));
    let config = &run.agent.config;
    assert_eq!(config["mapping"]["grow_margin_cells"], 48);
    assert_eq!(config["control"]["pursuit"]["top_speed"], 0.15);
    assert_eq!(
        config["guards"]["contact_guard"],
        serde_json::json!([20, 4])
    );
    // Written and read back from the file's text, it is the profile, every constant.
    let text = run.to_json();
    let back = RunFile::parse("run.ratorun", &text).unwrap_or_else(|e| panic!("{e}"));
    let read: AgentConfig =
        serde_json::from_value(back.agent.config.clone()).unwrap_or_else(|e| panic!("{e}"));
    let json = |c: &AgentConfig| serde_json::to_string(c).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(json(&read), json(&swift));
    assert_eq!(
        read.planning.astar_clearance_cells,
        swift.planning.astar_clearance_cells
    );
    assert_eq!(back.config_difference(), None);
    // A field this build does not have, and one the file lacks, are both named.
    let mut edited = back.clone();
    let groups = edited
        .agent
        .config
        .as_object_mut()
        .unwrap_or_else(|| panic!("object"));
    groups.insert("future".into(), serde_json::json!(1));
    groups.remove("coverage");
    let diff = edited.config_difference().unwrap_or_default();
    assert!(
        diff.contains("coverage: not in the file, this build {")
            && diff.contains("future: file 1, not in this build"),
        "{diff}"
    );
}

#[test]
fn version_1_files_still_read_and_verify() {
    // Version 1 held the configuration as its Debug text.
    let run = swift_run();
    let mut old = run.clone();
    old.version = 1;
    old.agent.config = serde_json::Value::String(format!(
        "{:#?}",
        AgentConfig::profile("swift").unwrap_or_else(|| panic!("no swift"))
    ));
    let text = old.to_json();
    let back = RunFile::parse("old.ratorun", &text).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back.version, 1);
    let v = back.verify("old.ratorun").unwrap_or_else(|e| panic!("{e}"));
    assert!(v.reproduced(), "{v:?}");
    assert_eq!(v.config_difference, None);
    // A changed constant is named by its line, as version 1 did.
    let changed = text.replacen("wall_margin: 0.15", "wall_margin: 0.3", 1);
    let back = RunFile::parse("old.ratorun", &changed).unwrap_or_else(|e| panic!("{e}"));
    let diff = back.config_difference().unwrap_or_default();
    assert!(
        diff.contains("file «wall_margin: 0.3,», this build «wall_margin: 0.15,»"),
        "{diff}"
    );
    // Each version's configuration has its own shape.
    let mixed = text.replacen("\"version\": 1", "\"version\": 2", 1);
    assert!(parse_err(&mixed).contains("agent.config must be a JSON object"));
    let v2 = run.to_json();
    let mixed = v2.replacen("\"version\": 2", "\"version\": 1", 1);
    assert!(parse_err(&mixed).contains("agent.config must be a string"));
    let zero = v2.replacen("\"version\": 2", "\"version\": 0", 1);
    assert!(
        parse_err(&zero).contains("format version 0 is not one this build reads (versions 1 to 2)")
    );
}

#[test]
fn a_user_agents_run_keeps_its_code_and_says_where_it_replays() {
    use rato_session::runfile::{UserCode, USER_PROFILE};
    use rato_session::{AnswerLog, Participant};
    let p = vec![Participant::External {
        name: USER_PROFILE.into(),
        spec: rato_types::RobotSpec::default(),
        log: AnswerLog::default(),
    }];
    let options = SessionOptions {
        max_cycles: Some(120),
        ..SessionOptions::default()
    };
    let mut s = Session::with_participants(short_default(600), 3, p, options)
        .unwrap_or_else(|e| panic!("{e}"));
    let mut rec = Recorder::new(&s, 50);
    while !s.is_over() {
        s.answer(0, rato_types::Actions::drive(0.1, 0.08), Vec::new())
            .unwrap_or_else(|e| panic!("{e}"));
        s.step();
        rec.observe(&s);
    }
    let mut run = rec.finish(&s, "none", Some(120));
    assert_eq!(run.agent.profile, USER_PROFILE);
    // Without its code the file cannot be replayed, and says so.
    let err = parse_err(&run.to_json());
    assert!(err.contains("without its code (agent.user)"), "{err}");
    run.agent.user = Some(UserCode {
        language: "javascript".into(),
        code: "export function step(m) { return { left: 0.1, right: 0.08 }; }".into(),
    });
    let back = RunFile::parse("run.ratorun", &run.to_json()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back, run);
    // Only the web app runs the code: the CLI's replay says where to open it.
    let err = back
        .verify("run.ratorun")
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(
        err.contains("only the web app runs it; open the file there"),
        "{err}"
    );
    // A built-in agent's run carries no code.
    let mut reactive = reactive_run();
    reactive.agent.user = run.agent.user.clone();
    let err = parse_err(&reactive.to_json());
    assert!(
        err.contains("agent.user (a user agent's code) in a run of the built-in agent"),
        "{err}"
    );
}
