//! Trajectory discretisation (spec §1.5, "the key trick"): a fine-grid path is mapped back to
//! agent-frame coordinates, every point is snapped to its maze-cell centre (cells centred on
//! multiples of the square size, because the start is a cell centre), consecutive duplicates are
//! removed and the robot's own cell is dropped. The robot then drives centre to centre.

use rato_types::{CellState, Point};

use crate::occupancy::OccupancyGrid;

/// Snaps `p` to the centre of its maze cell (`square` units wide, centred on multiples of it).
pub fn snap(p: Point, square: f64) -> Point {
    let s = if square > 0.0 { square } else { 2.0 };
    Point::new(libm::round(p.x / s) * s, libm::round(p.y / s) * s)
}

/// The waypoints of a cell path, seen from the robot at `robot` (its snapped cell is dropped
/// from the front).
///
/// With `corner_clearance` set (a fix beyond the paper), the robot's own cell centre is kept when
/// the straight line from the robot to the next waypoint passes closer than that to a WALL cell:
/// a robot standing near its cell's edge would otherwise cut the corner of the wall end between
/// it and the next cell centre and drive into it.
pub fn waypoints(
    grid: &OccupancyGrid,
    cells: &[usize],
    robot: Point,
    square: f64,
    corner_clearance: Option<f64>,
) -> Vec<Point> {
    let mut out: Vec<Point> = Vec::new();
    for &c in cells {
        let p = snap(grid.center(c), square);
        if out.last() != Some(&p) {
            out.push(p);
        }
    }
    if out.first() == Some(&snap(robot, square)) {
        let keep = match (corner_clearance, out.get(1)) {
            (Some(r), Some(&next)) => !segment_clear(grid, robot, next, r),
            _ => false,
        };
        if !keep {
            out.remove(0);
        }
    }
    out
}

/// Whether every point of the segment `a`–`b` is farther than `clearance` (units, measured
/// between cell centres) from every WALL cell of `grid`.
pub fn segment_clear(grid: &OccupancyGrid, a: Point, b: Point, clearance: f64) -> bool {
    let step = grid.cell_size() / 2.0;
    let n = (a.distance(b) / step).ceil().max(1.0) as usize;
    let reach = (clearance / grid.cell_size()).ceil() as isize;
    for k in 0..=n {
        let t = k as f64 / n as f64;
        let p = Point::new(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t);
        let Some((cx, cy)) = grid.cell_of(p) else {
            return false;
        };
        for dy in -reach..=reach {
            for dx in -reach..=reach {
                let (x, y) = (cx as isize + dx, cy as isize + dy);
                if grid.state_xy(x, y) != CellState::Wall {
                    continue;
                }
                let c = Point::new(
                    grid.center(0).x + x as f64 * grid.cell_size(),
                    grid.center(0).y + y as f64 * grid.cell_size(),
                );
                if c.distance(p) < clearance {
                    return false;
                }
            }
        }
    }
    true
}

/// Agent-frame centres of a cell path (for the debug view).
pub fn centres(grid: &OccupancyGrid, cells: &[usize]) -> Vec<Point> {
    cells.iter().map(|&c| grid.center(c)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snapping_dedups_and_drops_the_robot_cell() {
        let g = OccupancyGrid::around_start(8.0, 8.0, 4, 0.15);
        let cells: Vec<usize> = (0..17)
            .map(|k| g.index_of(Point::new(0.1 + 0.25 * k as f64, 0.1)).unwrap())
            .collect();
        let w = waypoints(&g, &cells, Point::new(0.05, -0.1), 2.0, None);
        assert_eq!(w, vec![Point::new(2.0, 0.0), Point::new(4.0, 0.0)]);
        assert_eq!(snap(Point::new(-0.99, 3.01), 2.0), Point::new(-0.0, 4.0));
    }

    #[test]
    fn the_own_cell_centre_is_kept_when_the_shortcut_cuts_a_wall_end() {
        // The robot stands low in its cell (0, 0) beside a wall stub that ends just below the
        // cell centres' line; the path goes up to the centre, then east to (2, 0). Driving
        // straight to (2, 0) would graze the stub's end.
        let mut g = OccupancyGrid::around_start(8.0, 8.0, 4, 0.15);
        for k in 0..6 {
            let idx = g.index_of(Point::new(1.1, -0.4 - 0.25 * k as f64)).unwrap();
            g.set_state(idx, CellState::Wall);
        }
        let robot = Point::new(0.3, -0.8);
        let cells: Vec<usize> = [(0.3, -0.8), (0.3, -0.1), (0.3, 0.1), (1.1, 0.1), (2.1, 0.1)]
            .iter()
            .map(|&(x, y)| g.index_of(Point::new(x, y)).unwrap())
            .collect();
        let plain = waypoints(&g, &cells, robot, 2.0, None);
        assert_eq!(plain, vec![Point::new(2.0, 0.0)]);
        let kept = waypoints(&g, &cells, robot, 2.0, Some(0.45));
        assert_eq!(kept, vec![Point::new(0.0, 0.0), Point::new(2.0, 0.0)]);
        assert!(segment_clear(
            &g,
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
            0.3
        ));
    }
}
