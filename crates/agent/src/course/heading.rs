//! A heading without a compass (the C1 and C5 configurations send none), for the course
//! challenges only: the pose filter integrates the heading from the motor outputs
//! ([`crate::pose::PoseEstimator::integrate_heading`]), and the drift that the motor noise
//! adds is taken out by wall alignment — driving straight along a wall of the maze (walls are
//! on the axes of the lattice), a side sensor's distance changes by sin δ per unit travelled,
//! δ being the true heading's angle to the wall. A window of readings that lie on a line
//! (no opening, no post) gives δ; the estimate moves a fraction of the way to the axis + δ.
//!
//! The side sensors at ±60° see a parallel wall perpendicularly through their cone's edge ray,
//! so their reading is the perpendicular distance less a term that varies with the heading by
//! only 0.25 per radian (see [`crate::lattice`]).

use std::collections::VecDeque;
use std::f64::consts::{FRAC_PI_2, TAU};

use crate::config::AgentConfig;
use crate::lattice::LatticeConfig;
use crate::pose::PoseEstimator;
use crate::sensing::{Percept, LEFT, RIGHT};

/// Samples in a fitting window (cycles of straight driving).
pub const WINDOW: usize = 6;
/// Least distance travelled over a window, units (a shorter baseline gives a noisy slope).
pub const MIN_BASELINE: f64 = 0.45;
/// Side readings farther than this are not of a wall beside the robot, units.
pub const MAX_SIDE: f64 = 0.9;
/// Largest spread of the estimated heading over a window (driving straight), radians.
pub const MAX_TURN: f64 = 0.06;
/// Largest RMS residual of a side's readings about their line, units (an opening or a post
/// breaks the line).
pub const MAX_RESIDUAL: f64 = 0.03;
/// Headings farther than this from an axis are not aligned with a wall, radians.
pub const MAX_OFF_AXIS: f64 = 0.35;
/// Largest correction taken from one window, radians.
pub const MAX_FIX: f64 = 0.12;
/// Fraction of the measured error applied.
pub const GAIN: f64 = 0.5;

/// The compass-free runs' extra lattice fixes: up to 0.6 units (the lattice rounds to the
/// nearest cell boundary, so anything under half a cell is safe), a gentle gain.
pub const RELOCATE: LatticeConfig = LatticeConfig {
    angle_tolerance_deg: 8.0,
    max_side: 0.75,
    max_front: 1.0,
    max_fix: 0.6,
    gain: 0.15,
};

/// A side reading under this with the bumper on is a contact with that side's wall (units).
pub const TOUCH: f64 = 0.25;
/// How far a contact turns the estimate toward the wall touched, per cycle (radians, 1.5°).
pub const BUMP_TURN: f64 = 0.026;

/// One cycle's sample: distance travelled so far, estimated heading, left and right readings.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Sample {
    s: f64,
    heading: f64,
    left: Option<f64>,
    right: Option<f64>,
}

/// The wall-alignment heading corrector.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WallHeading {
    travelled: f64,
    window: VecDeque<Sample>,
    /// Corrections applied so far (for tests and the debug view).
    pub fixes: u32,
}

impl WallHeading {
    /// A corrector with nothing seen yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// One cycle, after the pose filter's update: records the sample and, when a window of
    /// straight driving along a wall is complete, corrects `pose`'s heading; then the lattice
    /// fixes of the position ([`crate::lattice`]) with a wider reach ([`RELOCATE`]): without a
    /// compass the estimate can drift farther than the profile's fixes reach.
    ///
    /// A contact with a side wall (bumper on, that side's reading under [`TOUCH`]) says the
    /// robot points more toward that wall than the estimate does: the estimate turns toward
    /// it by [`BUMP_TURN`] a cycle (the follower then steers away), and the lattice fixes run
    /// with a wide heading tolerance.
    pub fn update(&mut self, pose: &mut PoseEstimator, p: &Percept, c: &AgentConfig) {
        self.observe(
            pose,
            p.bumped,
            p.cycles,
            p.distance[LEFT],
            p.distance[RIGHT],
        );
        let mut relocate = RELOCATE;
        if p.bumped {
            let near = |d: Option<f64>| d.filter(|d| *d < TOUCH);
            let turn = match (near(p.distance[LEFT]), near(p.distance[RIGHT])) {
                (Some(l), Some(r)) if l < r => BUMP_TURN,
                (Some(_), Some(_)) => -BUMP_TURN,
                (Some(_), None) => BUMP_TURN,
                (None, Some(_)) => -BUMP_TURN,
                (None, None) => 0.0,
            };
            pose.pose.heading = libm::remainder(pose.pose.heading + turn, TAU);
            relocate.angle_tolerance_deg = 12.0;
            relocate.gain = 0.5;
        }
        crate::lattice::update(
            &mut pose.pose,
            &p.distance,
            &c.sensing.ir_angles_deg,
            c.mapping.square_size,
            &relocate,
        );
    }

