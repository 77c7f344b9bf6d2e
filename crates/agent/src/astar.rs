//! A* (paper §VII-B.1): 4-connected, unit cost, Manhattan heuristic, over GROUND only (the known
//! path) or GROUND + UNKNOWN (the optimistic path). Banded open list ([`crate::search::OpenList`]) and flat arrays; tie-break in
//! [`crate::search`]. The start and goal cells are always enterable; cells within `relax`
//! moves of the start need no clearance.

use crate::occupancy::OccupancyGrid;
use crate::search::{passable, SearchScratch, Traverse, NEIGHBOURS};

/// The shortest cell path (start first, goal last) or `None`.
pub fn astar(
    grid: &OccupancyGrid,
    start: usize,
    goal: usize,
    mode: Traverse,
    clearance: usize,
    relax: u32,
    s: &mut SearchScratch,
) -> Option<Vec<usize>> {
    search(
        grid,
        start,
        goal,
        mode,
        clearance,
        relax,
        Costs {
            step: 1,
            unknown: 0,
        },
        s,
    )
}

/// Cost of one move in [`astar_prefer_known`]; an UNKNOWN cell adds 1 on top, so among the
/// shortest paths the one with the fewest UNKNOWN cells wins (paths stay shortest as long as
/// they cross fewer than this many UNKNOWN cells).
pub const MOVE_COST: u32 = 4096;

/// The shortest optimistic (GROUND + UNKNOWN) cell path, and among equally short ones the path
/// with the fewest UNKNOWN cells (profile `swift`): it is all GROUND exactly when a known path
/// as short as the optimistic one exists — the paper's known-versus-unknown test in one
/// search — and its first UNKNOWN cell is the one that can still shorten the way back.
pub fn astar_prefer_known(
    grid: &OccupancyGrid,
    start: usize,
    goal: usize,
    clearance: usize,
    relax: u32,
    s: &mut SearchScratch,
) -> Option<Vec<usize>> {
    let costs = Costs {
        step: MOVE_COST,
        unknown: 1,
    };
    search(
        grid,
        start,
        goal,
        Traverse::Optimistic,
        clearance,
        relax,
        costs,
        s,
    )
}

/// Move costs of a search: `step` per move (the heuristic is Manhattan × `step`), plus
/// `unknown` for entering an UNKNOWN cell.
#[derive(Debug, Clone, Copy)]
struct Costs {
    step: u32,
    unknown: u32,
}

/// The one A* loop behind [`astar`] and [`astar_prefer_known`].
#[allow(clippy::too_many_arguments)]
fn search(
    grid: &OccupancyGrid,
    start: usize,
    goal: usize,
    mode: Traverse,
    clearance: usize,
    relax: u32,
    costs: Costs,
    s: &mut SearchScratch,
) -> Option<Vec<usize>> {
    let (w, n) = (grid.width(), grid.width() * grid.height());
    if start >= n || goal >= n || w == 0 {
        return None;
    }
    if clearance > 0 && goal_confined(grid, start, goal, mode, clearance, relax, s) {
        return None;
    }
    let (gx, gy) = ((goal % w) as isize, (goal / w) as isize);
    let h = |x: isize, y: isize| {
        ((x - gx).unsigned_abs() + (y - gy).unsigned_abs()) as u32 * costs.step
    };
    s.begin(n);
    s.set_band_shift(costs.step.max(1).ilog2());
    s.push(
        start,
        0,
        h((start % w) as isize, (start / w) as isize),
        start,
    );
    while let Some(i) = s.pop_open() {
        if i == goal {
            return Some(s.path(start, goal));
        }
        let g = s.g[i];
        let (x, y) = ((i % w) as isize, (i / w) as isize);
        for (dx, dy) in NEIGHBOURS {
            let (nx, ny) = (x + dx, y + dy);
            if nx < 0 || ny < 0 || nx as usize >= w || ny as usize >= grid.height() {
                continue;
            }
            if !s.in_window(nx, ny) {
                continue;
            }
            let j = ny as usize * w + nx as usize;
            let extra = if costs.unknown > 0 && grid.state(j) == rato_types::CellState::Unknown {
                costs.unknown
            } else {
                0
            };
            let gj = g.saturating_add(costs.step + extra);
            // What `offer` would refuse is refused before the (dearer) passability test.
            if !s.improves(j, gj) {
                continue;
            }
            let r = if g / costs.step < relax { 0 } else { clearance };
            if j != goal && !passable(grid, nx, ny, mode, r) {
                continue;
            }
            s.push(j, gj, h(nx, ny), i);
        }
    }
    None
}

/// Cells [`goal_confined`] visits at most before it leaves the answer to the search.
const POCKET_BUDGET: usize = 4096;

/// Whether a search from `start` surely fails because `goal` lies in a small pocket of cells
/// passable with `clearance` (a start cell in a dead end too narrow for it). A failing search
/// floods everything it can reach from `start` before it gives up — tens of thousands of cells
/// in an open field, for nothing — while a flood from the goal side ends within a few hundred.
///
/// Exact, never a false alarm: on a path the search would find, every cell but the goal more
/// than `relax` moves from `start` passed the clearance test (the relaxed cells lie within
/// `relax` moves of `start`, their successor within `relax + 1`). So a breadth-first flood from
/// `goal` over cells passable with `clearance` meets a cell within `relax + 1` (Manhattan) of
/// `start` whenever such a path exists. Stops at [`POCKET_BUDGET`] cells, answering false.
fn goal_confined(
    grid: &OccupancyGrid,
    start: usize,
    goal: usize,
    mode: Traverse,
    clearance: usize,
    relax: u32,
    s: &mut SearchScratch,
) -> bool {
    let (sx, sy) = grid.xy(start);
    let near_start = |i: usize| {
        let (x, y) = grid.xy(i);
        (x - sx).unsigned_abs() + (y - sy).unsigned_abs() <= relax as usize + 1
    };
    s.begin(grid.width() * grid.height());
    s.push_fifo(goal, 0, goal);
    let mut visited = 0;
    while let Some(i) = s.pop_fifo() {
        visited += 1;
        if near_start(i) || visited > POCKET_BUDGET {
            return false;
        }
        let (x, y) = grid.xy(i);
        for (dx, dy) in NEIGHBOURS {
            let (nx, ny) = (x + dx, y + dy);
            let Some(j) = s.unseen(grid, nx, ny) else {
                continue;
            };
            if passable(grid, nx, ny, mode, clearance) {
                s.push_fifo(j, 0, i);
            }
        }
    }
    true
}

/// Tries each clearance in order; the first path found wins.
pub fn astar_with_fallback(
    grid: &OccupancyGrid,
    start: usize,
    goal: usize,
    mode: Traverse,
    clearances: &[usize],
    relax: u32,
    s: &mut SearchScratch,
) -> Option<Vec<usize>> {
    clearances
        .iter()
        .find_map(|&r| astar(grid, start, goal, mode, r, relax, s))
}
