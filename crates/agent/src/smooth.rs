//! Any-angle paths over known cells (profile `swift`): a grid path of the A* planner is pulled
//! taut — string pulling, as Theta* does during its search — so that every straight leg crosses
//! only GROUND cells whose centres lie at least `clearance` from every WALL or UNKNOWN cell
//! centre. The
//! result is a short polyline the pursuit follower ([`crate::pursuit`]) drives at speed,
//! instead of a staircase of cell-centre waypoints with a stop at each corner.
//!
//! Cost: each leg is found by a doubling-then-bisecting search along the grid path (visibility
//! along a path is nearly monotone; every chosen leg is checked in full, so the result is always
//! clear), each test samples the segment every eighth of a unit against the WALL cells within
//! reach. A 30-unit return costs well under a millisecond.

use rato_types::{CellState, Point};

use crate::occupancy::OccupancyGrid;

/// Sampling step along a segment, units.
const STEP: f64 = 0.125;

/// Whether the straight segment `a`–`b` crosses only GROUND cells whose centres are at least
/// `clearance` units from every WALL or UNKNOWN cell centre (an unseen cell may hide a wall
/// end; outside the grid fails).
pub fn clear_line(grid: &OccupancyGrid, a: Point, b: Point, clearance: f64) -> bool {
    let cs = grid.cell_size();
    let n = (a.distance(b) / STEP).ceil().max(1.0) as usize;
    let reach = (clearance / cs).ceil() as isize;
    let c2 = clearance * clearance;
    let mut last: Option<(usize, usize)> = None;
    for k in 0..=n {
        let t = k as f64 / n as f64;
        let p = Point::new(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t);
        let Some((cx, cy)) = grid.cell_of(p) else {
            return false;
        };
        if last == Some((cx, cy)) {
            continue;
        }
        last = Some((cx, cy));
        let (x, y) = (cx as isize, cy as isize);
        if grid.state_xy(x, y) != CellState::Ground {
            return false;
        }
        for dy in -reach..=reach {
            for dx in -reach..=reach {
                if grid.state_xy(x + dx, y + dy) == CellState::Ground {
                    continue;
                }
                let d2 = ((dx * dx + dy * dy) as f64) * cs * cs;
                if d2 < c2 {
                    return false;
                }
            }
        }
    }
    true
}

/// Pulls the cell path `cells` (start first) taut from `from` (the robot's position): the
/// returned polyline starts at `from`, ends at the last cell's centre, and each leg is
/// [`clear_line`] with `clearance`. Where no leg leaves a point with that clearance (a tight
/// spot), the next cell centre is taken as it is. Empty for an empty path.
pub fn pull(grid: &OccupancyGrid, cells: &[usize], from: Point, clearance: f64) -> Vec<Point> {
    let pts: Vec<Point> = cells.iter().map(|&c| grid.center(c)).collect();
    let Some(&end) = pts.last() else {
        return Vec::new();
    };
    let mut out = vec![from];
    let mut anchor = from;
    let mut i = 0; // index of the last path point reached
    while i + 1 < pts.len() {
        let visible = |j: usize| clear_line(grid, anchor, pts[j], clearance);
        // Doubling, then bisection between the last visible and the first hidden index.
        let mut good = i;
        let mut step = 1;
        let mut bad = None;
        while good + step < pts.len() {
            let j = good + step;
            if visible(j) {
                good = j;
                step *= 2;
            } else {
                bad = Some(j);
                break;
            }
        }
        if let Some(mut hi) = bad {
            while hi - good > 1 {
                let mid = (good + hi) / 2;
                if visible(mid) {
                    good = mid;
                } else {
                    hi = mid;
                }
            }
        }
        if good == i {
            good = i + 1; // nothing clear from here: take the next cell as it is
        }
        anchor = pts[good];
        out.push(anchor);
        i = good;
    }
    if out.last() != Some(&end) {
        out.push(end);
    }
    out
}

/// Length of a polyline, units.
pub fn length(points: &[Point]) -> f64 {
    points.windows(2).map(|w| w[0].distance(w[1])).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::astar::astar;
    use crate::search::{SearchScratch, Traverse};

    fn grid(rows: &[&str]) -> OccupancyGrid {
        OccupancyGrid::from_rows(rows)
    }

    #[test]
    fn an_l_shaped_corridor_becomes_two_legs_round_the_corner() {
        // 0.25-unit cells; a corridor going east then north, 8 cells wide.
        let mut rows = Vec::new();
        for r in 0..30 {
            let row: String = (0..30)
                .map(|c| {
                    let in_east = (2..10).contains(&r) && c < 28;
                    let in_north = (20..28).contains(&c) && r < 28;
                    if r >= 28 || c >= 28 || !(in_east || in_north) {
                        '#'
                    } else {
                        '.'
                    }
                })
                .collect();
            rows.push(row);
        }
        let rows: Vec<&str> = rows.iter().map(String::as_str).collect();
        let g = grid(&rows);
        let w = g.width();
        // from_rows puts the first row on top: row r of the picture is y = 29 − r.
        let idx = |c: usize, r: usize| (29 - r) * w + c;
        let mut s = SearchScratch::default();
        let cells = astar(&g, idx(1, 5), idx(24, 25), Traverse::Known, 0, 0, &mut s).unwrap();
        let from = g.center(cells[0]);
        let poly = pull(&g, &cells, from, 0.5);
        assert!(poly.len() <= 4, "{poly:?}");
        assert!(length(&poly) < crate::search::moves(&cells) as f64 * 0.25);
        for leg in poly.windows(2) {
            assert!(clear_line(&g, leg[0], leg[1], 0.5) || leg[0].distance(leg[1]) <= 0.36);
        }
    }

    #[test]
    fn a_line_through_unknown_or_too_near_a_wall_is_not_clear() {
        let g = grid(&["..........", "....#.....", "..........", "....?....."]);
        // from_rows: the first row is the top one (y = 3); the wall is at (4, 2).
        let a = g.center(10);
        let b = g.center(19);
        assert!(
            clear_line(&g, a, b, 0.2),
            "one row below the wall, 0.25 away"
        );
        assert!(!clear_line(&g, a, b, 0.3));
        let c = g.center(9);
        assert!(
            !clear_line(&g, g.center(0), c, 0.0),
            "crosses the unknown cell"
        );
    }
}
