//! The second look (profile `swift`): before EXPLORING_OBJECTIVE gives up on an unreachable
//! target, the walls that close the explored region get a look from up close.
//!
//! In a loop-free maze one false wall cuts the maze in two (an IR reading of a nearby wall end
//! during an in-place turn can paint a wall across a truly open cell side), and the flood fill
//! then finds nothing to explore. With walls on the maze lattice, each candidate is a lattice
//! wall segment that reads WALL at its midpoint, with a GROUND maze-cell centre on this side and
//! an UNKNOWN one behind it *inside* the observed region (the outer wall's far side is never
//! observed, so the maze border is not looked at). The robot drives to the centre on its side,
//! faces the segment and stands still for a few cycles: over an open side the IR adds ground
//! evidence through the false wall cells until they read GROUND and the flood fill goes on;
//! over a real wall it adds more wall evidence, and the segment is not looked at again. The
//! nearest candidates come first, at most [`MAX_LOOKS`] per run, so a truly unreachable target
//! still ends in TARGET_UNREACHABLE.

use rato_types::{CellState, Point};

use super::{Cmd, Ctx, STOP};
use crate::controller::rotate_toward;
use crate::path::snap;
use crate::search::Traverse;

/// Second looks per run (8 left 2 of 126 doubled-noise runs in a false TARGET_UNREACHABLE
/// that 24 solve; `crates/agent/BENCH.md`, round 5).
pub const MAX_LOOKS: usize = 24;
/// Cycles of standing still facing the segment.
const HOLD_CYCLES: u32 = 12;
/// Cycles a look may take in all (drive, turn, hold) before it is abandoned.
const MAX_CYCLES: u32 = 240;
/// Offsets across a wall line at which a side is tested for WALL, units.
const BAND: [f64; 5] = [-0.3, -0.15, 0.0, 0.15, 0.3];
/// How far past the observed box a cell behind a wall may lie, units.
const INSIDE_MARGIN: f64 = 0.6;
/// Distance from the stand point at which the drive ends, units.
const ARRIVED: f64 = 0.3;

/// One second look under way.
#[derive(Debug, Clone, PartialEq)]
pub struct Look {
    /// The maze-cell centre the robot looks from.
    pub stand: Point,
    /// The wall segment's midpoint.
    pub face: Point,
    /// Cycles stood facing it so far.
    pub held: u32,
    /// Cycles since the look began.
    pub age: u32,
}

/// The segments looked at so far (lattice coordinates of their midpoints).
pub type Looked = Vec<(i64, i64)>;

/// Picks the nearest candidate segment not looked at yet and sets the waypoints to its stand
/// point; `None` when none is left (or the run's looks are used up).
pub(super) fn start(cx: &mut Ctx, looked: &mut Looked) -> Option<Look> {
    if !cx.c.mapping.wall_lines_only || looked.len() >= MAX_LOOKS {
        return None;
    }
    let mut candidates = candidates(cx, looked);
    let robot = cx.robot();
    candidates.sort_by(|a, b| {
        a.0.stand
            .distance(robot)
            .total_cmp(&b.0.stand.distance(robot))
            .then(a.1.cmp(&b.1))
    });
    for (look, key) in candidates {
        looked.push(key);
        let (Some(from), Some(to)) = (cx.b.grid.index_of(robot), cx.b.grid.index_of(look.stand))
        else {
            continue;
        };
        let Some(cells) = cx.plan.astar(cx.b, cx.c, from, to, Traverse::Known) else {
            continue;
        };
        let mut w = cx.path_waypoints(&cells, robot);
        w.push(look.stand);
        cx.d.waypoints = w;
        cx.plan.exploration_cells = cells;
        cx.replanned("second look at a closing wall");
        return Some(look);
    }
    None
}

/// One cycle of a look: the motor powers, or `None` when it is over.
pub(super) fn drive(cx: &mut Ctx, look: &mut Look) -> Option<Cmd> {
    look.age += 1;
    if look.age > MAX_CYCLES {
        return None;
    }
    if cx.robot().distance(look.stand) > ARRIVED && !cx.d.waypoints.is_empty() {
        return Some(cx.follow());
    }
    cx.d.waypoints.clear();
    let (l, r, facing) = rotate_toward(cx.b.pose.pose, look.face, cx.c);
    if !facing && look.held == 0 {
        return Some((l, r));
    }
    look.held += 1;
    (look.held <= HOLD_CYCLES).then_some(STOP)
}

