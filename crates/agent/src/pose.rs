//! Pose estimation (paper §V): the agent's own copy of the simulator's motor filter, fed the
//! powers it commanded (motor noise ignored), translation `lin = (outL + outR)/2` along the
//! **compass** heading, rotation taken from the compass rather than integrated.
//!
//! Frame: the agent's own — the start is the origin; axes are the lab's, because the compass is
//! absolute. The translation of a cycle is applied when the next measures arrive, and skipped if
//! those report a collision (the simulator refused that move) or the robot was stopped.

use rato_types::Pose;

/// Dead-reckoning pose estimate.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseEstimator {
    /// Current estimate (agent frame, heading in radians).
    pub pose: Pose,
    out_left: f64,
    out_right: f64,
    commanded: Option<(f64, f64)>,
    moving: bool,
    /// Without a compass, integrate the heading from the motor outputs (ω = outR − outL per
    /// cycle, as the simulator's kinematics): set only by the course challenges' options
    /// ([`crate::course::heading`]); off, the heading stays where the compass last put it.
    pub integrate_heading: bool,
}

impl Default for PoseEstimator {
    fn default() -> Self {
        Self::new()
    }
}

impl PoseEstimator {
    /// An estimator at the origin, motors at rest.
    pub fn new() -> Self {
        Self {
            pose: Pose::default(),
            out_left: 0.0,
            out_right: 0.0,
            commanded: None,
            moving: false,
            integrate_heading: false,
        }
    }

    /// Advances the estimate with one cycle's measures: runs the motor filter on the powers
    /// commanded last cycle, translates along the previous heading unless `collided` or the
    /// robot was not running, then takes `compass_rad` (if any) as the new heading.
    pub fn update(&mut self, collided: bool, compass_rad: Option<f64>) {
        self.update_over(1, collided, compass_rad);
    }

    /// [`Self::update`] for measures that arrive `cycles` simulator cycles after the previous
    /// ones (a real-time client that missed some): the simulator kept applying the last
    /// command for each of them, so the motor filter and the translation run `cycles` times
    /// (along the previous heading; only the new compass reading is known). `cycles` 0 is 1.
    pub fn update_over(&mut self, cycles: u32, collided: bool, compass_rad: Option<f64>) {
        if let Some((l, r)) = self.commanded.take() {
            for k in 0..cycles.max(1) {
                self.out_left = 0.5 * l + 0.5 * self.out_left;
                self.out_right = 0.5 * r + 0.5 * self.out_right;
                // A collision is reported for the cycle just simulated; earlier missed cycles
                // moved freely.
                let blocked = collided && k + 1 == cycles.max(1);
                if self.moving && !blocked {
                    let lin = (self.out_left + self.out_right) / 2.0;
                    self.pose.x += lin * libm::cos(self.pose.heading);
                    self.pose.y += lin * libm::sin(self.pose.heading);
                }
                // The heading turns on a collision too (spec §3.3).
                if self.integrate_heading && self.moving {
                    let h = self.pose.heading + (self.out_right - self.out_left);
                    self.pose.heading = libm::remainder(h, std::f64::consts::TAU);
                }
            }
        }
        if let Some(h) = compass_rad.filter(|h| h.is_finite()) {
            self.pose.heading = h;
        }
    }

    /// Records the clipped powers sent this cycle; `moving` is false while the agent (or the
    /// simulator) is stopped, so the next update does not translate.
    pub fn commanded(&mut self, left: f64, right: f64, moving: bool) {
        self.commanded = Some((left, right));
        self.moving = moving;
    }

    /// The motor filter's current outputs (left, right), units per cycle.
    pub fn outputs(&self) -> (f64, f64) {
        (self.out_left, self.out_right)
    }

    /// Linear speed of the filtered motors, units per cycle.
    pub fn linear_speed(&self) -> f64 {
        (self.out_left + self.out_right) / 2.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_response_follows_the_half_half_filter_along_the_compass() {
        let mut p = PoseEstimator::new();
        p.update(false, Some(0.0));
        let mut expected = 0.0;
        let mut out: f64 = 0.0;
        for _ in 0..5 {
            p.commanded(0.1, 0.1, true);
            p.update(false, Some(0.0));
            out = 0.5 * 0.1 + 0.5 * out;
            expected += out;
        }
        assert!((p.pose.x - expected).abs() < 1e-12);
        assert_eq!(p.pose.y, 0.0);
        p.commanded(0.1, 0.1, true);
        p.update(false, Some(std::f64::consts::FRAC_PI_2));
        let x = p.pose.x;
        p.commanded(0.1, 0.1, true);
        p.update(false, None);
        assert!((p.pose.x - x).abs() < 1e-12, "moves along the new heading");
        assert!(p.pose.y > 0.09);
    }

    #[test]
    fn missed_cycles_keep_applying_the_last_command() {
        let (mut one, mut three) = (PoseEstimator::new(), PoseEstimator::new());
        for _ in 0..3 {
            one.commanded(0.1, 0.1, true);
            one.update(false, Some(0.0));
        }
        // The same three cycles seen as one late Measures: the command was not repeated, the
        // simulator reused it.
        three.commanded(0.1, 0.1, true);
        three.update_over(3, false, Some(0.0));
        assert!(
            (one.pose.x - three.pose.x).abs() < 1e-12,
            "{} {}",
            one.pose.x,
            three.pose.x
        );
        assert_eq!(one.outputs(), three.outputs());
    }

    #[test]
    fn no_translation_when_bumped_or_stopped() {
        let mut p = PoseEstimator::new();
        p.commanded(0.15, 0.15, true);
        p.update(true, Some(0.0));
        p.commanded(0.15, 0.15, false);
        p.update(false, Some(0.0));
        assert_eq!(p.pose.x, 0.0);
        assert!(p.linear_speed() > 0.1, "the filter still runs");
    }
}
