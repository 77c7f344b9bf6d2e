//! The reference files of the course challenges, as the official simulator writes them at
//! Time 0 (spec §9.4, §9.5; `cbRobot::updateStateMapping` / `updateStatePlanning`):
//! `mapping.out` (mode 2) and `planning.out` (mode 3, with the optimal visiting order and its
//! length when the lab has at least two beacons).
//!
//! The map is (4·cellsW − 1) × (4·cellsH − 1) characters centred on the robot's start cell:
//! cell centres at even offsets from the centre, `|` / `-` for the walls between cells (a
//! centre-to-centre ray that meets a wall, `cbLab::reachable`), `X` for every cell centre and
//! gap reachable from the start, walls that touch no `X` blanked, corner posts always spaces.
//! The official code writes out of its array for some starts and lab sizes; here such writes
//! are dropped (they never happen for 2-unit-lattice labs such as the course labs).

use super::tour::{optimal_tour, Tour};
use crate::world::control_loop::reachable;
use crate::world::wall_geometry::WallSet;
use glam::DVec2;
use rato_types::{Lab, Point};

/// A character map, row 0 at the bottom (the official `lmap[ly][lx]`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CharMap {
    width: usize,
    height: usize,
    cells: Vec<u8>,
}

impl CharMap {
    fn blank(width: usize, height: usize) -> Self {
        Self {
            width,
            height,
            cells: vec![b' '; width * height],
        }
    }

    /// Columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// The character at column `lx`, row `ly` (0 = bottom), or `None` outside.
    pub fn get(&self, lx: i64, ly: i64) -> Option<u8> {
        let (x, y) = (usize::try_from(lx).ok()?, usize::try_from(ly).ok()?);
        (x < self.width && y < self.height).then(|| self.cells[y * self.width + x])
    }

    fn at(&self, lx: usize, ly: usize) -> u8 {
        self.cells[ly * self.width + lx]
    }

    /// Writes `c` at (`lx`, `ly`); a position outside the map is ignored.
    fn set(&mut self, lx: i64, ly: i64, c: u8) {
        if let (Ok(x), Ok(y)) = (usize::try_from(lx), usize::try_from(ly)) {
            if x < self.width && y < self.height {
                self.cells[y * self.width + x] = c;
            }
        }
    }

    /// The rows as text, top row first, one `\n`-terminated line each (the file layout).
    pub fn text(&self) -> String {
        let mut s = String::with_capacity((self.width + 1) * self.height);
        for ly in (0..self.height).rev() {
            for lx in 0..self.width {
                s.push(char::from(self.at(lx, ly)));
            }
            s.push('\n');
        }
        s
    }
}

/// Which reference file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReferenceKind {
    /// `mapping.out` (mode 2): the start marked `I`.
    Mapping,
    /// `planning.out` (mode 3): each beacon's cell marked with its index digit, then the tour.
    Planning,
}

/// A reference file of a course challenge.
#[derive(Debug, Clone, PartialEq)]
pub struct CourseReference {
    /// Mapping or planning.
    pub kind: ReferenceKind,
    /// The map.
    pub map: CharMap,
    /// The start cell (⌊x/2⌋, ⌊y/2⌋) the map is centred on.
    pub start_cell: (i64, i64),
    /// Planning with at least two beacons (and at most [`super::tour::MAX_TOUR_BEACONS`]):
    /// the optimal closed tour from beacon 0.
    pub tour: Option<Tour>,
}

impl CourseReference {
    /// The reference for scoring mode `mode` (2 or 3; `None` for any other mode), for a robot
    /// starting at `start` in `lab`.
    pub fn for_mode(mode: u32, lab: &Lab, start: Point) -> Option<Self> {
        let kind = match mode {
            2 => ReferenceKind::Mapping,
            3 => ReferenceKind::Planning,
            _ => return None,
        };
        Some(Self::build(kind, lab, &WallSet::new(lab), start))
    }

    /// The reference of `kind` with the lab's wall geometry already built.
    pub fn build(kind: ReferenceKind, lab: &Lab, walls: &WallSet, start: Point) -> Self {
        let start_cell = cell_of(start);
        let mut map = reachable_map(lab, walls, start_cell);
        let (w, h) = (map.width as i64, map.height as i64);
        let tour = match kind {
            ReferenceKind::Mapping => {
                map.set(w / 2, h / 2, b'I');
                None
            }
            ReferenceKind::Planning => {
                // Official: Target(bi)'s cell for each beacon index bi (targets and beacons
                // come in pairs in the course labs); a lab with fewer targets than beacons
                // marks what it has.
                for (bi, t) in lab.targets.iter().take(lab.beacons.len()).enumerate() {
                    let c = cell_of(t.center);
                    let digit = u8::try_from(bi).ok().and_then(|b| b.checked_add(b'0'));
                    if let Some(d) = digit {
                        map.set(
                            (c.0 - start_cell.0) * 2 + w / 2,
                            (c.1 - start_cell.1) * 2 + h / 2,
                            d,
                        );
                    }
                }
                optimal_tour(lab, walls)
            }
        };
        Self {
            kind,
            map,
            start_cell,
            tour,
        }
    }

