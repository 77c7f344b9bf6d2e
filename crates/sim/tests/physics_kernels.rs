//! The accelerated wall kernels (bounding boxes, the wall grid, cross-product pre-tests) must
//! return exactly what the official algorithm returns. This test re-states the official
//! cbWall/cbLab kernels literally — every face with the endpoint-bearing test, every corner
//! with the bearing cone test, no culling — and compares bit for bit on random labs with
//! oblique and concave walls, from random points and directions (spec §3.1, §4.1).

use glam::DVec2;
use proptest::prelude::*;
use rato_sim::world::wall_geometry::WallSet;
use rato_types::{Lab, Point, Wall};
use std::f64::consts::PI;

fn ang(p: DVec2, q: DVec2) -> f64 {
    libm::atan2(q.y - p.y, q.x - p.x)
}

/// cbWall::distance(p, θ), literally (hence no range `contains`).
#[allow(clippy::manual_range_contains)]
fn face_ray(c: &[DVec2], p: DVec2, mut theta: f64) -> f64 {
    while theta > PI {
        theta -= 2.0 * PI;
    }
    while theta < -PI {
        theta += 2.0 * PI;
    }
    let n = c.len();
    let mut a = c[n - 1];
    let (mut alpha, mut da) = (ang(p, a), p.distance(a));
    let mut min = -1.0;
    for &b in c {
        let (beta, db) = (ang(p, b), p.distance(b));
        let delta = beta - alpha;
        let skip = (delta > PI && theta > alpha && theta < beta)
            || (delta < -PI && theta > beta && theta < alpha)
            || (delta <= PI && delta > 0.0 && (theta < alpha || theta > beta))
            || (delta >= -PI && delta < 0.0 && (theta < beta || theta > alpha));
        let dist = if skip {
            None
        } else if alpha == beta {
            (theta == alpha).then_some(da.min(db))
        } else {
            let (x, y);
            if theta == PI / 2.0 {
                x = p.x;
                y = ((b.y - a.y) / (b.x - a.x)) * (x - a.x) + a.y;
            } else if a.x == b.x {
                x = a.x;
                y = libm::tan(theta) * (x - p.x) + p.y;
            } else {
                let m1 = libm::tan(theta);
                let b1 = p.y - m1 * p.x;
                let m2 = (b.y - a.y) / (b.x - a.x);
                let b2 = a.y - m2 * a.x;
                x = (b1 - b2) / (m2 - m1);
                y = (m2 * b1 - m1 * b2) / (m2 - m1);
            }
            Some(((x - p.x) * (x - p.x) + (y - p.y) * (y - p.y)).sqrt())
        };
        if let Some(d) = dist {
            if min == -1.0 || d < min {
                min = d;
            }
        }
        a = b;
        alpha = beta;
        da = db;
    }
    min
}

/// cbWall::distance(p), literally.
fn face_dist(c: &[DVec2], p: DVec2) -> f64 {
    let n = c.len();
    let mut a = c[n - 1];
    let mut min = p.distance(a);
    for &b in c {
        let len = a.distance(b);
        let (nx, ny) = ((b.x - a.x) / len, (b.y - a.y) / len);
        let d = if nx * (p.x - a.x) + ny * (p.y - a.y) < 0.0 {
            p.distance(a)
        } else if nx * (p.x - b.x) + ny * (p.y - b.y) > 0.0 {
            p.distance(b)
        } else {
            (ny * (p.x - a.x) - nx * (p.y - a.y)).abs()
        };
        min = min.min(d);
        a = b;
    }
    min
}

fn rings(lab: &Lab) -> Vec<Vec<DVec2>> {
    let (w, h) = (lab.width, lab.height);
    let mut r = vec![vec![
        DVec2::ZERO,
        DVec2::new(0.0, h),
        DVec2::new(w, h),
        DVec2::new(w, 0.0),
    ]];
    r.extend(
        lab.walls
            .iter()
            .map(|w| w.corners.iter().map(|c| DVec2::new(c.x, c.y)).collect()),
    );
    r
}

fn reference_ray(lab: &Lab, p: DVec2, theta: f64) -> f64 {
    let mut min = -1.0;
    for c in rings(lab) {
        let d = face_ray(&c, p, theta);
        if d != -1.0 && (min == -1.0 || d < min) {
            min = d;
        }
    }
    min
}