/// Every candidate segment with its key.
fn candidates(cx: &Ctx, looked: &Looked) -> Vec<(Look, (i64, i64))> {
    let grid = &cx.b.grid;
    let square = cx.c.mapping.square_size;
    let Some((x0, y0, x1, y1)) = grid.observed() else {
        return Vec::new();
    };
    let (lo, hi) = (
        grid.center(y0 * grid.width() + x0),
        grid.center(y1 * grid.width() + x1),
    );
    // Inside the observed box grown by 0.6: a cell centre behind an interior wall may lie just
    // past what was seen, while the far side of the maze border (1 beyond the wall line, of
    // which at most 0.3 is painted) stays out.
    let m = INSIDE_MARGIN;
    let inside = |p: Point| p.x > lo.x - m && p.x < hi.x + m && p.y > lo.y - m && p.y < hi.y + m;
    let state = |p: Point| grid.index_of(p).map(|i| grid.state(i));
    let (c0, c1) = (snap(lo, square), snap(hi, square));
    let (nx, ny) = (
        libm::round((c1.x - c0.x) / square) as i64,
        libm::round((c1.y - c0.y) / square) as i64,
    );
    let mut out = Vec::new();
    for j in 0..=ny {
        for i in 0..=nx {
            let stand = Point::new(c0.x + i as f64 * square, c0.y + j as f64 * square);
            if state(stand) != Some(CellState::Ground) {
                continue;
            }
            for (dx, dy) in [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)] {
                let face = Point::new(stand.x + dx * square / 2.0, stand.y + dy * square / 2.0);
                let behind = Point::new(stand.x + dx * square, stand.y + dy * square);
                let key = (
                    libm::round(face.x * 2.0 / square) as i64,
                    libm::round(face.y * 2.0 / square) as i64,
                );
                // The wall band straddles the line by 0.3 either side, and a pose error can
                // shift what was painted: any WALL across the band closes the side.
                let closed = BAND.iter().any(|&t| {
                    state(Point::new(face.x + dx * t, face.y + dy * t)) == Some(CellState::Wall)
                });
                if closed
                    && state(behind) == Some(CellState::Unknown)
                    && inside(behind)
                    && !looked.contains(&key)
                {
                    let look = Look {
                        stand,
                        face,
                        held: 0,
                        age: 0,
                    };
                    out.push((look, key));
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use rato_types::{Agent, Measures, Point};

    use super::{start, Looked, MAX_LOOKS};
    use crate::behaviour::Leds;
    use crate::{AgentConfig, PathfinderAgent};

    /// A swift agent at the start, its map holding GROUND around the robot and east to x = 2.6,
    /// a painted wall band across the east side (x = 1, open in truth), the east cell's centre
    /// (2, 0) UNKNOWN, and a wall band across the west side with nothing observed behind it.
    fn scene() -> PathfinderAgent {
        let mut a = PathfinderAgent::new(AgentConfig::swift());
        a.step(&Measures {
            time: 1,
            compass: Some(0.0),
            ..Measures::default()
        });
        let g = &mut a.belief.grid;
        let mut paint = |x0: f64, x1: f64, y0: f64, y1: f64, wall: bool| {
            let (mut y, cs) = (y0, g.cell_size());
            while y <= y1 {
                let mut x = x0;
                while x <= x1 {
                    if let Some(i) = g.index_of(Point::new(x, y)) {
                        for _ in 0..20 {
                            if wall {
                                g.add_wall(i)
                            } else {
                                g.add_ground(i)
                            }
                        }
                    }
                    x += cs;
                }
                y += cs;
            }
        };
        paint(-0.6, 0.6, -0.6, 0.6, false);
        paint(0.8, 1.2, -0.9, 0.9, true);
        paint(-1.2, -0.8, -0.9, 0.9, true);
        paint(2.55, 2.65, -0.1, 0.1, false);
        a
    }

    #[test]
    fn the_closing_wall_inside_the_seen_region_is_looked_at_and_the_border_is_not() {
        let mut a = scene();
        let p = a.senses.perceive(&Measures::default());
        let mut looked = Looked::new();
        let look = a.with_ctx(&p, &mut Leds::default(), |cx| start(cx, &mut looked));
        let look = look.expect("the east side is a candidate");
        assert_eq!(
            (look.stand, look.face),
            (Point::new(0.0, 0.0), Point::new(1.0, 0.0))
        );
        // Looked at once only; the west side (nothing seen behind it) never.
        let again = a.with_ctx(&p, &mut Leds::default(), |cx| start(cx, &mut looked));
        assert_eq!(again, None);
        assert_eq!(looked.len(), 1);
    }

    #[test]
    fn looks_stop_at_the_cap() {
        let mut a = scene();
        let p = a.senses.perceive(&Measures::default());
        let mut looked: Looked = (0..MAX_LOOKS as i64).map(|k| (100 + k, 0)).collect();
        let look = a.with_ctx(&p, &mut Leds::default(), |cx| start(cx, &mut looked));
        assert_eq!(look, None);
    }
}
