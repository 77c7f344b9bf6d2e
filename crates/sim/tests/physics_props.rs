//! Property tests of the physics (bounded case counts): no robot ever ends a cycle closer than
//! 0.5 to a wall edge (random labs with oblique walls, random driving, two robots); the same
//! seed gives the same trace bit for bit; zero noise gives exact, repeatable readings.

use proptest::prelude::*;
use rato_sim::format::default_maze;
use rato_sim::world::wall_geometry::WallSet;
use rato_sim::Simulator;
use rato_types::{Actions, Grid, GridPosition, Lab, Measures, Point, RobotSpec, SimParams, Wall};

/// A rotated rectangle (counter-clockwise corners).
fn quad(cx: f64, cy: f64, len: f64, thick: f64, angle: f64) -> Wall {
    let (c, s) = (angle.cos(), angle.sin());
    let at = |u: f64, v: f64| Point::new(cx + u * c - v * s, cy + u * s + v * c);
    let (hl, ht) = (len / 2.0, thick / 2.0);
    Wall {
        height: 4.0,
        corners: vec![at(-hl, -ht), at(hl, -ht), at(hl, ht), at(-hl, ht)],
    }
}

fn wall_strategy() -> impl Strategy<Value = Wall> {
    (
        1.0..19.0f64,
        1.0..11.0f64,
        0.3..5.0f64,
        0.05..0.6f64,
        -3.2..3.2f64,
    )
        .prop_map(|(x, y, l, t, a)| quad(x, y, l, t, a))
}

fn commands() -> impl Strategy<Value = Vec<(f64, f64, u8)>> {
    prop::collection::vec((-0.2..0.2f64, -0.2..0.2f64, 1u8..25), 1..12)
}

fn drive(
    sim: &mut Simulator,
    ids: &[u32],
    cmds: &[(f64, f64, u8)],
    mut each: impl FnMut(&Simulator),
) {
    for (k, &(l, r, n)) in cmds.iter().enumerate() {
        for _ in 0..n {
            for (j, &id) in ids.iter().enumerate() {
                let (l, r) = if (j + k) % 2 == 0 { (l, r) } else { (r, l) };
                sim.queue_actions(id, Actions::drive(l, r));
            }
            sim.step();
            each(sim);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn no_robot_ends_a_cycle_within_half_a_unit_of_a_wall(
        walls in prop::collection::vec(wall_strategy(), 0..8),
        starts in prop::collection::vec((0.5..19.5f64, 0.5..11.5f64, -180.0..180.0f64), 2),
        cmds in commands(),
        seed in any::<u64>(),
    ) {
        let lab = Lab { name: "random".into(), width: 20.0, height: 12.0, walls, ..Lab::default() };
        let ws = WallSet::new(&lab);
        let clear: Vec<_> = starts.iter().filter(|s| ws.distance(glam::DVec2::new(s.0, s.1)) >= 0.5).collect();
        prop_assume!(!clear.is_empty());
        let grid = Grid { positions: clear.iter().map(|s| GridPosition { position: Point::new(s.0, s.1), heading_deg: s.2 }).collect() };
        let mut sim = Simulator::from_parts(lab, grid, SimParams { sim_time: 0, ..SimParams::default() }, seed);
        let ids: Vec<u32> = (0..clear.len()).map(|_| sim.register(&RobotSpec::default()).expect("register")).collect();
        sim.start();
        let mut worst = f64::INFINITY;
        drive(&mut sim, &ids, &cmds, |s| {
            for &id in &ids {
                let p = s.robot(id).pose;
                worst = worst.min(ws.distance(glam::DVec2::new(p.x, p.y)));
            }
        });
        prop_assert!(worst >= 0.5, "a robot ended a cycle {worst} from a wall");
    }

    #[test]
    fn same_seed_same_trace(seed in any::<u64>(), cmds in commands()) {
        let run = |seed: u64| {
            let mut maze = default_maze();
            maze.params.gps = true;
            maze.params.beacon_sensor = true;
            let mut sim = Simulator::new(&maze, seed);
            let a = sim.register(&RobotSpec::default()).expect("register");
            let b = sim.register(&RobotSpec::default()).expect("register");
            sim.start();
            let mut trace: Vec<(Measures, [u64; 3])> = Vec::new();
            drive(&mut sim, &[a, b], &cmds, |s| {
                for id in [a, b] {
                    let p = s.robot(id).pose;
                    trace.push((s.measures(id), [p.x.to_bits(), p.y.to_bits(), p.heading.to_bits()]));
                }
            });
            trace
        };
        let first = run(seed);
        prop_assert_eq!(&first, &run(seed));
        let other = run(seed ^ 0x5DEE_CE66_D1CE_5EED);
        prop_assert_ne!(first.iter().map(|t| t.1).collect::<Vec<_>>(), other.iter().map(|t| t.1).collect::<Vec<_>>());
    }

    #[test]
    fn zero_noise_gives_exact_repeatable_readings(seed_a in any::<u64>(), seed_b in any::<u64>(), cmds in commands()) {
        let run = |seed: u64| {
            let mut maze = default_maze();
            maze.params = SimParams { gps: true, ..SimParams::noiseless() };
            let mut sim = Simulator::new(&maze, seed);
            let id = sim.register(&RobotSpec::default()).expect("register");
            sim.start();
            let mut trace = Vec::new();
            drive(&mut sim, &[id], &cmds, |s| {
                let m = s.measures(id);
                let r = s.robot(id);
                // Exact readings: compass is the rounded true heading, IR the rounded 1/d.
                let deg = (r.pose.heading * 180.0 / std::f64::consts::PI + 0.5).floor();
                assert_eq!(m.compass, Some(deg));
                for k in 0..4 {
                    assert_eq!(m.ir[k], Some(rato_sim::world::sensor::ir::reading(r.ir_distances[k], 0.0)));
                }
                trace.push(m);
            });
            trace
        };
        prop_assert_eq!(run(seed_a), run(seed_b));
    }
}
