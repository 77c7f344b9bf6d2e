//! Full-run benchmarks: the reactive fixture over 5 000 cycles (issue 2), a default-lab run
//! with the paper agent (issue 3: ≤ 100 ms median) and a 16×16 micromouse run (≤ 1 s); and the
//! per-animation-frame views (frame, summary, digest).

use criterion::{criterion_group, criterion_main, Criterion};
use rato_session::{Session, SessionOptions};
use rato_sim::format::{self, Maze, MicromouseOptions};

fn default_with_sim_time(sim_time: u32) -> Maze {
    let mut maze = format::default_maze();
    maze.params.sim_time = sim_time;
    maze
}

fn run(maze: &Maze, agent: &str, seed: u64) -> u32 {
    let options = SessionOptions {
        trail_len: 0,
        ..SessionOptions::default()
    };
    let mut s = match Session::from_names(maze.clone(), seed, &[agent], options) {
        Ok(s) => s,
        Err(e) => panic!("{e}"),
    };
    s.run_to_end();
    s.time()
}

fn benches(c: &mut Criterion) {
    let long = default_with_sim_time(5000);
    let mut g = c.benchmark_group("full_run");
    g.sample_size(20);
    g.bench_function("reactive_default_5000_cycles", |b| {
        b.iter(|| run(&long, "reactive", 1))
    });
    let default = format::default_maze();
    g.bench_function("paper_default_lab", |b| {
        b.iter(|| run(&default, "paper", 1))
    });
    let text = include_str!("../tests/data/japan2000.txt");
    if let Ok(p) = format::parse_micromouse("japan2000.txt", text, &MicromouseOptions::default()) {
        g.sample_size(10);
        g.bench_function("paper_micromouse_16x16", |b| {
            b.iter(|| run(&p.value, "paper", 1))
        });
    }
    g.finish();

    // The views the browser asks for once per animation frame, on a finished default-lab run.
    let mut done =
        match Session::from_names(default.clone(), 1, &["paper"], SessionOptions::default()) {
            Ok(s) => s,
            Err(e) => panic!("{e}"),
        };
    done.run_to_end();
    let mut v = c.benchmark_group("views");
    v.bench_function("frame_paper_default_finished", |b| b.iter(|| done.frame()));
    v.bench_function("summary_paper_default_finished", |b| {
        b.iter(|| done.summary())
    });
    v.bench_function("digest_paper_default_finished", |b| {
        b.iter(|| done.digest())
    });
    v.finish();
}

criterion_group!(session, benches);
criterion_main!(session);
