//! Measures the time-travel figures of issue 14 natively: keyframe size (live heap bytes each
//! checkpoint adds, counted by a `cap` allocator as the browser's module does), the keyframes
//! and bytes kept under the budget, and the time of random jumps (each followed by one cycle
//! back, as ← does) with their median and maximum.
//!
//! `cargo run --release -p rato-session --example timeline -- LAB [GRID [PARAMS]] [--agent NAME]
//! [--seed N] [--interval N] [--split-ms X] [--budget-mb M] [--near-mb M] [--no-clock]
//! [--jumps N] [--max-cycles N] [--refine]` (`--no-clock`: keyframes by cycles, as without a
//! clock; `--refine`: re-place the keyframes after the run, as the worker does while idle).
//! (LAB: Lab XML or micromouse text, e.g. `../shared/micromouse/halfsize/japan2010hef.txt`).

use std::alloc::System;
use std::process::ExitCode;
use std::sync::OnceLock;
use std::time::Instant;

use cap::Cap;
use rato_session::timeline::TimelineOptions;
use rato_session::{Session, SessionOptions, Timeline};
use rato_sim::format;

#[global_allocator]
static ALLOC: Cap<System> = Cap::new(System, usize::MAX);

fn live() -> usize {
    ALLOC.allocated()
}

/// Milliseconds since the first call (the timeline's clock, as `performance.now` in the page).
fn now_ms() -> f64 {
    static START: OnceLock<Instant> = OnceLock::new();
    START.get_or_init(Instant::now).elapsed().as_secs_f64() * 1e3
}

