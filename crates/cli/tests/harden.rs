//! Issue 12's command reproductions as bounded tests of the `ratolab` binary: non-regular
//! files read through a bounded reader, stdout failures (`/dev/full`, a closed pipe) as exit
//! 1 instead of a panic, `--default-start-goal`, and one rule for `check` and `run`.

use std::io::Read;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn ratolab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ratolab"))
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("cannot start ratolab: {e}"))
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn repo(rel: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
        .display()
        .to_string()
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ratolab-harden-{}", std::process::id()));
    std::fs::create_dir_all(&dir).ok();
    dir.join(name)
}

/// A micromouse maze without S (as the 16 training mazes).
const NO_START: &str = "o---o---o\n|       |\no   o   o\n|     G |\no---o---o\n";

/// Item 3: `/dev/zero` grew to 4.9 GB; it is refused after reading 4 MiB + 1 byte.
#[test]
fn endless_files_are_cut_at_the_limit() {
    if !std::path::Path::new("/dev/zero").exists() {
        return;
    }
    let started = Instant::now();
    let o = ratolab(&["check", "/dev/zero"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("/dev/zero:1:1: error: the file is larger than the 4194304-byte limit"),
        "{}",
        stderr(&o)
    );
    let o = ratolab(&["run", "--lab", "/dev/zero"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(started.elapsed() < Duration::from_secs(20));
}

/// Item 3: a file given on a pipe (what `--lab <(…)` passes) is read, through the same bound.
#[test]
fn a_pipe_is_read_like_a_file() {
    let lab = std::fs::read(repo("mazes/default-lab.xml")).unwrap_or_default();
    let mut child = Command::new(env!("CARGO_BIN_EXE_ratolab"))
        .args(["check", "/dev/stdin"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start ratolab: {e}"));
    if let Some(mut stdin) = child.stdin.take() {
        use std::io::Write;
        stdin.write_all(&lab).ok();
    }
    let o = child.wait_with_output().unwrap_or_else(|e| panic!("{e}"));
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains(": ok: lab 'Default LAB'"));
}

/// Item 6: a full disk on stdout is `error: cannot write to stdout` and exit 1, for every
/// printing subcommand (was a panic, exit 101).
#[test]
fn a_full_stdout_is_an_error_not_a_panic() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return;
    };
    let lab = repo("mazes/default-lab.xml");
    let manifest = tmp("full-manifest.json");
    std::fs::write(&manifest, format!(r#"[{{"name":"d","lab":"{lab}"}}]"#)).ok();
    let manifest = manifest.display().to_string();
    let actions = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/default-step.jsonl");
    let actions = actions.display().to_string();
    let runs: Vec<Vec<&str>> = vec![
        vec!["run", "--agent", "reactive", "--json"],
        vec!["run", "--agent", "reactive"],
        vec!["run", "--list-agents"],
        vec!["check", &lab],
        vec!["convert", &lab, "-"],
        vec!["drive", "--actions", &actions],
        vec![
            "bench",
            "--manifest",
            &manifest,
            "--seeds",
            "1",
            "--agent",
            "reactive",
        ],
        vec!["serve", "--port", "0"],
        vec!["check", "--help"],
    ];
    for args in runs {
        let o = Command::new(env!("CARGO_BIN_EXE_ratolab"))
            .args(&args)
            .stdout(full.try_clone().unwrap_or_else(|e| panic!("{e}")))
            .output()
            .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        assert!(
            stderr(&o).contains("error: cannot write to stdout"),
            "{args:?}: {}",
            stderr(&o)
        );
        assert!(!stderr(&o).contains("panicked"), "{args:?}: {}", stderr(&o));
    }
}

/// Item 6: a reader that goes away (`| head -1`) ends the subcommand quietly with exit 1:
/// `drive` writes ~3 MB here, far more than a pipe buffers.
#[test]
fn a_closed_pipe_ends_quietly() {
    let actions = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/default-step.jsonl");
    let mut child = Command::new(env!("CARGO_BIN_EXE_ratolab"))
        .args(["drive", "--cycles", "20000", "--actions"])
        .arg(&actions)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot start ratolab: {e}"));
    if let Some(mut out) = child.stdout.take() {
        let mut first = [0u8; 64];
        out.read_exact(&mut first).ok();
        // Dropping `out` closes the pipe, as `head` does after its line.
    }
    let o = child.wait_with_output().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(stderr(&o), "", "quiet on a broken pipe");
}

/// Item 4: a training maze without S runs, checks and converts with `--default-start-goal`,
/// and the error without it names the flag.
#[test]
fn default_start_goal_flag() {
    let maze = tmp("no-start.txt");
    std::fs::write(&maze, NO_START).ok();
    let maze = maze.display().to_string();
    let o = ratolab(&["check", &maze]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains(":1:1: error: no start cell 'S'"),
        "{}",
        stderr(&o)
    );
    assert!(
        stderr(&o).contains("--default-start-goal"),
        "{}",
        stderr(&o)
    );
    let o = ratolab(&["run", "--lab", &maze, "--agent", "reactive", "--json"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(ratolab(&["check", "--default-start-goal", &maze])
        .status
        .success());
    let o = ratolab(&[
        "run",
        "--lab",
        &maze,
        "--default-start-goal",
        "--agent",
        "reactive",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = tmp("no-start_lab.xml").display().to_string();
    let o = ratolab(&["convert", "--default-start-goal", &maze, &out]);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// Item 4: `check` and `run` give the same verdict on the two inputs they disagreed on.
#[test]
fn check_and_run_agree() {
    let doctype = tmp("doctype-lab.xml");
    std::fs::write(
        &doctype,
        "<!DOCTYPE Lab [ <!ENTITY x \">\"> ]>\n<Lab Width=\"2\" Height=\"2\"><Target X=\"1\" Y=\"1\"/></Lab>",
    )
    .ok();
    let params = tmp("wrapped-params.xml");
    std::fs::write(&params, "<Config><Parameters SimTime=\"10\"/></Config>").ok();
    let (doctype, params) = (doctype.display().to_string(), params.display().to_string());
    let checked = ratolab(&["check", &doctype]);
    let ran = ratolab(&["run", "--agent", "reactive", "--lab", &doctype]);
    assert_eq!(
        (checked.status.code(), ran.status.code()),
        (Some(1), Some(1))
    );
    let first = |o: &Output| stderr(o).lines().next().unwrap_or("").to_string();
    assert_eq!(first(&checked), first(&ran));
    assert!(
        first(&ran).contains(":1:1: error: a <!DOCTYPE> is not accepted"),
        "{}",
        first(&ran)
    );
    let checked = ratolab(&["check", &params]);
    let ran = ratolab(&["run", "--agent", "reactive", "--params", &params]);
    assert_eq!(
        (checked.status.code(), ran.status.code()),
        (Some(1), Some(1))
    );
}

/// Item 5: meaningless parameters are located errors for `run` and `check` alike, and a
/// start inside a wall is a located warning before the run.
#[test]
fn meaningless_values_and_bad_starts_are_reported() {
    let params = tmp("bad-params.xml");
    std::fs::write(
        &params,
        "<Parameters MotorsNoise=\"1e9\" ObstacleNoise=\"-1\"/>",
    )
    .ok();
    let params = params.display().to_string();
    let o = ratolab(&["run", "--agent", "reactive", "--params", &params, "--json"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("MotorsNoise=\"1e9\": at most 100"),
        "{}",
        stderr(&o)
    );
    assert!(
        stderr(&o).contains("ObstacleNoise=\"-1\": a noise level"),
        "{}",
        stderr(&o)
    );
    assert_eq!(ratolab(&["check", &params]).status.code(), Some(1));
    let grid = tmp("in-wall-grid.xml");
    // (6, 6) is inside a wall of the default lab (the wall line below the start row).
    std::fs::write(
        &grid,
        "<Grid>\n<Position X=\"6\" Y=\"6\" Dir=\"0\"/></Grid>",
    )
    .ok();
    let grid = grid.display().to_string();
    let o = ratolab(&[
        "run",
        "--agent",
        "reactive",
        "--grid",
        &grid,
        "--max-cycles",
        "5",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o)
            .contains("in-wall-grid.xml:2:1: warning: start 1 at (6.00, 6.00) lies inside wall"),
        "{}",
        stderr(&o)
    );
}

/// Item 8: `check` warns about a walled-off goal (the issue's `001-anomaly-test`).
#[test]
fn check_warns_about_a_walled_off_goal() {
    let maze = repo("../shared/micromouse/classic/001-anomaly-test.txt");
    let maze = if std::path::Path::new(&maze).is_file() {
        maze
    } else {
        let local = tmp("walled-off.txt");
        std::fs::write(
            &local,
            "o---o---o---o\n| S |     G |\no   o   o   o\n|   |       |\no---o---o---o\n",
        )
        .ok();
        local.display().to_string()
    };
    let o = ratolab(&["check", &maze]);
    assert!(
        o.status.success(),
        "a warning, not an error: {}",
        stderr(&o)
    );
    assert!(
        stderr(&o).contains("warning: target 1 at"),
        "{}",
        stderr(&o)
    );
    assert!(
        stderr(&o).contains("cannot be reached from start 1"),
        "{}",
        stderr(&o)
    );
}

/// Item 9: `--max-cycles` caps a run, `--events` streams the trace to its file, and SimTime
/// beyond 10 000 000 cycles is refused.
#[test]
fn long_runs_are_capped_and_stream_their_events() {
    let untimed = tmp("untimed-params.xml");
    std::fs::write(&untimed, "<Parameters SimTime=\"0\"/>").ok();
    let untimed = untimed.display().to_string();
    let events = tmp("events.jsonl");
    let o = ratolab(&[
        "run",
        "--agent",
        "reactive",
        "--params",
        &untimed,
        "--max-cycles",
        "1500",
        "--json",
        "--events",
        &events.display().to_string(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value =
        serde_json::from_str(String::from_utf8_lossy(&o.stdout).trim()).unwrap_or_default();
    assert_eq!(v["cycles_simulated"], 1500);
    let text = std::fs::read_to_string(&events).unwrap_or_default();
    assert!(text.lines().count() > 2, "{text}");
    for line in text.lines() {
        let e: serde_json::Value = serde_json::from_str(line).unwrap_or_default();
        assert!(e["cycle"].as_u64().is_some_and(|c| c <= 1500), "{line}");
    }
    let huge = tmp("huge-params.xml");
    std::fs::write(&huge, "<Parameters SimTime=\"4294967295\"/>").ok();
    let o = ratolab(&["run", "--params", &huge.display().to_string()]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("at most 10000000 cycles"),
        "{}",
        stderr(&o)
    );
    assert_eq!(
        ratolab(&["run", "--max-cycles", "0"]).status.code(),
        Some(2)
    );
    let o = ratolab(&[
        "run",
        "--agent",
        "reactive",
        "--events",
        "/nonexistent/dir/e.jsonl",
    ]);
    assert_eq!(
        o.status.code(),
        Some(1),
        "an unwritable --events path fails before the run"
    );
}
