//! C1 laps (scoring mode 1, spec §9.3): the simulator traces its control loop from the start
//! cell, first move east, taking at each cell the first of right, straight and left whose
//! centre-to-centre segment is free, and pays +10 each time the robot enters the loop's next
//! cell. The agent drives the same rule on its own map: approaching a cell it picks the next
//! one from the walls it has seen round that cell ([`super::map::side`]), and keeps going —
//! on a straight it aims at the next cell before reaching the centre, on a turn it passes
//! near the centre first. The agent frame's +x is taken as east (the start heading, or the
//! compass's east): every course grid starts the robot facing east.

use std::f64::consts::{FRAC_PI_2, TAU};

use rato_types::{Point, Pose};

use super::map::{side, Side};
use crate::occupancy::OccupancyGrid;

/// A straight continues when the robot is this close to the cell's centre (units).
pub const STRAIGHT_SWITCH: f64 = 0.75;
/// A turn is taken when the robot is this close to the cell's centre (units).
pub const TURN_SWITCH: f64 = 0.3;
/// The next cell is chosen when the robot is this close to the cell's centre (units): its
/// side sensors have seen the cell's walls by then.
pub const DECIDE: f64 = 1.1;
/// A boundary still unknown this close to the centre is looked at (units).
pub const UNKNOWN_AS_WALL: f64 = 0.35;
/// The front sensor checks the way straight on when the heading is this close to it (radians).
pub const FACING: f64 = 0.35;
/// A front reading shorter than the reading of the faced side's wall plus this is that wall
/// (units; an open side shows the next wall at least a cell farther).
pub const FRONT_MARGIN: f64 = 0.6;
/// Near the centre, a front reading shorter than the faced side's wall reading plus this is
/// that wall (units; the corners of the sides beside it are outside the ±30° cone there).
pub const LOOK_MARGIN: f64 = 0.45;

/// A maze cell (relative to the start) or a step between two.
pub type Cell = (i64, i64);

/// The lap state: the cell being driven to, the direction the robot entered it in, and the
/// next cell once chosen.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Lap {
    /// The maze cell (relative to the start) being driven to.
    pub cell: (i64, i64),
    /// The direction of the move into it (east at the start).
    pub dir: (i64, i64),
    /// The next cell and the direction into it, once chosen.
    pub next: Option<((i64, i64), (i64, i64))>,
    /// Cells entered so far.
    pub cells: u32,
    /// What the front sensor said of the cell's right, straight and left sides while it faced
    /// them (it overrides the map: a map smeared by a heading error can close a side).
    pub looked: [Option<Side>; 3],
    /// The cell, direction and rule index (0 right, 1 straight, 2 left; 3 back) the last move
    /// was chosen from, to take it back when it proves blocked ([`Lap::undo`]).
    pub prev: Option<(Cell, Cell, usize)>,
    /// Consecutive cycles the follower has stood still on the way (see [`Lap::undo`]).
    pub stall: u32,
}

impl Default for Lap {
    fn default() -> Self {
        Self {
            cell: (0, 0),
            dir: (1, 0),
            next: None,
            cells: 0,
            looked: [None; 3],
            prev: None,
            stall: 0,
        }
    }
}

/// Right, straight and left of `dir`, in the rule's order.
pub fn candidates(dir: (i64, i64)) -> [(i64, i64); 3] {
    let (dx, dy) = dir;
    [(dy, -dx), (dx, dy), (-dy, dx)]
}

/// What the lap asks of the motors this cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Aim {
    /// Drive to this point (agent frame).
    Drive(Point),
    /// Turn in place to this heading (radians): a side of the cell is still unknown and the
    /// front sensor will see it.
    Look(f64),
}

/// The next cell by the rule from `cell` entered along `dir`, on the map `grid`, the front
/// sensor's verdict `front` (the direction the robot faces and what it sees there) taking the
/// place of the map's for that side; `None` while a boundary before the first open one is
/// unknown, or when every boundary is a wall.
pub fn choose(
    grid: &OccupancyGrid,
    square: f64,
    cell: (i64, i64),
    dir: (i64, i64),
    looked: &[Option<Side>; 3],
    straight_blocked: bool,
) -> Option<((i64, i64), (i64, i64))> {
    for (k, d) in candidates(dir).into_iter().enumerate() {
        let verdict = match looked[k] {
            None if k == 1 && straight_blocked => Some(Side::Wall),
            l => l,
        };
        match seen(grid, square, cell, d, verdict) {
            Side::Open => return Some(((cell.0 + d.0, cell.1 + d.1), d)),
            Side::Wall => {}
            Side::Unknown => return None,
        }
    }
    None
}

