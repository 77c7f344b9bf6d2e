//! The occupancy grid (paper §VI): per cell a wall counter, a ground counter, a visited counter
//! and a state UNKNOWN / GROUND / WALL, recomputed whenever one of the cell's counters changes.
//!
//! Decision rule: visited ⇒ GROUND; else wall > margin × ground ⇒ WALL; else GROUND; a cell never
//! touched stays UNKNOWN. Cells outside the grid read as WALL. Coordinates are the agent's own
//! frame (start at the origin); the grid is sized generously around it because CiberRato never
//! tells the agent the lab's size.

use rato_types::{CellState, OccupancyView, Point};

/// Wall observations below which a WALL cell counts as weak (see
/// [`OccupancyGrid::weak_wall_xy`]).
pub const WEAK_WALL: u32 = 12;

/// A fine occupancy grid (0.25-unit cells by default).
///
/// A clone (an agent snapshot: time travel keeps dozens) leaves out the kept wall counts
/// ([`Self::wall_near`], a third of the grid's bytes): they follow from the states, so the
/// clone answers clearance tests by looking (the same answers) until
/// [`Self::refresh_near`] rebuilds them, once, in a few passes over the grid.
#[derive(Debug)]
pub struct OccupancyGrid {
    width: usize,
    height: usize,
    cell_size: f64,
    origin: Point,
    wall_margin: f64,
    wall: Vec<u32>,
    ground: Vec<u32>,
    visited: Vec<u32>,
    state: Vec<CellState>,
    revision: u64,
    bbox: Option<(usize, usize, usize, usize)>,
    /// Per cell, the WALL cells in its (2r+1)² square for r = 1, 2, 3 ([`NEAR_RADII`]), kept up
    /// to date on every change to or from WALL, so a clearance test is one lookup instead of up
    /// to 49.
    wall_near: [Vec<u16>; NEAR_RADII],
    /// How many times a WALL cell stopped being WALL.
    wall_removals: u64,
}

impl Clone for OccupancyGrid {
    fn clone(&self) -> Self {
        Self {
            width: self.width,
            height: self.height,
            cell_size: self.cell_size,
            origin: self.origin,
            wall_margin: self.wall_margin,
            wall: self.wall.clone(),
            ground: self.ground.clone(),
            visited: self.visited.clone(),
            state: self.state.clone(),
            revision: self.revision,
            bbox: self.bbox,
            wall_near: Default::default(),
            wall_removals: self.wall_removals,
        }
    }
}

/// Two grids are equal when what they observed is: the kept wall counts follow from it.
impl PartialEq for OccupancyGrid {
    fn eq(&self, o: &Self) -> bool {
        (
            self.width,
            self.height,
            self.cell_size,
            self.origin,
            self.wall_margin,
        ) == (o.width, o.height, o.cell_size, o.origin, o.wall_margin)
            && (self.wall == o.wall && self.ground == o.ground && self.visited == o.visited)
            && (self.state == o.state && self.revision == o.revision && self.bbox == o.bbox)
            && self.wall_removals == o.wall_removals
    }
}

/// How flat indices moved when the grid grew ([`OccupancyGrid::grow`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GridShift {
    /// Columns added on the left.
    pub dx: usize,
    /// Rows added at the bottom.
    pub dy: usize,
    /// Width before.
    pub old_width: usize,
    /// Width after.
    pub new_width: usize,
}

impl GridShift {
    /// The new index of the cell that had index `idx`.
    pub fn apply(&self, idx: usize) -> usize {
        let (x, y) = (idx % self.old_width, idx / self.old_width);
        (y + self.dy) * self.new_width + x + self.dx
    }

    /// A per-cell array laid out for the grown grid of `new_len` cells (new cells `fill`).
    pub fn relayout<T: Copy>(&self, v: &[T], new_len: usize, fill: T) -> Vec<T> {
        let mut out = vec![fill; new_len];
        for (i, &x) in v.iter().enumerate() {
            out[self.apply(i)] = x;
        }
        out
    }

    /// [`Self::apply`] to every index of `cells`.
    pub fn apply_all(&self, cells: &mut [usize]) {
        for c in cells {
            *c = self.apply(*c);
        }
    }
}

