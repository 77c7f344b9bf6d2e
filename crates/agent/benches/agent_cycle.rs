//! The agent's per-cycle cost: a closed-loop run in the tests' rectangular world is recorded
//! once (its Measures), then replayed through fresh agents; every `step` is timed and the
//! **median** per-cycle time is what criterion reports.

#[path = "../tests/support/mod.rs"]
mod support;

use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, Criterion};
use rato_agent::{AgentConfig, PathfinderAgent};
use rato_types::{Agent, Measures, Point, SimParams};

/// Records the Measures of one run (a 5-cell corridor with the target at its far end).
fn record(profile: &str) -> Vec<Measures> {
    let mut w = support::World::room(-0.9, 8.9, -0.9, 0.9);
    w.target = Some((Point::new(8.0, 0.0), 1.0));
    let mut a = PathfinderAgent::new(AgentConfig::profile(profile).unwrap());
    a.start(&SimParams::default());
    let mut m = w.measures();
    let mut out = vec![m.clone()];
    let mut act = a.step(&m);
    for _ in 0..1500 {
        m = w.step(&act);
        out.push(m.clone());
        act = a.step(&m);
        if a.state().is_terminal() {
            break;
        }
    }
    out
}

fn median_step(measures: &[Measures], profile: &str, iters: u64) -> Duration {
    let mut times = Vec::with_capacity(measures.len());
    let mut a = PathfinderAgent::new(AgentConfig::profile(profile).unwrap());
    a.start(&SimParams::default());
    for m in measures {
        let t = Instant::now();
        std::hint::black_box(a.step(m));
        times.push(t.elapsed());
    }
    times.sort();
    times[times.len() / 2] * iters as u32
}

fn benches(c: &mut Criterion) {
    for profile in ["paper", "tuned"] {
        let measures = record(profile);
        eprintln!("{profile}: {} recorded cycles", measures.len());
        c.bench_function(&format!("agent_cycle_median_{profile}"), |b| {
            b.iter_custom(|iters| median_step(&measures, profile, iters))
        });
    }
}

criterion_group!(agent_cycle, benches);
criterion_main!(agent_cycle);
