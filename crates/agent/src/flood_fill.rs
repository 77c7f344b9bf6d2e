//! Exploration planner (paper §VII-B.2, §VII-E): "flood fill" = Dijkstra with h = 0 from the
//! robot cell, 4-connected, unit cost, through GROUND and UNKNOWN cells, stopping at the first
//! UNKNOWN cell whose cost is at least `min_cost` (nearer unknown cells are ignored). The caller
//! tries clearance radii largest first (see [`crate::search::passable`]); cells within `relax`
//! moves of the start need no clearance. Tie-break: see
//! [`crate::search`].

use crate::occupancy::OccupancyGrid;
use crate::search::{passable, SearchScratch, Traverse, NEIGHBOURS};

/// The cell path (start first) from `start` to the nearest UNKNOWN cell at cost ≥ `min_cost` for
/// which `goal_ok` holds, or `None` when no such cell is reachable.
pub fn nearest_unknown(
    grid: &OccupancyGrid,
    start: usize,
    min_cost: u32,
    clearance: usize,
    relax: u32,
    goal_ok: &dyn Fn(usize) -> bool,
    s: &mut SearchScratch,
) -> Option<Vec<usize>> {
    nearest_unknown_in(
        grid,
        Traverse::Optimistic,
        start,
        min_cost,
        clearance,
        relax,
        goal_ok,
        None,
        s,
    )
}

/// A preference among nearly equally near goals (an improvement beyond the paper): once the
/// first goal is found at cost `g0`, every goal up to `g0 + window` is a candidate and the one
/// with the smallest `g + penalty(cell)` wins (ties: the first found). The agent uses it to
/// charge a turn for goals off its heading, so it keeps going straight instead of leaving a
/// corridor half explored.
#[derive(Clone, Copy)]
pub struct Preference<'a> {
    /// Extra cost of a goal cell, in moves.
    pub penalty: &'a dyn Fn(usize) -> u32,
    /// How much farther than the nearest goal a candidate may be, in moves.
    pub window: u32,
}

/// [`nearest_unknown`] crossing the cells `mode` allows (`Optimistic` or `Hopeful`).
#[allow(clippy::too_many_arguments)]
pub fn nearest_unknown_in(
    grid: &OccupancyGrid,
    mode: Traverse,
    start: usize,
    min_cost: u32,
    clearance: usize,
    relax: u32,
    goal_ok: &dyn Fn(usize) -> bool,
    prefer: Option<Preference>,
    s: &mut SearchScratch,
) -> Option<Vec<usize>> {
    let (w, n) = (grid.width(), grid.width() * grid.height());
    if start >= n {
        return None;
    }
    s.begin(n);
    s.push_fifo(start, 0, start);
    // (score, cell, cost of the first goal found)
    let mut best: Option<(u32, usize, u32)> = None;
    while let Some(i) = s.pop_fifo() {
        let g = s.g[i];
        if let (Some((_, _, g0)), Some(p)) = (best, prefer) {
            if g > g0 + p.window {
                break;
            }
        }
        if g >= min_cost && grid.state(i) == rato_types::CellState::Unknown && goal_ok(i) {
            let Some(p) = prefer else {
                return Some(s.path(start, i));
            };
            let score = g + (p.penalty)(i);
            match best {
                Some((b, _, _)) if b <= score => {}
                Some((_, _, g0)) => best = Some((score, i, g0)),
                None => best = Some((score, i, g)),
            }
            continue;
        }
        let (x, y) = ((i % w) as isize, (i / w) as isize);
        for (dx, dy) in NEIGHBOURS {
            let (nx, ny) = (x + dx, y + dy);
            let Some(j) = s.unseen(grid, nx, ny) else {
                continue;
            };
            let r = if g < relax { 0 } else { clearance };
            if !passable(grid, nx, ny, mode, r) {
                continue;
            }
            s.push_fifo(j, g + 1, i);
        }
    }
    best.map(|(_, i, _)| s.path(start, i))
}

#[allow(clippy::too_many_arguments)]
/// Tries each clearance of `clearances` in order and returns the first path found with the
/// clearance that produced it.
pub fn nearest_unknown_with_fallback(
    grid: &OccupancyGrid,
    mode: Traverse,
    start: usize,
    min_cost: u32,
    clearances: &[usize],
    relax: u32,
    goal_ok: &dyn Fn(usize) -> bool,
    prefer: Option<Preference>,
    s: &mut SearchScratch,
) -> Option<(Vec<usize>, usize)> {
    clearances.iter().find_map(|&r| {
        nearest_unknown_in(grid, mode, start, min_cost, r, relax, goal_ok, prefer, s)
            .map(|p| (p, r))
    })
}

/// Ground coverage planner: breadth-first from `start` through visited cells and through GROUND
/// and UNKNOWN cells with `clearance`
/// (relaxed to 0 within `relax` moves of the start) to the nearest cell for which `goal` holds
/// (the caller checks "uncovered, with goal clearance"), at most `max_cost` moves away
/// (`u32::MAX` = anywhere). Returns the cell path, start first.
#[allow(clippy::too_many_arguments)]
pub fn nearest_uncovered(
    grid: &OccupancyGrid,
    start: usize,
    clearance: usize,
    relax: u32,
    max_cost: u32,
    goal: &dyn Fn(usize) -> bool,
    s: &mut SearchScratch,
) -> Option<Vec<usize>> {
    let (w, n) = (grid.width(), grid.width() * grid.height());
    if start >= n {
        return None;
    }
    s.begin(n);
    s.push_fifo(start, 0, start);
    while let Some(i) = s.pop_fifo() {
        let g = s.g[i];
        if i != start && goal(i) {
            return Some(s.path(start, i));
        }
        if g >= max_cost {
            continue;
        }
        let (x, y) = ((i % w) as isize, (i / w) as isize);
        for (dx, dy) in NEIGHBOURS {
            let (nx, ny) = (x + dx, y + dy);
            let Some(j) = s.unseen(grid, nx, ny) else {
                continue;
            };
            let r = if g < relax { 0 } else { clearance };
            // A cell the robot centre stood in is passable whatever the (over-marked) walls
            // around it say.
            if !grid.is_visited(j) && !passable(grid, nx, ny, Traverse::Optimistic, r) {
                continue;
            }
            s.push_fifo(j, g + 1, i);
        }
    }
    None
}
