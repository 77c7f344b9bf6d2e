//! The benchmark manifests say what they promise: every maze of `micromouse.json` and
//! `mazes.json` has a target robot 1 can reach, every maze of `unreachable.json` has none
//! (checked with the simulator's own disc-path validation, not with an agent). Entries under
//! `../shared` are skipped when that folder is absent.

use std::path::{Path, PathBuf};

use rato_sim::format;
use rato_sim::validate::{validate, IssueCode, Subject};
use serde_json::Value;

fn manifests() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../mazes/manifests")
}

/// `(name, robot 1 can reach the target)` for each entry whose files exist.
fn reachability(manifest: &str) -> Vec<(String, bool)> {
    let dir = manifests();
    let text = std::fs::read_to_string(dir.join(manifest)).expect("manifest readable");
    let items: Value = serde_json::from_str(&text).expect("manifest is JSON");
    let mut out = Vec::new();
    for it in items.as_array().expect("a JSON list") {
        let file = |key: &str| it[key].as_str().map(|rel| dir.join(rel));
        let lab = file("lab").expect("every entry has a lab");
        if !lab.is_file() {
            continue;
        }
        let read = |p: &PathBuf| (p.display().to_string(), std::fs::read_to_string(p).unwrap());
        let (lab, grid, params) = (
            read(&lab),
            file("grid").map(|p| read(&p)),
            file("params").map(|p| read(&p)),
        );
        let maze = format::load_maze(
            &lab.0,
            &lab.1,
            grid.as_ref().map(|(a, b)| (a.as_str(), b.as_str())),
            params.as_ref().map(|(a, b)| (a.as_str(), b.as_str())),
        )
        .unwrap_or_else(|e| panic!("{e}"))
        .value;
        let report = validate(&maze.lab, &maze.grid);
        let blocked = report
            .issues
            .iter()
            .any(|i| i.code == IssueCode::Unreachable && i.subject == Subject::Start(0));
        out.push((it["name"].as_str().unwrap_or("?").to_string(), !blocked));
    }
    out
}

#[test]
fn reachable_manifests_hold_reachable_targets() {
    for m in ["mazes.json", "micromouse.json", "ciberrato-data.json"] {
        let all = reachability(m);
        if m == "mazes.json"
            || Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../../shared")
                .is_dir()
        {
            assert!(all.len() >= 8, "{m}: only {} entries checked", all.len());
        }
        for (name, ok) in all {
            assert!(ok, "{m}: {name}: robot 1 cannot reach the target");
        }
    }
}

#[test]
fn the_unreachable_manifest_holds_unreachable_targets() {
    let all = reachability("unreachable.json");
    assert!(!all.is_empty());
    for (name, ok) in all {
        assert!(
            !ok,
            "unreachable.json: {name}: robot 1 can reach the target"
        );
    }
}
