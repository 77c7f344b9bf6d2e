//! The maze being edited: a wall lattice plus whatever the lattice cannot hold (walls of other
//! shapes, kept as they are), its targets, beacons and start positions.

use rato_types::{Beacon, Grid, GridPosition, Lab, Point, Target, Wall, MAZE_CELL_SIZE};
use serde::{Deserialize, Serialize};

use super::lattice::{Lattice, WALL_HEIGHT};

/// The most start positions the editor places (CiberRato's usual grids hold up to 5).
pub const MAX_STARTS: usize = 5;

/// A maze in editable form. `to_lab`/`to_grid` give the simulator's view; `from_lab` reads
/// any lab, recognising its lattice walls.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EditMaze {
    /// The lab's name.
    pub name: String,
    /// Lab width in units (2 × cols for lattice-made mazes).
    pub width: f64,
    /// Lab height in units.
    pub height: f64,
    /// The lattice walls.
    pub lattice: Lattice,
    /// Walls that are not lattice segments, unchanged and in file order.
    pub extra_walls: Vec<Wall>,
    /// Target areas; the editor edits the first.
    pub targets: Vec<Target>,
    /// Beacons; one standing on a target moves with it.
    pub beacons: Vec<Beacon>,
    /// Start positions, robot 1 first (heading in degrees).
    pub starts: Vec<GridPosition>,
}

impl EditMaze {
    /// An empty `cols` × `rows` maze: start in the bottom-left cell heading east, target
    /// (radius 1, with a beacon of height 4) in the top-right cell.
    pub fn empty(cols: usize, rows: usize) -> Self {
        let lattice = Lattice::new(cols, rows);
        let (cols, rows) = (lattice.cols(), lattice.rows());
        let target = cell_centre(cols - 1, rows - 1);
        EditMaze {
            name: format!("Custom {cols}x{rows}"),
            width: cols as f64 * MAZE_CELL_SIZE,
            height: rows as f64 * MAZE_CELL_SIZE,
            lattice,
            extra_walls: Vec::new(),
            targets: vec![Target {
                center: target,
                radius: 1.0,
            }],
            beacons: vec![Beacon {
                position: target,
                height: WALL_HEIGHT,
            }],
            starts: vec![GridPosition {
                position: cell_centre(0, 0),
                heading_deg: 0.0,
            }],
        }
    }

    /// Reads a lab and grid: every lattice wall (see [`Lattice::recognise`]) goes to the
    /// lattice, every other wall is kept as an extra. The lattice covers ⌊width / 2⌋ ×
    /// ⌊height / 2⌋ cells.
    pub fn from_lab(lab: &Lab, grid: &Grid) -> Self {
        let cells = |v: f64| {
            if v.is_finite() && v > 0.0 {
                (v / MAZE_CELL_SIZE + 1e-9).floor() as usize
            } else {
                1
            }
        };
        let mut lattice = Lattice::new(cells(lab.width), cells(lab.height));
        let mut extra_walls = Vec::new();
        for wall in &lab.walls {
            match lattice.recognise(wall) {
                Some(edges) => edges.into_iter().for_each(|e| {
                    lattice.set(e, true);
                }),
                None => extra_walls.push(wall.clone()),
            }
        }
        EditMaze {
            name: lab.name.clone(),
            width: lab.width,
            height: lab.height,
            lattice,
            extra_walls,
            targets: lab.targets.clone(),
            beacons: lab.beacons.clone(),
            starts: grid.positions.clone(),
        }
    }

    /// The lab: lattice walls (merged runs) then the extra walls.
    pub fn to_lab(&self) -> Lab {
        let mut walls = self.lattice.to_walls();
        walls.extend(self.extra_walls.iter().cloned());
        Lab {
            name: self.name.clone(),
            width: self.width,
            height: self.height,
            walls,
            targets: self.targets.clone(),
            beacons: self.beacons.clone(),
        }
    }

    /// The start grid.
    pub fn to_grid(&self) -> Grid {
        Grid {
            positions: self.starts.clone(),
        }
    }

    /// True when the whole maze is on the lattice (no extra walls, the lab exactly cols × rows
    /// cells): it can then be written as micromouse text.
    pub fn on_lattice(&self) -> bool {
        self.extra_walls.is_empty()
            && self.width == self.lattice.cols() as f64 * MAZE_CELL_SIZE
            && self.height == self.lattice.rows() as f64 * MAZE_CELL_SIZE
    }

    /// Resizes to `cols` × `rows` cells: walls that fit are kept, starts and targets outside
    /// the new lab move to the nearest cell centre inside (beacons on them move along).
    pub fn resize(&mut self, cols: usize, rows: usize) {
        self.lattice = self.lattice.resized(cols, rows);
        self.width = self.lattice.cols() as f64 * MAZE_CELL_SIZE;
        self.height = self.lattice.rows() as f64 * MAZE_CELL_SIZE;
        let (w, h) = (self.width, self.height);
        let inside = |p: Point| p.x >= 0.0 && p.y >= 0.0 && p.x <= w && p.y <= h;
        let (c, r) = (self.lattice.cols(), self.lattice.rows());
        let pull = |p: Point| {
            let i = ((p.x / MAZE_CELL_SIZE).floor().max(0.0) as usize).min(c - 1);
            let j = ((p.y / MAZE_CELL_SIZE).floor().max(0.0) as usize).min(r - 1);
            cell_centre(i, j)
        };
        for s in &mut self.starts {
            if !inside(s.position) {
                s.position = pull(s.position);
            }
        }
        for t in 0..self.targets.len() {
            let p = self.targets[t].center;
            if !inside(p) {
                self.move_target(t, pull(p));
            }
        }
    }

    /// Moves target `t` (and any beacon standing on it); false if there is no such target.
    pub fn move_target(&mut self, t: usize, to: Point) -> bool {
        let Some(target) = self.targets.get_mut(t) else {
            return false;
        };
        let from = target.center;
        target.center = to;
        for b in self.beacons.iter_mut().filter(|b| b.position == from) {
            b.position = to;
        }
        true
    }
}

/// The centre of cell (i, j) in lab units: (2i + 1, 2j + 1).
pub fn cell_centre(i: usize, j: usize) -> Point {
    Point::new(
        i as f64 * MAZE_CELL_SIZE + 1.0,
        j as f64 * MAZE_CELL_SIZE + 1.0,
    )
}
