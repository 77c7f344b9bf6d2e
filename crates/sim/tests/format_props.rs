//! Property tests: `parse(write(x)) == x` for labs, grids and parameters; micromouse text
//! survives import and export; row-pattern expansion always yields counter-clockwise walls.

use proptest::prelude::*;
use rato_sim::format::{
    order_counter_clockwise, parse_grid, parse_lab, parse_micromouse, parse_params, turning_sum,
    write_grid, write_lab, write_micromouse, write_params, MicromouseOptions, Winding,
};
use rato_types::{Beacon, Grid, GridPosition, Lab, Point, SimParams, Target, Wall};

fn coord() -> impl Strategy<Value = f64> {
    prop_oneof![
        (-2000i32..2000).prop_map(|v| f64::from(v) / 10.0),
        -1.0e5..1.0e5f64
    ]
}

fn point() -> impl Strategy<Value = Point> {
    (coord(), coord()).prop_map(|(x, y)| Point::new(x, y))
}

/// A convex polygon, counter-clockwise: corners at increasing angles around a centre.
fn wall() -> impl Strategy<Value = Wall> {
    (
        point(),
        0.05..50.0f64,
        proptest::collection::vec(0.1..1.0f64, 3..8),
        0.0..10.0f64,
    )
        .prop_map(|(c, r, gaps, height)| {
            let total: f64 = gaps.iter().sum();
            let mut a = 0.0;
            let corners = gaps
                .iter()
                .map(|g| {
                    let p = Point::new(c.x + r * libm::cos(a), c.y + r * libm::sin(a));
                    a += g / total * 2.0 * std::f64::consts::PI;
                    p
                })
                .collect();
            Wall { height, corners }
        })
}

fn name() -> impl Strategy<Value = String> {
    "[ -~·àé<>&\"']{0,24}"
}

