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

/// Wall posts at the maze lattice's vertices (row labs, micromouse): a leg keeps `clearance`
/// from every vertex (odd multiples of half a `square` in the agent frame, whose origin is a
/// cell centre). A wall end sits on a vertex and is the part of a wall the IR sees worst, so
/// the evidence grid alone can leave a leg grazing it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Posts {
    /// Maze-cell side, units.
    pub square: f64,
    /// Smallest distance from a leg to a vertex, units.
    pub clearance: f64,
}

/// Closest point of segment `a`–`b` to `p`: (parameter in [0, 1], squared distance).
pub(crate) fn project(p: Point, a: Point, b: Point) -> (f64, f64) {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p.x - a.x) * dx + (p.y - a.y) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let q = Point::new(a.x + t * dx, a.y + t * dy);
    (t, (q.x - p.x).powi(2) + (q.y - p.y).powi(2))
}

/// Distance from `p` to the segment `a`–`b`.
fn segment_distance(p: Point, a: Point, b: Point) -> f64 {
    project(p, a, b).1.sqrt()
}

/// Whether the segment `a`–`b` keeps the posts' clearance from every lattice vertex.
fn clear_of_posts(a: Point, b: Point, posts: Posts) -> bool {
    let (s, r) = (posts.square, posts.clearance);
    let half = s / 2.0;
    let range = |lo: f64, hi: f64| {
        let k0 = libm::ceil((lo - r - half) / s) as i64;
        let k1 = libm::floor((hi + r - half) / s) as i64;
        k0..=k1
    };
    for kx in range(a.x.min(b.x), a.x.max(b.x)) {
        for ky in range(a.y.min(b.y), a.y.max(b.y)) {
            let v = Point::new(half + kx as f64 * s, half + ky as f64 * s);
            if segment_distance(v, a, b) < r {
                return false;
            }
        }
    }
    true
}

/// Whether the straight segment `a`–`b` crosses only GROUND cells whose centres are at least
/// `clearance` units from every WALL or UNKNOWN cell centre (an unseen cell may hide a wall
/// end; outside the grid fails).
pub fn clear_line(
    grid: &OccupancyGrid,
    a: Point,
    b: Point,
    clearance: f64,
    posts: Option<Posts>,
) -> bool {
    if posts.is_some_and(|p| !clear_of_posts(a, b, p)) {
        return false;
    }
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

/// Pulls the path through `pts` (start first) taut from `from` (the robot's position): the
/// returned polyline starts at `from`, ends at the last point, and each leg is [`clear_line`]
/// with `clearance` (and the posts). Where no leg leaves a point with that clearance (a tight
/// spot), the next point is taken as it is — so the points must be safe to drive between
/// (grid cells of a clearance A* path, or maze-cell centres in a lattice maze). Empty for no
/// points.
pub fn pull(
    grid: &OccupancyGrid,
    pts: &[Point],
    from: Point,
    clearance: f64,
    posts: Option<Posts>,
) -> Vec<Point> {
    let Some(&end) = pts.last() else {
        return Vec::new();
    };
    // The robot's position is point 0: where nothing is clear from it, the first path point
    // is taken as it is.
    let pts: Vec<Point> = std::iter::once(from).chain(pts.iter().copied()).collect();
    let mut out = vec![from];
    let mut anchor = from;
    let mut i = 0; // index of the last point reached
    while i + 1 < pts.len() {
        let visible = |j: usize| clear_line(grid, anchor, pts[j], clearance, posts);
        // Doubling, then bisection between the last visible and the first hidden index.
        let mut good = i;
        let mut step = 1;
        let mut bad = None;
        while good + 1 < pts.len() {
            let j = (good + step).min(pts.len() - 1);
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
            good = i + 1; // nothing clear from here: take the next point as it is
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

/// Maze-cell centres joined by lattice moves only: a diagonal step (a grid path cutting past a
/// lattice vertex snaps to diagonal neighbours) becomes two orthogonal ones through the corner
/// centre whose legs cross GROUND only (the first one when neither does); repeated points are
/// dropped.
pub fn orthogonal(grid: &OccupancyGrid, centres: &[Point]) -> Vec<Point> {
    let mut out: Vec<Point> = Vec::with_capacity(centres.len() + 4);
    for &p in centres {
        if let Some(&q) = out.last() {
            if q == p {
                continue;
            }
            if (q.x - p.x).abs() > 1e-9 && (q.y - p.y).abs() > 1e-9 {
                let (a, b) = (Point::new(p.x, q.y), Point::new(q.x, p.y));
                let ok = |m: Point| {
                    clear_line(grid, q, m, 0.0, None) && clear_line(grid, m, p, 0.0, None)
                };
                out.push(if ok(a) || !ok(b) { a } else { b });
            }
        }
        out.push(p);
    }
    out
}

/// `points` with the midpoint of every pair of neighbours inserted: in a lattice maze a
/// taut path through a staircase runs through the middles of the cell sides, not the centres.
pub fn with_midpoints(points: &[Point]) -> Vec<Point> {
    let mut out = Vec::with_capacity(points.len() * 2);
    for (k, &p) in points.iter().enumerate() {
        if k > 0 {
            let q = points[k - 1];
            out.push(Point::new((p.x + q.x) / 2.0, (p.y + q.y) / 2.0));
        }
        out.push(p);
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
        let pts: Vec<Point> = cells.iter().map(|&c| g.center(c)).collect();
        let poly = pull(&g, &pts, from, 0.5, None);
        assert!(poly.len() <= 4, "{poly:?}");
        assert!(length(&poly) < crate::search::moves(&cells) as f64 * 0.25);
        for leg in poly.windows(2) {
            assert!(clear_line(&g, leg[0], leg[1], 0.5, None) || leg[0].distance(leg[1]) <= 0.36);
        }
    }

    #[test]
    fn a_line_through_unknown_or_too_near_a_wall_is_not_clear() {
        let g = grid(&["..........", "....#.....", "..........", "....?....."]);
        // from_rows: the first row is the top one (y = 3); the wall is at (4, 2).
        let a = g.center(10);
        let b = g.center(19);
        assert!(
            clear_line(&g, a, b, 0.2, None),
            "one row below the wall, 0.25 away"
        );
        assert!(!clear_line(&g, a, b, 0.3, None));
        let c = g.center(9);
        assert!(
            !clear_line(&g, g.center(0), c, 0.0, None),
            "crosses the unknown cell"
        );
    }

    #[test]
    fn legs_keep_clear_of_lattice_posts() {
        let posts = Posts {
            square: 2.0,
            clearance: 0.8,
        };
        // The post at (1, 1): a diagonal through it fails, lines along the cell centres pass.
        let o = Point::new(0.0, 0.0);
        assert!(!clear_of_posts(o, Point::new(2.0, 2.0), posts));
        assert!(clear_of_posts(o, Point::new(4.0, 0.0), posts));
        assert!(!clear_of_posts(
            Point::new(0.0, 0.5),
            Point::new(4.0, 0.5),
            posts
        ));
        assert!(clear_of_posts(o, Point::new(0.0, -6.0), posts));
    }
}
