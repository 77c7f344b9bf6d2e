//! The optimal visiting order of `planning.out` (spec §9.5, `cbRobot::updateStatePlanning`):
//! shortest beacon-to-beacon distances on the 4-connected graph of cell centres (edges of 2
//! units between centres whose ray meets no wall), then every order of beacons 1..n−1 between
//! a start and an end at beacon 0, in `std::next_permutation` order, the first strictly
//! shortest kept.

use crate::world::control_loop::reachable;
use crate::world::wall_geometry::WallSet;
use glam::DVec2;
use rato_types::Lab;
use std::collections::VecDeque;

/// Most beacons a tour is computed for: one digit each in the map, and 9! orders at most.
pub const MAX_TOUR_BEACONS: usize = 10;

/// The official "no path" distance (`MAXINT`), used between beacons the graph does not join.
pub const NO_PATH: f64 = 2_147_483_647.0;

/// An optimal closed tour over the beacons.
#[derive(Debug, Clone, PartialEq)]
pub struct Tour {
    /// Beacon indices, starting and ending at 0.
    pub order: Vec<usize>,
    /// Its length in lab units.
    pub length: f64,
}

/// The tour, for labs with 2 to [`MAX_TOUR_BEACONS`] beacons (the official simulator writes
/// no tour for fewer than 2).
pub fn optimal_tour(lab: &Lab, walls: &WallSet) -> Option<Tour> {
    let n = lab.beacons.len();
    if !(2..=MAX_TOUR_BEACONS).contains(&n) {
        return None;
    }
    let graph = CellGraph::new(lab, walls);
    let nodes: Vec<Option<usize>> = lab
        .beacons
        .iter()
        .map(|b| graph.node(b.position.x, b.position.y))
        .collect();
    let mut dist = vec![vec![NO_PATH; n]; n];
    for i in 0..n {
        let Some(from) = nodes[i] else { continue };
        let d = graph.distances(from);
        for j in (i + 1)..n {
            if let Some(Some(hops)) = nodes[j].map(|t| d[t]) {
                dist[i][j] = 2.0 * hops as f64;
                dist[j][i] = dist[i][j];
            }
        }
    }
    let mut path: Vec<usize> = (0..n).chain([0]).collect();
    let mut best = Tour {
        order: path.clone(),
        length: f64::from(i32::MAX),
    };
    loop {
        let len: f64 = path.windows(2).map(|p| dist[p[0]][p[1]]).sum();
        if len < best.length {
            best = Tour {
                order: path.clone(),
                length: len,
            };
        }
        if !next_permutation(&mut path[1..n]) {
            break;
        }
    }
    Some(best)
}

/// `std::next_permutation`: the next lexicographic order, false (and sorted) after the last.
fn next_permutation(v: &mut [usize]) -> bool {
    let Some(i) = (1..v.len()).rev().find(|&i| v[i - 1] < v[i]) else {
        v.reverse();
        return false;
    };
    let j = (i..v.len()).rev().find(|&j| v[j] > v[i - 1]).unwrap_or(i);
    v.swap(i - 1, j);
    v[i..].reverse();
    true
}

/// Cell centres (2cx+1, 2cy+1) and the wall-free links between neighbours.
struct CellGraph {
    cols: usize,
    rows: usize,
    /// Per node: east, north links open.
    east: Vec<bool>,
    north: Vec<bool>,
}

impl CellGraph {
    fn new(lab: &Lab, walls: &WallSet) -> Self {
        // Official loops: x = 1, 3, … while x < Width − 2 (links east), y likewise.
        let cols = count_centres(lab.width);
        let rows = count_centres(lab.height);
        let mut east = vec![false; cols * rows];
        let mut north = vec![false; cols * rows];
        let c = |i: usize| i as f64 * 2.0 + 1.0;
        for y in 0..rows {
            for x in 0..cols {
                let from = DVec2::new(c(x), c(y));
                if c(x) < lab.width - 2.0 && reachable(walls, from, from + DVec2::X * 2.0) {
                    east[y * cols + x] = true;
                }
                if c(y) < lab.height - 2.0 && reachable(walls, from, from + DVec2::Y * 2.0) {
                    north[y * cols + x] = true;
                }
            }
        }
        Self {
            cols,
            rows,
            east,
            north,
        }
    }

    /// The node whose centre is (x, y), else the cell containing it.
    fn node(&self, x: f64, y: f64) -> Option<usize> {
        let (cx, cy) = ((x / 2.0).floor(), (y / 2.0).floor());
        let ok = cx >= 0.0 && cy >= 0.0 && (cx as usize) < self.cols && (cy as usize) < self.rows;
        ok.then(|| cy as usize * self.cols + cx as usize)
    }

    /// Hop counts from `from` (breadth-first; every edge is 2 units).
    fn distances(&self, from: usize) -> Vec<Option<u32>> {
        let mut d = vec![None; self.cols * self.rows];
        d[from] = Some(0);
        let mut queue = VecDeque::from([from]);
        while let Some(n) = queue.pop_front() {
            let hops = d[n].unwrap_or(0) + 1;
            let (x, y) = (n % self.cols, n / self.cols);
            let mut next = Vec::with_capacity(4);
            if self.east[n] {
                next.push(n + 1);
            }
            if x > 0 && self.east[n - 1] {
                next.push(n - 1);
            }
            if self.north[n] {
                next.push(n + self.cols);
            }
            if y > 0 && self.north[n - self.cols] {
                next.push(n - self.cols);
            }
            for m in next {
                if d[m].is_none() {
                    d[m] = Some(hops);
                    queue.push_back(m);
                }
            }
        }
        d
    }
}

/// Cell centres 1, 3, 5, … below `size` (the official loops' nodes), at most 4096.
fn count_centres(size: f64) -> usize {
    if size.is_finite() && size > 1.0 {
        (((size - 1.0) / 2.0).ceil() as usize).min(4096)
    } else {
        0
    }
}

#[cfg(test)]
mod tests {
    use super::next_permutation;

    #[test]
    fn next_permutation_walks_every_order_once() {
        let mut v = vec![1, 2, 3];
        let mut seen = vec![v.clone()];
        while next_permutation(&mut v) {
            seen.push(v.clone());
        }
        assert_eq!(seen.len(), 6);
        assert_eq!(seen[1], vec![1, 3, 2]);
        assert_eq!(v, vec![1, 2, 3], "sorted again after the last");
    }
}
