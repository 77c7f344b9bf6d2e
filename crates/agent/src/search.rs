//! Shared machinery of the grid planners: flat per-cell arrays reused across searches
//! (generation stamps instead of clearing), a binary-heap open list, the neighbour order and the
//! passability rule.
//!
//! The A* open list ([`OpenList`]) keeps the current band of priorities in a binary heap and
//! later bands in plain vectors: with a consistent heuristic most of the open cells wait in a
//! later band, so they cost a vector push instead of a heap sift, and each heap holds one
//! contour of the search instead of all of it.
//!
//! **Tie-break (documented, reproducible):** the open list pops the smallest `f = g + h`; among
//! equal `f`, the smallest `h` (the node nearer the goal); among those, the earliest pushed
//! (FIFO). Neighbours are pushed east (+x), west (−x), south (−y), north (+y) — the original's
//! order, whose grid y axis pointed south. With `h = 0` (flood fill) this is a breadth-first
//! search in that neighbour order.

use std::cmp::Ordering;
use std::collections::{BinaryHeap, VecDeque};

use rato_types::CellState;

use crate::occupancy::OccupancyGrid;

/// Which cells a search may cross.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Traverse {
    /// GROUND only (the known path).
    Known,
    /// GROUND and UNKNOWN (the optimistic path; flood fill).
    Optimistic,
    /// GROUND, UNKNOWN and weak WALL cells (few wall observations): the last-resort
    /// exploration search before a target is declared unreachable.
    Hopeful,
}

/// Neighbour offsets in push order: east, west, south, north.
pub const NEIGHBOURS: [(isize, isize); 4] = [(1, 0), (-1, 0), (0, -1), (0, 1)];

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Open {
    pub f: u32,
    pub h: u32,
    pub seq: u32,
    pub idx: u32,
}

