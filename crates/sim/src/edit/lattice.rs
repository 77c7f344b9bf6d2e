//! The wall lattice of a cell maze: `cols` × `rows` cells of 2 × 2 units, walls 0.2 thick
//! centred on the interior cell boundaries (as CiberRato's row-pattern labs, spec §6.1). The
//! outer boundary is always closed by the lab's own border and is not stored.

use rato_types::{Point, Wall, MAZE_CELL_SIZE};
use serde::{Deserialize, Serialize};

/// Full thickness of a lattice wall, in lab units.
pub const WALL_THICKNESS: f64 = 0.2;
/// Height of lattice walls (CiberRato's row walls).
pub const WALL_HEIGHT: f64 = 4.0;
/// The largest lattice, in cells per side (a 64 × 64 maze is 128 × 128 units).
pub const MAX_CELLS_PER_SIDE: usize = 64;

/// Orientation of a wall segment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Orient {
    /// Along x, on the line y = 2·`j`, over x ∈ [2·`i`, 2·`i` + 2].
    Horizontal,
    /// Along y, on the line x = 2·`i`, over y ∈ [2·`j`, 2·`j` + 2].
    Vertical,
}

/// One interior wall segment of the lattice (one cell side).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Edge {
    /// Horizontal or vertical.
    pub orient: Orient,
    /// Column index (see [`Orient`]).
    pub i: usize,
    /// Row index (see [`Orient`]).
    pub j: usize,
}

impl Edge {
    /// A horizontal segment on y = 2j over cell column i.
    pub const fn h(i: usize, j: usize) -> Self {
        Edge {
            orient: Orient::Horizontal,
            i,
            j,
        }
    }
    /// A vertical segment on x = 2i over cell row j.
    pub const fn v(i: usize, j: usize) -> Self {
        Edge {
            orient: Orient::Vertical,
            i,
            j,
        }
    }
    /// The segment's end points in lab units.
    pub fn ends(self) -> (Point, Point) {
        let (x, y) = (
            self.i as f64 * MAZE_CELL_SIZE,
            self.j as f64 * MAZE_CELL_SIZE,
        );
        match self.orient {
            Orient::Horizontal => (Point::new(x, y), Point::new(x + MAZE_CELL_SIZE, y)),
            Orient::Vertical => (Point::new(x, y), Point::new(x, y + MAZE_CELL_SIZE)),
        }
    }
}

/// Which interior cell sides carry a wall.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Lattice {
    cols: usize,
    rows: usize,
    /// Horizontal segments, index `(j - 1) * cols + i` for j in 1..rows.
    horizontal: Vec<bool>,
    /// Vertical segments, index `j * (cols - 1) + (i - 1)` for i in 1..cols.
    vertical: Vec<bool>,
}

impl Lattice {
    /// An empty lattice of `cols` × `rows` cells (each clamped to 1..=[`MAX_CELLS_PER_SIDE`]).
    pub fn new(cols: usize, rows: usize) -> Self {
        let (cols, rows) = (
            cols.clamp(1, MAX_CELLS_PER_SIDE),
            rows.clamp(1, MAX_CELLS_PER_SIDE),
        );
        Lattice {
            cols,
            rows,
            horizontal: vec![false; cols * (rows - 1)],
            vertical: vec![false; (cols - 1) * rows],
        }
    }

    /// Cells across (x).
    pub fn cols(&self) -> usize {
        self.cols
    }

    /// Cells up (y).
    pub fn rows(&self) -> usize {
        self.rows
    }

    fn slot(&self, e: Edge) -> Option<usize> {
        match e.orient {
            Orient::Horizontal if e.i < self.cols && e.j >= 1 && e.j < self.rows => {
                Some((e.j - 1) * self.cols + e.i)
            }
            Orient::Vertical if e.j < self.rows && e.i >= 1 && e.i < self.cols => {
                Some(e.j * (self.cols - 1) + e.i - 1)
            }
            _ => None,
        }
    }

    /// True when `e` is an interior segment of this lattice.
    pub fn contains(&self, e: Edge) -> bool {
        self.slot(e).is_some()
    }

    /// True when the segment carries a wall. Border segments are always walls.
    pub fn wall(&self, e: Edge) -> bool {
        match (self.slot(e), e.orient) {
            (Some(k), Orient::Horizontal) => self.horizontal[k],
            (Some(k), Orient::Vertical) => self.vertical[k],
            (None, _) => true,
        }
    }

    /// Sets a segment; returns false (and changes nothing) for a border or outside segment.
    pub fn set(&mut self, e: Edge, on: bool) -> bool {
        match (self.slot(e), e.orient) {
            (Some(k), Orient::Horizontal) => self.horizontal[k] = on,
            (Some(k), Orient::Vertical) => self.vertical[k] = on,
            (None, _) => return false,
        }
        true
    }