    /// The official file name: `mapping.out` or `planning.out`.
    pub fn file_name(&self) -> &'static str {
        match self.kind {
            ReferenceKind::Mapping => "mapping.out",
            ReferenceKind::Planning => "planning.out",
        }
    }

    /// The file's text, byte for byte as the official simulator writes it (the map; then, for
    /// planning with a tour, ` 0 i j … 0` and the length with `%f`).
    pub fn text(&self) -> String {
        let mut s = self.map.text();
        if let Some(t) = &self.tour {
            for i in &t.order {
                s.push_str(&format!(" {i}"));
            }
            s.push_str(&format!("\n{:.6}\n", t.length));
        }
        s
    }
}

/// The official `getRobotCell`: (int)(x/2), (int)(y/2) (truncation towards zero).
pub fn cell_of(p: Point) -> (i64, i64) {
    ((p.x / 2.0) as i64, (p.y / 2.0) as i64)
}

fn centre(cx: i64, cy: i64) -> DVec2 {
    DVec2::new(cx as f64 * 2.0 + 1.0, cy as f64 * 2.0 + 1.0)
}

/// Walls, the reachable flood and the blanking of unseen walls (the part mapping.out and
/// planning.out share), before the start or targets are marked.
fn reachable_map(lab: &Lab, walls: &WallSet, init: (i64, i64)) -> CharMap {
    // int(Width)/2: the official truncation (a NaN or negative size gives an empty lab).
    let cw = (lab.width.max(0.0) as i64 / 2).min(4096);
    let ch = (lab.height.max(0.0) as i64 / 2).min(4096);
    let (w, h) = ((cw * 4 - 1).max(1), (ch * 4 - 1).max(1));
    let mut map = CharMap::blank(w as usize, h as usize);
    let blocked = |from: (i64, i64), to: (i64, i64)| {
        !reachable(walls, centre(from.0, from.1), centre(to.0, to.1))
    };
    let col = |cx: i64| (cx - init.0) * 2 + w / 2;
    let row = |cy: i64| (cy - init.1) * 2 + h / 2;
    // Vertical walls, east of every cell, then west of column 0.
    for cy in 0..ch {
        for cx in 0..cw {
            if blocked((cx, cy), (cx + 1, cy)) {
                map.set(col(cx) + 1, row(cy), b'|');
            }
        }
        if blocked((0, cy), (-1, cy)) {
            map.set(col(0) - 1, row(cy), b'|');
        }
    }
    // Horizontal walls, north of every cell (the official loop runs cx up to the map width),
    // then south of row 0.
    for cy in 0..ch {
        for cx in 0..w {
            if blocked((cx, cy), (cx, cy + 1)) {
                map.set(col(cx), row(cy) + 1, b'-');
            }
        }
    }
    for cx in 0..w {
        if blocked((cx, 0), (cx, -1)) {
            map.set(col(cx), row(0) - 1, b'-');
        }
    }
    flood(&mut map);
    blank_unseen_walls(&mut map);
    map
}

/// Marks `X` from the centre over every space that touches an `X`, corner posts excepted,
/// until nothing changes (the official sweep: rows 1..h−2, columns 1..w−1).
fn flood(map: &mut CharMap) {
    let (w, h) = (map.width as i64, map.height as i64);
    map.set(w / 2, h / 2, b'X');
    let x = |m: &CharMap, lx: i64, ly: i64| m.get(lx, ly) == Some(b'X');
    let mut changes = true;
    while changes {
        changes = false;
        for ly in 1..h - 1 {
            for lx in 1..w {
                if lx % 2 == 0 && ly % 2 == 0 {
                    continue;
                }
                if map.get(lx, ly) == Some(b' ')
                    && (x(map, lx + 1, ly)
                        || x(map, lx - 1, ly)
                        || x(map, lx, ly + 1)
                        || x(map, lx, ly - 1))
                {
                    changes = true;
                    map.set(lx, ly, b'X');
                }
            }
        }
    }
}

/// Blanks every wall with no `X` on either side (inner walls, then the outer rows and columns).
fn blank_unseen_walls(map: &mut CharMap) {
    let (w, h) = (map.width as i64, map.height as i64);
    let not_x = |m: &CharMap, lx: i64, ly: i64| m.get(lx, ly) != Some(b'X');
    for ly in 1..h - 1 {
        for lx in 1..w - 1 {
            let c = map.get(lx, ly);
            if c == Some(b'-') && not_x(map, lx, ly - 1) && not_x(map, lx, ly + 1) {
                map.set(lx, ly, b' ');
            }
            if c == Some(b'|') && not_x(map, lx - 1, ly) && not_x(map, lx + 1, ly) {
                map.set(lx, ly, b' ');
            }
        }
    }
    for lx in 0..w {
        if map.get(lx, 0) == Some(b'-') && not_x(map, lx, 1) {
            map.set(lx, 0, b' ');
        }
    }
    for lx in 0..w {
        if map.get(lx, h - 1) == Some(b'-') && not_x(map, lx, h - 2) {
            map.set(lx, h - 1, b' ');
        }
    }
    for ly in 0..h {
        if map.get(0, ly) == Some(b'|') && not_x(map, 1, ly) {
            map.set(0, ly, b' ');
        }
    }
    for ly in 0..h {
        if map.get(w - 1, ly) == Some(b'|') && not_x(map, w - 2, ly) {
            map.set(w - 1, ly, b' ');
        }
    }
}