impl Ord for Open {
    fn cmp(&self, o: &Self) -> Ordering {
        // BinaryHeap is a max-heap: reverse so the smallest (f, h, seq) pops first.
        (o.f, o.h, o.seq).cmp(&(self.f, self.h, self.seq))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// A priority queue of [`Open`] cells popping the smallest `(f, h, seq)` first, like one binary
/// heap, built for A*: priorities are grouped in bands of `2^shift` (`f >> shift`; the shift is
/// the log of the move cost, so a band is one contour `moves + manhattan`). The current band
/// and any lower one live in a heap; later bands wait unordered in vectors until the heap
/// runs dry, then the next non-empty band is heapified. Any push order is served exactly as
/// one heap would serve it: every cell in the heap has a band ≤ the current one, every cell
/// waiting has a later band.
#[derive(Debug, Clone, Default)]
pub(crate) struct OpenList {
    shift: u32,
    /// The band being served, and the band of `later[0]`; `None` before the first push.
    band: Option<(u32, u32)>,
    cur: BinaryHeap<Open>,
    later: Vec<Vec<Open>>,
    /// Cells waiting in `later`, and one past the highest index used since the last clear.
    waiting: usize,
    used: usize,
}

impl OpenList {
    /// Empties the list; bands become `2^shift` priorities wide.
    pub(crate) fn clear(&mut self, shift: u32) {
        self.shift = shift.min(31);
        self.band = None;
        self.cur.clear();
        for v in &mut self.later[..self.used] {
            v.clear();
        }
        self.waiting = 0;
        self.used = 0;
    }

    pub(crate) fn push(&mut self, o: Open) {
        let b = o.f >> self.shift;
        let (band, base) = *self.band.get_or_insert((b, b));
        if b <= band {
            self.cur.push(o);
            return;
        }
        let k = (b - base) as usize;
        if self.later.len() <= k {
            self.later.resize_with(k + 1, Vec::new);
        }
        self.later[k].push(o);
        self.waiting += 1;
        self.used = self.used.max(k + 1);
    }

    pub(crate) fn pop(&mut self) -> Option<Open> {
        loop {
            if let Some(o) = self.cur.pop() {
                return Some(o);
            }
            let (band, base) = self.band?;
            if self.waiting == 0 {
                return None;
            }
            let mut k = (band - base) as usize + 1;
            while self.later[k].is_empty() {
                k += 1;
            }
            self.waiting -= self.later[k].len();
            self.band = Some((base + k as u32, base));
            // Swap buffers: the emptied heap's vector becomes the band's, so nothing is
            // reallocated from search to search.
            let spare = std::mem::take(&mut self.cur).into_vec();
            self.cur = BinaryHeap::from(std::mem::replace(&mut self.later[k], spare));
        }
    }
}

/// Reusable search memory for one grid size.
///
/// A clone (an agent snapshot: time travel keeps dozens) carries the search window only: every
/// search starts by re-initialising what it reads, so the buffers — about half an agent's
/// memory per grid cell — are rebuilt on first use instead of copied.
#[derive(Debug, Default)]
pub struct SearchScratch {
    stamp: Vec<u32>,
    closed: Vec<u32>,
    gen: u32,
    pub(crate) g: Vec<u32>,
    pub(crate) parent: Vec<u32>,
    pub(crate) open: OpenList,
    /// The open list of unit-cost searches without a heuristic (breadth first, FIFO).
    queue: VecDeque<u32>,
    pub(crate) seq: u32,
    /// Cells expanded by the last search (for tests and benchmarks).
    pub expanded: usize,
    /// Columns and rows `(x0, y0, x1, y1)`, inclusive, that searches may enter; `None` = the
    /// whole grid (profile `paper`). Set by the agent from the map's observed bounding box plus
    /// a margin, so a search costs what the robot has seen, not what the grid allocates.
    pub window: Option<(isize, isize, isize, isize)>,
}

impl Clone for SearchScratch {
    fn clone(&self) -> Self {
        Self {
            window: self.window,
            ..Self::default()
        }
    }
}

impl SearchScratch {
    /// Starts a new search over `n` cells.
    pub(crate) fn begin(&mut self, n: usize) {
        if self.stamp.len() != n {
            self.stamp = vec![0; n];
            self.closed = vec![0; n];
            self.g = vec![0; n];
            self.parent = vec![0; n];
            self.gen = 0;
        }
        self.gen = self.gen.wrapping_add(1);
        if self.gen == 0 {
            self.stamp.fill(0);
            self.closed.fill(0);
            self.gen = 1;
        }
        self.open.clear(0);
        self.queue.clear();
        self.seq = 0;
        self.expanded = 0;
    }

    /// Whether column `x`, row `y` lies inside the search window (always, without one).
    #[inline]
    pub fn in_window(&self, x: isize, y: isize) -> bool {
        self.window
            .is_none_or(|(x0, y0, x1, y1)| x >= x0 && x <= x1 && y >= y0 && y <= y1)
    }

    /// Whether cell `i` was reached in this search.
    pub(crate) fn seen(&self, i: usize) -> bool {
        self.stamp[i] == self.gen
    }

    pub(crate) fn is_closed(&self, i: usize) -> bool {
        self.closed[i] == self.gen
    }

    pub(crate) fn close(&mut self, i: usize) {
        self.closed[i] = self.gen;
    }

    /// Open-list bands `2^shift` priorities wide for the search just begun (A*: the log of its
    /// move cost).
    pub(crate) fn set_band_shift(&mut self, shift: u32) {
        self.open.clear(shift);
    }

    /// Records `g` and `parent` for cell `i` and pushes it with priority `f`, `h`.
    pub(crate) fn push(&mut self, i: usize, g: u32, h: u32, parent: usize) {
        self.stamp[i] = self.gen;
        self.g[i] = g;
        self.parent[i] = parent as u32;
        self.open.push(Open {
            f: g + h,
            h,
            seq: self.seq,
            idx: i as u32,
        });
        self.seq = self.seq.wrapping_add(1);
    }

    /// Pops the open cell with the smallest priority that is not closed yet, closes it and counts
    /// it as expanded; `None` when the open list is exhausted.
    pub(crate) fn pop_open(&mut self) -> Option<usize> {
        while let Some(o) = self.open.pop() {
            let i = o.idx as usize;
            if self.is_closed(i) {
                continue;
            }
            self.close(i);
            self.expanded += 1;
            return Some(i);
        }
        None
    }

    /// Whether reaching cell `j` at cost `g` would be pushed: it is not closed and not already
    /// reached at a cost no higher.
    #[inline]
    pub(crate) fn improves(&self, j: usize, g: u32) -> bool {
        !(self.is_closed(j) || (self.seen(j) && self.g[j] <= g))
    }

    /// Breadth-first searches (unit cost, no heuristic): records `g` and `parent` for cell `i`
    /// and queues it. With every move costing one and `h = 0`, the heap's order (smallest
    /// `(g, seq)`) is the push order, so a FIFO queue pops the same cells in the same order for
    /// a fraction of the cost.
    pub(crate) fn push_fifo(&mut self, i: usize, g: u32, parent: usize) {
        self.stamp[i] = self.gen;
        self.g[i] = g;
        self.parent[i] = parent as u32;
        self.queue.push_back(i as u32);
    }

    /// Pops the oldest queued cell (breadth first), closes it and counts it as expanded.
    pub(crate) fn pop_fifo(&mut self) -> Option<usize> {
        let i = self.queue.pop_front()? as usize;
        self.close(i);
        self.expanded += 1;
        Some(i)
    }

    /// A breadth-first search's next candidate: the index of cell (`x`, `y`) when it lies in
    /// the grid and the window and was not reached yet (costs never decrease along the queue,
    /// so an earlier reach is never more expensive). Asked before the passability test, which
    /// then runs once per cell instead of once per neighbour.
    #[inline]
    pub(crate) fn unseen(&self, grid: &OccupancyGrid, x: isize, y: isize) -> Option<usize> {
        let inside =
            x >= 0 && y >= 0 && (x as usize) < grid.width() && (y as usize) < grid.height();
        if !inside || !self.in_window(x, y) {
            return None;
        }
        let j = y as usize * grid.width() + x as usize;
        (!self.seen(j)).then_some(j)
    }

    /// The parent chain from `goal` back to `start`, returned start first.
    pub(crate) fn path(&self, start: usize, goal: usize) -> Vec<usize> {
        let mut path = vec![goal];
        let mut cur = goal;
        while cur != start {
            cur = self.parent[cur] as usize;
            path.push(cur);
        }
        path.reverse();
        path
    }
}

/// Whether a search may enter cell (`x`, `y`): its state fits `mode` and no WALL lies within
/// `clearance` cells (a (2r+1)² square; outside the grid counts as WALL).
pub fn passable(
    grid: &OccupancyGrid,
    x: isize,
    y: isize,
    mode: Traverse,
    clearance: usize,
) -> bool {
    let blocks = |x: isize, y: isize| {
        grid.state_xy(x, y) == CellState::Wall
            && !(mode == Traverse::Hopeful && grid.weak_wall_xy(x, y))
    };
    if blocks(x, y) || (mode == Traverse::Known && grid.state_xy(x, y) == CellState::Unknown) {
        return false;
    }
    if clearance == 0 {
        return true;
    }
    // The grid's kept wall counts answer in one lookup (weak walls matter only when Hopeful).
    if mode != Traverse::Hopeful {
        if let Some(near) = grid.wall_within(x, y, clearance) {
            return !near;
        }
    }
    let r = clearance as isize;
    for dy in -r..=r {
        for dx in -r..=r {
            if blocks(x + dx, y + dy) {
                return false;
            }
        }
    }
    true
}

/// Number of moves of a cell path (cells − 1; 0 for an empty path).
pub fn moves(path: &[usize]) -> usize {
    path.len().saturating_sub(1)
}
