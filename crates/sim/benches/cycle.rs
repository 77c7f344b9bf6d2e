//! One simulation cycle of one robot on the built-in default lab (28 × 14, 54 walls) with every
//! sensor on (IR ×4, compass, ground, collision, GPS, beacon) and default noise.
//! Target: ≤ 5 µs median per cycle. Run: `cargo bench -p rato-sim --bench cycle`.

use criterion::{criterion_group, criterion_main, Criterion};
use rato_sim::format::default_maze;
use rato_sim::Simulator;
use rato_types::{Actions, RobotSpec};
use std::hint::black_box;

fn one_cycle(c: &mut Criterion) {
    let mut maze = default_maze();
    maze.params.sim_time = 0; // untimed: never finishes
    maze.params.gps = true;
    maze.params.beacon_sensor = true;
    let mut sim = Simulator::new(&maze, 7);
    let id = sim.register(&RobotSpec::default()).expect("register");
    sim.start();
    let mut k: u64 = 0;
    c.bench_function("sim_cycle_1_robot_default_lab_all_sensors", |b| {
        b.iter(|| {
            // A slow arc that keeps turning, so the sensors see ever-changing geometry.
            k += 1;
            let (l, r) = if (k / 200) & 1 == 0 {
                (0.02, 0.05)
            } else {
                (0.05, 0.02)
            };
            sim.queue_actions(id, Actions::drive(l, r));
            sim.step();
            black_box(sim.measures(id));
        })
    });
}

/// For information: one cycle with all five grid positions taken (robots see each other).
fn five_robots(c: &mut Criterion) {
    let mut maze = default_maze();
    maze.params.sim_time = 0;
    let mut sim = Simulator::new(&maze, 7);
    let ids: Vec<u32> = (0..5)
        .map(|_| sim.register(&RobotSpec::default()).expect("register"))
        .collect();
    sim.start();
    let mut k: u64 = 0;
    c.bench_function("sim_cycle_5_robots_default_lab", |b| {
        b.iter(|| {
            k += 1;
            for &id in &ids {
                let (l, r) = if ((k + u64::from(id) * 37) / 150) & 1 == 0 {
                    (0.03, 0.05)
                } else {
                    (0.05, 0.03)
                };
                sim.queue_actions(id, Actions::drive(l, r));
            }
            sim.step();
            black_box(sim.measures(ids[0]));
        })
    });
}

criterion_group!(benches, one_cycle, five_robots);
criterion_main!(benches);