/// Clearance radii (cells) whose wall counts the grid keeps: 1, 2 and 3.
pub const NEAR_RADII: usize = 3;

impl OccupancyGrid {
    /// An all-UNKNOWN grid of `width` × `height` cells of `cell_size` units whose cell (0, 0) has
    /// its bottom-left corner at `origin` (agent frame).
    pub fn new(
        width: usize,
        height: usize,
        cell_size: f64,
        origin: Point,
        wall_margin: f64,
    ) -> Self {
        let n = width * height;
        Self {
            width,
            height,
            cell_size,
            origin,
            wall_margin,
            wall: vec![0; n],
            ground: vec![0; n],
            visited: vec![0; n],
            state: vec![CellState::Unknown; n],
            revision: 0,
            bbox: None,
            wall_near: [vec![0; n], vec![0; n], vec![0; n]],
            wall_removals: 0,
        }
    }

    /// A grid centred on the agent's start: `half_w` × `half_h` units each side of the origin.
    pub fn around_start(half_w: f64, half_h: f64, cells_per_unit: usize, wall_margin: f64) -> Self {
        let cpu = cells_per_unit.max(1);
        let cell = 1.0 / cpu as f64;
        let hw = (half_w.max(1.0) * cpu as f64).ceil() as usize;
        let hh = (half_h.max(1.0) * cpu as f64).ceil() as usize;
        let origin = Point::new(-(hw as f64) * cell, -(hh as f64) * cell);
        Self::new(2 * hw, 2 * hh, cell, origin, wall_margin)
    }

    /// A grid with given states (tests and benchmarks); `rows` top row first, `#` WALL,
    /// `.` GROUND, `?` UNKNOWN.
    pub fn from_rows(rows: &[&str]) -> Self {
        let height = rows.len();
        let width = rows.iter().map(|r| r.len()).max().unwrap_or(0);
        let mut g = Self::new(width, height, 0.25, Point::default(), 0.15);
        for (r, row) in rows.iter().enumerate() {
            let y = height - 1 - r;
            for (x, c) in row.bytes().enumerate() {
                let s = match c {
                    b'#' => CellState::Wall,
                    b'.' => CellState::Ground,
                    _ => CellState::Unknown,
                };
                g.set_state(y * width + x, s);
            }
        }
        g
    }

    /// Forces a cell's state (tests and benchmarks; counters are left alone).
    pub fn set_state(&mut self, idx: usize, s: CellState) {
        if let Some(c) = self.state.get_mut(idx) {
            if *c != s {
                let was = *c;
                *c = s;
                self.revision += 1;
                self.track_wall(idx, was, s);
            }
        }
    }

    /// Keeps [`Self::wall_near`] in step with a state change of cell `idx`.
    fn track_wall(&mut self, idx: usize, was: CellState, now: CellState) {
        let delta: i32 = match (was == CellState::Wall, now == CellState::Wall) {
            (false, true) => 1,
            (true, false) => {
                self.wall_removals += 1;
                -1
            }
            _ => return,
        };
        if self.near_stale() {
            return;
        }
        let (w, h) = (self.width as isize, self.height as isize);
        let (x, y) = ((idx % self.width) as isize, (idx / self.width) as isize);
        let r_max = NEAR_RADII as isize;
        for dy in -r_max..=r_max {
            let ny = y + dy;
            if ny < 0 || ny >= h {
                continue;
            }
            for dx in -r_max..=r_max {
                let nx = x + dx;
                if nx < 0 || nx >= w {
                    continue;
                }
                let j = (ny * w + nx) as usize;
                let reach = dx.abs().max(dy.abs()) as usize;
                for r in reach.max(1)..=NEAR_RADII {
                    let c = &mut self.wall_near[r - 1][j];
                    *c = (*c as i32 + delta) as u16;
                }
            }
        }
    }

    /// How many times a WALL cell stopped being WALL (evidence against it): a planner whose
    /// result only walls can spoil reruns when this moves.
    pub fn wall_removals(&self) -> u64 {
        self.wall_removals
    }

