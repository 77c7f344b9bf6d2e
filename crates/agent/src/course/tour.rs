//! The C3/C4 tour (spec §9.5) on the agent's own map: the shortest closed walk from the start
//! through every target it found, by brute force over the visiting orders with A* distances
//! ([`crate::astar::astar`]) on the map's characters taken as a grid (one grid cell per
//! character: `X`, `I` free, anything else blocked; so one maze-cell step is two moves), and
//! the planning path file it hands in.

use crate::astar::astar;
use crate::course::map::AgentMap;
use crate::occupancy::OccupancyGrid;
use crate::search::{SearchScratch, Traverse};

/// Most targets besides the start the brute force takes (8! orders).
pub const MAX_TARGETS: usize = 8;

/// A closed tour over maze cells relative to the start.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Tour {
    /// Maze cells (i, j) from the start (0, 0) back to it, one step apart.
    pub cells: Vec<(i64, i64)>,
    /// Targets left out (not reachable on the map, or beyond [`MAX_TARGETS`]).
    pub missed: usize,
}

impl Tour {
    /// Steps (one maze cell each).
    pub fn steps(&self) -> usize {
        self.cells.len().saturating_sub(1)
    }

    /// The planning path file: one `x y` a line, in lab units (a maze cell is `square`
    /// units) relative to the start, from `0 0` back to `0 0`.
    pub fn path_text(&self, square: f64) -> String {
        let mut s = String::new();
        for &(i, j) in &self.cells {
            let (x, y) = (i as f64 * square, j as f64 * square);
            s.push_str(&format!("{} {}\n", fmt(x), fmt(y)));
        }
        s
    }
}

fn fmt(v: f64) -> String {
    if v == v.trunc() && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{v}")
    }
}

/// The character map as a grid: `X` and `I` GROUND, everything else WALL.
fn char_grid(map: &AgentMap) -> OccupancyGrid {
    let rows: Vec<String> = (0..map.height)
        .rev()
        .map(|ly| {
            (0..map.width)
                .map(|lx| match map.get(lx as i64, ly as i64) {
                    Some(b'X' | b'I') => '.',
                    _ => '#',
                })
                .collect()
        })
        .collect();
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    OccupancyGrid::from_rows(&refs)
}

/// The shortest closed tour from the start through `targets` (maze cells relative to the
/// start; the start itself and repeats are dropped) on `map`. Targets the map cannot reach
/// are left out and counted in [`Tour::missed`].
pub fn shortest_tour(map: &AgentMap, targets: &[(i64, i64)]) -> Tour {
    let grid = char_grid(map);
    let w = map.width as i64;
    let index = |(i, j): (i64, i64)| -> Option<usize> {
        let (lx, ly) = map.cell_char(i, j);
        (map.get(lx, ly).is_some()).then(|| (ly * w + lx) as usize)
    };
    let mut scratch = SearchScratch::default();
    let mut path = |a: usize, b: usize| astar(&grid, a, b, Traverse::Known, 0, 0, &mut scratch);
    let Some(home) = index((0, 0)) else {
        return Tour {
            cells: vec![(0, 0)],
            missed: targets.len(),
        };
    };
    let mut stops = vec![home];
    let mut missed = 0;
    for &t in targets {
        match index(t) {
            Some(k) if !stops.contains(&k) => {
                if stops.len() > MAX_TARGETS || path(home, k).is_none() {
                    missed += 1;
                } else {
                    stops.push(k);
                }
            }
            Some(_) => {}
            None => missed += 1,
        }
    }
    let n = stops.len();
    let mut dist = vec![vec![0usize; n]; n];
    for a in 0..n {
        for b in a + 1..n {
            let d = path(stops[a], stops[b]).map_or(usize::MAX / 4, |p| p.len() - 1);
            dist[a][b] = d;
            dist[b][a] = d;
        }
    }
    let order = best_order(&dist);
    let mut chars: Vec<usize> = vec![home];
    for pair in order.windows(2) {
        if let Some(p) = path(stops[pair[0]], stops[pair[1]]) {
            chars.extend_from_slice(&p[1..]);
        }
    }
    Tour {
        cells: chars_to_cells(map, &chars),
        missed,
    }
}