/// The side of `cell` toward `d`: the front sensor's verdict `looked` when it has one, else
/// the map's.
fn seen(
    grid: &OccupancyGrid,
    square: f64,
    cell: (i64, i64),
    d: (i64, i64),
    looked: Option<Side>,
) -> Side {
    match looked {
        Some(v) if v != Side::Unknown => v,
        _ => side(grid, square, cell.0, cell.1, d.0, d.1),
    }
}

/// What the front sensor says of the side of the cell centred at `centre` the robot at `pose`
/// faces (when it faces an axis within [`FACING`]; used near the centre, where the cone sees
/// that side only): a reading short of that side's wall face plus [`LOOK_MARGIN`] is a wall,
/// anything farther is open.
pub fn front_verdict(
    pose: Pose,
    front: Option<f64>,
    centre: Point,
    square: f64,
) -> Option<((i64, i64), Side)> {
    let r = front?;
    let q = libm::round(pose.heading / FRAC_PI_2);
    if libm::remainder(pose.heading - q * FRAC_PI_2, TAU).abs() > FACING {
        return None;
    }
    let f = match (q as i64).rem_euclid(4) {
        0 => (1, 0),
        1 => (0, 1),
        2 => (-1, 0),
        _ => (0, -1),
    };
    let along = (centre.x - pose.x) * f.0 as f64 + (centre.y - pose.y) * f.1 as f64;
    // The sensor is 0.5 ahead of the centre; a wall face 0.1 short of the cell's side.
    let wall_reading = along + square / 2.0 - 0.6;
    let verdict = if r < wall_reading + LOOK_MARGIN {
        Side::Wall
    } else {
        Side::Open
    };
    Some((f, verdict))
}

impl Lap {
    /// The centre of the cell being driven to (agent frame).
    pub fn centre(&self, square: f64) -> Point {
        Point::new(self.cell.0 as f64 * square, self.cell.1 as f64 * square)
    }

    /// One cycle with the robot at `pose`, its front sensor reading `front` (filtered,
    /// units): chooses the next cell when close enough (again every cycle until it moves on:
    /// the walls round the cell are seen better and better), moves on to it when the robot is
    /// where the move begins. At the centre with a side still unknown it turns to look; with
    /// every side a wall (a map gone wrong: the loop has no dead end) it turns back.
    pub fn advance(
        &mut self,
        grid: &OccupancyGrid,
        square: f64,
        pose: Pose,
        front: Option<f64>,
    ) -> Aim {
        let centre = self.centre(square);
        let d = pose.position().distance(centre);
        if d <= DECIDE {
            if d <= UNKNOWN_AS_WALL {
                if let Some((f, v)) = front_verdict(pose, front, centre, square) {
                    if let Some(k) = candidates(self.dir).iter().position(|&c| c == f) {
                        self.looked[k] = Some(v);
                    }
                }
            }
            // Facing along the way in, the front sensor sees the far side of the cell: a wall
            // there is nearer than the distance to the centre plus the cell's half side.
            let along = libm::atan2(self.dir.1 as f64, self.dir.0 as f64);
            let facing = libm::remainder(pose.heading - along, TAU).abs() <= FACING;
            let blocked = facing && front.is_some_and(|f| f < d + square / 2.0 + FRONT_MARGIN);
            self.next = choose(grid, square, self.cell, self.dir, &self.looked, blocked);
            if self.next.is_none() && d <= UNKNOWN_AS_WALL {
                // Nothing open: look at the first side (in the rule's order) the front sensor
                // has not judged — unknown on the map, or a wall the map may have wrong.
                let unjudged = candidates(self.dir)
                    .into_iter()
                    .zip(self.looked)
                    .find(|&(_, l)| l.is_none())
                    .map(|(c, _)| c);
                match unjudged {
                    Some(u) => return Aim::Look(libm::atan2(u.1 as f64, u.0 as f64)),
                    None => {
                        let back = (-self.dir.0, -self.dir.1);
                        self.next = Some(((self.cell.0 + back.0, self.cell.1 + back.1), back));
                    }
                }
            }
        }
        if let Some((cell, dir)) = self.next {
            let switch = if dir == self.dir {
                STRAIGHT_SWITCH
            } else {
                TURN_SWITCH
            };
            if d <= switch {
                let k = candidates(self.dir)
                    .iter()
                    .position(|&c| c == dir)
                    .unwrap_or(3);
                self.prev = Some((self.cell, self.dir, k));
                self.cell = cell;
                self.dir = dir;
                self.next = None;
                self.looked = [None; 3];
                self.cells += 1;
            }
        }
        Aim::Drive(self.centre(square))
    }

