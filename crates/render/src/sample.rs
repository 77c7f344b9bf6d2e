//! A small hand-made [`Frame`] (a 14 × 7 lab with a square wall, an L-shaped wall, a target, a
//! beacon, one robot with an estimate, an occupancy map and every path kind), for tests and demos.

use rato_types::{
    Beacon, CellState, Frame, Lab, OccupancyView, PathKind, PathView, Point, Pose, RobotView,
    Target, Wall,
};

fn pts(v: &[(f64, f64)]) -> Vec<Point> {
    v.iter().map(|&(x, y)| Point::new(x, y)).collect()
}

/// The sample frame. Known facts tests rely on: (5, 3.5) is inside the square wall;
/// (9.5, 2.5) is inside the L wall; (11, 3) is in the L's notch (floor, unknown on the map);
/// (8.5, 3) is a map wall cell off any true wall; (1, 6) is plain
/// floor far from everything; the robot stands at (2, 1) heading east.
pub fn frame() -> Frame {
    let lab = Lab {
        name: "sample".into(),
        width: 14.0,
        height: 7.0,
        walls: vec![
            Wall {
                height: 1.0,
                corners: pts(&[(4.0, 2.5), (6.0, 2.5), (6.0, 4.5), (4.0, 4.5)]),
            },
            Wall {
                height: 1.0,
                corners: pts(&[
                    (9.0, 1.0),
                    (12.0, 1.0),
                    (12.0, 2.0),
                    (10.0, 2.0),
                    (10.0, 4.0),
                    (9.0, 4.0),
                ]),
            },
        ],
        targets: vec![Target {
            center: Point::new(12.5, 5.5),
            radius: 1.0,
        }],
        beacons: vec![Beacon {
            position: Point::new(12.5, 5.5),
            height: 4.0,
        }],
    };
    let (w, h) = (14 * 4, 7 * 4);
    let cells = (0..w * h)
        .map(|i| match (i % w, i / w) {
            (x, _) if x < 32 => CellState::Ground,
            (x, _) if x < 40 => CellState::Wall,
            _ => CellState::Unknown,
        })
        .collect();
    Frame {
        cycle: 42,
        lab,
        starts: vec![Pose::new(1.0, 1.0, 0.0)],
        robots: vec![RobotView {
            pose: Pose::new(2.0, 1.0, 0.0),
            estimated: Some(Pose::new(2.2, 1.1, 0.05)),
            collided: true,
            ir_angles: [0.0f64, 60.0, -60.0, 180.0]
                .iter()
                .map(|d| d.to_radians())
                .collect(),
            ir_values: vec![0.5, 1.0, 2.0, 0.0],
            trail: pts(&[(1.0, 1.0), (1.5, 1.0), (2.0, 1.0)]),
        }],
        occupancy: Some(OccupancyView {
            origin: Point::new(0.0, 0.0),
            cell_size: 0.25,
            width: w,
            height: h,
            cells,
        }),
        paths: vec![
            PathView {
                kind: PathKind::Exploration,
                points: pts(&[(2.0, 1.0), (2.0, 6.0)]),
            },
            PathView {
                kind: PathKind::Known,
                points: pts(&[(3.0, 6.5), (8.0, 6.5)]),
            },
            PathView {
                kind: PathKind::Unknown,
                points: pts(&[(3.0, 6.0), (8.0, 6.0)]),
            },
            PathView {
                kind: PathKind::Return,
                points: pts(&[(3.0, 5.5), (8.0, 5.5)]),
            },
        ],
        goal: Some(Point::new(11.0, 3.0)),
        drawing: Vec::new(),
        course: None,
    }
}
