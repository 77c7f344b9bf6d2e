//! `ratolab bench` and `bench merge`: the bench file's fields, shards + merge = one bench, seed
//! and output checks before any run, duplicate names, the exit rule. Cheap: a 4 × 4-cell
//! micromouse maze (`tests/data/tiny_mouse.txt`, 750 cycles of SimTime), the seed paper's
//! profile (fast in debug builds), a few hundred cycles.

use std::path::{Path, PathBuf};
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
    let dir = std::env::temp_dir().join(format!("ratolab-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).ok();
    dir.join(name)
}

fn s(p: &Path) -> String {
    p.display().to_string()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The lines of a bench file, parsed.
fn lines(path: &Path) -> Vec<Value> {
    std::fs::read_to_string(path)
        .unwrap_or_default()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap_or(Value::Null))
        .collect()
}

fn of_type<'a>(lines: &'a [Value], kind: &str) -> Vec<&'a Value> {
    lines.iter().filter(|l| l["type"] == kind).collect()
}

/// A manifest of the tiny maze under two names.
fn two_maze_manifest() -> PathBuf {
    let m = tmp("two.json");
    let lab = data("tiny_mouse.txt");
    std::fs::write(
        &m,
        format!(r#"[{{"name":"a","lab":"{lab}"}},{{"name":"b","lab":"{lab}"}}]"#),
    )
    .ok();
    m
}

const AGENT: [&str; 2] = ["--agent", "paper"];

#[test]
fn the_bench_file_has_every_field_and_sane_values() {
    let (json, md) = (tmp("smoke.json"), tmp("smoke.md"));
    let mut args = vec!["bench", "--seeds", "2", "--json", "", "--markdown", ""];
    let (j, m) = (s(&json), s(&md));
    args[4] = &j;
    args[6] = &m;
    let lab = data("tiny_mouse.txt");
    args.push(&lab);
    args.extend(AGENT);
    let o = ratolab(&args);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    for col in [
        "ratio p90",
        "to FINISHED",
        "mapped",
        "step µs",
        "p99.9 µs",
        "max µs",
    ] {
        assert!(out.contains(col), "{col}: {out}");
    }
    let l = lines(&json);
    assert_eq!(l.first().map(|h| h["type"].clone()), Some("bench".into()));
    assert_eq!(l[0]["runs_in_file"], 2);
    assert_eq!(l[0]["mazes"][0]["lab"], lab.as_str());
    let runs = of_type(&l, "run");
    assert_eq!(runs.len(), 2);
    for r in runs {
        assert_eq!(r["lab"], lab.as_str(), "the lab path is kept");
        assert_eq!(r["final_state"], "FINISHED", "{r}");
        let cycles = r["cycles_simulated"].as_u64().unwrap_or(0);
        let finished = r["finished_cycle"].as_u64().unwrap_or(u64::MAX);
        assert!(finished > 0 && finished <= cycles, "{r}");
        assert!(r["return_ratio"].as_f64().unwrap_or(0.0) >= 1.0, "{r}");
        let share = r["exploration_share"].as_f64().unwrap_or(-1.0);
        assert!(share > 0.2 && share <= 1.0, "{r}");
        let area = r["reachable_area"].as_f64().unwrap_or(0.0);
        assert!(
            area > 40.0 && area < 64.0,
            "8 × 8 units minus walls: {area}"
        );
        let f = |k: &str| r[k].as_f64().unwrap_or(-1.0);
        let (med, p999, max) = (f("step_us_median"), f("step_us_p999"), f("step_us_max"));
        assert!(
            med > 0.0 && med <= p999 && p999 <= max,
            "{med} {p999} {max}"
        );
        let steps: u64 = r["step_ns"]["buckets"]
            .as_array()
            .map(|b| b.iter().map(|c| c[1].as_u64().unwrap_or(0)).sum())
            .unwrap_or(0);
        assert_eq!(
            steps,
            cycles + 1,
            "one step per cycle plus the Time-0 answer"
        );
    }
    let sum = of_type(&l, "summary");
    assert_eq!(sum.len(), 1);
    let t = &sum[0]["total"];
    for key in [
        "return_ratio",
        "return_ratio_p90",
        "median_finished_cycle",
        "exploration_share",
        "step_us_median",
        "step_us_p999",
        "step_us_max",
    ] {
        assert!(t[key].as_f64().is_some_and(|v| v > 0.0), "{key}: {t}");
    }
    assert_eq!(sum[0]["complete"], true);
    let md = std::fs::read_to_string(&md).unwrap_or_default();
    assert!(
        md.starts_with("| maze |") && md.contains("ratio p90"),
        "{md}"
    );
}

/// Removes what differs between two benches of the same runs (times, the file's own shard).
fn untimed(mut v: Value) -> Value {
    if let Some(o) = v.as_object_mut() {
        for k in [
            "wall_ms",
            "step_us_median",
            "step_us_p999",
            "step_us_max",
            "step_ns",
        ] {
            o.remove(k);
        }
        for (_, x) in o.iter_mut() {
            *x = untimed(x.take());
        }
    } else if let Some(a) = v.as_array_mut() {
        for x in a.iter_mut() {
            *x = untimed(x.take());
        }
    }
    v
}

#[test]
fn shards_merged_equal_the_unsharded_bench() {
    let manifest = s(&two_maze_manifest());
    let common = |json: &str, extra: &[&str]| {
        let mut a = vec![
            "bench",
            "--manifest",
            &manifest,
            "--seeds",
            "3",
            "--max-cycles",
            "120",
            "--json",
            json,
        ];
        a.extend(AGENT);
        a.extend(extra);
        let o = ratolab(&a);
        assert!(o.status.success(), "{extra:?}: {}", stderr(&o));
    };
    let whole = s(&tmp("whole.json"));
    common(&whole, &[]);
    let shards: Vec<String> = (1..=4)
        .map(|k| s(&tmp(&format!("shard{k}.json"))))
        .collect();
    for (k, f) in shards.iter().enumerate() {
        common(f, &["--shard", &format!("{}/4", k + 1)]);
    }
    assert_eq!(
        of_type(&lines(Path::new(&shards[3])), "run").len(),
        1,
        "6 runs over 4 shards"
    );
    let merged = tmp("merged.json");
    let mut a = vec!["bench", "merge"];
    a.extend(shards.iter().map(String::as_str));
    let m = s(&merged);
    a.extend(["--json", &m]);
    let o = ratolab(&a);
    assert!(o.status.success(), "{}", stderr(&o));
    let (w, g) = (lines(Path::new(&whole)), lines(&merged));
    let summary = |l: &[Value]| untimed(of_type(l, "summary")[0].clone());
    assert_eq!(summary(&w), summary(&g));
    let mut runs_w: Vec<Value> = of_type(&w, "run")
        .into_iter()
        .cloned()
        .map(untimed)
        .collect();
    runs_w.sort_by_key(|r| r["index"].as_u64());
    let runs_g: Vec<Value> = of_type(&g, "run")
        .into_iter()
        .cloned()
        .map(untimed)
        .collect();
    assert_eq!(runs_w, runs_g, "merged runs in run-list order");
    // Overlapping shards and other settings are refused.
    let o = ratolab(&["bench", "merge", &shards[0], &whole]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("overlapping"), "{}", stderr(&o));
    let other = s(&tmp("other.json"));
    common(&other, &["--shard", "1/4", "--first-seed", "7"]);
    let o = ratolab(&["bench", "merge", &shards[1], &other]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("not the same benchmark"),
        "{}",
        stderr(&o)
    );
    // An interrupted file (half a last line) still merges, reported incomplete.
    let text = std::fs::read_to_string(&whole).unwrap_or_default();
    let cut = tmp("cut.json");
    let keep: Vec<&str> = text.lines().take(4).collect();
    std::fs::write(
        &cut,
        format!("{}\n{{\"type\":\"run\",\"ind", keep.join("\n")),
    )
    .ok();
    let o = ratolab(&["bench", "merge", &s(&cut)]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("truncated") && stderr(&o).contains("missing"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn bad_seeds_shards_and_outputs_fail_before_any_run() {
    let lab = data("tiny_mouse.txt");
    for (args, code, says) in [
        (vec!["--seeds", "18446744073709551615"], 2, "1..=1000000"),
        (vec!["--seeds", "0"], 2, "1..=1000000"),
        (
            vec!["--first-seed", "18446744073709551615", "--seeds", "2"],
            2,
            "would pass",
        ),
        (vec!["--shard", "0/3"], 2, "numbered from 1"),
        (vec!["--shard", "4/3"], 2, "between 1 and 3"),
        (
            vec!["--json", "/nonexistent/dir/b.json"],
            1,
            "/nonexistent/dir/b.json",
        ),
        (
            vec!["--markdown", "/nonexistent/dir/b.md"],
            1,
            "/nonexistent/dir/b.md",
        ),
        (vec!["--agent", "no-such-agent"], 2, "unknown agent"),
    ] {
        let mut a = vec!["bench", lab.as_str()];
        a.extend(&args);
        let o = ratolab(&a);
        assert_eq!(o.status.code(), Some(code), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(says), "{args:?}: {}", stderr(&o));
        assert!(o.stdout.is_empty(), "{args:?}: nothing ran");
    }
    let m = tmp("dup.json");
    std::fs::write(
        &m,
        format!(r#"[{{"name":"x","lab":"{lab}"}},{{"name":"x","lab":"{lab}"}}]"#),
    )
    .ok();
    let o = ratolab(&["bench", "--manifest", &s(&m)]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("'x' is used twice"), "{}", stderr(&o));
}

#[test]
fn the_exit_status_follows_the_documented_rule() {
    let lab = data("tiny_mouse.txt");
    let base = ["bench", lab.as_str(), "--seeds", "1", "--max-cycles", "30"];
    // 30 cycles: the run does not succeed, but it was done.
    let mut a = base.to_vec();
    a.extend(AGENT);
    let o = ratolab(&a);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    a.push("--fail-on-unsuccessful");
    let o = ratolab(&a);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    // A bad file: exit 1, the good maze's runs are still in the bench file.
    let json = tmp("bad.json");
    let (j, bad) = (s(&json), data("bad_mouse.txt"));
    let mut a = base.to_vec();
    a.extend(AGENT);
    a.extend([bad.as_str(), "--json", &j]);
    let o = ratolab(&a);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("bad_mouse.txt"), "{}", stderr(&o));
    let l = lines(&json);
    assert_eq!(of_type(&l, "run").len(), 1);
    assert_eq!(of_type(&l, "failed").len(), 1);
    // A maze without S and G is a bad file, unless the classic default is asked for.
    let plain = tmp("no_start_goal.txt");
    let text = std::fs::read_to_string(&lab).unwrap_or_default();
    std::fs::write(&plain, text.replace(['S', 'G'], " ")).ok();
    let p = s(&plain);
    let mut a = vec!["bench", p.as_str(), "--seeds", "1", "--max-cycles", "30"];
    a.extend(AGENT);
    assert_eq!(ratolab(&a).status.code(), Some(1));
    a.push("--default-start-goal");
    let o = ratolab(&a);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let help = ratolab(&["bench", "--help"]);
    let text = String::from_utf8_lossy(&help.stdout);
    assert!(
        text.contains("Exit status: 0 when every run was done"),
        "{text}"
    );
    assert!(ratolab(&["bench", "merge", "--help"]).status.success());
}

#[test]
fn several_agents_print_their_tables_and_the_side_by_side_difference() {
    let maze = data("tiny_mouse.txt");
    let o = ratolab(&[
        "bench",
        &maze,
        "--agent",
        "paper",
        "--agent",
        "reactive",
        "--seeds",
        "1",
        "--max-cycles",
        "200",
        "--jobs",
        "1",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("agent paper, 1 runs") && out.contains("agent reactive, 1 runs"),
        "{out}"
    );
    let side = out
        .split("side by side")
        .nth(1)
        .unwrap_or_else(|| panic!("no side-by-side table: {out}"));
    assert!(
        side.contains("paper success%") && side.contains("Δ reactive arrival"),
        "{side}"
    );
    assert!(side.lines().any(|l| l.starts_with("total")), "{side}");
    // Files hold one agent's runs.
    let json = tmp("two-agents.json");
    let o = ratolab(&[
        "bench",
        &maze,
        "--agent",
        "paper",
        "--agent",
        "reactive",
        "--json",
        &s(&json),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("take one --agent"), "{}", stderr(&o));
    assert!(!json.exists(), "nothing is written before the usage error");
}
