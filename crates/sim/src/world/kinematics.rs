//! Differential-drive kinematics (spec §2.3): forward Euler with the old heading, rotation
//! `outR − outL` (wheel axis = diameter 1), heading wrapped once.

use rato_types::{Pose, ROBOT_RADIUS};
use std::f64::consts::PI;

/// The proposed next pose from wheel outputs, and the linear speed `v` (units per cycle).
pub fn next_pose(pose: Pose, out_left: f64, out_right: f64) -> (Pose, f64) {
    let vel = (out_right + out_left) / 2.0;
    let rot = (out_right - out_left) / (2.0 * ROBOT_RADIUS);
    let x = pose.x + vel * libm::cos(pose.heading);
    let y = pose.y + vel * libm::sin(pose.heading);
    (Pose::new(x, y, wrap_once(pose.heading + rot)), vel)
}

/// Wrap an angle into [−π, π] by adding or subtracting 2π once, as the official code does.
pub fn wrap_once(mut theta: f64) -> f64 {
    if theta > PI {
        theta -= 2.0 * PI;
    } else if theta < -PI {
        theta += 2.0 * PI;
    }
    theta
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_and_spin() {
        let (p, v) = next_pose(Pose::new(1.0, 2.0, 0.0), 0.1, 0.1);
        assert_eq!(v, 0.1);
        assert!((p.x - 1.1).abs() < 1e-15 && p.y == 2.0 && p.heading == 0.0);
        let (p, v) = next_pose(Pose::new(0.0, 0.0, 3.0), -0.15, 0.15);
        assert_eq!(v, 0.0);
        assert!((p.heading - (3.3 - 2.0 * PI)).abs() < 1e-12);
    }
}