fn stats(mut xs: Vec<f64>) -> (f64, f64) {
    xs.sort_by(f64::total_cmp);
    match xs.last() {
        Some(&max) => (xs[xs.len() / 2], max),
        None => (0.0, 0.0),
    }
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), String> {
    let mut files = Vec::new();
    let (mut agent, mut seed, mut interval, mut budget_mb, mut jumps) = (
        rato_session::agents::DEFAULT_AGENT.to_string(),
        1u64,
        100u32,
        64usize,
        200u32,
    );
    let mut max_cycles = None;
    let mut refine = false;
    let (mut split_ms, mut near_mb, mut clock) =
        (TimelineOptions::default().split_ms, 8usize, true);
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        let mut value = || it.next().ok_or(format!("{a} needs a value"));
        let num = |v: String| v.parse::<u64>().map_err(|e| format!("{a} {v}: {e}"));
        match a.as_str() {
            "--agent" => agent = value()?,
            "--seed" => seed = num(value()?)?,
            "--interval" => interval = num(value()?)? as u32,
            "--budget-mb" => budget_mb = num(value()?)? as usize,
            "--near-mb" => near_mb = num(value()?)? as usize,
            "--split-ms" => {
                let v = value()?;
                split_ms = v.parse().map_err(|e| format!("{a} {v}: {e}"))?;
            }
            "--no-clock" => clock = false,
            "--refine" => refine = true,
            "--jumps" => jumps = num(value()?)? as u32,
            "--max-cycles" => max_cycles = Some(num(value()?)? as u32),
            f if f.starts_with("--") => return Err(format!("unknown option {f}")),
            f => files.push(f.to_string()),
        }
    }
    let lab = files
        .first()
        .ok_or("usage: timeline LAB [GRID [PARAMS]] [options]")?;
    let read = |p: &String| std::fs::read_to_string(p).map_err(|e| format!("{p}: {e}"));
    let lab_text = read(lab)?;
    let (grid_text, params_text) = (
        files.get(1).map(read).transpose()?,
        files.get(2).map(read).transpose()?,
    );
    let grid = files
        .get(1)
        .zip(grid_text.as_deref())
        .map(|(f, t)| (f.as_str(), t));
    let params = files
        .get(2)
        .zip(params_text.as_deref())
        .map(|(f, t)| (f.as_str(), t));
    let maze = format::load_maze(lab, &lab_text, grid, params)
        .map_err(|e| e.to_string())?
        .value;
    let options = TimelineOptions {
        interval,
        split_ms,
        budget_bytes: budget_mb * 1024 * 1024,
        near_bytes: near_mb * 1024 * 1024,
        ..TimelineOptions::default()
    };
    let name = agent.clone();
    let build = move || {
        let opts = SessionOptions {
            max_cycles,
            ..SessionOptions::default()
        };
        Session::from_names(maze.clone(), seed, &[name.as_str()], opts)
    };
    let before = live();
    let t0 = Instant::now();
    let mut t = Timeline::new(Box::new(build), options, Some(live)).map_err(|e| e.to_string())?;
    if clock {
        t.set_clock(now_ms);
    }
    let mut sizes = Vec::new();
    let mut last = (t.keyframe_count(), t.keyframe_bytes());
    while !t.session().is_over() {
        t.step();
        let now = (t.keyframe_count(), t.keyframe_bytes());
        if now.0 == last.0 + 1 {
            sizes.push(now.1 - last.1);
        }
        last = now;
    }
    let run_ms = t0.elapsed().as_secs_f64() * 1e3;
    if refine {
        // As the worker does while the page is idle: slices of 8 ms until there is no more.
        let (r0, gap0) = (Instant::now(), t.max_gap_cost());
        let mut slices = 0;
        while t.refine(8.0).map_err(|e| e.to_string())? {
            slices += 1;
        }
        println!(
            "refined        dearest gap {gap0:.1} -> {:.1} in {slices} slices, {:.0} ms",
            t.max_gap_cost(),
            r0.elapsed().as_secs_f64() * 1e3
        );
    }
    let end = t.horizon();
    let first = sizes.first().copied().unwrap_or(0);
    sizes.sort_unstable();
    if sizes.is_empty() {
        sizes.push(0);
    }
    let mb = |b: usize| b as f64 / (1024.0 * 1024.0);
    println!("run            {lab} agent {agent} seed {seed}: {end} cycles in {run_ms:.0} ms");
    println!(
        "keyframe bytes first {:.2} MB, median {:.2} MB, max {:.2} MB ({} measured: those that did not thin the store)",
        mb(first),
        mb(sizes[sizes.len() / 2]),
        mb(sizes[sizes.len() - 1]),
        sizes.len()
    );
    let unit = if clock { "ms" } else { "cycles" };
    println!(
        "kept           {} keyframes, {:.1} MB = {} bytes (budget {budget_mb} MB = {} bytes, {near_mb} MB of it near the shown cycle), widest gap {} cycles, dearest gap {:.1} {unit} to re-simulate",
        t.keyframe_count(),
        mb(t.keyframe_bytes()),
        t.keyframe_bytes(),
        budget_mb * 1024 * 1024,
        t.interval(),
        t.max_gap_cost()
    );
    println!(
        "run cost       {:.0} {unit} in all (each cycle timed once, when first computed)",
        t.costs().between(0, end)
    );
    println!(
        "heap           {:.1} MB live in all (timeline, session, maze)",
        mb(live().saturating_sub(before))
    );
    // Deterministic pseudo-random jump targets (SplitMix64).
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let (mut times, mut backs) = (Vec::new(), Vec::new());
    for _ in 0..jumps {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        let target = ((z ^ (z >> 31)) % (u64::from(end) + 1)) as u32;
        let j0 = Instant::now();
        t.seek(target).map_err(|e| e.to_string())?;
        times.push(j0.elapsed().as_secs_f64() * 1e3);
        let j1 = Instant::now();
        t.seek(target.saturating_sub(1))
            .map_err(|e| e.to_string())?;
        backs.push(j1.elapsed().as_secs_f64() * 1e3);
    }
    if jumps > 0 {
        let ((m, x), (bm, bx)) = (stats(times), stats(backs));
        println!(
            "jumps          {jumps}: median {m:.1} ms, max {x:.1} ms; one cycle back after each: median {bm:.1} ms, max {bx:.1} ms (native; {} near keyframes held)",
            t.near_count()
        );
    }
    Ok(())
}
