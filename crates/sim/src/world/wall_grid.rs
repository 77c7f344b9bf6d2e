//! A uniform grid over the lab listing which walls' bounding boxes touch each cell, so a ray
//! cast visits only the walls along its path (Amanatides–Woo traversal) and stops once the
//! cells ahead start beyond the nearest hit found. This only skips walls that cannot lower the
//! minimum; the per-face test stays the official one (see [`super::wall_geometry`]).

use glam::DVec2;

/// Extra margin added to wall boxes when filing them into cells (lab units).
const FILE_EPS: f64 = 1e-6;

/// Wall indices per grid cell.
#[derive(Debug, Clone)]
pub struct WallGrid {
    cell: f64,
    nx: usize,
    ny: usize,
    starts: Vec<u32>,
    items: Vec<u32>,
    /// Entries too large to file cell by cell (checked on every query instead).
    big: Vec<u32>,
}

/// Entries covering more cells than this go to the always-checked list (bounds memory).
const MAX_CELLS_PER_ENTRY: usize = 256;

impl WallGrid {
    /// File walls (given by index and bounding box) into cells over the lab rectangle (0,0)–(w,h).
    pub fn new(w: f64, h: f64, boxes: &[(usize, DVec2, DVec2)]) -> Self {
        let size = w.max(h).max(1e-9);
        let cell = if size <= 64.0 { 1.0 } else { size / 64.0 };
        let nx = ((w / cell).ceil() as usize).clamp(1, 4096);
        let ny = ((h / cell).ceil() as usize).clamp(1, 4096);
        let mut lists = vec![Vec::new(); nx * ny];
        let mut big = Vec::new();
        for &(idx, lo, hi) in boxes {
            let clamp_x = |v: f64| ((v / cell).floor().max(0.0) as usize).min(nx - 1);
            let clamp_y = |v: f64| ((v / cell).floor().max(0.0) as usize).min(ny - 1);
            let (x0, x1) = (clamp_x(lo.x - FILE_EPS), clamp_x(hi.x + FILE_EPS));
            let (y0, y1) = (clamp_y(lo.y - FILE_EPS), clamp_y(hi.y + FILE_EPS));
            if (x1 - x0 + 1) * (y1 - y0 + 1) > MAX_CELLS_PER_ENTRY {
                big.push(idx as u32);
                continue;
            }
            for y in y0..=y1 {
                for x in x0..=x1 {
                    lists[y * nx + x].push(idx as u32);
                }
            }
        }
        let mut starts = Vec::with_capacity(nx * ny + 1);
        let mut items = Vec::new();
        for l in &lists {
            starts.push(items.len() as u32);
            items.extend_from_slice(l);
        }
        starts.push(items.len() as u32);
        Self {
            cell,
            nx,
            ny,
            starts,
            items,
            big,
        }
    }

    /// The indices filed in the cell containing `p` (clamped to the grid), plus the large
    /// entries filed nowhere.
    pub fn items_at(&self, p: DVec2) -> impl Iterator<Item = u32> + '_ {
        let x = ((p.x / self.cell).floor().max(0.0) as usize).min(self.nx - 1);
        let y = ((p.y / self.cell).floor().max(0.0) as usize).min(self.ny - 1);
        self.big.iter().chain(self.cell_items(x, y)).copied()
    }

    fn cell_items(&self, x: usize, y: usize) -> &[u32] {
        let i = y * self.nx + x;
        &self.items[self.starts[i] as usize..self.starts[i + 1] as usize]
    }

    /// Visit the walls filed in the cells along the ray from `p` (inside the grid) in
    /// direction `d`, in order of the cells' entry distance. `best` is a known hit distance
    /// (≥ 0; e.g. the border's); `visit(index)` returns the best hit distance so far;
    /// traversal stops when the next cell starts beyond it.
    pub fn traverse(&self, p: DVec2, d: DVec2, mut best: f64, mut visit: impl FnMut(u32) -> f64) {
        let cs = self.cell;
        let mut ix = ((p.x / cs).floor().max(0.0) as usize).min(self.nx - 1);
        let mut iy = ((p.y / cs).floor().max(0.0) as usize).min(self.ny - 1);
        let axis = |o: f64, dir: f64, i: usize| -> (f64, f64) {
            if dir > 0.0 {
                (((i + 1) as f64 * cs - o) / dir, cs / dir)
            } else if dir < 0.0 {
                ((i as f64 * cs - o) / dir, -cs / dir)
            } else {
                (f64::INFINITY, f64::INFINITY)
            }
        };
        let (mut tmx, tdx) = axis(p.x, d.x, ix);
        let (mut tmy, tdy) = axis(p.y, d.y, iy);
        for &w in &self.big {
            best = visit(w);
        }
        loop {
            for &w in self.cell_items(ix, iy) {
                best = visit(w);
            }
            let exit = tmx.min(tmy);
            if exit > best + 1e-9 {
                return;
            }
            if tmx <= tmy {
                if d.x > 0.0 && ix + 1 < self.nx {
                    ix += 1;
                } else if d.x < 0.0 && ix > 0 {
                    ix -= 1;
                } else {
                    return;
                }
                tmx += tdx;
            } else {
                if d.y > 0.0 && iy + 1 < self.ny {
                    iy += 1;
                } else if d.y < 0.0 && iy > 0 {
                    iy -= 1;
                } else {
                    return;
                }
                tmy += tdy;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn huge_entries_are_checked_everywhere_and_small_ones_locally() {
        let boxes = [
            (0, DVec2::new(0.0, 0.0), DVec2::new(40.0, 40.0)),
            (1, DVec2::new(2.2, 2.2), DVec2::new(2.4, 2.4)),
        ];
        let g = WallGrid::new(40.0, 40.0, &boxes);
        assert_eq!(
            g.items_at(DVec2::new(30.5, 30.5)).collect::<Vec<_>>(),
            vec![0]
        );
        assert_eq!(
            g.items_at(DVec2::new(2.3, 2.3)).collect::<Vec<_>>(),
            vec![0, 1]
        );
        let mut seen = Vec::new();
        g.traverse(
            DVec2::new(0.5, 0.5),
            DVec2::new(1.0, 1.0).normalize(),
            100.0,
            |w| {
                seen.push(w);
                100.0
            },
        );
        assert!(seen.contains(&0) && seen.contains(&1));
    }
}
