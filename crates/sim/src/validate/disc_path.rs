//! Shortest paths for a disc (the robot, radius 0.5) through a lab, on a fine sample grid.
//!
//! Method: the lab is sampled on square cells of side `h` (0.1 by default, coarser only for
//! labs above [`MAX_CELLS`] cells). A cell is free when its centre has exact clearance ≥ the
//! radius (see [`clearance`](super::clearance)). Dijkstra runs from the goal over the free cells,
//! 8-connected without cutting corners; a start then walks down the distance field, and the
//! cell path is string-pulled and its turns rounded towards the clearance arcs ([`super::refine`]):
//! each kept segment is checked exactly (clearance ≥ radius along the whole segment against
//! every wall and the border).
//!
//! Accuracy: reachability is exact except for passages whose width is within about `h` of the
//! disc's diameter (a gap of exactly 1.0 between two walls may be reported closed). The length
//! is that of a feasible polyline, so it is an upper bound of the true shortest length; on the
//! repository's mazes it exceeds the tangent-graph length of `world::shortest_disc_path` by
//! a few hundredths of a unit per turn (checked by `tests/editor_corpus.rs`). Only steps between
//! neighbouring sample cells (≤ `h`·√2 long) are kept without the exact check; along them the
//! clearance may dip by at most `h`/√2 below the radius.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use rato_types::{Lab, Point};
use serde::{Deserialize, Serialize};

use super::clearance::{edges, inside_polygon, is_solid, point_segment_distance};
use super::refine::Obstacles;

/// The most sample cells a lab is searched with; larger labs get a coarser sample step.
pub const MAX_CELLS: f64 = 500_000.0;

/// A collision-free path for a disc: polyline from the start to the goal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DiscPath {
    /// Length of the polyline, in lab units.
    pub length: f64,
    /// Corners of the polyline, start first and goal last.
    pub points: Vec<Point>,
}

/// Where a search that could not reach the goal got closest to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Blocked {
    /// The reachable point nearest to the goal (lab units).
    pub closest: Point,
    /// Its straight-line distance to the goal.
    pub distance_left: f64,
}

/// The free-space sample of a lab for a disc of a given radius.
pub struct FreeGrid<'a> {
    lab: &'a Lab,
    radius: f64,
    h: f64,
    nx: usize,
    ny: usize,
    free: Vec<bool>,
}

/// Distances (lab units along the grid) from every free cell to one goal cell.
pub struct Field {
    goal: Point,
    dist: Vec<f64>,
}

#[derive(PartialEq)]
struct Entry(f64, usize);
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        other.0.total_cmp(&self.0).then(other.1.cmp(&self.1))
    }
}

const STEPS: [(i64, i64); 8] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
];

impl<'a> FreeGrid<'a> {
    /// Samples `lab` for a disc of `radius`, with a sample step of at least `resolution`.
    /// The lab size must be positive and finite.
    pub fn new(lab: &'a Lab, radius: f64, resolution: f64) -> Self {
        let h = resolution.max((lab.width * lab.height / MAX_CELLS).sqrt());
        let nx = ((lab.width / h).ceil() as usize).max(1);
        let ny = ((lab.height / h).ceil() as usize).max(1);
        let mut grid = FreeGrid {
            lab,
            radius,
            h,
            nx,
            ny,
            free: vec![false; nx * ny],
        };
        for j in 0..ny {
            for i in 0..nx {
                let c = grid.center(j * nx + i);
                grid.free[j * nx + i] = c.x >= radius
                    && c.y >= radius
                    && lab.width - c.x >= radius
                    && lab.height - c.y >= radius;
            }
        }
        for wall in lab.walls.iter().filter(|w| is_solid(w)) {
            grid.carve(wall);
        }
        grid
    }

    /// The sample step in lab units.
    pub fn step(&self) -> f64 {
        self.h
    }

    fn carve(&mut self, wall: &rato_types::Wall) {
        let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        for c in &wall.corners {
            x0 = x0.min(c.x);
            y0 = y0.min(c.y);
            x1 = x1.max(c.x);
            y1 = y1.max(c.y);
        }
        let r = self.radius;
        let range = |lo: f64, hi: f64, n: usize| {
            let a = ((lo - r) / self.h - 0.5).floor().max(0.0) as usize;
            let b = (((hi + r) / self.h - 0.5).ceil().max(0.0) as usize).min(n - 1);
            (a, b)
        };
        let ((i0, i1), (j0, j1)) = (range(x0, x1, self.nx), range(y0, y1, self.ny));
        for j in j0..=j1 {
            for i in i0..=i1 {
                let k = j * self.nx + i;
                if !self.free[k] {
                    continue;
                }
                let p = self.center(k);
                let near = edges(wall).any(|(a, b)| point_segment_distance(p, a, b) < r);
                if near || inside_polygon(p, &wall.corners) {
                    self.free[k] = false;
                }
            }
        }
    }

    fn center(&self, k: usize) -> Point {
        let (i, j) = (k % self.nx, k / self.nx);
        Point::new((i as f64 + 0.5) * self.h, (j as f64 + 0.5) * self.h)
    }

    /// Free neighbours of cell `k` with the step length (no corner cutting).
    fn neighbours(&self, k: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        let (i, j) = ((k % self.nx) as i64, (k / self.nx) as i64);
        STEPS.iter().filter_map(move |&(di, dj)| {
            let cell = |a: i64, b: i64| -> Option<usize> {
                (a >= 0 && b >= 0 && (a as usize) < self.nx && (b as usize) < self.ny)
                    .then(|| b as usize * self.nx + a as usize)
                    .filter(|&c| self.free[c])
            };
            let n = cell(i + di, j + dj)?;
            if di != 0 && dj != 0 {
                cell(i + di, j)?;
                cell(i, j + dj)?;
                Some((n, self.h * std::f64::consts::SQRT_2))
            } else {
                Some((n, self.h))
            }
        })
    }

