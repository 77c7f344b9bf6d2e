//! The exploration frontier as a heat layer, derived from a snapshot's occupancy map: the
//! observed-free cells next to a never-observed one (where exploring can go on), each with its
//! flood-fill distance through observed-free cells from the robot's estimated position. That
//! wave is the one the agent's exploration goal comes from (it heads for the nearest unknown
//! cell), so the hottest cells are where it is about to go. A pure function of the snapshot:
//! the worker sends nothing more for it, and it costs nothing while the layer is off.

use std::collections::VecDeque;

use rato_types::{CellState, OccupancyView, Point};

/// One frontier cell: its column and row in the map and its flood-fill distance in cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FrontierCell {
    /// Column (x) in the map.
    pub x: usize,
    /// Row (y) in the map, from the bottom.
    pub y: usize,
    /// 4-connected steps from the robot's cell through observed-free cells.
    pub distance: u32,
}

/// The frontier cells reachable from `from` (lab frame, the map's frame), nearest first; empty
/// when `from` is off the map or the map is malformed.
pub fn frontier(occ: &OccupancyView, from: Point) -> Vec<FrontierCell> {
    let (w, h) = (occ.width, occ.height);
    if occ.cell_size <= 0.0 || w == 0 || h == 0 || occ.cells.len() < w * h {
        return Vec::new();
    }
    let fx = ((from.x - occ.origin.x) / occ.cell_size).floor();
    let fy = ((from.y - occ.origin.y) / occ.cell_size).floor();
    if !(fx >= 0.0 && fy >= 0.0 && fx < w as f64 && fy < h as f64) {
        return Vec::new();
    }
    let start = fy as usize * w + fx as usize;
    let cell = |i: usize| occ.cells[i];
    let neighbours = |i: usize| {
        let (x, y) = (i % w, i / w);
        [
            (x > 0).then(|| i - 1),
            (x + 1 < w).then(|| i + 1),
            (y > 0).then(|| i - w),
            (y + 1 < h).then(|| i + w),
        ]
        .into_iter()
        .flatten()
    };
    let mut dist = vec![u32::MAX; w * h];
    let mut queue = VecDeque::from([start]);
    dist[start] = 0;
    let mut out = Vec::new();
    // The robot's own cell counts as free (at the start it may not be observed yet).
    while let Some(i) = queue.pop_front() {
        let d = dist[i];
        if neighbours(i).any(|n| cell(n) == CellState::Unknown) {
            out.push(FrontierCell {
                x: i % w,
                y: i / w,
                distance: d,
            });
        }
        for n in neighbours(i) {
            if dist[n] == u32::MAX && cell(n) == CellState::Ground {
                dist[n] = d + 1;
                queue.push_back(n);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(rows: &[&str]) -> OccupancyView {
        // Top row first in the picture; the map's rows go from the bottom.
        let height = rows.len();
        let width = rows[0].len();
        let mut cells = Vec::with_capacity(width * height);
        for r in rows.iter().rev() {
            cells.extend(r.chars().map(|c| match c {
                '.' => CellState::Ground,
                '#' => CellState::Wall,
                _ => CellState::Unknown,
            }));
        }
        OccupancyView {
            origin: Point::new(0.0, 0.0),
            cell_size: 1.0,
            width,
            height,
            cells,
        }
    }

    #[test]
    fn frontier_cells_are_free_cells_next_to_unknown_ones_with_their_distance() {
        let occ = map(&["#?##", "#..#", "#..#", "####"]);
        // The robot in the bottom-left free cell (column 1, row 1).
        let f = frontier(&occ, Point::new(1.5, 1.5));
        // Only (1, 2) touches the unknown cell (1, 3): one step up from the robot's cell.
        assert_eq!(
            f,
            vec![FrontierCell {
                x: 1,
                y: 2,
                distance: 1
            }]
        );
    }

    #[test]
    fn walls_block_the_wave_and_nearest_come_first() {
        let occ = map(&["??????", "......", "####.#", "......"]);
        let f = frontier(&occ, Point::new(0.5, 0.5));
        // Around the wall row: up the right end (x 4), then the top free row.
        assert!(!f.is_empty());
        assert!(f.windows(2).all(|p| p[0].distance <= p[1].distance));
        assert!(f.iter().all(|c| c.y == 2));
        assert_eq!(
            f[0],
            FrontierCell {
                x: 4,
                y: 2,
                distance: 6
            }
        );
    }

    #[test]
    fn off_the_map_or_malformed_gives_nothing() {
        let occ = map(&["?.", ".."]);
        assert!(frontier(&occ, Point::new(-1.0, 0.5)).is_empty());
        assert!(frontier(&occ, Point::new(f64::NAN, 0.5)).is_empty());
        let mut bad = occ.clone();
        bad.cells.pop();
        assert!(frontier(&bad, Point::new(0.5, 0.5)).is_empty());
    }
}
