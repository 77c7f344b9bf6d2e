//! Golden runs: a few maze × agent × seed triples with their expected outcome and small event
//! trace (everything but replans), stored in `tests/golden/*.json`.
//!
//! `UPDATE_GOLDEN=1 cargo test -p rato-session --test golden` re-mints the files; a mismatch
//! writes `<name>.json.new` next to the golden file for a readable diff, and fails.

mod common;

use std::path::PathBuf;

use rato_session::{Session, SessionOptions};
use rato_sim::format::Maze;
use rato_types::SimParams;
use serde_json::{json, Value};

/// At most this many milestone events are kept per golden file.
const MAX_EVENTS: usize = 60;

fn golden_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("golden")
}

fn outcome(name: &str, maze: Maze, agent: &str, seed: u64) -> Value {
    let mut session = Session::from_names(maze, seed, &[agent], SessionOptions::default())
        .unwrap_or_else(|e| panic!("{e}"));
    session.run_to_end();
    let mut stats = serde_json::to_value(&session.run_stats()[0]).unwrap_or(Value::Null);
    if let Some(obj) = stats.as_object_mut() {
        obj.remove("wall_ms");
    }
    let events: Vec<Value> = session
        .events()
        .iter()
        .filter(|e| e.kind.is_milestone())
        .take(MAX_EVENTS)
        .map(|e| serde_json::to_value(e).unwrap_or(Value::Null))
        .collect();
    json!({
        "name": name,
        "agent": agent,
        "seed": seed,
        "digest": format!("{:016x}", session.digest()),
        "outcome": stats,
        "events": events,
    })
}

fn check(name: &str, maze: Maze, agent: &str, seed: u64) {
    let got = outcome(name, maze, agent, seed);
    let text = serde_json::to_string_pretty(&got).unwrap_or_default() + "\n";
    let path = golden_dir().join(format!("{name}.json"));
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::create_dir_all(golden_dir()).ok();
        std::fs::write(&path, &text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        return;
    }
    let expected = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (run with UPDATE_GOLDEN=1 to mint it)",
            path.display()
        )
    });
    // Text, not parsed JSON: serde_json's default float parser may be one ULP off, and the
    // file is our own rendering anyway.
    if expected.replace("\r\n", "\n") != text {
        let new = path.with_extension("json.new");
        std::fs::write(&new, &text).ok();
        panic!(
            "golden run {name} changed; compare {} with {} (UPDATE_GOLDEN=1 re-mints)",
            path.display(),
            new.display()
        );
    }
}

#[test]
fn golden_default_reactive_seed_1() {
    check(
        "default-reactive-s1",
        common::default_maze(SimParams::default()),
        "reactive",
        1,
    );
}

#[test]
fn golden_default_paper_seed_1() {
    check(
        "default-paper-s1",
        common::default_maze(SimParams::default()),
        "paper",
        1,
    );
}

#[test]
fn golden_default_paper_seed_2() {
    check(
        "default-paper-s2",
        common::default_maze(SimParams::default()),
        "paper",
        2,
    );
}

#[test]
fn golden_default_paper_noiseless() {
    check(
        "default-paper-noiseless",
        common::noiseless_default(),
        "paper",
        1,
    );
}

#[test]
fn golden_micromouse_paper_seed_1() {
    check("japan2000-paper-s1", common::micromouse_16(), "paper", 1);
}

#[test]
fn golden_default_tuned_seed_1() {
    check(
        "default-tuned-s1",
        common::default_maze(SimParams::default()),
        "tuned",
        1,
    );
}

#[test]
fn golden_micromouse_tuned_seed_1() {
    check("japan2000-tuned-s1", common::micromouse_16(), "tuned", 1);
}

#[test]
fn golden_default_swift_seed_1() {
    check(
        "default-swift-s1",
        common::default_maze(SimParams::default()),
        "swift",
        1,
    );
}

#[test]
fn golden_micromouse_swift_seed_1() {
    check("japan2000-swift-s1", common::micromouse_16(), "swift", 1);
}
