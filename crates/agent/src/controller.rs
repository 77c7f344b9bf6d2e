//! Motion control (paper §VII-A, §VII-H; spec §1.6): the PD point follower, the in-place
//! rotation controller and the reverse reflex.

use crate::config::AgentConfig;
use rato_types::{Point, Pose};

/// Normalises an angle in degrees into (−180, 180].
pub fn normalize_deg(mut a: f64) -> f64 {
    if !a.is_finite() {
        return 0.0;
    }
    a %= 360.0;
    if a > 180.0 {
        a -= 360.0;
    } else if a <= -180.0 {
        a += 360.0;
    }
    a
}

/// Bearing error in degrees from `pose` to `target`: positive means turn left (CCW).
pub fn heading_error_deg(pose: Pose, target: Point) -> f64 {
    let bearing = libm::atan2(target.y - pose.y, target.x - pose.x).to_degrees();
    normalize_deg(bearing - pose.heading.to_degrees())
}

/// The PD point follower. Its derivative memory is kept across waypoints and states unless
/// [`crate::config::ControlConfig::reset_derivative`] asks for a reset (the caller calls [`Pd::reset`]).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Pd {
    last_error: f64,
}

impl Pd {
    /// Forgets the derivative memory.
    pub fn reset(&mut self) {
        self.last_error = 0.0;
    }

    /// Motor powers (left, right) driving `pose` toward `target`, clipped to ±max_speed.
    pub fn follow(&mut self, pose: Pose, target: Point, c: &AgentConfig) -> (f64, f64) {
        let e = heading_error_deg(pose, target) / c.control.norm_factor;
        // The original's integral term had KI = 0 (and a lower clip of −0.28 through a macro
        // quirk): it never contributed, so it is not modelled.
        let corr = c.control.kp * e + c.control.kd * (e - self.last_error);
        self.last_error = e;
        (
            clip(c.control.base_speed - corr, c.control.max_speed),
            clip(c.control.base_speed + corr, c.control.max_speed),
        )
    }
}

/// In-place rotation toward `target`: (left, right, done). Done when |error| ≤ the tolerance.
pub fn rotate_toward(pose: Pose, target: Point, c: &AgentConfig) -> (f64, f64, bool) {
    let err = heading_error_deg(pose, target);
    if err.abs() <= c.control.rotate_tolerance_deg {
        return (0.0, 0.0, true);
    }
    let v = clip(err * c.control.rotate_gain, c.control.max_speed);
    (-v, v, false)
}

/// The reverse reflex: both motors back when the front is within `reverse_distance` or bumped
/// — unless the back sensor sees a wall as close, then both motors stop (a fix: the original
/// reversed blindly).
pub fn reverse_reflex(
    front: Option<f64>,
    back: Option<f64>,
    bumped: bool,
    c: &AgentConfig,
) -> Option<(f64, f64)> {
    let near = front.is_some_and(|d| d <= c.control.reverse_distance);
    if !(near || bumped) {
        return None;
    }
    if back.is_some_and(|d| d <= c.control.reverse_distance + 0.1) {
        return Some((0.0, 0.0));
    }
    Some((c.control.reverse_power, c.control.reverse_power))
}

/// Clamps `v` to ±`max` (NaN becomes 0).
pub fn clip(v: f64, max: f64) -> f64 {
    if v.is_nan() {
        0.0
    } else {
        v.clamp(-max, max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pd_steers_toward_the_target_and_clips() {
        let c = AgentConfig::paper();
        let mut pd = Pd::default();
        let (l, r) = pd.follow(Pose::default(), Point::new(2.0, 0.0), &c);
        assert!((l - 0.13).abs() < 1e-12 && (r - 0.13).abs() < 1e-12);
        let (l, r) = pd.follow(Pose::default(), Point::new(0.0, 2.0), &c);
        assert!(l < 0.0 && r == 0.15, "hard left: {l} {r}");
        // Derivative: same error twice gives a smaller correction the second time.
        let mut pd = Pd::default();
        let t = Point::new(2.0, 0.2);
        let (l1, _) = pd.follow(Pose::default(), t, &c);
        let (l2, _) = pd.follow(Pose::default(), t, &c);
        assert!(l2 > l1, "{l1} {l2}");
    }

    #[test]
    fn rotation_and_reflex() {
        let c = AgentConfig::paper();
        let (l, r, done) = rotate_toward(Pose::default(), Point::new(0.0, 1.0), &c);
        assert!(!done && l < 0.0 && r > 0.0 && (r - 0.15).abs() < 1e-12);
        let (_, _, done) = rotate_toward(Pose::default(), Point::new(10.0, 0.3), &c);
        assert!(done);
        assert_eq!(
            reverse_reflex(Some(0.15), None, false, &c),
            Some((-0.1, -0.1))
        );
        assert_eq!(reverse_reflex(Some(0.5), None, false, &c), None);
        assert_eq!(
            reverse_reflex(None, Some(2.0), true, &c),
            Some((-0.1, -0.1))
        );
        assert_eq!(reverse_reflex(None, Some(0.2), true, &c), Some((0.0, 0.0)));
        assert_eq!(normalize_deg(190.0), -170.0);
        assert_eq!(normalize_deg(-180.0), 180.0);
    }
}
