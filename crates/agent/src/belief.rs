//! The [`Belief`]: what the agent holds true about the world — its pose, the occupancy map,
//! the ground it has swept, where its start and the target are, and the time it was given.
//! Updated once per cycle from the [`Percept`]; the behaviour states read it, and mark it only
//! where the paper's rules say (a probed cell, a wall painted across a blocked path).

use std::collections::VecDeque;

use rato_types::Point;

use crate::config::AgentConfig;
use crate::correction::Correction;
use crate::mapping;
use crate::occupancy::{GridShift, OccupancyGrid};
use crate::pose::PoseEstimator;
use crate::sensing::{Percept, LEFT, RIGHT};

/// The agent's belief about itself and the maze (agent frame: start at the origin).
#[derive(Debug, Clone)]
pub struct Belief {
    /// The pose filter.
    pub pose: PoseEstimator,
    /// The occupancy grid.
    pub grid: OccupancyGrid,
    /// Side-wall position correction (its streak counter).
    pub correction: Correction,
    /// Ground coverage: cells the ground sensor has swept (see [`crate::config::AgentConfig::coverage`]).
    pub covered: Vec<bool>,
    /// The grid cell of the start.
    pub start_cell: usize,
    /// The grid cell where the ground sensor found the target, once found.
    pub objective: Option<usize>,
    /// The position where it fired.
    pub objective_point: Option<Point>,
    /// The run's time limit (cycles; 0 = none), from the simulator's parameters.
    pub sim_time: u32,
    /// Estimated headings of the last cycles (newest last), as long as the longest IR filter.
    recent_headings: VecDeque<f64>,
}

impl Belief {
    /// Nothing known yet: an all-UNKNOWN grid round the start.
    pub fn new(c: &AgentConfig) -> Self {
        let m = &c.mapping;
        let (half_w, half_h) = match m.grow_margin_cells {
            Some(cells) => {
                let half = (2 * cells) as f64 / m.cells_per_unit.max(1) as f64;
                (
                    half.min(m.grid_half_width_units),
                    half.min(m.grid_half_height_units),
                )
            }
            None => (m.grid_half_width_units, m.grid_half_height_units),
        };
        let grid = OccupancyGrid::around_start(half_w, half_h, m.cells_per_unit, m.wall_margin);
        let start_cell = grid.index_of(Point::new(1e-9, 1e-9)).unwrap_or(0);
        Self {
            pose: PoseEstimator::new(),
            grid,
            correction: Correction::default(),
            covered: Vec::new(),
            start_cell,
            objective: None,
            objective_point: None,
            sim_time: 0,
            recent_headings: VecDeque::new(),
        }
    }

    /// One cycle's update: the pose filter over the cycles the Measures stands for, then the
    /// map (paper §VI) and the ground coverage.
    pub fn update(&mut self, p: &Percept, c: &AgentConfig) -> Option<GridShift> {
        self.grid.refresh_near();
        self.pose.update_over(p.cycles, p.bumped, p.compass);
        let shift = self.make_room(c);
        let distances = if self.turning_fast(c) {
            p.latest
        } else {
            p.distance
        };
        mapping::integrate(&mut self.grid, self.pose.pose, &distances, c);
        self.cover(c);
        shift
    }