    /// Column and row of cell `idx`.
    pub fn xy(&self, idx: usize) -> (isize, isize) {
        let w = self.width.max(1);
        ((idx % w) as isize, (idx / w) as isize)
    }

    /// Whether any WALL lies in the (2r+1)² square around (`x`, `y`), counting outside the grid
    /// as WALL; `None` when `r` is not one of the kept radii (1..=[`NEAR_RADII`]).
    pub fn wall_within(&self, x: isize, y: isize, r: usize) -> Option<bool> {
        if r == 0 || r > NEAR_RADII || self.near_stale() {
            return None;
        }
        let ri = r as isize;
        if x < ri || y < ri || x + ri >= self.width as isize || y + ri >= self.height as isize {
            return Some(true);
        }
        Some(self.wall_near[r - 1][y as usize * self.width + x as usize] > 0)
    }

    /// Columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Cell side, units.
    pub fn cell_size(&self) -> f64 {
        self.cell_size
    }

    /// Bumped whenever any cell changes state: planners recompute only when it moved.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// All states, row-major from the bottom row.
    pub fn states(&self) -> &[CellState] {
        &self.state
    }

    /// The cell containing agent-frame point `p`, as (column, row).
    pub fn cell_of(&self, p: Point) -> Option<(usize, usize)> {
        let fx = (p.x - self.origin.x) / self.cell_size;
        let fy = (p.y - self.origin.y) / self.cell_size;
        if !(fx >= 0.0 && fy >= 0.0) {
            return None;
        }
        let (x, y) = (fx as usize, fy as usize);
        (x < self.width && y < self.height).then_some((x, y))
    }

    /// How many of the points `p + k·step` (k = 1, 2, …) surely lie in the same cell as `p`
    /// (`p` inside the grid): the run is cut 10⁻⁶ of a cell short of the boundary, far beyond
    /// the rounding of a point computed afresh, so a caller that skips them and tests the next
    /// point with [`Self::index_of`] sees exactly the cells that testing every point sees.
    pub fn same_cell_run(&self, p: Point, step: (f64, f64)) -> usize {
        const EPS: f64 = 1e-6;
        let axis = |v: f64, o: f64, d: f64| -> f64 {
            let f = (v - o) / self.cell_size;
            let df = d / self.cell_size;
            let cell = libm::floor(f);
            if df > 0.0 {
                (cell + 1.0 - EPS - f) / df
            } else if df < 0.0 {
                (f - cell - EPS) / -df
            } else {
                f64::INFINITY
            }
        };
        let m = axis(p.x, self.origin.x, step.0).min(axis(p.y, self.origin.y, step.1));
        if m >= 1.0 {
            (libm::floor(m) as usize).min(1 << 20)
        } else {
            0
        }
    }

    /// Flat index of the cell containing `p`.
    pub fn index_of(&self, p: Point) -> Option<usize> {
        self.cell_of(p).map(|(x, y)| y * self.width + x)
    }

    /// Agent-frame centre of the cell with flat index `idx`.
    pub fn center(&self, idx: usize) -> Point {
        let (x, y) = (idx % self.width.max(1), idx / self.width.max(1));
        Point::new(
            self.origin.x + (x as f64 + 0.5) * self.cell_size,
            self.origin.y + (y as f64 + 0.5) * self.cell_size,
        )
    }

    /// State of cell `idx`; out of range reads as WALL.
    pub fn state(&self, idx: usize) -> CellState {
        self.state.get(idx).copied().unwrap_or(CellState::Wall)
    }

    /// State at column `x`, row `y` (signed; outside reads as WALL).
    pub fn state_xy(&self, x: isize, y: isize) -> CellState {
        if x < 0 || y < 0 || x as usize >= self.width || y as usize >= self.height {
            CellState::Wall
        } else {
            self.state[y as usize * self.width + x as usize]
        }
    }

    /// One more wall observation in cell `idx`.
    pub fn add_wall(&mut self, idx: usize) {
        if let Some(c) = self.wall.get_mut(idx) {
            *c = c.saturating_add(1);
            self.refresh(idx);
        }
    }

