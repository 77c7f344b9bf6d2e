//! The exploration share: how much of the floor the robot can reach the agent had mapped when
//! its run ended.
//!
//! The reachable area is the floor a robot disc (radius 0.5) can sweep from robot 1's start:
//! the sim's free-space sample ([`FreeGrid`], step 0.1 units, exact clearance) gives the centres
//! the disc can reach, and every sample cell within 0.5 of one of them is swept floor (for a
//! 2-unit micromouse cell that is the whole corridor between the 0.2-thick walls). A swept
//! sample counts as mapped when the agent's occupancy cell under it (the session's lab-frame
//! view) is not `UNKNOWN` (ground or wall).

use rato_sim::format::Maze;
use rato_sim::validate::disc_path::FreeGrid;
use rato_types::{CellState, OccupancyView, Point, ROBOT_RADIUS};

/// Sample step of the free-space search, units (the sim's validation default).
const STEP_UNITS: f64 = 0.1;

/// The floor the robot can sweep from its start, as sample points.
#[derive(Debug, Clone, PartialEq)]
pub struct ReachableArea {
    /// Centres of the swept sample cells, lab frame, units.
    points: Vec<Point>,
    /// Area of one sample cell, units².
    cell_area: f64,
}

impl ReachableArea {
    /// The area swept from robot 1's start of `maze`; `None` when the lab has no positive finite
    /// size, no start, or the start has no free space near it.
    pub fn of(maze: &Maze) -> Option<ReachableArea> {
        let lab = &maze.lab;
        let sized = |v: f64| v > 0.0 && v.is_finite();
        if !(sized(lab.width) && sized(lab.height)) {
            return None;
        }
        let start = maze.grid.positions.first()?.position;
        let free = FreeGrid::new(lab, ROBOT_RADIUS, STEP_UNITS);
        let h = free.step();
        let centres = free.reachable_from(start);
        if centres.is_empty() {
            return None;
        }
        let nx = ((lab.width / h).ceil() as usize).max(1);
        let ny = ((lab.height / h).ceil() as usize).max(1);
        let cell =
            |p: Point| ((p.x / h) as usize).min(nx - 1) + ((p.y / h) as usize).min(ny - 1) * nx;
        // Offsets whose centre-to-centre distance is within the radius (plus rounding slack).
        let reach = (ROBOT_RADIUS / h + 1e-9).floor() as i64;
        let disc: Vec<(i64, i64)> = (-reach..=reach)
            .flat_map(|dj| (-reach..=reach).map(move |di| (di, dj)))
            .filter(|&(di, dj)| ((di * di + dj * dj) as f64).sqrt() * h <= ROBOT_RADIUS + 1e-9)
            .collect();
        let mut swept = vec![false; nx * ny];
        for &c in &centres {
            let k = cell(c);
            let (i, j) = ((k % nx) as i64, (k / nx) as i64);
            for &(di, dj) in &disc {
                let (a, b) = (i + di, j + dj);
                if a >= 0 && b >= 0 && (a as usize) < nx && (b as usize) < ny {
                    swept[b as usize * nx + a as usize] = true;
                }
            }
        }
        let points = (0..swept.len())
            .filter(|&k| swept[k])
            .map(|k| Point::new(((k % nx) as f64 + 0.5) * h, ((k / nx) as f64 + 0.5) * h))
            .collect();
        Some(ReachableArea {
            points,
            cell_area: h * h,
        })
    }

    /// The reachable area, units².
    pub fn area(&self) -> f64 {
        self.points.len() as f64 * self.cell_area
    }

    /// The fraction (0–1) of the reachable area whose cell in `map` is not `UNKNOWN`; points
    /// outside the map count as unknown.
    pub fn mapped_share(&self, map: &OccupancyView) -> f64 {
        if self.points.is_empty() {
            return 0.0;
        }
        let known = self
            .points
            .iter()
            .filter(|p| state_at(map, **p).is_some_and(|s| s != CellState::Unknown))
            .count();
        known as f64 / self.points.len() as f64
    }
}

/// The map's cell state under lab point `p`, `None` outside the map.
fn state_at(map: &OccupancyView, p: Point) -> Option<CellState> {
    if map.cell_size.is_nan() || map.cell_size <= 0.0 {
        return None;
    }
    let fx = ((p.x - map.origin.x) / map.cell_size).floor();
    let fy = ((p.y - map.origin.y) / map.cell_size).floor();
    if fx < 0.0 || fy < 0.0 || fx >= map.width as f64 || fy >= map.height as f64 {
        return None;
    }
    map.cells
        .get(fy as usize * map.width + fx as usize)
        .copied()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rato_sim::format;

    #[test]
    fn an_open_room_is_swept_whole_and_the_share_counts_known_cells() {
        // 6 × 4 open lab: the disc sweeps all of it (24 units², minus the rounded corners).
        let mut maze = format::default_maze();
        maze.lab.walls.clear();
        maze.lab.width = 6.0;
        maze.lab.height = 4.0;
        maze.grid.positions.truncate(1);
        maze.grid.positions[0].position = Point::new(1.0, 1.0);
        let Some(area) = ReachableArea::of(&maze) else {
            panic!("the start is free");
        };
        assert!(area.area() > 23.0 && area.area() <= 24.0, "{}", area.area());
        let mut map = OccupancyView {
            origin: Point::new(0.0, 0.0),
            cell_size: 0.25,
            width: 24,
            height: 16,
            cells: vec![CellState::Unknown; 24 * 16],
        };
        assert_eq!(area.mapped_share(&map), 0.0);
        // The left half known (ground or wall), the right half unknown.
        for y in 0..16 {
            for x in 0..12 {
                map.cells[y * 24 + x] = if x == 0 {
                    CellState::Wall
                } else {
                    CellState::Ground
                };
            }
        }
        let share = area.mapped_share(&map);
        assert!((share - 0.5).abs() < 0.02, "{share}");
        maze.grid.positions.clear();
        assert_eq!(ReachableArea::of(&maze), None);
    }
}
