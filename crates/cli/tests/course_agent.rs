//! Golden runs of the pathfinder (`swift`) on one lab per course challenge, seed 1: the
//! official offline score of the map or path it hands in (`run --course-out`), which must
//! also meet the targets (C2 ≥ 95 % of the perfect map's score, C3/C4 ≥ 0.95).
//! Small labs and the short practice editions keep them cheap (a few seconds in debug).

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

/// `ratolab run` on a course preset's lab, grid and parameters (files of `year`) in scoring
/// `mode`, seed 1, with `extra` options.
fn run_preset(year: &str, files: [&str; 3], mode: &str, extra: &[&str]) -> std::process::Output {
    let [lab, grid, params] = files.map(|f| course(&format!("{year}/{f}")));
    let mut args = vec![
        "run",
        "--lab",
        &lab,
        "--grid",
        &grid,
        "--params",
        &params,
        "--scoring",
        mode,
        "--seed",
        "1",
    ];
    args.extend_from_slice(extra);
    ratolab(&args)
}

/// Runs `swift` on the preset with `--course-out` and returns the score it printed, the
/// reference's own score (the maximum) and the files' directory.
fn run(year: &str, lab: &str, grid: &str, params: &str, mode: &str) -> (f64, f64, PathBuf) {
    let dir = std::env::temp_dir().join(format!(
        "ratolab-course-agent-{}-{year}-{lab}",
        std::process::id()
    ));
    let dir_s = dir.display().to_string();
    let o = run_preset(year, [lab, grid, params], mode, &["--course-out", &dir_s]);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "{err}");
    let number = |text: &str, key: &str| -> f64 {
        let at = text
            .find(key)
            .unwrap_or_else(|| panic!("no {key:?} in {text}"));
        text[at + key.len()..]
            .trim_start()
            .split(|c: char| c.is_whitespace() || c == '(')
            .next()
            .and_then(|v| v.parse().ok())
            .unwrap_or_else(|| panic!("no number after {key:?} in {text}"))
    };
    let (key, reference) = if mode == "2" {
        ("mapping score:", "mapping.out")
    } else {
        ("Planning score:", "planning.out")
    };
    let score = number(&err, key);
    let max = if mode == "2" {
        let r = dir.join(reference).display().to_string();
        let (lab, grid) = (
            course(&format!("{year}/{lab}")),
            course(&format!("{year}/{grid}")),
        );
        let o = ratolab(&["score", "mapping", "--lab", &lab, "--grid", &grid, &r]);
        number(&String::from_utf8_lossy(&o.stdout), key)
    } else {
        1.0
    };
    (score, max, dir)
}

#[test]
fn c2_the_map_it_hands_in_scores_as_the_perfect_map() {
    let (score, max, dir) = run(
        "rmi-2122",
        "C2-lab-min.xml",
        "C2-grid.xml",
        "C2-config-min.xml",
        "2",
    );
    assert_eq!((score, max), (370.0, 370.0));
    let map = std::fs::read_to_string(dir.join("agent-map.out")).unwrap_or_default();
    assert_eq!(map.lines().count(), 27);
}

#[test]
fn c3_the_tour_it_hands_in_is_optimal() {
    let (score, _, dir) = run(
        "rmi-2122",
        "C3-lab-min.xml",
        "C3-grid.xml",
        "C3-config-min.xml",
        "3",
    );
    assert_eq!(score, 1.0);
    let path = std::fs::read_to_string(dir.join("agent-path.out")).unwrap_or_default();
    assert_eq!(path.lines().next(), Some("0 0"));
    assert_eq!(path.lines().last(), Some("0 0"));
}

#[test]
fn c4_without_gps_the_tour_is_optimal_too() {
    let (score, _, _) = run(
        "rmi-2425",
        "C4-lab.xml",
        "C4-grid.xml",
        "C4-config.xml",
        "3",
    );
    assert_eq!(score, 1.0);
}

/// Runs `swift` on a preset with `--json` and returns the run's statistics.
fn run_json(year: &str, lab: &str, grid: &str, params: &str, mode: &str) -> String {
    let o = run_preset(year, [lab, grid, params], mode, &["--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// A number field of a one-line JSON object.
fn field(json: &str, key: &str) -> f64 {
    let k = format!("\"{key}\":");
    let at = json
        .find(&k)
        .unwrap_or_else(|| panic!("no {key} in {json}"))
        + k.len();
    json[at..]
        .split([',', '}'])
        .next()
        .and_then(|v| v.trim().parse().ok())
        .unwrap_or_else(|| panic!("{key} is not a number in {json}"))
}

#[test]
fn c1_laps_without_a_compass_and_without_a_collision() {
    // No compass, no GPS: the heading is integrated and kept by wall alignment. The whole
    // SimTime (5000 cycles) of laps: about 7.8 laps of the 38-cell loop, +10 a cell.
    let json = run_json(
        "rmi-2122",
        "C1-lab.xml",
        "C1-grid.xml",
        "C1-config.xml",
        "1",
    );
    assert_eq!(field(&json, "collisions"), 0.0, "{json}");
    let score = field(&json, "score");
    assert!(score >= 2800.0, "{json}");
    assert_eq!(field(&json, "cycles_simulated"), 5000.0);
}