    /// One more free-space observation in cell `idx`.
    pub fn add_ground(&mut self, idx: usize) {
        if let Some(c) = self.ground.get_mut(idx) {
            *c = c.saturating_add(1);
            self.refresh(idx);
        }
    }

    /// The robot stood in cell `idx`: it is GROUND from now on.
    pub fn visit(&mut self, idx: usize) {
        if let Some(c) = self.visited.get_mut(idx) {
            *c = c.saturating_add(1);
            self.refresh(idx);
        }
    }

    /// Whether cell (`x`, `y`) is a WALL on thin evidence (fewer than [`WEAK_WALL`] wall
    /// observations, never forced). Outside the grid is never weak.
    pub fn weak_wall_xy(&self, x: isize, y: isize) -> bool {
        if x < 0 || y < 0 || x as usize >= self.width || y as usize >= self.height {
            return false;
        }
        let i = y as usize * self.width + x as usize;
        self.state[i] == CellState::Wall && self.wall[i] < WEAK_WALL
    }

    /// Hard evidence of a wall in cell `idx` (the bumper or a blocked path): forgets any visit
    /// (it came from a pose error) and adds wall observations until the cell reads WALL.
    pub fn force_wall(&mut self, idx: usize) {
        if idx >= self.state.len() {
            return;
        }
        self.visited[idx] = 0;
        let need = ((self.wall_margin * self.ground[idx] as f64).floor() as u32 + 1).max(WEAK_WALL);
        self.wall[idx] = self.wall[idx].max(need);
        self.refresh(idx);
    }

    /// Whether the robot has stood in cell `idx`.
    pub fn is_visited(&self, idx: usize) -> bool {
        self.visited.get(idx).is_some_and(|&v| v > 0)
    }

    fn refresh(&mut self, idx: usize) {
        let s = if self.visited[idx] > 0 {
            CellState::Ground
        } else if self.wall[idx] as f64 > self.wall_margin * self.ground[idx] as f64 {
            CellState::Wall
        } else {
            CellState::Ground
        };
        if self.state[idx] != s {
            let was = self.state[idx];
            self.state[idx] = s;
            self.revision += 1;
            self.track_wall(idx, was, s);
        }
        let (x, y) = (idx % self.width, idx / self.width);
        self.bbox = Some(match self.bbox {
            None => (x, y, x, y),
            Some((a, b, c, d)) => (a.min(x), b.min(y), c.max(x), d.max(y)),
        });
    }

    /// Adds `left`, `bottom`, `right` and `top` columns and rows of UNKNOWN cells round the
    /// grid (a grid that grows with what the robot has seen). Agent-frame positions keep their
    /// cells; flat indices change as [`GridShift::apply`] says.
    pub fn grow(&mut self, left: usize, bottom: usize, right: usize, top: usize) -> GridShift {
        let (w, h) = (self.width, self.height);
        let (nw, nh) = (w + left + right, h + bottom + top);
        let shift = GridShift {
            dx: left,
            dy: bottom,
            old_width: w,
            new_width: nw,
        };
        let n = nw * nh;
        let stale = self.near_stale();
        self.wall = shift.relayout(&self.wall, n, 0);
        self.ground = shift.relayout(&self.ground, n, 0);
        self.visited = shift.relayout(&self.visited, n, 0);
        self.state = shift.relayout(&self.state, n, CellState::Unknown);
        if !stale {
            for near in &mut self.wall_near {
                *near = shift.relayout(near, n, 0);
            }
        }
        self.width = nw;
        self.height = nh;
        self.origin = Point::new(
            self.origin.x - left as f64 * self.cell_size,
            self.origin.y - bottom as f64 * self.cell_size,
        );
        self.bbox = self
            .bbox
            .map(|(x0, y0, x1, y1)| (x0 + left, y0 + bottom, x1 + left, y1 + bottom));
        if stale {
            return shift;
        }
        // The new cells' wall counts: walls of the old grid within reach of its border.
        let r = NEAR_RADII as isize;
        let (ox0, oy0) = (left as isize, bottom as isize);
        let (ox1, oy1) = (ox0 + w as isize - 1, oy0 + h as isize - 1);
        for y in (oy0 - r).max(0)..=(oy1 + r).min(nh as isize - 1) {
            for x in (ox0 - r).max(0)..=(ox1 + r).min(nw as isize - 1) {
                let inside = x >= ox0 && x <= ox1 && y >= oy0 && y <= oy1;
                if !inside {
                    self.recount(x, y);
                }
            }
        }
        shift
    }

