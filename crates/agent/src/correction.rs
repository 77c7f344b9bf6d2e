//! Position correction from the side sensors (paper §VII-C, spec §1.7): when the heading is
//! within a tolerance of an axis, the left and right (±60°) distances are equal and sum to the
//! centred-corridor value for N consecutive cycles, the cross-track coordinate snaps to the
//! nearest cell centre line — once per streak, and only if already near it.

use rato_types::Pose;

use crate::config::CorrectionConfig;
use crate::controller::normalize_deg;

/// Streak counter of the side-wall centring.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Correction {
    streak: u32,
    /// How many snaps happened so far.
    pub snaps: u32,
}

impl Correction {
    /// Checks one cycle; may snap `pose` in place. Returns true when it snapped.
    pub fn update(
        &mut self,
        pose: &mut Pose,
        left: Option<f64>,
        right: Option<f64>,
        square: f64,
        c: &CorrectionConfig,
    ) -> bool {
        let (Some(l), Some(r)) = (left, right) else {
            self.streak = 0;
            return false;
        };
        let deg = pose.heading.to_degrees();
        let along_x = [0.0, 180.0]
            .iter()
            .any(|a| normalize_deg(deg - a).abs() <= c.angle_tolerance_deg);
        let along_y = [90.0, -90.0]
            .iter()
            .any(|a| normalize_deg(deg - a).abs() <= c.angle_tolerance_deg);
        let centred = (l - r).abs() < c.max_side_difference
            && (l + r - c.expected_side_sum).abs() <= c.side_sum_tolerance;
        if !c.enabled || !(along_x || along_y) || !centred {
            self.streak = 0;
            return false;
        }
        self.streak += 1;
        if self.streak != c.cycles.max(1) {
            return false;
        }
        let coord = if along_x { &mut pose.y } else { &mut pose.x };
        let line = libm::round(*coord / square) * square;
        if (*coord - line).abs() < c.max_snap_distance {
            *coord = line;
            self.snaps += 1;
            return true;
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn snaps_once_after_the_streak() {
        let c = CorrectionConfig::code();
        let mut k = Correction::default();
        let mut p = Pose::new(3.0, 0.3, 0.01);
        for i in 1..=6 {
            let snapped = k.update(&mut p, Some(0.46), Some(0.47), 2.0, &c);
            assert_eq!(snapped, i == 4, "cycle {i}");
        }
        assert_eq!(p.y, 0.0);
        assert_eq!(p.x, 3.0);
        let mut p = Pose::new(0.3, 5.1, std::f64::consts::FRAC_PI_2);
        let mut k = Correction::default();
        for _ in 0..4 {
            k.update(&mut p, Some(0.46), Some(0.47), 2.0, &c);
        }
        assert_eq!(p.x, 0.0);
        // Off-centre or skewed: no snap.
        let mut p = Pose::new(0.0, 0.3, 0.2);
        let mut k = Correction::default();
        for _ in 0..5 {
            assert!(!k.update(&mut p, Some(0.46), Some(0.47), 2.0, &c));
        }
    }
}
