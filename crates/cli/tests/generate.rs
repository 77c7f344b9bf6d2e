//! `ratolab generate`: files written, parse back to the generated maze, deterministic, errors.

use std::process::Command;

use rato_sim::edit::EditMaze;
use rato_sim::format::{parse_grid, parse_lab, parse_micromouse, MicromouseOptions};
use rato_sim::generate::{generate, GenerateOptions};

fn ratolab(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_ratolab"))
        .args(args)
        .output()
        .expect("run ratolab")
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("ratolab-generate-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn writes_lab_and_grid_that_read_back_as_the_generated_maze() {
    let dir = tmp("ok");
    let out = dir.to_str().unwrap();
    let o = ratolab(&[
        "generate",
        "--width",
        "9",
        "--height",
        "6",
        "--loops",
        "0.2",
        "--seed",
        "5",
        "--out",
        out,
        "--micromouse",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let lab_text = std::fs::read_to_string(dir.join("generated-9x6-s5_lab.xml")).unwrap();
    let grid_text = std::fs::read_to_string(dir.join("generated-9x6-s5_grid.xml")).unwrap();
    let lab = parse_lab("lab", &lab_text).unwrap().value;
    let grid = parse_grid("grid", &grid_text).unwrap().value;
    let want = generate(GenerateOptions {
        cols: 9,
        rows: 6,
        loops: 0.2,
        seed: 5,
    })
    .unwrap();
    assert_eq!(lab, want.to_lab());
    assert_eq!(grid, want.to_grid());
    assert_eq!(EditMaze::from_lab(&lab, &grid), want);
    let mm = std::fs::read_to_string(dir.join("generated-9x6-s5.txt")).unwrap();
    let from_mm = parse_micromouse("mm", &mm, &MicromouseOptions::default())
        .unwrap()
        .value;
    assert_eq!(
        EditMaze::from_lab(&from_mm.lab, &grid).lattice,
        want.lattice,
        "micromouse text keeps the walls"
    );
    let again = tmp("again");
    let o = ratolab(&[
        "generate",
        "--width",
        "9",
        "--height",
        "6",
        "--loops",
        "0.2",
        "--seed",
        "5",
        "--out",
        again.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert_eq!(
        std::fs::read_to_string(again.join("generated-9x6-s5_lab.xml")).unwrap(),
        lab_text
    );
    let _ = std::fs::remove_dir_all(dir);
    let _ = std::fs::remove_dir_all(again);
}

#[test]
fn bad_options_are_usage_errors() {
    let dir = tmp("bad");
    let o = ratolab(&["generate", "--width", "0", "--out", dir.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("cells"));
    let o = ratolab(&["generate", "--loops", "2", "--out", dir.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!dir.exists(), "nothing written on error");
}
