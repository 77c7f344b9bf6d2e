//! Noise statistics with the default parameters (spec §2.2, §4): IR readings N(1/d, 0.1²)
//! rounded to 0.1; compass N(heading, 2°²) rounded to whole degrees; motor gains N(1, 0.015²)
//! per wheel per cycle; GPS N(0, 0.5²) per axis. Sample sizes keep the checks within a few
//! standard errors.

mod common;

use common::{corridor, grid_of};
use rato_sim::Simulator;
use rato_types::{Actions, RobotSpec, SimParams};

fn corridor_sim(seed: u64, params: SimParams) -> (Simulator, u32) {
    let mut s = Simulator::from_parts(corridor(), grid_of(&[(10.0, 2.0, 0.0)]), params, seed);
    let id = s.register(&RobotSpec::default()).expect("register");
    (s, id)
}

fn mean_sd(xs: &[f64]) -> (f64, f64) {
    let n = xs.len() as f64;
    let m = xs.iter().sum::<f64>() / n;
    (
        m,
        (xs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt(),
    )
}

#[test]
fn ir_compass_and_gps_noise_have_the_official_spread() {
    let params = SimParams {
        gps: true,
        motors_noise_percent: 0.0,
        ..SimParams::default()
    };
    let (mut s, id) = corridor_sim(5, params);
    let (mut ir, mut compass, mut gps) = (Vec::new(), Vec::new(), Vec::new());
    let off = s.robot(id).gps_offset;
    for _ in 0..4000 {
        s.step(); // stopped: sensors refresh, the robot stays put
        let m = s.measures(id);
        ir.push(m.ir[0].expect("ir"));
        compass.push(m.compass.expect("compass"));
        gps.push(m.gps.expect("gps").x - off.x);
    }
    // Rounding to 0.1 adds a uniform error of variance 0.1²/12.
    let (m, sd) = mean_sd(&ir);
    assert!((m - 2.5).abs() < 0.01, "IR mean {m}");
    let want = (0.1f64.powi(2) + 0.01 / 12.0).sqrt();
    assert!((sd - want).abs() < 0.006, "IR sd {sd} vs {want}");
    let (m, sd) = mean_sd(&compass);
    assert!(m.abs() < 0.12, "compass mean {m}");
    let want = (4.0f64 + 1.0 / 12.0).sqrt();
    assert!((sd - want).abs() < 0.08, "compass sd {sd} vs {want}");
    assert!(compass.iter().all(|c| c.fract() == 0.0), "whole degrees");
    let (m, sd) = mean_sd(&gps);
    assert!((m - 10.0).abs() < 0.03, "gps mean {m}");
    assert!(
        (sd - (0.25f64 + 0.01 / 12.0).sqrt()).abs() < 0.02,
        "gps sd {sd}"
    );
}

#[test]
fn motor_gain_noise_is_one_and_a_half_percent() {
    // One cycle from rest with both wheels at 0.1: ω = 0.05·(g_R − g_L), so
    // sd(ω) = 0.05·0.015·√2, and v = 0.025·(g_R + g_L): mean 0.05, sd 0.025·0.015·√2.
    let (mut omegas, mut speeds) = (Vec::new(), Vec::new());
    for seed in 0..3000 {
        let (mut s, id) = corridor_sim(seed, SimParams::default());
        s.start();
        s.queue_actions(id, Actions::drive(0.1, 0.1));
        s.step();
        let p = s.robot(id).pose;
        omegas.push(p.heading);
        speeds.push(p.x - 10.0);
    }
    let (m, sd) = mean_sd(&omegas);
    let want = 0.05 * 0.015 * 2f64.sqrt();
    assert!(m.abs() < 4.0 * want / 3000f64.sqrt(), "ω mean {m}");
    assert!((sd / want - 1.0).abs() < 0.06, "ω sd {sd} vs {want}");
    let (m, sd) = mean_sd(&speeds);
    assert!((m - 0.05).abs() < 1e-4, "v mean {m}");
    let want = 0.025 * 0.015 * 2f64.sqrt();
    assert!((sd / want - 1.0).abs() < 0.06, "v sd {sd} vs {want}");
}

/// Issue 12 item 5: `MotorsNoise="1e9"` (now refused by the parser, but reachable through
/// `SimParams`) turned the pose into NaN by cycle 30; it stays finite, whatever the gains.
#[test]
fn absurd_motor_noise_never_makes_the_pose_nan() {
    for sigma in [1e9, 1e300, f64::MAX] {
        let params = SimParams {
            motors_noise_percent: sigma,
            ..SimParams::default()
        };
        let (mut s, id) = corridor_sim(3, params);
        s.start();
        for t in 0..300 {
            s.queue_actions(
                id,
                Actions {
                    left_motor: Some(0.15),
                    right_motor: Some(0.1),
                    ..Actions::default()
                },
            );
            s.step();
            let p = s.robot(id).pose;
            assert!(
                p.x.is_finite() && p.y.is_finite() && p.heading.is_finite(),
                "σ {sigma}: cycle {t}: {p:?}"
            );
        }
    }
}