    /// Every interior segment, horizontal ones first (row by row), then vertical ones.
    pub fn edges(&self) -> impl Iterator<Item = Edge> + '_ {
        let h = (1..self.rows).flat_map(move |j| (0..self.cols).map(move |i| Edge::h(i, j)));
        let v = (0..self.rows).flat_map(move |j| (1..self.cols).map(move |i| Edge::v(i, j)));
        h.chain(v)
    }

    /// The interior segments that carry a wall, in [`edges`](Self::edges) order.
    pub fn walls(&self) -> Vec<Edge> {
        self.edges().filter(|&e| self.wall(e)).collect()
    }

    /// Removes every interior wall.
    pub fn clear(&mut self) {
        self.horizontal.iter_mut().for_each(|w| *w = false);
        self.vertical.iter_mut().for_each(|w| *w = false);
    }

    /// A copy resized to `cols` × `rows` cells, keeping the segments that still fit.
    pub fn resized(&self, cols: usize, rows: usize) -> Self {
        let mut out = Lattice::new(cols, rows);
        for e in self.walls() {
            out.set(e, true);
        }
        out
    }

    /// The interior segment nearest to `p` (lab units), if within `tolerance` of its middle
    /// line and not beyond its ends: what a click on the canvas means.
    pub fn nearest_edge(&self, p: Point, tolerance: f64) -> Option<Edge> {
        let s = MAZE_CELL_SIZE;
        let (fx, fy) = (p.x / s, p.y / s);
        let (dx, dy) = ((fx - fx.round()).abs() * s, (fy - fy.round()).abs() * s);
        let cand = if dy <= dx {
            (fy.round() >= 0.0 && fx >= 0.0)
                .then(|| Edge::h(fx.floor() as usize, fy.round() as usize))
        } else {
            (fx.round() >= 0.0 && fy >= 0.0)
                .then(|| Edge::v(fx.round() as usize, fy.floor() as usize))
        };
        cand.filter(|&e| dx.min(dy) <= tolerance && self.contains(e))
    }

    /// The walls as CiberRato polygons (counter-clockwise rectangles, 0.2 thick, height 4):
    /// maximal straight runs merged, horizontal runs first. Coordinates are computed as
    /// `integer / 10` so they equal the decimals a file would hold (exact round trip).
    pub fn to_walls(&self) -> Vec<Wall> {
        let mut out = Vec::new();
        for j in 1..self.rows {
            for (a, b) in runs((0..self.cols).map(|i| self.wall(Edge::h(i, j)))) {
                out.push(rect_tenths(
                    20 * a as i64,
                    20 * j as i64 - 1,
                    20 * b as i64,
                    20 * j as i64 + 1,
                ));
            }
        }
        for i in 1..self.cols {
            for (a, b) in runs((0..self.rows).map(|j| self.wall(Edge::v(i, j)))) {
                out.push(rect_tenths(
                    20 * i as i64 - 1,
                    20 * a as i64,
                    20 * i as i64 + 1,
                    20 * b as i64,
                ));
            }
        }
        out
    }

    /// The lattice segments a wall polygon stands for, if it is a lattice wall: an axis-aligned
    /// rectangle 0.2 thick (±1e-6), centred on an interior cell boundary, covering whole cell
    /// sides (its ends on the lattice, or 0.1 beyond, as posts). `None` for any other wall.
    pub fn recognise(&self, wall: &Wall) -> Option<Vec<Edge>> {
        const EPS: f64 = 1e-6;
        if wall.corners.len() != 4 || (wall.height - WALL_HEIGHT).abs() > EPS {
            return None;
        }
        let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
        for c in &wall.corners {
            (x0, y0, x1, y1) = (x0.min(c.x), y0.min(c.y), x1.max(c.x), y1.max(c.y));
        }
        let on_box = |c: &Point| {
            ((c.x - x0).abs() < EPS || (c.x - x1).abs() < EPS)
                && ((c.y - y0).abs() < EPS || (c.y - y1).abs() < EPS)
        };
        if !wall.corners.iter().all(on_box) {
            return None;
        }
        let line = |lo: f64, hi: f64| -> Option<usize> {
            let mid = (lo + hi) / 2.0 / MAZE_CELL_SIZE;
            ((hi - lo - WALL_THICKNESS).abs() < EPS
                && (mid - mid.round()).abs() * MAZE_CELL_SIZE < EPS
                && mid > 0.5)
                .then_some(mid.round() as usize)
        };
        let span = |lo: f64, hi: f64| -> Option<(usize, usize)> {
            let snap = |v: f64, post: f64| {
                let c = v / MAZE_CELL_SIZE;
                let r = ((v + post) / MAZE_CELL_SIZE).round();
                ((c - c.round()).abs() * MAZE_CELL_SIZE < EPS)
                    .then_some(c.round())
                    .or(((v + post - r * MAZE_CELL_SIZE).abs() < EPS).then_some(r))
            };
            let (a, b) = (
                snap(lo, WALL_THICKNESS / 2.0)?,
                snap(hi, -WALL_THICKNESS / 2.0)?,
            );
            (a >= 0.0 && b > a).then_some((a as usize, b as usize))
        };
        let edges: Vec<Edge> =
            if let Some(j) = line(y0, y1).filter(|_| x1 - x0 > WALL_THICKNESS + EPS) {
                let (a, b) = span(x0, x1)?;
                (a..b).map(|i| Edge::h(i, j)).collect()
            } else {
                let i = line(x0, x1)?;
                let (a, b) = span(y0, y1)?;
                (a..b).map(|j| Edge::v(i, j)).collect()
            };
        edges.iter().all(|&e| self.contains(e)).then_some(edges)
    }
}

/// Maximal runs of `true` as half-open index ranges.
fn runs(flags: impl Iterator<Item = bool>) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut open = None;
    let mut n = 0;
    for (k, on) in flags.enumerate() {
        match (on, open) {
            (true, None) => open = Some(k),
            (false, Some(a)) => {
                out.push((a, k));
                open = None;
            }
            _ => {}
        }
        n = k + 1;
    }
    if let Some(a) = open {
        out.push((a, n));
    }
    out
}

/// A counter-clockwise rectangle from corner coordinates given in tenths of a unit.
fn rect_tenths(x0: i64, y0: i64, x1: i64, y1: i64) -> Wall {
    let t = |v: i64| v as f64 / 10.0;
    Wall {
        height: WALL_HEIGHT,
        corners: vec![
            Point::new(t(x0), t(y0)),
            Point::new(t(x1), t(y0)),
            Point::new(t(x1), t(y1)),
            Point::new(t(x0), t(y1)),
        ],
    }
}
