//! Tests of the lattice, the editable maze, the history and the share code.

use rato_types::{Grid, Lab, Point, Wall};

use super::lattice::{Edge, Lattice};
use super::*;
use crate::validate::{validate, IssueCode};

fn corridor() -> EditMaze {
    // 5 × 1 cells: one corridor from the start (1, 1) to the target (9, 1).
    let mut m = EditMaze::empty(5, 1);
    m.name = "corridor".into();
    m
}

#[test]
fn lattice_walls_round_trip_through_polygons() {
    let mut l = Lattice::new(4, 3);
    for e in [
        Edge::h(0, 1),
        Edge::h(1, 1),
        Edge::h(3, 2),
        Edge::v(2, 0),
        Edge::v(2, 1),
        Edge::v(3, 2),
    ] {
        assert!(l.set(e, true));
    }
    assert!(
        !l.set(Edge::h(0, 0), true),
        "border segments are not stored"
    );
    assert!(!l.set(Edge::v(4, 0), true));
    let walls = l.to_walls();
    assert_eq!(walls.len(), 4, "runs are merged: {walls:?}");
    assert_eq!(walls[0].corners[0], Point::new(0.0, 1.9));
    assert_eq!(walls[0].corners[2], Point::new(4.0, 2.1));
    let mut back = Lattice::new(4, 3);
    for w in &walls {
        for e in back.recognise(w).expect("lattice wall") {
            back.set(e, true);
        }
    }
    assert_eq!(back, l);
}

#[test]
fn recognise_accepts_posts_and_rejects_other_walls() {
    let l = Lattice::new(4, 4);
    let rect = |x0: f64, y0: f64, x1: f64, y1: f64| Wall {
        height: 4.0,
        corners: vec![
            Point::new(x0, y0),
            Point::new(x0, y1),
            Point::new(x1, y1),
            Point::new(x1, y0),
        ],
    };
    assert_eq!(
        l.recognise(&rect(1.9, -0.1, 2.1, 4.1)),
        Some(vec![Edge::v(1, 0), Edge::v(1, 1)])
    );
    assert_eq!(
        l.recognise(&rect(1.9, 4.0, 6.1, 4.1)),
        None,
        "not centred on a line"
    );
    assert_eq!(
        l.recognise(&rect(0.0, 3.9, 6.0, 4.1)),
        Some(vec![Edge::h(0, 2), Edge::h(1, 2), Edge::h(2, 2)])
    );
    assert_eq!(l.recognise(&rect(1.75, 0.0, 2.25, 2.0)), None, "0.5 thick");
    assert_eq!(
        l.recognise(&rect(0.0, 7.9, 2.0, 8.1)),
        None,
        "on the border"
    );
    assert_eq!(l.recognise(&rect(3.9, 3.9, 4.1, 4.1)), None, "a lone post");
}

#[test]
fn from_lab_keeps_other_walls_and_to_lab_returns_them() {
    let mut m = corridor();
    m.lattice = Lattice::new(5, 2);
    m.height = 4.0;
    m.lattice.set(Edge::v(2, 0), true);
    let odd = Wall {
        height: 1.0,
        corners: vec![
            Point::new(7.0, 2.5),
            Point::new(8.0, 2.5),
            Point::new(7.5, 3.5),
        ],
    };
    m.extra_walls.push(odd.clone());
    let (lab, grid) = (m.to_lab(), m.to_grid());
    assert_eq!(lab.walls.len(), 2);
    assert_eq!(lab.walls[1], odd);
    assert_eq!(EditMaze::from_lab(&lab, &grid), m);
    assert!(!m.on_lattice());
}

#[test]
fn nearest_edge_is_what_a_click_means() {
    let l = Lattice::new(3, 3);
    assert_eq!(
        l.nearest_edge(Point::new(3.0, 2.1), 0.4),
        Some(Edge::h(1, 1))
    );
    assert_eq!(
        l.nearest_edge(Point::new(4.05, 5.0), 0.4),
        Some(Edge::v(2, 2))
    );
    assert_eq!(
        l.nearest_edge(Point::new(3.0, 3.0), 0.4),
        None,
        "cell middle"
    );
    assert_eq!(l.nearest_edge(Point::new(3.0, 0.1), 0.4), None, "border");
}

#[test]
fn a_wall_across_the_only_corridor_is_reported_and_undone() {
    let mut ed = Editor::new(corridor());
    assert!(validate(&ed.maze().to_lab(), &ed.maze().to_grid()).is_valid());
    assert_eq!(
        ed.apply(Op::ToggleWall {
            edge: Edge::v(2, 0)
        }),
        Ok(true)
    );
    let r = validate(&ed.maze().to_lab(), &ed.maze().to_grid());
    assert_eq!(
        r.issues.iter().map(|i| i.code).collect::<Vec<_>>(),
        vec![IssueCode::Unreachable]
    );
    assert!(ed.undo());
    let r = validate(&ed.maze().to_lab(), &ed.maze().to_grid());
    assert!(r.is_valid());
    assert!((r.path(0, 0).unwrap().length - 8.0).abs() < 1e-9);
    assert!(ed.redo());
    assert!(ed.maze().lattice.wall(Edge::v(2, 0)));
}

