//! Random maze generation: a perfect maze (randomised depth-first search, so exactly one path
//! between any two cells) on `cols` × `rows` cells of 2 units, plus an optional share of loops
//! (that fraction of the remaining interior walls removed at random).
//!
//! Deterministic: one [`GenerateOptions`] gives the same maze on every platform (ChaCha8 seeded
//! with `seed`, no global RNG, no floating point in the choices). The start is a random cell,
//! heading towards an open side; the target (radius 1, with a beacon of height 4 on it, as in
//! CiberRato's default lab) is the cell farthest from the start in the perfect maze.

use rand_chacha::ChaCha8Rng;
use rand_core::{Rng, SeedableRng};
use rato_types::{Beacon, GridPosition, Target};

use crate::edit::lattice::{Edge, Lattice, MAX_CELLS_PER_SIDE, WALL_HEIGHT};
use crate::edit::{cell_centre, EditMaze};

/// What to generate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GenerateOptions {
    /// Cells across, 1..=64 (the lab is twice as wide in units).
    pub cols: usize,
    /// Cells up, 1..=64.
    pub rows: usize,
    /// Share of the perfect maze's interior walls removed to make loops, 0..=1 (0 = perfect).
    pub loops: f64,
    /// RNG seed.
    pub seed: u64,
}

/// Options that cannot make a maze.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GenerateError {
    /// Size out of range, or a single cell (no room for a start and a target).
    #[error("a maze must be 1..={MAX_CELLS_PER_SIDE} cells each way and at least 2 cells, not {0} × {1}")]
    BadSize(usize, usize),
    /// Loops share not in 0..=1.
    #[error("the loops share must be between 0 and 1, not {0}")]
    BadLoops(f64),
}

/// Uniform integer in 0..n (n > 0), from the high bits of a 64 × 64-bit product.
fn below(rng: &mut ChaCha8Rng, n: usize) -> usize {
    ((u128::from(rng.next_u64()) * n as u128) >> 64) as usize
}

/// The (up to four) neighbours of cell `c`, the segment between and the heading towards each
/// (degrees), in E, N, W, S order.
fn neighbours(cols: usize, rows: usize, c: usize) -> Vec<(usize, Edge, f64)> {
    let (i, j) = (c % cols, c / cols);
    let mut out = Vec::with_capacity(4);
    if i + 1 < cols {
        out.push((c + 1, Edge::v(i + 1, j), 0.0));
    }
    if j + 1 < rows {
        out.push((c + cols, Edge::h(i, j + 1), 90.0));
    }
    if i > 0 {
        out.push((c - 1, Edge::v(i, j), 180.0));
    }
    if j > 0 {
        out.push((c - cols, Edge::h(i, j), -90.0));
    }
    out
}

/// Generates a maze in editable form (see the module docs).
pub fn generate(opts: GenerateOptions) -> Result<EditMaze, GenerateError> {
    let GenerateOptions {
        cols,
        rows,
        loops,
        seed,
    } = opts;
    let side = 1..=MAX_CELLS_PER_SIDE;
    if !side.contains(&cols) || !side.contains(&rows) || cols * rows < 2 {
        return Err(GenerateError::BadSize(cols, rows));
    }
    if !(0.0..=1.0).contains(&loops) {
        return Err(GenerateError::BadLoops(loops));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut lattice = Lattice::new(cols, rows);
    lattice
        .edges()
        .collect::<Vec<_>>()
        .into_iter()
        .for_each(|e| {
            lattice.set(e, true);
        });
    let n = cols * rows;
    let start = below(&mut rng, n);
    // Randomised depth-first search carving passages; `depth` is the tree distance from start.
    let mut depth = vec![usize::MAX; n];
    depth[start] = 0;
    let mut stack = vec![start];
    while let Some(&c) = stack.last() {
        let fresh: Vec<_> = neighbours(cols, rows, c)
            .into_iter()
            .filter(|(d, _, _)| depth[*d] == usize::MAX)
            .collect();
        if fresh.is_empty() {
            stack.pop();
            continue;
        }
        let (d, e, _) = fresh[below(&mut rng, fresh.len())];
        lattice.set(e, false);
        depth[d] = depth[c] + 1;
        stack.push(d);
    }
    // DFS depth is the path length in a perfect maze (each cell is reached by its only path).
    let target = (0..n)
        .max_by_key(|&c| (depth[c], usize::MAX - c))
        .unwrap_or(0);
    let mut walls = lattice.walls();
    let remove = (loops * walls.len() as f64).round() as usize;
    for k in 0..remove.min(walls.len()) {
        let pick = k + below(&mut rng, walls.len() - k);
        walls.swap(k, pick);
        lattice.set(walls[k], false);
    }
    let heading_deg = neighbours(cols, rows, start)
        .iter()
        .find(|(_, e, _)| !lattice.wall(*e))
        .map_or(0.0, |&(_, _, deg)| deg);
    let cell = |c: usize| cell_centre(c % cols, c / cols);
    let mut maze = EditMaze::empty(cols, rows);
    maze.name = if loops > 0.0 {
        format!("Generated {cols}x{rows} loops {loops} seed {seed}")
    } else {
        format!("Generated {cols}x{rows} seed {seed}")
    };
    maze.lattice = lattice;
    maze.targets = vec![Target {
        center: cell(target),
        radius: 1.0,
    }];
    maze.beacons = vec![Beacon {
        position: cell(target),
        height: WALL_HEIGHT,
    }];
    maze.starts = vec![GridPosition {
        position: cell(start),
        heading_deg,
    }];
    Ok(maze)
}

#[cfg(test)]
mod tests;