    /// Grows the grid ([`crate::config::MappingConfig::grow_margin_cells`]) so that it holds
    /// the observed map and the robot plus the margin; the cell indices the belief keeps move
    /// with it, and the shift is returned for the planner's.
    fn make_room(&mut self, c: &AgentConfig) -> Option<GridShift> {
        let m = c.mapping.grow_margin_cells? as isize;
        let g = &self.grid;
        let (ex0, ey0, ex1, ey1) = g.extent();
        let cs = g.cell_size();
        let p = self.robot();
        // The robot's cell in grid columns and rows (it may lie outside the grid).
        let rx = libm::floor(p.x / cs) as isize - ex0;
        let ry = libm::floor(p.y / cs) as isize - ey0;
        let (mut x0, mut y0, mut x1, mut y1) = (rx, ry, rx, ry);
        if let Some((a, b, cc, d)) = g.observed() {
            (x0, y0) = (x0.min(a as isize), y0.min(b as isize));
            (x1, y1) = (x1.max(cc as isize), y1.max(d as isize));
        }
        let (w, h) = (g.width() as isize, g.height() as isize);
        let cpu = c.mapping.cells_per_unit.max(1) as f64;
        let max_x = (c.mapping.grid_half_width_units.max(1.0) * cpu).ceil() as isize;
        let max_y = (c.mapping.grid_half_height_units.max(1.0) * cpu).ceil() as isize;
        // Columns or rows to add on one side: none while the margin fits, else the shortfall
        // plus a whole margin, never past the fixed extent (`room` cells left there).
        let side = |short: isize, room: isize| {
            if short <= 0 {
                0
            } else {
                (short + 2 * m).min(room).max(0) as usize
            }
        };
        let left = side(m - x0, ex0 + max_x);
        let bottom = side(m - y0, ey0 + max_y);
        let right = side(x1 + m - (w - 1), max_x - 1 - ex1);
        let top = side(y1 + m - (h - 1), max_y - 1 - ey1);
        if left + bottom + right + top == 0 {
            return None;
        }
        let shift = self.grid.grow(left, bottom, right, top);
        let n = self.grid.width() * self.grid.height();
        if !self.covered.is_empty() {
            self.covered = shift.relayout(&self.covered, n, false);
        }
        self.start_cell = shift.apply(self.start_cell);
        self.objective = self.objective.map(|o| shift.apply(o));
        Some(shift)
    }

    /// After the decision: side-wall centring and, while moving, lattice localisation.
    pub fn localise(&mut self, p: &Percept, c: &AgentConfig, moving: bool) {
        let square = c.mapping.square_size;
        self.correction.update(
            &mut self.pose.pose,
            p.distance[LEFT],
            p.distance[RIGHT],
            square,
            &c.localisation.correction,
        );
        if let (Some(lc), true) = (c.localisation.lattice, moving) {
            crate::lattice::update(
                &mut self.pose.pose,
                &p.distance,
                &c.sensing.ir_angles_deg,
                square,
                &lc,
            );
        }
    }

    /// The robot's estimated position.
    pub fn robot(&self) -> Point {
        self.pose.pose.position()
    }

    /// The grid cell under the robot's estimated position (the start cell off the grid).
    pub fn robot_cell(&self) -> usize {
        self.grid.index_of(self.robot()).unwrap_or(self.start_cell)
    }

    /// Whether the heading turned more than [`crate::config::SensingConfig::raw_mapping_turn_deg`] over the IR
    /// filter window (records this cycle's heading).
    fn turning_fast(&mut self, c: &AgentConfig) -> bool {
        let window = c.sensing.ir_filter_sizes.iter().copied().max().unwrap_or(1);
        self.recent_headings.push_back(self.pose.pose.heading);
        while self.recent_headings.len() > window.max(1) {
            self.recent_headings.pop_front();
        }
        let Some(limit) = c.sensing.raw_mapping_turn_deg else {
            return false;
        };
        let now = self.pose.pose.heading;
        self.recent_headings.iter().any(|&h| {
            let d = libm::remainder(now - h, std::f64::consts::TAU);
            d.abs().to_degrees() > limit
        })
    }

    /// Marks the cells within [`crate::config::CoverageConfig::radius`] of the robot centre as covered
    /// (swept by the ground sensor).
    fn cover(&mut self, c: &AgentConfig) {
        if !c.coverage.enabled {
            return;
        }
        let n_cells = self.grid.width() * self.grid.height();
        if self.covered.len() != n_cells {
            self.covered = vec![false; n_cells];
        }
        let p = self.robot();
        let r = c.coverage.radius;
        let cs = self.grid.cell_size();
        let n = (r / cs).ceil() as i32 + 1;
        for dy in -n..=n {
            for dx in -n..=n {
                let q = Point::new(p.x + dx as f64 * cs, p.y + dy as f64 * cs);
                if let Some(idx) = self.grid.index_of(q) {
                    if self.grid.center(idx).distance(p) <= r {
                        self.covered[idx] = true;
                    }
                }
            }
        }
    }
}
