//! Scenario tests for validation and the disc path search.

use rato_types::{Grid, GridPosition, Lab, Point, Target, Wall};

use super::clearance::segment_clearance;
use super::*;

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Wall {
    Wall {
        height: 4.0,
        corners: vec![
            Point::new(x0, y0),
            Point::new(x1, y0),
            Point::new(x1, y1),
            Point::new(x0, y1),
        ],
    }
}

fn maze(w: f64, h: f64, walls: Vec<Wall>, target: Point, starts: &[Point]) -> (Lab, Grid) {
    let lab = Lab {
        name: "test".into(),
        width: w,
        height: h,
        walls,
        targets: vec![Target {
            center: target,
            radius: 1.0,
        }],
        beacons: vec![],
    };
    let grid = Grid {
        positions: starts
            .iter()
            .map(|&position| GridPosition {
                position,
                heading_deg: 0.0,
            })
            .collect(),
    };
    (lab, grid)
}

fn codes(r: &Report) -> Vec<IssueCode> {
    r.issues.iter().map(|i| i.code).collect()
}

#[test]
fn a_straight_corridor_is_valid_with_its_length() {
    let (lab, grid) = maze(
        10.0,
        2.0,
        vec![],
        Point::new(9.0, 1.0),
        &[Point::new(1.0, 1.0)],
    );
    let r = validate(&lab, &grid);
    assert!(r.is_valid(), "{:?}", r.issues);
    let p = r.path(0, 0).expect("path");
    assert!((p.length - 8.0).abs() < 1e-9, "length {}", p.length);
    assert_eq!(p.points.first(), Some(&Point::new(1.0, 1.0)));
    assert_eq!(p.points.last(), Some(&Point::new(9.0, 1.0)));
}

#[test]
fn a_wall_across_the_corridor_makes_the_target_unreachable() {
    let walls = vec![rect(1.9, 0.0, 2.1, 2.0), rect(4.9, 0.0, 5.1, 2.0)];
    let (lab, grid) = maze(
        10.0,
        2.0,
        walls,
        Point::new(9.0, 1.0),
        &[Point::new(3.0, 1.0)],
    );
    let r = validate(&lab, &grid);
    assert!(!r.is_valid());
    assert_eq!(codes(&r), vec![IssueCode::Unreachable]);
    let i = &r.issues[0];
    assert_eq!(i.subject, Subject::Start(0));
    assert_eq!(i.related, Some(Subject::Target(0)));
    assert!((i.at.x - 4.4).abs() < 0.11, "closest approach {:?}", i.at);
    assert!(i.message.contains("wall 2"), "{}", i.message);
    assert!(require_valid(&lab, &grid).is_err());
}

#[test]
fn every_problem_is_listed_at_once_with_its_location() {
    let walls = vec![rect(4.0, 0.0, 6.0, 3.0)];
    let (mut lab, mut grid) = maze(
        10.0,
        6.0,
        walls,
        Point::new(5.0, 1.0),
        &[
            Point::new(5.0, 2.0),
            Point::new(0.2, 3.0),
            Point::new(12.0, 3.0),
            Point::new(3.7, 2.0),
        ],
    );
    lab.targets[0].radius = 0.4;
    grid.positions.push(GridPosition {
        position: Point::new(f64::NAN, 1.0),
        heading_deg: 0.0,
    });
    let r = validate(&lab, &grid);
    let got: Vec<(IssueCode, Subject, Option<Subject>)> = r
        .issues
        .iter()
        .map(|i| (i.code, i.subject, i.related))
        .collect();
    assert_eq!(
        got,
        vec![
            (
                IssueCode::InsideWall,
                Subject::Start(0),
                Some(Subject::Wall(0))
            ),
            (
                IssueCode::TooCloseToWall,
                Subject::Start(1),
                Some(Subject::Border)
            ),
            (
                IssueCode::OutsideLab,
                Subject::Start(2),
                Some(Subject::Border)
            ),
            (
                IssueCode::TooCloseToWall,
                Subject::Start(3),
                Some(Subject::Wall(0))
            ),
            (IssueCode::NotFinite, Subject::Start(4), None),
            (IssueCode::TargetTooSmall, Subject::Target(0), None),
            (
                IssueCode::InsideWall,
                Subject::Target(0),
                Some(Subject::Wall(0))
            ),
        ]
    );
    assert_eq!(r.issues[1].at, Point::new(0.2, 3.0));
    assert!(
        r.issues[3].message.contains("0.30 units from wall 1"),
        "{}",
        r.issues[3].message
    );
}

#[test]
fn missing_starts_and_targets_and_bad_sizes_are_errors() {
    let lab = Lab {
        width: 4.0,
        height: 4.0,
        ..Lab::default()
    };
    let r = validate(&lab, &Grid::default());
    assert_eq!(codes(&r), vec![IssueCode::NoStart, IssueCode::NoTarget]);
    let lab = Lab {
        width: 0.0,
        height: f64::INFINITY,
        ..Lab::default()
    };
    assert_eq!(
        codes(&validate(&lab, &Grid::default())),
        vec![IssueCode::BadLabSize]
    );
}

