//! Hand-built labs and grids shared by the physics tests (each test file uses a subset).
#![allow(dead_code)]

use rato_types::{Grid, GridPosition, Lab, Point, Wall};

/// An axis-aligned wall block of height 4 from (`x0`, `y0`) to (`x1`, `y1`).
pub fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Wall {
    let c = Point::new;
    Wall {
        height: 4.0,
        corners: vec![c(x0, y0), c(x1, y0), c(x1, y1), c(x0, y1)],
    }
}

/// A grid with one start per `(x, y, heading in degrees)`.
pub fn grid_of(starts: &[(f64, f64, f64)]) -> Grid {
    Grid {
        positions: starts
            .iter()
            .map(|&(x, y, deg)| GridPosition {
                position: Point::new(x, y),
                heading_deg: deg,
            })
            .collect(),
    }
}

/// CiberRato's standard 28 × 14 lab with no walls but the border.
pub fn open_lab() -> Lab {
    Lab {
        name: "open".into(),
        width: 28.0,
        height: 14.0,
        ..Lab::default()
    }
}

/// A corridor along x, 2 units wide between 0.2-thick walls (faces at y = 1.1 and 2.9),
/// closed by an end wall whose face is at x = 10.9.
pub fn corridor() -> Lab {
    Lab {
        name: "corridor".into(),
        width: 20.0,
        height: 4.0,
        walls: vec![
            rect(0.0, 0.9, 20.0, 1.1),
            rect(0.0, 2.9, 20.0, 3.1),
            rect(10.9, 1.1, 11.1, 2.9),
        ],
        ..Lab::default()
    }
}
