//! Unit tests of the wall kernels on small hand-built labs.
use super::*;
use rato_types::{Point, Wall};

fn boxed_lab() -> Lab {
    let c = |x, y| Point::new(x, y);
    Lab {
        name: "t".into(),
        width: 10.0,
        height: 6.0,
        walls: vec![Wall {
            height: 4.0,
            corners: vec![c(4.0, 2.0), c(6.0, 2.0), c(6.0, 4.0), c(4.0, 4.0)],
        }],
        ..Lab::default()
    }
}

#[test]
fn point_distance_uses_faces_and_border() {
    let ws = WallSet::new(&boxed_lab());
    assert!((ws.distance(DVec2::new(3.0, 3.0)) - 1.0).abs() < 1e-12);
    assert!((ws.distance(DVec2::new(0.25, 5.0)) - 0.25).abs() < 1e-12);
    // Nearest point is a corner.
    let d = ws.distance(DVec2::new(3.0, 1.0));
    assert!((d - 2f64.sqrt()).abs() < 1e-12 || (d - 1.0).abs() < 1e-12);
}

#[test]
fn ray_hits_front_face_and_border() {
    let ws = WallSet::new(&boxed_lab());
    assert!((ws.ray_distance(DVec2::new(1.0, 3.0), 0.0, 0.0) - 3.0).abs() < 1e-12);
    assert!((ws.ray_distance(DVec2::new(1.0, 3.0), PI, 0.0) - 1.0).abs() < 1e-12);
    assert!((ws.ray_distance(DVec2::new(1.0, 3.0), PI / 2.0, 0.0) - 3.0).abs() < 1e-12);
    assert!((ws.ray_distance(DVec2::new(1.0, 3.0), -PI / 2.0, 0.0) - 3.0).abs() < 1e-12);
    // Walls lower than the asked height are ignored (here every wall, border included).
    assert_eq!(ws.ray_distance(DVec2::new(1.0, 3.0), 0.0, 5.0), -1.0);
}

#[test]
fn ray_through_corner_gives_corner_distance() {
    let ws = WallSet::new(&boxed_lab());
    let p = DVec2::new(3.0, 1.0);
    let theta = libm::atan2(1.0, 1.0);
    assert!((ws.ray_distance(p, theta, 0.0) - 2f64.sqrt()).abs() < 1e-9);
    // A sensor point lying on a face reads distance 0 when looking into it.
    assert_eq!(ws.ray_distance(DVec2::new(10.0, 3.0), 0.0, 0.0), 0.0);
}

#[test]
fn corners_inside_the_cone_only() {
    let ws = WallSet::new(&boxed_lab());
    let p = DVec2::new(3.0, 3.0);
    // Corners (4,2) and (4,4) are at ±45°: outside a ±30° cone, inside a ±50° one;
    // (6,2) and (6,4) are at ±18.4°.
    let d = ws.corner_distance(p, 0.0, PI / 6.0, -1.0);
    assert!((d - 10f64.sqrt()).abs() < 1e-12);
    assert_eq!(ws.corner_distance(p, PI / 2.0, 0.1, -1.0), -1.0);
    let d = ws.corner_distance(p, 0.0, 50f64.to_radians(), -1.0);
    assert!((d - 2f64.sqrt()).abs() < 1e-12);
}