    /// [`Self::update`] from its parts: the bumper, the cycles the measures stand for and the
    /// filtered left and right distances.
    pub fn observe(
        &mut self,
        pose: &mut PoseEstimator,
        bumped: bool,
        cycles: u32,
        left: Option<f64>,
        right: Option<f64>,
    ) {
        let v = pose.linear_speed();
        if bumped || v < 0.02 {
            self.window.clear();
            return;
        }
        self.travelled += v * f64::from(cycles.max(1));
        self.window.push_back(Sample {
            s: self.travelled,
            heading: pose.pose.heading,
            left: left.filter(|d| *d < MAX_SIDE),
            right: right.filter(|d| *d < MAX_SIDE),
        });
        if self.window.len() > WINDOW {
            self.window.pop_front();
        }
        if let Some(fix) = self.measure() {
            pose.pose.heading = libm::remainder(pose.pose.heading + GAIN * fix, TAU);
            self.fixes += 1;
            self.window.clear();
        }
    }

    /// The heading error the window shows (true minus estimated), if it shows one.
    fn measure(&self) -> Option<f64> {
        if self.window.len() < WINDOW {
            return None;
        }
        let first = self.window.front()?;
        let last = self.window.back()?;
        if last.s - first.s < MIN_BASELINE {
            return None;
        }
        let h0 = first.heading;
        let rel: Vec<f64> = self
            .window
            .iter()
            .map(|w| libm::remainder(w.heading - h0, TAU))
            .collect();
        let (lo, hi) = rel
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        if hi - lo > MAX_TURN {
            return None;
        }
        let mean = h0 + rel.iter().sum::<f64>() / rel.len() as f64;
        let axis = libm::round(mean / FRAC_PI_2) * FRAC_PI_2;
        let off = libm::remainder(mean - axis, TAU);
        if off.abs() > MAX_OFF_AXIS {
            return None;
        }
        // The left wall comes closer as the robot turns toward it (δ > 0): slope −sin δ; the
        // right wall the other way round.
        let mut estimates = Vec::with_capacity(2);
        if let Some(slope) = self.slope(|w| w.left) {
            estimates.push(-slope);
        }
        if let Some(slope) = self.slope(|w| w.right) {
            estimates.push(slope);
        }
        if estimates.is_empty() {
            return None;
        }
        let sin = estimates.iter().sum::<f64>() / estimates.len() as f64;
        let delta = libm::asin(sin.clamp(-1.0, 1.0));
        let error = delta - off;
        (error.abs() <= MAX_FIX).then_some(error)
    }

    /// The least-squares slope of one side's readings over the distance travelled, when every
    /// sample has a reading and they lie on a line.
    fn slope(&self, side: impl Fn(&Sample) -> Option<f64>) -> Option<f64> {
        let pts: Vec<(f64, f64)> = self
            .window
            .iter()
            .map(|w| side(w).map(|d| (w.s, d)))
            .collect::<Option<_>>()?;
        let n = pts.len() as f64;
        let (mx, my) = pts
            .iter()
            .fold((0.0, 0.0), |(a, b), &(x, y)| (a + x / n, b + y / n));
        let sxx: f64 = pts.iter().map(|&(x, _)| (x - mx) * (x - mx)).sum();
        if sxx <= 0.0 {
            return None;
        }
        let sxy: f64 = pts.iter().map(|&(x, y)| (x - mx) * (y - my)).sum();
        let slope = sxy / sxx;
        let rss: f64 = pts
            .iter()
            .map(|&(x, y)| {
                let r = y - (my + slope * (x - mx));
                r * r
            })
            .sum();
        (libm::sqrt(rss / n) <= MAX_RESIDUAL).then_some(slope)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rato_types::Pose;

    /// Drives 40 cycles at 0.1 per cycle with the true heading `truth` along a wall on the
    /// left 0.5 away at the start, the estimate believing `believed`.
    fn drive(truth: f64, believed: f64) -> (PoseEstimator, WallHeading) {
        let mut pose = PoseEstimator::new();
        pose.pose = Pose::new(0.0, 0.0, believed);
        let mut h = WallHeading::new();
        let mut y = 0.0;
        for _ in 0..40 {
            pose.commanded(0.1, 0.1, true);
            pose.update(false, None);
            y += 0.1 * libm::sin(truth);
            h.observe(&mut pose, false, 1, Some(0.5 - y), None);
        }
        (pose, h)
    }

    #[test]
    fn a_drifted_heading_comes_back_to_the_walls_direction() {
        let (pose, h) = drive(0.04, 0.0);
        assert!(h.fixes >= 1);
        assert!(
            (pose.pose.heading - 0.04).abs() < 0.01,
            "{}",
            pose.pose.heading
        );
        let (pose, _) = drive(0.0, -0.05);
        assert!(pose.pose.heading.abs() < 0.01, "{}", pose.pose.heading);
    }

    #[test]
    fn an_opening_or_a_turn_gives_no_fix() {
        let mut pose = PoseEstimator::new();
        let mut h = WallHeading::new();
        for k in 0..40 {
            pose.commanded(0.1, 0.1, true);
            pose.update(false, None);
            // A gap in the wall every few cycles: the readings jump.
            let d = if k % 7 < 3 { 0.5 } else { 0.8 };
            h.observe(&mut pose, false, 1, Some(d), None);
        }
        assert_eq!(h.fixes, 0);
        let mut pose = PoseEstimator::new();
        pose.integrate_heading = true;
        let mut h = WallHeading::new();
        for _ in 0..40 {
            pose.commanded(0.05, 0.15, true);
            pose.update(false, None);
            h.observe(&mut pose, false, 1, Some(0.5), None);
        }
        assert_eq!(h.fixes, 0, "turning");
    }
}
