//! `serve --lockstep` + `connect` equals the in-process session (issue 12, item 12), on every
//! PathFinder lab of `mazes/manifests/ciberrato-data.json` (read from `../shared` when present)
//! and every agent profile, seed 1 and the labs' own parameters: after the same number of
//! cycles the simulator truth (pose bits, motors, IR, collisions, LEDs: one digest) and the
//! statistics are the same, and the agent ends in the same state.
//!
//! Cheap by design (a debug build runs it in CI): each run is capped at [`CYCLES`] cycles with
//! `ServeConfig::max_cycles` / `Session::step_n`. Full runs over UDP: the default lab in
//! `lockstep.rs`, and every PathFinder lab × profile × seeds 1–5 to the end in the ignored
//! test below, run in release by `scripts/net-equivalence.sh` (minutes, not for CI).

mod common;

use std::path::PathBuf;
use std::time::Duration;

use common::Running;
use rato_net::client::{connect, ConnectConfig};
use rato_net::server::{truth_digest, ServeConfig};
use rato_session::{agents, RunStats, Session, SessionOptions};
use rato_sim::format::{load_maze, Maze};
use serde_json::Value;

/// Cycles per run.
const CYCLES: u32 = 300;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The PathFinder labs of the ciberrato-data manifest, if `../shared` is there.
fn pathfinder_labs() -> Vec<(String, Maze)> {
    let dir = root().join("mazes/manifests");
    let Ok(text) = std::fs::read_to_string(dir.join("ciberrato-data.json")) else {
        return Vec::new();
    };
    let entries: Vec<Value> = serde_json::from_str(&text).expect("manifest JSON");
    let read = |rel: &str| -> Option<(String, String)> {
        let path = dir.join(rel);
        let text = std::fs::read_to_string(&path).ok()?;
        Some((path.display().to_string(), text))
    };
    let mut labs = Vec::new();
    for e in entries {
        let name = e["name"].as_str().unwrap_or_default();
        if !name.starts_with("pathfinder/") {
            continue;
        }
        let field = |k: &str| e[k].as_str().and_then(read);
        let Some((lab_file, lab_text)) = field("lab") else {
            continue; // ../shared is not there
        };
        let grid = field("grid");
        let params = field("params");
        let maze = load_maze(
            &lab_file,
            &lab_text,
            grid.as_ref().map(|(f, t)| (f.as_str(), t.as_str())),
            params.as_ref().map(|(f, t)| (f.as_str(), t.as_str())),
        )
        .unwrap_or_else(|e| panic!("{name}: {e:?}"))
        .value;
        labs.push((name.to_string(), maze));
    }
    labs
}

/// What the network cannot know (the agent's name and state) or measures differently.
fn outcome(s: &RunStats) -> RunStats {
    RunStats {
        agent: String::new(),
        final_state: String::new(),
        wall_ms: 0.0,
        lab: String::new(),
        ..s.clone()
    }
}

/// Compare one run of `cycles` cycles (`None`: to the end).
fn check(name: &str, maze: &Maze, profile: &str, seed: u64, cycles: Option<u32>) {
    let mut session =
        Session::from_names(maze.clone(), seed, &[profile], SessionOptions::default())
            .expect("session");
    match cycles {
        Some(n) => {
            session.step_n(n);
        }
        None => session.run_to_end(),
    }
    let want = session.run_stats().remove(0);
    let want_digest = truth_digest(session.simulator());

    let config = ServeConfig {
        lockstep: true,
        autostart: Some(1),
        max_cycles: cycles,
        ..ServeConfig::default()
    };
    let server = Running::start(maze, seed, config);
    let mut agent = agents::by_name(profile).expect("agent");
    let client = ConnectConfig {
        server: server.addr,
        ..ConnectConfig::default()
    };
    let report = connect(agent.as_mut(), &client).expect("connect");
    let served = server.join(Duration::from_secs(10));
    let ctx = format!("{name} / {profile} / seed {seed}");
    assert_eq!(outcome(&served.stats[0].run), outcome(&want), "{ctx}");
    assert_eq!(
        served.truth_digest, want_digest,
        "{ctx}: simulator truth differs"
    );
    assert_eq!(
        report.agent_state.as_deref(),
        Some(want.final_state.as_str()),
        "{ctx}"
    );
    assert_eq!(report.cycles_skipped, 0, "{ctx}");
    if cycles.is_none() {
        eprintln!(
            "{ctx}: equal over UDP ({} cycles, success {})",
            want.cycles_simulated, want.success
        );
    }
}

fn profiles() -> Vec<&'static str> {
    agents::names()
        .into_iter()
        .filter(|&n| n != agents::REACTIVE)
        .collect()
}

#[test]
fn lockstep_equals_in_process_on_every_pathfinder_lab_and_profile() {
    let labs = pathfinder_labs();
    if labs.is_empty() {
        eprintln!("skipped: ../shared/ciberrato-data is not there");
        return;
    }
    let profiles = profiles();
    assert!(!profiles.is_empty());
    for (name, maze) in &labs {
        for profile in &profiles {
            check(name, maze, profile, 1, Some(CYCLES));
        }
    }
    eprintln!(
        "{} labs x {} profiles: {CYCLES} cycles each equal over UDP",
        labs.len(),
        profiles.len()
    );
}

/// Full runs, seeds 1–5 (`scripts/net-equivalence.sh`, release).
#[test]
#[ignore = "minutes in release: scripts/net-equivalence.sh"]
fn full_runs_equal_in_process_on_every_pathfinder_lab_profile_and_seed() {
    let labs = pathfinder_labs();
    assert!(!labs.is_empty(), "needs ../shared/ciberrato-data");
    for (name, maze) in &labs {
        for profile in profiles() {
            for seed in 1..=5 {
                check(name, maze, profile, seed, None);
            }
        }
    }
}