#[test]
fn a_gesture_is_one_undo_step_and_no_op_edits_add_none() {
    let mut ed = Editor::new(EditMaze::empty(4, 4));
    ed.begin();
    for i in 0..4 {
        ed.apply(Op::SetWall {
            edge: Edge::h(i, 2),
            on: true,
        })
        .unwrap();
    }
    ed.apply(Op::MoveTarget {
        index: 0,
        to: Point::new(5.0, 5.0),
    })
    .unwrap();
    ed.end();
    assert_eq!(
        ed.apply(Op::SetWall {
            edge: Edge::h(0, 2),
            on: true
        }),
        Ok(false)
    );
    assert_eq!(ed.undo_len(), 1);
    assert_eq!(
        ed.maze().beacons[0].position,
        Point::new(5.0, 5.0),
        "the beacon follows its target"
    );
    assert!(ed.undo());
    assert_eq!(ed.maze(), &EditMaze::empty(4, 4));
    assert!(!ed.undo());
}

#[test]
fn bad_edits_are_refused_and_change_nothing() {
    let mut ed = Editor::new(EditMaze::empty(3, 3));
    for _ in 0..4 {
        ed.apply(Op::AddStart {
            at: Point::new(3.0, 3.0),
            heading_deg: 270.0,
        })
        .unwrap();
    }
    assert_eq!(ed.maze().starts[1].heading_deg, -90.0);
    let before = ed.maze().clone();
    assert_eq!(
        ed.apply(Op::AddStart {
            at: Point::new(3.0, 3.0),
            heading_deg: 0.0
        }),
        Err(EditError::TooManyStarts)
    );
    assert_eq!(
        ed.apply(Op::MoveStart {
            index: 9,
            to: Point::new(1.0, 1.0)
        }),
        Err(EditError::NoSuchStart(9))
    );
    assert!(ed
        .apply(Op::SetTargetRadius {
            index: 0,
            radius: f64::NAN
        })
        .is_err());
    assert!(ed
        .apply(Op::MoveTarget {
            index: 0,
            to: Point::new(f64::INFINITY, 1.0)
        })
        .is_err());
    assert_eq!(
        ed.apply(Op::ToggleWall {
            edge: Edge::h(0, 0)
        }),
        Err(EditError::NotInterior)
    );
    assert_eq!(ed.maze(), &before);
    ed.apply(Op::MoveStart {
        index: 0,
        to: Point::new(-4.0, 99.0),
    })
    .unwrap();
    assert_eq!(
        ed.maze().starts[0].position,
        Point::new(0.0, 6.0),
        "clamped into the lab"
    );
}

#[test]
fn resize_keeps_what_fits_and_pulls_starts_and_targets_inside() {
    let mut m = EditMaze::empty(6, 6);
    m.lattice.set(Edge::v(1, 0), true);
    m.lattice.set(Edge::v(5, 5), true);
    Op::Resize { cols: 3, rows: 2 }.apply(&mut m).unwrap();
    assert_eq!((m.width, m.height), (6.0, 4.0));
    assert!(m.lattice.wall(Edge::v(1, 0)));
    assert_eq!(m.lattice.walls().len(), 1);
    assert_eq!(m.targets[0].center, Point::new(5.0, 3.0));
    assert_eq!(m.beacons[0].position, Point::new(5.0, 3.0));
    assert!(m.on_lattice());
}

#[test]
fn share_codes_are_short_exact_and_checked() {
    let mut m = EditMaze::empty(16, 16);
    for (k, e) in m
        .lattice
        .edges()
        .collect::<Vec<_>>()
        .into_iter()
        .enumerate()
    {
        m.lattice.set(e, k % 3 == 0);
    }
    m.targets[0].radius = 1.25;
    m.starts[0].heading_deg = 0.1 + 0.2; // not a short decimal: stored as f64 bits
    let code = share::encode(&m);
    assert!(code.len() < 160, "{} chars", code.len());
    assert_eq!(share::decode(&code), Ok(m));
    assert!(share::decode(&code[..code.len() - 3]).is_err());
    let e = share::decode("AB*").unwrap_err();
    assert_eq!(e.at, 2);
    assert!(share::decode("Ag").unwrap_err().what.contains("version"));
}

#[test]
fn from_lab_of_an_empty_lab_does_not_panic() {
    let m = EditMaze::from_lab(&Lab::default(), &Grid::default());
    assert_eq!((m.lattice.cols(), m.lattice.rows()), (1, 1));
}