    /// Whether the kept wall counts are missing (a clone's, before [`Self::refresh_near`]).
    fn near_stale(&self) -> bool {
        self.wall_near[0].len() != self.state.len()
    }

    /// Rebuilds the kept wall counts of a clone (nothing to do otherwise): per radius, a
    /// sliding sum of WALL cells along each row, then one along each column of those sums —
    /// cells outside the grid count as none, as [`Self::track_wall`] keeps them.
    pub fn refresh_near(&mut self) {
        if !self.near_stale() {
            return;
        }
        let (w, h, n) = (self.width, self.height, self.state.len());
        let walls: Vec<u16> = self
            .state
            .iter()
            .map(|&s| u16::from(s == CellState::Wall))
            .collect();
        let mut rows = vec![0u16; n];
        for r in 1..=NEAR_RADII {
            for y in 0..h {
                let line = &walls[y * w..(y + 1) * w];
                let mut sum: u16 = line[..r.min(w)].iter().sum();
                for x in 0..w {
                    if x + r < w {
                        sum += line[x + r];
                    }
                    rows[y * w + x] = sum;
                    if x >= r {
                        sum -= line[x - r];
                    }
                }
            }
            let mut near = vec![0u16; n];
            for x in 0..w {
                let mut sum: u16 = (0..r.min(h)).map(|y| rows[y * w + x]).sum();
                for y in 0..h {
                    if y + r < h {
                        sum += rows[(y + r) * w + x];
                    }
                    near[y * w + x] = sum;
                    if y >= r {
                        sum -= rows[(y - r) * w + x];
                    }
                }
            }
            self.wall_near[r - 1] = near;
        }
    }

    /// Recomputes [`Self::wall_near`] of cell (`x`, `y`) from the states round it.
    fn recount(&mut self, x: isize, y: isize) {
        let (w, h) = (self.width as isize, self.height as isize);
        let mut counts = [0u16; NEAR_RADII];
        let r_max = NEAR_RADII as isize;
        for dy in -r_max..=r_max {
            for dx in -r_max..=r_max {
                let (nx, ny) = (x + dx, y + dy);
                if nx < 0 || ny < 0 || nx >= w || ny >= h {
                    continue;
                }
                if self.state[(ny * w + nx) as usize] == CellState::Wall {
                    let reach = dx.abs().max(dy.abs()) as usize;
                    for c in counts.iter_mut().skip(reach.max(1) - 1) {
                        *c += 1;
                    }
                }
            }
        }
        let j = (y * w + x) as usize;
        for (r, c) in counts.into_iter().enumerate() {
            self.wall_near[r][j] = c;
        }
    }

    /// The grid's extent in cells relative to the start's cell: `(x0, y0, x1, y1)`, inclusive,
    /// where the start's cell is (0, 0).
    pub fn extent(&self) -> (isize, isize, isize, isize) {
        let ox = libm::round(self.origin.x / self.cell_size) as isize;
        let oy = libm::round(self.origin.y / self.cell_size) as isize;
        (
            ox,
            oy,
            ox + self.width as isize - 1,
            oy + self.height as isize - 1,
        )
    }

    /// The observed bounding box in grid columns and rows, inclusive; `None` before the first
    /// observation.
    pub fn observed(&self) -> Option<(usize, usize, usize, usize)> {
        self.bbox
    }

    /// The observed bounding box (every cell whose counters ever changed) grown by `margin`
    /// cells each side, as inclusive `(x0, y0, x1, y1)` columns and rows (not clamped to the
    /// grid: cells outside it read as WALL anyway); `None` before the first observation.
    pub fn observed_window(&self, margin: usize) -> Option<(isize, isize, isize, isize)> {
        let (x0, y0, x1, y1) = self.bbox?;
        let m = margin as isize;
        Some((
            x0 as isize - m,
            y0 as isize - m,
            x1 as isize + m,
            y1 as isize + m,
        ))
    }