fn reference_corner(lab: &Lab, p: DVec2, dir: f64, margin: f64) -> f64 {
    let mut min = -1.0;
    for c in rings(lab) {
        for &q in &c {
            let mut delta = (ang(p, q) - dir).abs();
            if delta > PI {
                delta = 2.0 * PI - delta;
            }
            if delta <= margin {
                let d = p.distance(q);
                if min == -1.0 || d < min {
                    min = d;
                }
            }
        }
    }
    min
}

/// A wall polygon: a rotated rectangle or a concave "L", counter-clockwise.
fn wall() -> impl Strategy<Value = Wall> {
    (
        1.0..19.0f64,
        1.0..11.0f64,
        0.2..4.0f64,
        0.1..1.0f64,
        -3.2..3.2f64,
        any::<bool>(),
    )
        .prop_map(|(cx, cy, l, t, a, ell)| {
            let (c, s) = (libm::cos(a), libm::sin(a));
            let at = |u: f64, v: f64| Point::new(cx + u * c - v * s, cy + u * s + v * c);
            let corners = if ell {
                vec![
                    at(0.0, 0.0),
                    at(l, 0.0),
                    at(l, t),
                    at(t, t),
                    at(t, l),
                    at(0.0, l),
                ]
            } else {
                vec![at(0.0, 0.0), at(l, 0.0), at(l, t), at(0.0, t)]
            };
            Wall {
                height: 4.0,
                corners,
            }
        })
}

/// Axis-aligned maze-like walls on a 0.1 lattice, where exact ties are common.
fn lattice_wall() -> impl Strategy<Value = Wall> {
    (1u32..18, 1u32..10, 1u32..4, any::<bool>()).prop_map(|(i, j, n, vertical)| {
        let (x, y) = (i as f64, j as f64);
        let c = Point::new;
        let (x0, y0, x1, y1) = if vertical {
            (x - 0.1, y, x + 0.1, y + 2.0 * n as f64)
        } else {
            (x, y - 0.1, x + 2.0 * n as f64, y + 0.1)
        };
        Wall {
            height: 4.0,
            corners: vec![c(x0, y0), c(x1, y0), c(x1, y1), c(x0, y1)],
        }
    })
}

fn check(lab: &Lab, probes: &[(f64, f64, f64)]) -> Result<(), TestCaseError> {
    let ws = WallSet::new(lab);
    for &(x, y, th) in probes {
        let p = DVec2::new(x, y);
        for dir in [th, th + PI / 6.0, th - PI / 6.0] {
            let (got, want) = (ws.ray_distance(p, dir, 0.0), reference_ray(lab, p, dir));
            prop_assert_eq!(
                got.to_bits(),
                want.to_bits(),
                "ray from {} at {}: {} vs {}",
                p,
                dir,
                got,
                want
            );
        }
        let (got, want) = (
            ws.corner_distance(p, th, PI / 6.0, -1.0),
            reference_corner(lab, p, th, PI / 6.0),
        );
        prop_assert_eq!(
            got.to_bits(),
            want.to_bits(),
            "corners from {} at {}",
            p,
            th
        );
        let want = rings(lab)
            .iter()
            .map(|c| face_dist(c, p))
            .fold(lab.width + lab.height, f64::min);
        prop_assert_eq!(
            ws.distance(p).to_bits(),
            want.to_bits(),
            "distance from {}",
            p
        );
    }
    Ok(())
}

fn probes() -> impl Strategy<Value = Vec<(f64, f64, f64)>> {
    prop::collection::vec((0.0..20.0f64, 0.0..12.0f64, -PI..PI), 1..40)
}

/// Probes on the 0.05 lattice with headings that are multiples of 15°: exact ties.
fn lattice_probes() -> impl Strategy<Value = Vec<(f64, f64, f64)>> {
    prop::collection::vec((0u32..400, 0u32..240, -12i32..12), 1..40).prop_map(|v| {
        v.into_iter()
            .map(|(i, j, k)| (i as f64 * 0.05, j as f64 * 0.05, k as f64 * PI / 12.0))
            .collect()
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn kernels_equal_the_literal_official_algorithm(walls in prop::collection::vec(wall(), 0..10), pr in probes()) {
        let lab = Lab { width: 20.0, height: 12.0, walls, ..Lab::default() };
        check(&lab, &pr)?;
    }

    #[test]
    fn kernels_equal_the_official_algorithm_on_lattice_ties(walls in prop::collection::vec(lattice_wall(), 0..14), pr in lattice_probes()) {
        let lab = Lab { width: 20.0, height: 12.0, walls, ..Lab::default() };
        check(&lab, &pr)?;
    }
}
