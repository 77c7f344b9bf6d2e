//! Helpers shared by the session's integration tests: mazes and lab-truth geometry.
#![allow(dead_code)]

use rato_sim::format::{self, Maze, MicromouseOptions};
use rato_types::{Lab, Point, SimParams};

/// The built-in default lab and grid with `params`.
pub fn default_maze(params: SimParams) -> Maze {
    let mut maze = format::default_maze();
    maze.params = params;
    maze
}

/// A generated 5 × 4 maze (loops 0.2, RNG `seed`) with SimTime `sim_time` and default noise:
/// small and quick, for the timeline tests.
pub fn generated_5x4(seed: u64, sim_time: u32) -> Maze {
    let edit = rato_sim::generate::generate(rato_sim::generate::GenerateOptions {
        cols: 5,
        rows: 4,
        loops: 0.2,
        seed,
    })
    .unwrap_or_else(|e| panic!("{e}"));
    Maze {
        lab: edit.to_lab(),
        grid: edit.to_grid(),
        params: SimParams {
            sim_time,
            ..SimParams::default()
        },
    }
}

/// The default lab without any noise.
pub fn noiseless_default() -> Maze {
    let mut maze = format::default_maze();
    let sim_time = maze.params.sim_time;
    maze.params = SimParams {
        sim_time,
        ..SimParams::noiseless()
    };
    maze
}

/// A 16×16 classic micromouse maze shipped as test data (japan2000).
pub fn micromouse_16() -> Maze {
    let text = include_str!("../data/japan2000.txt");
    match format::parse_micromouse("japan2000.txt", text, &MicromouseOptions::default()) {
        Ok(p) => p.value,
        Err(e) => panic!("test data does not import: {:?}", e.diagnostics),
    }
}

/// Even-odd point-in-polygon.
pub fn inside(poly: &[Point], p: Point) -> bool {
    let mut c = false;
    let n = poly.len();
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + n - 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x {
            c = !c;
        }
    }
    c
}

/// Distance from `p` to segment `a`–`b`.
pub fn segment_distance(p: Point, a: Point, b: Point) -> f64 {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let len2 = dx * dx + dy * dy;
    let t = if len2 == 0.0 {
        0.0
    } else {
        (((p.x - a.x) * dx + (p.y - a.y) * dy) / len2).clamp(0.0, 1.0)
    };
    p.distance(Point::new(a.x + t * dx, a.y + t * dy))
}

/// Distance from `p` to the nearest wall edge (the border included).
pub fn wall_distance(lab: &Lab, p: Point) -> f64 {
    let mut d = f64::INFINITY;
    for w in lab.walls.iter().filter(|w| w.height > 0.0) {
        let n = w.corners.len();
        for i in 0..n {
            d = d.min(segment_distance(p, w.corners[i], w.corners[(i + 1) % n]));
        }
    }
    let border = [
        Point::new(0.0, 0.0),
        Point::new(lab.width, 0.0),
        Point::new(lab.width, lab.height),
        Point::new(0.0, lab.height),
    ];
    for i in 0..4 {
        d = d.min(segment_distance(p, border[i], border[(i + 1) % 4]));
    }
    d
}

/// Whether `p` lies inside a wall polygon.
pub fn in_wall(lab: &Lab, p: Point) -> bool {
    lab.walls
        .iter()
        .any(|w| w.height > 0.0 && w.corners.len() >= 3 && inside(&w.corners, p))
}
