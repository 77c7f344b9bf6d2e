//! Integration tests of the `ratolab` binary: run --json fields, drive's trace format, check's
//! exit status, convert (bench: `tests/bench.rs`).

use std::path::PathBuf;
use std::process::{Command, Output};

use serde_json::Value;

fn ratolab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ratolab"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot start ratolab: {e}"))
}

fn data(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
        .display()
        .to_string()
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ratolab-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).ok();
    dir.join(name)
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn help_on_every_subcommand() {
    for sub in ["run", "drive", "check", "convert", "bench"] {
        let o = ratolab(&[sub, "--help"]);
        assert!(o.status.success(), "{sub} --help");
        assert!(
            stdout(&o).contains("Usage: ratolab"),
            "{sub}: {}",
            stdout(&o)
        );
    }
    let o = ratolab(&["--help"]);
    assert!(stdout(&o).contains("bench"));
}

#[test]
fn run_json_has_every_field() {
    let o = ratolab(&["run", "--agent", "reactive", "--seed", "3", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(stdout(&o).trim()).unwrap_or(Value::Null);
    for key in [
        "lab",
        "seed",
        "agent",
        "visited",
        "returned",
        "success",
        "collisions",
        "arrival_cycle",
        "return_start_cycle",
        "finish_cycle",
        "return_cycles",
        "return_distance_lower_bound",
        "return_cycles_lower_bound",
        "score",
        "final_state",
        "cycles_simulated",
        "wall_ms",
    ] {
        assert!(v.get(key).is_some(), "missing {key} in {v}");
    }
    assert_eq!(v["seed"], 3);
    assert_eq!(v["agent"], "reactive");
    assert_eq!(v["cycles_simulated"], 1800);
}

#[test]
fn run_accepts_a_micromouse_maze_without_grid() {
    let lab = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../session/tests/data/japan2000.txt");
    let o = ratolab(&[
        "run",
        "--lab",
        &lab.display().to_string(),
        "--agent",
        "reactive",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_str(stdout(&o).trim()).unwrap_or(Value::Null);
    assert!(v["lab"].as_str().unwrap_or("").ends_with("japan2000.txt"));
}

#[test]
fn run_rejects_an_unknown_agent_with_status_2() {
    let o = ratolab(&["run", "--agent", "nobody"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("unknown agent 'nobody'"));
}

/// The parameters of a trace, from its header.
fn trace_params(trace: &str) -> PathBuf {
    let text = std::fs::read_to_string(trace).unwrap_or_default();
    let header: Value =
        serde_json::from_str(text.lines().next().unwrap_or("")).unwrap_or(Value::Null);
    let params = header["params_file"].as_str().unwrap_or("").to_string();
    let path = tmp("trace-params.xml");
    std::fs::write(&path, params).ok();
    path
}

#[test]
fn drive_reproduces_a_conformance_trace_format() {
    let trace = data("default-step.jsonl");
    let params = trace_params(&trace);
    let o = ratolab(&[
        "drive",
        "--params",
        &params.display().to_string(),
        "--actions",
        &trace,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let ours: Vec<Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or(Value::Null))
        .collect();
    let text = std::fs::read_to_string(&trace).unwrap_or_default();
    let official: Vec<Value> = text
        .lines()
        .skip(1)
        .map(|l| serde_json::from_str(l).unwrap_or(Value::Null))
        .collect();
    assert_eq!(
        ours.len(),
        official.len(),
        "one line per cycle, t = 0 included"
    );
    for (a, b) in ours.iter().zip(&official) {
        for key in ["t", "collision", "compass", "ground", "ir", "gps", "true"] {
            assert!(a.get(key).is_some(), "missing {key} in {a}");
        }
        assert_eq!(a["t"], b["t"]);
        assert_eq!(a["collision"], b["collision"], "t = {}", b["t"]);
        assert_eq!(a["ground"], b["ground"], "t = {}", b["t"]);
        assert_eq!(
            a["compass"].as_f64(),
            b["compass"].as_f64(),
            "t = {}",
            b["t"]
        );
        for k in 0..3 {
            let (x, y) = (
                a["true"][k].as_f64().unwrap_or(f64::NAN),
                b["true"][k].as_f64().unwrap_or(f64::NAN),
            );
            assert!((x - y).abs() < 1e-4, "t = {}: true[{k}] {x} vs {y}", b["t"]);
        }
        for k in 0..4 {
            let (x, y) = (
                a["ir"][k].as_f64().unwrap_or(f64::NAN),
                b["ir"][k].as_f64().unwrap_or(f64::NAN),
            );
            assert!(
                (x - y).abs() < 0.1 + 1e-9,
                "t = {}: ir[{k}] {x} vs {y}",
                b["t"]
            );
        }
    }
}

#[test]
fn check_valid_and_invalid_files() {
    let good = tmp("good_lab.xml");
    let o = ratolab(&[
        "convert",
        &data("../../../session/tests/data/japan2000.txt"),
        &good.display().to_string(),
    ]);
    assert!(o.status.success(), "convert: {}", stderr(&o));
    let o = ratolab(&["check", &good.display().to_string()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains(": ok: lab"));
    let grid = good.with_file_name("good_grid.xml");
    assert!(grid.is_file(), "convert writes the grid next to the lab");
    let o = ratolab(&["check", &grid.display().to_string(), &data("bad_lab.xml")]);
    assert_eq!(o.status.code(), Some(1));
    let err = stderr(&o);
    assert!(err.contains("bad_lab.xml:"), "located error: {err}");
    let o = ratolab(&["check", &data("bad_mouse.txt")]);
    assert_eq!(o.status.code(), Some(1));
    let o = ratolab(&["check", "/nonexistent/file.xml"]);
    assert_eq!(o.status.code(), Some(1));
}

fn repo(rel: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
        .display()
        .to_string()
}

#[test]
fn every_shipped_maze_checks_and_every_manifest_entry_exists() {
    let dir = PathBuf::from(repo("mazes"));
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .map(|rd| {
            rd.filter_map(Result::ok)
                .map(|e| e.path())
                .filter(|p| p.is_file())
                .collect::<Vec<_>>()
        })
        .unwrap_or_default()
        .into_iter()
        .filter(|p| p.extension().is_some_and(|e| e == "xml" || e == "txt"))
        .map(|p| p.display().to_string())
        .collect();
    files.sort();
    assert!(
        files.len() >= 10,
        "mazes/ holds the shipped labs: {files:?}"
    );
    let mut args = vec!["check", "--quiet"];
    args.extend(files.iter().map(String::as_str));
    let o = ratolab(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    for m in ["mazes.json", "unreachable.json"] {
        let path = dir.join("manifests").join(m);
        let items: Value =
            serde_json::from_str(&std::fs::read_to_string(&path).unwrap_or_default())
                .unwrap_or(Value::Null);
        let items = items.as_array().cloned().unwrap_or_default();
        assert!(!items.is_empty(), "{m}");
        for it in items {
            for key in ["lab", "grid", "params"] {
                if let Some(rel) = it[key].as_str() {
                    assert!(dir.join("manifests").join(rel).is_file(), "{m}: {rel}");
                }
            }
        }
    }
}

#[test]
fn convert_normalises_a_lab() {
    let out = tmp("default-normalised.xml");
    let o = ratolab(&[
        "convert",
        &repo("mazes/default-lab.xml"),
        &out.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&out).unwrap_or_default();
    assert!(
        text.contains("<Lab") && text.contains("<Wall") && !text.contains("<Row"),
        "{text}"
    );
    let o = ratolab(&["check", &out.display().to_string()]);
    assert!(o.status.success(), "{}", stderr(&o));
}