/// The shortest walk of maze cells from `from` to `to` (relative to the start) on `map`, one
/// step apart, or `None` when the map does not join them.
pub fn cell_path(map: &AgentMap, from: (i64, i64), to: (i64, i64)) -> Option<Vec<(i64, i64)>> {
    let grid = char_grid(map);
    let w = map.width as i64;
    let index = |(i, j): (i64, i64)| -> Option<usize> {
        let (lx, ly) = map.cell_char(i, j);
        (map.get(lx, ly).is_some()).then(|| (ly * w + lx) as usize)
    };
    let mut scratch = SearchScratch::default();
    let p = astar(
        &grid,
        index(from)?,
        index(to)?,
        Traverse::Known,
        0,
        0,
        &mut scratch,
    )?;
    Some(chars_to_cells(map, &p))
}

/// The maze cells among a character path (the characters at cell-centre positions).
fn chars_to_cells(map: &AgentMap, chars: &[usize]) -> Vec<(i64, i64)> {
    let w = map.width as i64;
    let (cx, cy) = map.centre();
    chars
        .iter()
        .map(|&k| (k as i64 % w - cx, k as i64 / w - cy))
        .filter(|&(dx, dy)| dx % 2 == 0 && dy % 2 == 0)
        .map(|(dx, dy)| (dx / 2, dy / 2))
        .collect()
}

/// The visiting order (0 first and last) of least total distance, by brute force over the
/// permutations of 1..n in lexicographic order (the first best wins: deterministic).
fn best_order(dist: &[Vec<usize>]) -> Vec<usize> {
    let n = dist.len();
    let mut perm: Vec<usize> = (1..n).collect();
    let cost = |p: &[usize]| {
        let mut c = 0usize;
        let mut at = 0;
        for &k in p {
            c = c.saturating_add(dist[at][k]);
            at = k;
        }
        c.saturating_add(dist[at][0])
    };
    let mut best = (cost(&perm), perm.clone());
    while next_permutation(&mut perm) {
        let c = cost(&perm);
        if c < best.0 {
            best = (c, perm.clone());
        }
    }
    let mut order = vec![0];
    order.extend(best.1);
    order.push(0);
    order
}

/// The next permutation in lexicographic order; false after the last.
fn next_permutation(p: &mut [usize]) -> bool {
    let n = p.len();
    if n < 2 {
        return false;
    }
    let mut i = n - 1;
    while i > 0 && p[i - 1] >= p[i] {
        i -= 1;
    }
    if i == 0 {
        return false;
    }
    let mut j = n - 1;
    while p[j] <= p[i - 1] {
        j -= 1;
    }
    p.swap(i - 1, j);
    p[i..].reverse();
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map(rows: &[&str]) -> AgentMap {
        let (w, h) = (rows[0].len(), rows.len());
        let mut chars = vec![b' '; w * h];
        for (r, row) in rows.iter().enumerate() {
            for (x, c) in row.bytes().enumerate() {
                chars[(h - 1 - r) * w + x] = c;
            }
        }
        AgentMap {
            width: w,
            height: h,
            chars,
        }
    }

    #[test]
    fn the_tour_takes_the_short_order_and_writes_unit_steps() {
        // 3 × 2 maze cells (11 × 7 characters, start at the centre (5, 3)): cell (−1, 0) is
        // reached only through (−1, −1); targets (1, 0) and (−1, 0).
        let m = map(&[
            "           ",
            "           ",
            "           ",
            "   X|IXX   ",
            "   X X X   ",
            "   XXXXX   ",
            "           ",
        ]);
        let t = shortest_tour(&m, &[(1, 0), (-1, 0), (7, 7)]);
        assert_eq!(t.missed, 1);
        assert_eq!(t.cells.first(), Some(&(0, 0)));
        assert_eq!(t.cells.last(), Some(&(0, 0)));
        assert!(t.cells.contains(&(1, 0)) && t.cells.contains(&(-1, 0)));
        for s in t.cells.windows(2) {
            assert_eq!(
                (s[0].0 - s[1].0).abs() + (s[0].1 - s[1].1).abs(),
                1,
                "{s:?}"
            );
        }
        // Out to (1, 0) and back is 1 + 1; (−1, 0) is 3 away through the row below: 8 either way.
        assert_eq!(t.steps(), 8);
        assert!(t.path_text(2.0).starts_with("0 0\n"));
        assert!(t.path_text(2.0).ends_with("0 0\n"));
    }

    #[test]
    fn permutations_are_all_visited() {
        let mut p = vec![1, 2, 3, 4];
        let mut n = 1;
        while next_permutation(&mut p) {
            n += 1;
        }
        assert_eq!(n, 24);
    }
}