#[test]
fn warnings_do_not_block_a_run() {
    let (lab, grid) = maze(
        10.0,
        2.0,
        vec![],
        Point::new(9.0, 1.0),
        &[
            Point::new(1.0, 1.0),
            Point::new(1.6, 1.0),
            Point::new(8.8, 1.0),
        ],
    );
    let r = validate(&lab, &grid);
    assert_eq!(
        codes(&r),
        vec![IssueCode::StartsOverlap, IssueCode::StartInTarget]
    );
    assert!(r.is_valid());
    assert_eq!(r.paths.len(), 3);
}

#[test]
fn gaps_open_only_when_the_disc_fits() {
    for (gap, open) in [(1.2, true), (0.8, false)] {
        let lo = 2.0 - gap / 2.0;
        let walls = vec![rect(4.9, 0.0, 5.1, lo), rect(4.9, lo + gap, 5.1, 4.0)];
        let (lab, grid) = maze(
            10.0,
            4.0,
            walls,
            Point::new(9.0, 2.0),
            &[Point::new(1.0, 2.0)],
        );
        let r = validate(&lab, &grid);
        assert_eq!(r.is_valid(), open, "gap {gap}: {:?}", r.issues);
    }
}

#[test]
fn the_path_around_a_block_is_near_the_exact_length_and_clear() {
    let (lab, grid) = maze(
        10.0,
        10.0,
        vec![rect(4.5, 2.0, 5.5, 8.0)],
        Point::new(9.0, 5.0),
        &[Point::new(1.0, 5.0)],
    );
    let r = validate(&lab, &grid);
    let p = r.path(0, 0).expect("reachable");
    // Exact: tangent to the inflated corner (centre (4.5, 8), radius 0.5), arc, top edge, mirror.
    let d = (3.5f64 * 3.5 + 3.0 * 3.0).sqrt();
    let tangent = (d * d - 0.25).sqrt();
    let phi = (-3.0f64).atan2(-3.5).to_degrees() + 360.0;
    let touch = phi - (0.5 / d).acos().to_degrees();
    let arc = (touch - 90.0).to_radians() * 0.5;
    let exact = 2.0 * (tangent + arc) + 1.0;
    assert!(
        p.length >= exact - 1e-6 && p.length <= exact + 0.15,
        "length {} vs exact {exact}",
        p.length
    );
    for w in p.points.windows(2) {
        assert!(
            segment_clearance(&lab, w[0], w[1]) >= 0.5 - 0.08,
            "segment {:?}",
            w
        );
    }
}

#[test]
fn shortest_disc_path_answers_single_queries() {
    let lab = Lab {
        width: 6.0,
        height: 2.0,
        ..Lab::default()
    };
    let p =
        shortest_disc_path(&lab, Point::new(1.0, 1.0), Point::new(5.0, 1.0), 0.5).expect("path");
    assert!((p.length - 4.0).abs() < 1e-9);
    assert!(shortest_disc_path(&lab, Point::new(1.0, 1.0), Point::new(5.0, 1.0), 1.1).is_none());
}

#[test]
fn huge_labs_get_a_coarser_step() {
    let (lab, grid) = maze(
        200.0,
        200.0,
        vec![],
        Point::new(199.0, 199.0),
        &[Point::new(1.0, 1.0)],
    );
    let r = validate(&lab, &grid);
    assert!(r.is_valid());
    assert!(r.resolution > 0.2 && r.resolution < 0.3, "{}", r.resolution);
    assert!((r.path(0, 0).unwrap().length - 198.0 * 2f64.sqrt()).abs() < 1e-6);
}

#[test]
fn the_report_serialises_for_the_web() {
    let (lab, grid) = maze(
        10.0,
        2.0,
        vec![rect(4.9, 0.0, 5.1, 2.0)],
        Point::new(9.0, 1.0),
        &[Point::new(1.0, 1.0)],
    );
    let json = serde_json::to_string(&validate(&lab, &grid)).unwrap();
    assert!(json.contains(r#""code":"unreachable""#), "{json}");
    assert!(
        json.contains(r#""subject":{"kind":"start","index":0}"#),
        "{json}"
    );
}

#[test]
fn the_reachable_samples_stop_at_a_closed_wall() {
    // A 10 × 2 corridor closed at x = 5: from (1, 1) the disc centre reaches x ∈ [0.5, 4.4] ×
    // y ∈ [0.5, 1.5] (about 3.9 × 1.0 units²), nothing beyond the wall.
    let (lab, _) = maze(
        10.0,
        2.0,
        vec![rect(4.9, 0.0, 5.1, 2.0)],
        Point::new(9.0, 1.0),
        &[Point::new(1.0, 1.0)],
    );
    let free = disc_path::FreeGrid::new(&lab, 0.5, 0.1);
    let reached = free.reachable_from(Point::new(1.0, 1.0));
    let area = reached.len() as f64 * free.step() * free.step();
    assert!((area - 3.9).abs() < 0.5, "area {area}");
    assert!(reached.iter().all(|p| p.x < 4.9), "nothing past the wall");
    assert!(
        free.reachable_from(Point::new(5.0, 1.0)).is_empty(),
        "inside the wall"
    );
}