    /// The free cell whose centre is nearest to `p`, within three cells.
    fn snap(&self, p: Point) -> Option<usize> {
        let ci = (p.x / self.h - 0.5).round() as i64;
        let cj = (p.y / self.h - 0.5).round() as i64;
        let mut best: Option<(f64, usize)> = None;
        for j in cj - 3..=cj + 3 {
            for i in ci - 3..=ci + 3 {
                if i < 0 || j < 0 || i as usize >= self.nx || j as usize >= self.ny {
                    continue;
                }
                let k = j as usize * self.nx + i as usize;
                let d = p.distance(self.center(k));
                if self.free[k] && best.is_none_or(|(bd, _)| d < bd) {
                    best = Some((d, k));
                }
            }
        }
        best.map(|(_, k)| k)
    }

    /// Dijkstra from `goal` over the free cells; `None` when the goal has no free cell nearby.
    pub fn field(&self, goal: Point) -> Option<Field> {
        let source = self.snap(goal)?;
        let mut dist = vec![f64::INFINITY; self.free.len()];
        let mut heap = BinaryHeap::new();
        dist[source] = 0.0;
        heap.push(Entry(0.0, source));
        while let Some(Entry(d, k)) = heap.pop() {
            if d > dist[k] {
                continue;
            }
            for (n, cost) in self.neighbours(k) {
                if d + cost < dist[n] {
                    dist[n] = d + cost;
                    heap.push(Entry(d + cost, n));
                }
            }
        }
        Some(Field { goal, dist })
    }

    /// The path from `start` to the field's goal, or where the disc gets closest to it.
    pub fn path(&self, field: &Field, start: Point) -> Result<DiscPath, Blocked> {
        let Some(mut k) = self.snap(start).filter(|&k| field.dist[k].is_finite()) else {
            return Err(self.blocked(start, field.goal));
        };
        let mut points = vec![start, self.center(k)];
        while field.dist[k] > 0.0 {
            let next = self
                .neighbours(k)
                .min_by(|a, b| (field.dist[a.0] + a.1).total_cmp(&(field.dist[b.0] + b.1)));
            match next {
                Some((n, _)) if field.dist[n] < field.dist[k] => k = n,
                _ => break,
            }
            points.push(self.center(k));
        }
        points.push(field.goal);
        let obstacles = Obstacles::new(self.lab, self.radius);
        let pulled = obstacles.string_pull(&corners_only(&points));
        let points = obstacles.shorten(pulled, 2);
        let length = points.windows(2).map(|w| w[0].distance(w[1])).sum();
        Ok(DiscPath { length, points })
    }

    /// Centres (lab units) of every free sample cell the disc can reach from `from`, moving as
    /// the path search does (8-connected, no corner cutting), in cell order; empty when `from`
    /// has no free cell within three samples. Each stands for an `h` × `h` square
    /// ([`FreeGrid::step`]).
    pub fn reachable_from(&self, from: Point) -> Vec<Point> {
        let Some(s) = self.snap(from) else {
            return Vec::new();
        };
        let mut seen = vec![false; self.free.len()];
        let mut stack = vec![s];
        seen[s] = true;
        while let Some(k) = stack.pop() {
            for (n, _) in self.neighbours(k) {
                if !seen[n] {
                    seen[n] = true;
                    stack.push(n);
                }
            }
        }
        (0..seen.len())
            .filter(|&k| seen[k])
            .map(|k| self.center(k))
            .collect()
    }

    /// Flood from `start` and report the reachable sample nearest to `goal`.
    fn blocked(&self, start: Point, goal: Point) -> Blocked {
        let mut closest = start;
        if let Some(s) = self.snap(start) {
            let mut seen = vec![false; self.free.len()];
            let mut stack = vec![s];
            seen[s] = true;
            while let Some(k) = stack.pop() {
                let c = self.center(k);
                if c.distance(goal) < closest.distance(goal) {
                    closest = c;
                }
                for (n, _) in self.neighbours(k) {
                    if !seen[n] {
                        seen[n] = true;
                        stack.push(n);
                    }
                }
            }
        }
        Blocked {
            closest,
            distance_left: closest.distance(goal),
        }
    }
}

/// Drops the points where the cell path goes straight on (keeps the first and last).
fn corners_only(points: &[Point]) -> Vec<Point> {
    let mut out: Vec<Point> = Vec::with_capacity(points.len());
    for (i, &p) in points.iter().enumerate() {
        if i > 0 && i + 1 < points.len() {
            let (a, b) = (out[out.len() - 1], points[i + 1]);
            let turn = (p.x - a.x) * (b.y - p.y) - (p.y - a.y) * (b.x - p.x);
            if turn.abs() < 1e-12 && out.len() > 1 {
                continue;
            }
        }
        out.push(p);
    }
    out
}

/// Shortest path for a disc of `radius` from `from` to `to` (one query; validation reuses one
/// [`Field`] for every start). `None` when `to` cannot be reached or the lab size is not
/// positive and finite. Accuracy as in the module docs, with the default step 0.1.
pub fn shortest_disc_path(lab: &Lab, from: Point, to: Point, radius: f64) -> Option<DiscPath> {
    if !(lab.width > 0.0 && lab.height > 0.0 && lab.width.is_finite() && lab.height.is_finite()) {
        return None;
    }
    let grid = FreeGrid::new(lab, radius, 0.1);
    grid.path(&grid.field(to)?, from).ok()
}
