//! The browser's loop, natively (issue 13's throughput goal: ≥ 20 000 cycles/s at max speed
//! with the recommended agent on far-target and unreachable-target): a `Timeline` (what
//! `rato-wasm`'s `Sim` steps) run to the end with the default agent and with the `reactive`
//! fixture (≈ the simulator alone), and the views the worker builds once per drawn frame
//! (`frame`, `summary`, `digest`, the history) and a keyframe (`checkpoint`), on a run in
//! progress.

use criterion::{criterion_group, criterion_main, Criterion};
use rato_session::agents::{DEFAULT_AGENT, REACTIVE};
use rato_session::{Session, SessionOptions, Timeline, TimelineOptions};
use rato_sim::format::{load_maze, Maze};

fn maze(name: &str) -> Maze {
    let read = |f: &str| std::fs::read_to_string(format!("../../mazes/{name}-{f}.xml")).ok();
    let lab = read("lab").unwrap_or_else(|| panic!("mazes/{name}-lab.xml"));
    let (grid, params) = (read("grid"), read("params"));
    let loaded = load_maze(
        "lab.xml",
        &lab,
        grid.as_deref().map(|t| ("grid.xml", t)),
        params.as_deref().map(|t| ("params.xml", t)),
    );
    match loaded {
        Ok(m) => m.value,
        Err(e) => panic!("{e}"),
    }
}

fn timeline(maze: &Maze, agent: &'static str) -> Timeline {
    let m = maze.clone();
    let build = move || Session::from_names(m.clone(), 1, &[agent], SessionOptions::default());
    match Timeline::new(Box::new(build), TimelineOptions::default(), None) {
        Ok(t) => t,
        Err(e) => panic!("{e}"),
    }
}

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("browser_run");
    g.sample_size(10);
    for name in ["far-target", "unreachable-target"] {
        let m = maze(name);
        for agent in [DEFAULT_AGENT, REACTIVE] {
            g.bench_function(format!("{name}_{agent}_timeline_to_end"), |b| {
                b.iter(|| {
                    let mut t = timeline(&m, agent);
                    while t.step_n(1) == 1 {}
                    t.session().time()
                })
            });
        }
        // Without the timeline (no keyframes, no replay digests): what the keyframes cost.
        g.bench_function(format!("{name}_{DEFAULT_AGENT}_session_to_end"), |b| {
            b.iter(|| {
                let options = SessionOptions::default();
                let mut s = match Session::from_names(m.clone(), 1, &[DEFAULT_AGENT], options) {
                    Ok(s) => s,
                    Err(e) => panic!("{e}"),
                };
                s.run_to_end();
                s.time()
            })
        });
    }
    g.finish();
    let mut t = timeline(&maze("far-target"), DEFAULT_AGENT);
    t.step_n(1500);
    let s = t.session();
    let mut v = c.benchmark_group("browser_views");
    v.bench_function("frame_far_target_1500", |b| b.iter(|| s.frame()));
    v.bench_function("summary_far_target_1500", |b| b.iter(|| s.summary()));
    v.bench_function("digest_far_target_1500", |b| b.iter(|| s.digest()));
    // A timeline keyframe (every 100 cycles at first): the whole session, agent included.
    v.bench_function("checkpoint_far_target_1500", |b| b.iter(|| s.checkpoint()));
    v.bench_function("history_far_target_1500", |b| {
        b.iter(|| s.history(0).map(|h| h.cycle).sum::<u32>())
    });
    v.finish();
}

criterion_group!(browser, benches);
criterion_main!(browser);