    /// The move into the current cell proves blocked (the follower stood still before a wall
    /// it sees across the way): back to the cell it was chosen from, that side judged a wall.
    pub fn undo(&mut self) {
        if let Some((cell, dir, k)) = self.prev.take() {
            self.cell = cell;
            self.dir = dir;
            self.next = None;
            self.looked = [None; 3];
            if let Some(l) = self.looked.get_mut(k) {
                *l = Some(Side::Wall);
            }
            self.cells = self.cells.saturating_sub(1);
        }
        self.stall = 0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rato_types::CellState;

    #[test]
    fn right_then_straight_then_left() {
        assert_eq!(candidates((1, 0)), [(0, -1), (1, 0), (0, 1)]);
        assert_eq!(candidates((0, 1)), [(1, 0), (0, 1), (-1, 0)]);
    }

    /// A grid of 0.25 cells round the start, everything seen free, with a wall slab on the
    /// boundary south of the start cell.
    fn open_but_south() -> OccupancyGrid {
        let mut g = OccupancyGrid::new(40, 40, 0.25, Point::new(-5.0, -5.0), 0.15);
        for k in 0..g.width() * g.height() {
            let c = g.center(k);
            let wall = (c.y + 1.0).abs() < 0.2 && c.x.abs() < 1.0;
            g.set_state(
                k,
                if wall {
                    CellState::Wall
                } else {
                    CellState::Ground
                },
            );
        }
        g
    }

    #[test]
    fn the_rule_takes_the_first_open_side() {
        let g = open_but_south();
        // Entered eastward: right (south) is walled, straight is open.
        assert_eq!(
            choose(&g, 2.0, (0, 0), (1, 0), &[None; 3], false),
            Some(((1, 0), (1, 0)))
        );
        // Entered westward: right is north, open.
        assert_eq!(
            choose(&g, 2.0, (0, 0), (-1, 0), &[None; 3], false),
            Some(((0, 1), (0, 1)))
        );
        let unknown = OccupancyGrid::new(40, 40, 0.25, Point::new(-5.0, -5.0), 0.15);
        assert_eq!(
            choose(&unknown, 2.0, (0, 0), (1, 0), &[None; 3], false),
            None
        );
    }

    #[test]
    fn a_straight_is_aimed_past_early_and_a_turn_late() {
        let g = open_but_south();
        let mut lap = Lap::default();
        let at = |x: f64| Pose::new(x, 0.0, 0.0);
        let drive = |x: f64, y: f64| Aim::Drive(Point::new(x, y));
        // At the start, the next cell (east) is chosen and taken at once (a straight).
        assert_eq!(lap.advance(&g, 2.0, at(0.0), None), drive(2.0, 0.0));
        assert_eq!(lap.cells, 1);
        // Entering (1, 0) eastward the right (south) is open there: a turn, taken near the centre.
        assert_eq!(lap.advance(&g, 2.0, at(1.2), None), drive(2.0, 0.0));
        assert_eq!(lap.next, Some(((1, -1), (0, -1))));
        assert_eq!(lap.advance(&g, 2.0, at(1.9), None), drive(2.0, -2.0));
    }

    #[test]
    fn the_front_sensor_overrides_the_map_and_an_unknown_side_is_looked_at() {
        let g = open_but_south();
        // A wall seen ahead from the start (reading 0.4: the face of the cell's east side).
        let mut lap = Lap::default();
        assert_eq!(
            lap.advance(&g, 2.0, Pose::new(0.0, 0.0, 0.0), Some(0.4)),
            Aim::Drive(Point::new(0.0, 2.0)),
            "right walled, straight seen blocked: left (north)"
        );
        // Nothing seen at all: at the centre the robot turns to look at its right side first.
        let unknown = OccupancyGrid::new(40, 40, 0.25, Point::new(-5.0, -5.0), 0.15);
        let mut lap = Lap::default();
        let aim = lap.advance(&unknown, 2.0, Pose::new(0.0, 0.0, 0.0), None);
        assert_eq!(aim, Aim::Look(-FRAC_PI_2));
        assert_eq!(
            front_verdict(
                Pose::new(0.0, 0.0, -1.5),
                Some(2.5),
                Point::new(0.0, 0.0),
                2.0
            ),
            Some(((0, -1), Side::Open))
        );
    }
}
