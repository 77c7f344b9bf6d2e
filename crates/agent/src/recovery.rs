//! Collision recovery (a fix beyond the paper): after a bumper hit while following a path, the
//! robot backs off for a few cycles (unless a wall is as close behind), then turns in place
//! toward its next waypoint before driving on. The original simply reversed for one cycle and
//! drove on, which with a slightly wrong pose kept clipping the same wall corner.

use crate::agent::PathfinderAgent;
use crate::controller::{heading_error_deg, rotate_toward};

/// Where the recovery is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Recovery {
    /// Backing off for this many more cycles.
    Back(u32),
    /// Turning in place toward the next waypoint.
    Turn,
}

/// Cycles of backing off after a hit.
const BACK_CYCLES: u32 = 5;
/// The turn ends when the waypoint bearing is within this many degrees.
const TURN_DONE_DEG: f64 = 8.0;

impl PathfinderAgent {
    /// Starts a recovery if the bumper fired (and recovery is enabled).
    pub(crate) fn note_collision(&mut self) {
        if self.bumped && self.config.collision_recovery && self.recovery.is_none() {
            self.recovery = Some(Recovery::Back(BACK_CYCLES));
        }
    }

    /// The motor powers of the recovery in progress, if any.
    pub(crate) fn recovering(&mut self) -> Option<(f64, f64)> {
        match self.recovery? {
            Recovery::Back(n) => {
                let back_clear = self
                    .filters
                    .nearest(3)
                    .is_none_or(|d| d > self.config.reverse_distance + 0.1);
                self.recovery = if n > 1 && back_clear {
                    Some(Recovery::Back(n - 1))
                } else {
                    Some(Recovery::Turn)
                };
                let p = self.config.reverse_power;
                Some(if back_clear { (p, p) } else { (0.0, 0.0) })
            }
            Recovery::Turn => {
                let Some(&w) = self.waypoints.first() else {
                    self.recovery = None;
                    return None;
                };
                if heading_error_deg(self.pose.pose, w).abs() <= TURN_DONE_DEG {
                    self.recovery = None;
                    return None;
                }
                let (l, r, _) = rotate_toward(self.pose.pose, w, &self.config);
                Some((l, r))
            }
        }
    }
}