    /// The debug view: the bounding box of every observed cell plus `margin` cells, in the lab
    /// frame (`offset` = the lab position of the agent's origin; display only).
    pub fn view(&self, offset: Point, margin: usize) -> OccupancyView {
        let Some((x0, y0, x1, y1)) = self.bbox else {
            return OccupancyView {
                origin: offset,
                cell_size: self.cell_size,
                ..Default::default()
            };
        };
        let (x0, y0) = (x0.saturating_sub(margin), y0.saturating_sub(margin));
        let x1 = (x1 + margin).min(self.width - 1);
        let y1 = (y1 + margin).min(self.height - 1);
        let (w, h) = (x1 - x0 + 1, y1 - y0 + 1);
        let mut cells = Vec::with_capacity(w * h);
        for y in y0..=y1 {
            cells.extend_from_slice(&self.state[y * self.width + x0..=y * self.width + x1]);
        }
        OccupancyView {
            origin: Point::new(
                offset.x + self.origin.x + x0 as f64 * self.cell_size,
                offset.y + self.origin.y + y0 as f64 * self.cell_size,
            ),
            cell_size: self.cell_size,
            width: w,
            height: h,
            cells,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratio_rule_visited_and_outside() {
        let mut g = OccupancyGrid::around_start(2.0, 2.0, 4, 0.15);
        let i = g.index_of(Point::new(0.6, 0.1)).unwrap();
        assert_eq!(g.state(i), CellState::Unknown);
        g.add_wall(i);
        assert_eq!(g.state(i), CellState::Wall);
        for _ in 0..6 {
            g.add_ground(i);
        }
        assert_eq!(g.state(i), CellState::Wall, "1 > 0.15 × 6");
        g.add_ground(i);
        assert_eq!(g.state(i), CellState::Ground, "1 ≤ 0.15 × 7");
        g.add_wall(i);
        assert_eq!(g.state(i), CellState::Wall);
        g.visit(i);
        g.add_wall(i);
        assert_eq!(g.state(i), CellState::Ground, "visited is always ground");
        assert_eq!(g.state_xy(-1, 0), CellState::Wall);
        assert!(g.index_of(Point::new(5.0, 0.0)).is_none());
    }

    #[test]
    fn wall_counts_follow_every_change_and_match_a_scan() {
        let mut g = OccupancyGrid::new(12, 10, 0.25, Point::default(), 0.15);
        let changes = [
            (3, 3, true),
            (4, 3, true),
            (3, 3, false),
            (9, 8, true),
            (0, 0, true),
        ];
        for (x, y, wall) in changes {
            let s = if wall {
                CellState::Wall
            } else {
                CellState::Ground
            };
            g.set_state(y * 12 + x, s);
            for r in 1..=NEAR_RADII {
                for cy in 0..10isize {
                    for cx in 0..12isize {
                        let r_i = r as isize;
                        let scan = (-r_i..=r_i).any(|dy| {
                            (-r_i..=r_i).any(|dx| g.state_xy(cx + dx, cy + dy) == CellState::Wall)
                        });
                        assert_eq!(g.wall_within(cx, cy, r), Some(scan), "({cx},{cy}) r {r}");
                    }
                }
            }
        }
        assert_eq!(g.wall_within(5, 5, 0), None);
    }

    #[test]
    fn view_crops_to_observed_cells_in_the_lab_frame() {
        let mut g = OccupancyGrid::around_start(4.0, 4.0, 4, 0.15);
        let i = g.index_of(Point::new(0.1, 0.1)).unwrap();
        g.visit(i);
        let v = g.view(Point::new(5.0, 7.0), 1);
        assert_eq!((v.width, v.height), (3, 3));
        assert_eq!(v.cells[4], CellState::Ground);
        assert!((v.origin.x - 4.75).abs() < 1e-12 && (v.origin.y - 6.75).abs() < 1e-12);
    }
}
