//! The waypoint list and the PD follower shared by every state, and the progress memory of the
//! guards.

use rato_types::Point;

use super::{guards, Cmd, Ctx, STOP};
use crate::controller::Pd;

/// Driving state kept across the behaviour states.
#[derive(Debug, Clone, Default)]
pub struct Drive {
    /// The PD follower's derivative memory.
    pub pd: Pd,
    /// Waypoints being followed (agent frame).
    pub waypoints: Vec<Point>,
    /// Stuck guard: where and when the robot last made progress.
    pub anchor: (Point, u32),
    /// Consecutive cycles with the bumper on since the last stuck replan.
    pub bump_streak: u32,
    /// Cycle of the last contact replan of a pursuit leg.
    pub contact_replan: u32,
    /// The grinding back-off ([`crate::config::GuardConfig::contact_guard`]): cycles of
    /// reversing left, and the cycle the last one began.
    pub backoff: (u32, Option<u32>),
}

impl Ctx<'_> {
    /// Follows the waypoint list with the PD controller, popping reached waypoints.
    pub fn follow(&mut self) -> Cmd {
        let pos = self.robot();
        while let Some(&w) = self.d.waypoints.first() {
            if pos.distance(w) < self.c.control.waypoint_reached {
                self.d.waypoints.remove(0);
                if self.c.control.reset_derivative {
                    self.d.pd.reset();
                }
            } else {
                break;
            }
        }
        let pose = self.b.pose.pose;
        match self.d.waypoints.first().copied() {
            Some(w) if guards::wall_between(self, w) => {
                // Never drive on into a wall the front sensor sees across the waypoint: turn
                // in place (or wait for the replan) instead.
                let (l, r) = self.d.pd.follow(pose, w, self.c);
                let spin = (r - l) / 2.0;
                (-spin, spin)
            }
            Some(w) => self.d.pd.follow(pose, w, self.c),
            None => STOP,
        }
    }

    /// The PD follower straight toward `p`.
    pub fn follow_point(&mut self, p: Point) -> Cmd {
        let pose = self.b.pose.pose;
        self.d.pd.follow(pose, p, self.c)
    }
}
