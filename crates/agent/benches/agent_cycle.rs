//! The agent's per-cycle cost. Two Measures sequences are replayed through fresh agents, every
//! `step` is timed and the **median** per-cycle time is what criterion reports:
//! - `default_lab`: recorded from a real run of the `paper` agent on CiberRato's default lab
//!   (seed 1, default noise; `benches/data/default-lab-seed1.json`), so the replay reproduces
//!   that run's decisions exactly;
//! - `corridor`: a closed-loop run in the tests' rectangular world, recorded here.

#[path = "../tests/support/mod.rs"]
mod support;

use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, Criterion};
use rato_agent::{AgentConfig, PathfinderAgent};
use rato_types::{Agent, Measures, Point, SimParams};

const DEFAULT_LAB: &str = include_str!("data/default-lab-seed1.json");

/// Records the Measures of one run (a 5-cell corridor with the target at its far end).
fn record_corridor(profile: &str) -> Vec<Measures> {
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

/// Median time of one `step` over a replay of `measures`.
fn median_step(measures: &[Measures], profile: &str) -> Duration {
    let mut times = Vec::with_capacity(measures.len());
    let mut a = PathfinderAgent::new(AgentConfig::profile(profile).unwrap());
    a.start(&SimParams::default());
    for m in measures {
        let t = Instant::now();
        std::hint::black_box(a.step(m));
        times.push(t.elapsed());
    }
    times.sort();
    times[times.len() / 2]
}

fn benches(c: &mut Criterion) {
    let default_lab: Vec<Measures> = serde_json::from_str(DEFAULT_LAB).expect("fixture parses");
    let runs = [
        ("default_lab_paper", default_lab.clone(), "paper"),
        ("corridor_paper", record_corridor("paper"), "paper"),
        ("corridor_tuned", record_corridor("tuned"), "tuned"),
    ];
    for (name, measures, profile) in runs {
        eprintln!(
            "{name}: {} cycles, median {:?}",
            measures.len(),
            median_step(&measures, profile)
        );
        c.bench_function(&format!("agent_cycle_median_{name}"), |b| {
            b.iter_custom(|iters| {
                let m = median_step(&measures, profile);
                Duration::from_secs_f64(m.as_secs_f64() * iters as f64)
            })
        });
    }
}

criterion_group!(agent_cycle, benches);
criterion_main!(agent_cycle);
