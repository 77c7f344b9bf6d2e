//! `ratolab score` (the course challenges' offline scorers) and `--scoring` on run / bench,
//! on the shipped course labs.

use std::path::PathBuf;
use std::process::{Command, Output};

fn ratolab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ratolab"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot start ratolab: {e}"))
}

fn course(rel: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../mazes/course")
        .join(rel)
        .display()
        .to_string()
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ratolab-score-{}", std::process::id()));
    std::fs::create_dir_all(&dir).ok();
    dir.join(name)
}

fn out(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn err(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

#[test]
fn the_sample_path_scores_one_with_both_rule_sets() {
    let (lab, grid, path) = (
        course("rmi-2122/C3-lab.xml"),
        course("rmi-2122/C3-grid.xml"),
        course("rmi-2122/pathC3.out"),
    );
    for rules in ["2021", "iris"] {
        let o = ratolab(&[
            "score", "planning", "--lab", &lab, "--grid", &grid, &path, "--rules", rules,
        ]);
        assert!(o.status.success(), "{}", err(&o));
        let text = out(&o);
        assert!(text.starts_with("Planning score: 1\n"), "{text}");
        assert!(
            text.contains(
                "38 steps, path length 76, optimum 76 (order 0 1 2 0), targets visited 3/3"
            ),
            "{text}"
        );
    }
}

#[test]
fn the_reference_map_scores_itself_and_a_bad_map_is_a_located_error() {
    let (lab, grid) = (
        course("rmi-2425/C2-lab.xml"),
        course("rmi-2425/C2-grid.xml"),
    );
    let o = ratolab(&[
        "score",
        "reference",
        "--lab",
        &lab,
        "--grid",
        &grid,
        "--scoring",
        "2",
    ]);
    assert!(o.status.success(), "{}", err(&o));
    let reference = out(&o);
    let marked = reference
        .chars()
        .filter(|c| !matches!(c, ' ' | '\n'))
        .count();
    let map = tmp("c2.map");
    std::fs::write(&map, &reference).unwrap();
    let map_s = map.display().to_string();
    let o = ratolab(&["score", "mapping", "--lab", &lab, "--grid", &grid, &map_s]);
    assert!(o.status.success(), "{}", err(&o));
    let first = out(&o);
    assert_eq!(
        first.lines().next(),
        Some(format!("mapping score:{}", 10 * marked).as_str())
    );
    assert!(first.contains("best shift: 0 rows, 0 columns"), "{first}");
    // The same with the written reference file instead of the lab.
    let ref_file = tmp("mapping.out");
    std::fs::write(&ref_file, &reference).unwrap();
    let o = ratolab(&[
        "score",
        "mapping",
        "--reference",
        &ref_file.display().to_string(),
        &map_s,
    ]);
    assert_eq!(out(&o), first);
    // One unknown character: located, exit 1.
    std::fs::write(&map, reference.replacen('X', "#", 1)).unwrap();
    let o = ratolab(&["score", "mapping", "--lab", &lab, "--grid", &grid, &map_s]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        err(&o).contains(".map:") && err(&o).contains("error: unknown character '#'"),
        "{}",
        err(&o)
    );
}

#[test]
fn malformed_paths_and_unknown_modes_are_reported() {
    let (lab, grid) = (
        course("rmi-2122/C3-lab.xml"),
        course("rmi-2122/C3-grid.xml"),
    );
    let path = tmp("bad-path.out");
    std::fs::write(&path, "0 0\n4 0\n").unwrap();
    let o = ratolab(&[
        "score",
        "planning",
        "--lab",
        &lab,
        "--grid",
        &grid,
        &path.display().to_string(),
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        err(&o).contains("bad-path.out:2:1: error: the step from 0 0 to 4 0 is not one cell long"),
        "{}",
        err(&o)
    );
    let o = ratolab(&[
        "run",
        "--lab",
        &lab,
        "--grid",
        &grid,
        "--scoring",
        "5",
        "--max-cycles",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(err(&o).contains("not implemented"), "{}", err(&o));
}

#[test]
fn run_with_scoring_3_scores_competitively_from_zero_penalties() {
    let (lab, grid, params) = (
        course("rmi-2425/C3-lab.xml"),
        course("rmi-2425/C3-grid.xml"),
        course("rmi-2425/C3-config.xml"),
    );
    let o = ratolab(&[
        "run",
        "--lab",
        &lab,
        "--grid",
        &grid,
        "--params",
        &params,
        "--scoring",
        "3",
        "--max-cycles",
        "20",
        "--json",
    ]);
    assert!(o.status.success(), "{}", err(&o));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // The agent lights VisitingLed on target 0 (the start): P = 0 − 100; mode 0 would
    // start from 100 + 100 · 3 and show 300.
    assert_eq!(v["score"], -100.0, "{v}");
}

#[test]
fn run_course_out_writes_the_reference_and_says_when_the_agent_hands_in_nothing() {
    let (lab, grid) = (
        course("rmi-2425/C2-lab.xml"),
        course("rmi-2425/C2-grid.xml"),
    );
    let dir = tmp("course-out");
    let dir_s = dir.display().to_string();
    let run = |agent: &str| {
        ratolab(&[
            "run",
            "--lab",
            &lab,
            "--grid",
            &grid,
            "--scoring",
            "2",
            "--max-cycles",
            "3",
            "--agent",
            agent,
            "--course-out",
            &dir_s,
        ])
    };
    // The 2016 profile takes no part in the course challenges: said, not scored.
    let o = run("paper");
    assert!(o.status.success(), "{}", err(&o));
    let reference = ratolab(&[
        "score",
        "reference",
        "--lab",
        &lab,
        "--grid",
        &grid,
        "--scoring",
        "2",
    ]);
    assert_eq!(
        std::fs::read_to_string(dir.join("mapping.out")).unwrap(),
        out(&reference)
    );
    assert!(
        err(&o).contains("the agent handed in no map"),
        "{}",
        err(&o)
    );
    // swift hands in its map so far (3 cycles: the start cell's surroundings), scored as
    // `ratolab score mapping` scores the file.
    let o = run("swift");
    assert!(o.status.success(), "{}", err(&o));
    let map = dir.join("agent-map.out");
    let text = std::fs::read_to_string(&map).unwrap();
    assert_eq!(text.lines().count(), 27);
    assert!(text.lines().all(|l| l.chars().count() == 55));
    assert_eq!(
        text.lines().nth(13).and_then(|l| l.chars().nth(27)),
        Some('I')
    );
    let scored = ratolab(&[
        "score",
        "mapping",
        "--lab",
        &lab,
        "--grid",
        &grid,
        &map.display().to_string(),
    ]);
    let line = out(&scored).lines().next().unwrap_or_default().to_string();
    assert!(line.starts_with("mapping score:"), "{line}");
    assert!(
        err(&o).contains(&format!("course: {line} (")),
        "{}",
        err(&o)
    );
}