fn lab() -> impl Strategy<Value = Lab> {
    (
        name(),
        0.5..1000.0f64,
        0.5..1000.0f64,
        proptest::collection::vec(wall(), 0..8),
        proptest::collection::vec((point(), 0.0..10.0f64), 0..4),
        proptest::collection::vec((point(), 0.0..10.0f64), 0..4),
    )
        .prop_map(|(name, width, height, walls, targets, beacons)| Lab {
            name,
            width,
            height,
            walls,
            targets: targets
                .into_iter()
                .map(|(center, radius)| Target { center, radius })
                .collect(),
            beacons: beacons
                .into_iter()
                .map(|(position, height)| Beacon { position, height })
                .collect(),
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    #[test]
    fn lab_round_trips(lab in lab()) {
        // The generator makes counter-clockwise walls, as parsed labs have.
        for w in &lab.walls {
            let mut c = w.corners.clone();
            prop_assert_eq!(order_counter_clockwise(&mut c), Winding::CounterClockwise);
        }
        let text = write_lab(&lab);
        let back = parse_lab("w.xml", &text).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(back.value, lab);
    }

    #[test]
    fn grid_round_trips(ps in proptest::collection::vec((point(), -720.0..720.0f64), 1..8)) {
        let grid = Grid { positions: ps.into_iter().map(|(position, heading_deg)| GridPosition { position, heading_deg }).collect() };
        let back = parse_grid("g.xml", &write_grid(&grid)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(back.value, grid);
    }

    #[test]
    fn params_round_trip(
        times in (0u32..1_000_000, 1u32..1000, 0u32..1_000_000, 0u32..100),
        noise in (0.0..10.0f64, 0.0..10.0f64, 0.0..1.0f64, 0.0..10.0f64, 0.0..5.0f64, 0.0..10.0f64),
        flags in proptest::collection::vec(any::<bool>(), 9),
        lat in (0u32..10, 0u32..10, 0u32..10, 0u32..10, 0u32..10),
        pens in (-1000i64..1000, -1000i64..1000, -1000i64..1000, 0u32..2),
        files in (proptest::option::of("[a-z/._-]{1,12}"), proptest::option::of("[a-z/._&<-]{1,12}")),
    ) {
        let p = SimParams {
            sim_time: times.0, cycle_time_ms: times.1, key_time: times.2, n_requests_per_cycle: times.3,
            compass_noise_deg: noise.0, beacon_noise_deg: noise.1, obstacle_noise: noise.2,
            motors_noise_percent: noise.3, gps_lin_noise: noise.4, gps_dir_noise_deg: noise.5,
            gps: flags[0], beacon_sensor: flags[1], compass_sensor: flags[2], score_sensor: flags[3],
            obstacle_requestable: flags[4], beacon_requestable: flags[5], ground_requestable: flags[6],
            compass_requestable: flags[7], collision_requestable: flags[8],
            obstacle_latency: lat.0, beacon_latency: lat.1, ground_latency: lat.2, compass_latency: lat.3, collision_latency: lat.4,
            return_time_penalty: pens.0, arrival_time_penalty: pens.1, collision_wall_penalty: pens.2, scoring_mode: pens.3,
            beacon_aperture_rad: noise.2 * 3.0,
            lab_file: files.0, grid_file: files.1,
            ..SimParams::default()
        };
        let back = parse_params("p.xml", &write_params(&p)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(back.value, p);
    }

    #[test]
    fn micromouse_text_survives_import_and_export(
        (rows, cols, walls, s, g) in (1usize..10, 1usize..10).prop_flat_map(|(r, c)| (
            Just(r), Just(c),
            proptest::collection::vec(any::<bool>(), (r + 1) * c + r * (c + 1)),
            (0..r, 0..c), (0..r, 0..c),
        ))
    ) {
        prop_assume!(s != g);
        let text = render(rows, cols, &walls, s, g);
        let m = parse_micromouse("m.txt", &text, &MicromouseOptions::default()).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(write_micromouse(&m.value).map_err(|e| TestCaseError::fail(e.to_string()))?, text);
        let lab = parse_lab("m.xml", &write_lab(&m.value.lab)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(lab.value, m.value.lab);
    }

    #[test]
    fn row_patterns_always_give_ccw_walls(
        rows in proptest::collection::vec(("[ |·+/\\\\H-]{0,45}", 0i64..14, proptest::option::of(0.0..5.0f64)), 1..14)
    ) {
        let mut xml = String::from("<Lab Width=\"28\" Height=\"14\"><Target X=\"1\" Y=\"1\"/>");
        for (p, pos, h) in &rows {
            let h = h.map(|h| format!(" Height=\"{h}\"")).unwrap_or_default();
            xml.push_str(&format!("<Row Pos=\"{pos}\"{h} Pattern=\"{p}\"/>"));
        }
        xml.push_str("</Lab>");
        let lab = parse_lab("r.xml", &xml).map_err(|e| TestCaseError::fail(e.to_string()))?.value;
        for w in &lab.walls {
            prop_assert_eq!(w.corners.len(), 4);
            prop_assert!((turning_sum(&w.corners) - 2.0 * std::f64::consts::PI).abs() < 1e-9);
        }
        let back = parse_lab("w.xml", &write_lab(&lab)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(back.value, lab);
    }
}

/// Renders a closed maze: `walls` holds the interior and border flags, horizontal lines first.
fn render(
    rows: usize,
    cols: usize,
    walls: &[bool],
    s: (usize, usize),
    g: (usize, usize),
) -> String {
    let h = |i: usize, c: usize| i == 0 || i == rows || walls[i * cols + c];
    let v =
        |r: usize, k: usize| k == 0 || k == cols || walls[(rows + 1) * cols + r * (cols + 1) + k];
    let mut out = String::new();
    for i in 0..=rows {
        for c in 0..cols {
            out.push('o');
            out.push_str(if h(i, c) { "---" } else { "   " });
        }
        out.push_str("o\n");
        if i == rows {
            break;
        }
        for k in 0..=cols {
            out.push(if v(i, k) { '|' } else { ' ' });
            if k < cols {
                out.push_str(if (i, k) == s {
                    " S "
                } else if (i, k) == g {
                    " G "
                } else {
                    "   "
                });
            }
        }
        out.push('\n');
    }
    out
}
