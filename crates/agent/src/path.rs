//! Trajectory discretisation (spec §1.5, "the key trick"): a fine-grid path is mapped back to
//! agent-frame coordinates, every point is snapped to its maze-cell centre (cells centred on
//! multiples of the square size, because the start is a cell centre), consecutive duplicates are
//! removed and the robot's own cell is dropped. The robot then drives centre to centre.

use rato_types::Point;

use crate::occupancy::OccupancyGrid;

/// Snaps `p` to the centre of its maze cell (`square` units wide, centred on multiples of it).
pub fn snap(p: Point, square: f64) -> Point {
    let s = if square > 0.0 { square } else { 2.0 };
    Point::new(libm::round(p.x / s) * s, libm::round(p.y / s) * s)
}

/// The waypoints of a cell path, seen from the robot at `robot` (its snapped cell is dropped
/// from the front).
pub fn waypoints(grid: &OccupancyGrid, cells: &[usize], robot: Point, square: f64) -> Vec<Point> {
    let mut out: Vec<Point> = Vec::new();
    for &c in cells {
        let p = snap(grid.center(c), square);
        if out.last() != Some(&p) {
            out.push(p);
        }
    }
    if out.first() == Some(&snap(robot, square)) {
        out.remove(0);
    }
    out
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
        let w = waypoints(&g, &cells, Point::new(0.05, -0.1), 2.0);
        assert_eq!(w, vec![Point::new(2.0, 0.0), Point::new(4.0, 0.0)]);
        assert_eq!(snap(Point::new(-0.99, 3.01), 2.0), Point::new(-0.0, 4.0));
    }
}
