//! `ratolab run --record` and `ratolab replay [--at] [--json] [--verify]` (issue 14 item 3).

use std::path::PathBuf;
use std::process::{Command, Output};

use rato_agent::{AgentConfig, PathfinderAgent};
use rato_session::{Recorder, Session, SessionOptions};
use serde_json::Value;

fn ratolab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ratolab"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot start ratolab: {e}"))
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ratolab-replay-{}", std::process::id()));
    std::fs::create_dir_all(&dir).ok();
    dir.join(name)
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn record(name: &str, extra: &[&str]) -> String {
    let path = tmp(name).display().to_string();
    let mut args = vec!["run", "--agent", "swift", "--seed", "4", "--record", &path];
    args.extend_from_slice(extra);
    let o = ratolab(&args);
    assert!(o.status.success(), "{}", text(&o.stderr));
    path
}

#[test]
fn record_then_replay_verify_and_at() {
    let path = record(
        "run.ratorun",
        &["--noise", "default", "--max-cycles", "450"],
    );
    let o = ratolab(&["replay", &path, "--json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: Value = serde_json::from_str(text(&o.stdout).trim()).unwrap_or(Value::Null);
    assert_eq!(v["cycles"], 450);
    assert_eq!(v["noise"], "default");
    assert_eq!(v["keyframes"], 4, "0, 200, 400 and 450");
    let o = ratolab(&["replay", "--verify", &path]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("reproduced: 4 keyframes, 450 cycles"));
    let o = ratolab(&["replay", &path, "--at", "200", "--json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: Value = serde_json::from_str(text(&o.stdout).trim()).unwrap_or(Value::Null);
    assert_eq!(v["cycle"], 200);
    assert_eq!(v["keyframe_matches"], true);
    assert_eq!(v["summary"]["cycle"], 200);
    let o = ratolab(&["replay", &path, "--at", "451"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains("after the run's last cycle (450)"));
}

#[test]
fn verify_names_the_first_diverging_keyframe_after_an_agent_change() {
    // What an older build, whose `swift` had another waypoint radius, recorded.
    let mut config = AgentConfig::profile("swift").unwrap_or_else(|| panic!("no swift"));
    config.control.waypoint_reached *= 1.5;
    let maze = rato_sim::format::default_maze();
    let agent = Box::new(PathfinderAgent::new(config.clone()));
    let mut s = Session::with_options(
        maze,
        4,
        vec![("swift".into(), agent)],
        SessionOptions::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let mut rec = Recorder::new(&s, 100);
    while !s.is_over() {
        s.step();
        rec.observe(&s);
    }
    let mut run = rec.finish(&s, "maze", None);
    run.agent.config = serde_json::to_value(&config).unwrap_or_else(|e| panic!("{e}"));
    let path = tmp("old.ratorun");
    std::fs::write(&path, run.to_json()).unwrap_or_else(|e| panic!("{e}"));
    let path = path.display().to_string();
    let o = ratolab(&["replay", "--verify", &path]);
    assert_eq!(o.status.code(), Some(1));
    let err = text(&o.stderr);
    assert!(err.contains("diverges at keyframe cycle"), "{err}");
    assert!(
        err.contains("configured differently in this build: control.waypoint_reached: file 0.3"),
        "{err}"
    );
}

#[test]
fn bad_replay_files_are_located_errors() {
    let path = record("whole.ratorun", &["--max-cycles", "100"]);
    let body = std::fs::read_to_string(&path).unwrap_or_default();
    let cut = tmp("cut.ratorun");
    std::fs::write(&cut, &body[..body.len() / 3]).unwrap_or_else(|e| panic!("{e}"));
    let cut = cut.display().to_string();
    for args in [
        vec!["replay", cut.as_str()],
        vec!["replay", "--verify", &cut],
    ] {
        let o = ratolab(&args);
        assert_eq!(o.status.code(), Some(1));
        let err = text(&o.stderr);
        assert!(
            err.starts_with(&format!("{cut}:")) && err.contains("truncated"),
            "{err}"
        );
    }
    let o = ratolab(&["replay", "/nonexistent/x.ratorun"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("/nonexistent/x.ratorun"));
}
