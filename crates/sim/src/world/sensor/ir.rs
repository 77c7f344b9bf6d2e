//! IR obstacle sensor (spec §4.1): a sensor on the perimeter (radius 0.5) at its angle, seeing
//! a ±30° cone: the minimum of three rays (centre, ±30°), the wall corners inside the cone and
//! the other robots' discs; value `round(1/d + N(0, σ), 0.1)`, 100 when `d ≤ 0.01` or when
//! nothing is seen; no range limit.

use super::round_tenth;
use crate::world::wall_geometry::WallSet;
use glam::DVec2;
use rato_types::{Pose, ROBOT_RADIUS};
use std::f64::consts::PI;

/// Half-aperture of the IR cone (π/6).
pub const IR_HALF_APERTURE: f64 = PI / 6.0;

/// cos(π/6) and sin(π/6), for rotating the centre ray onto the edge rays (pre-tests only).
const COS_HALF: f64 = 0.866_025_403_784_438_6;
const SIN_HALF: f64 = 0.5;

/// One sensor's pose: position, wrapped direction θ and (cos, sin) of heading + angle.
#[derive(Debug, Clone, Copy)]
pub struct SensorRay {
    /// Sensor position (on the perimeter).
    pub p: DVec2,
    /// Direction, wrapped once into [−π, π].
    pub theta: f64,
    /// (cos, sin) of the unwrapped direction.
    pub dir: DVec2,
}

/// The sensor's position and wrapped direction for a robot at `pose`, sensor at `angle_rad`.
pub fn sensor_ray(pose: Pose, angle_rad: f64) -> SensorRay {
    let (c, s) = (
        libm::cos(angle_rad + pose.heading),
        libm::sin(angle_rad + pose.heading),
    );
    let x = pose.x + ROBOT_RADIUS * c;
    let y = pose.y + ROBOT_RADIUS * s;
    let mut theta = pose.heading + angle_rad;
    if theta > PI {
        theta -= 2.0 * PI;
    } else if theta < -PI {
        theta += 2.0 * PI;
    }
    SensorRay {
        p: DVec2::new(x, y),
        theta,
        dir: DVec2::new(c, s),
    }
}

/// Distance seen by one sensor (−1 when nothing is seen). `others` are the centres of the
/// other robots that are not removed (empty when robots are ignored).
pub fn ir_distance(walls: &WallSet, ray: &SensorRay, others: &[DVec2]) -> f64 {
    let (p, theta, d) = (ray.p, ray.theta, ray.dir);
    let left = DVec2::new(
        d.x * COS_HALF - d.y * SIN_HALF,
        d.y * COS_HALF + d.x * SIN_HALF,
    );
    let right = DVec2::new(
        d.x * COS_HALF + d.y * SIN_HALF,
        d.y * COS_HALF - d.x * SIN_HALF,
    );
    let mut min = walls.ray_distance_dir(p, theta, Some(d), 0.0);
    for (dir, v) in [
        (theta + IR_HALF_APERTURE, left),
        (theta - IR_HALF_APERTURE, right),
    ] {
        let dd = walls.ray_distance_dir(p, dir, Some(v), 0.0);
        if dd != -1.0 && (min == -1.0 || dd < min) {
            min = dd;
        }
    }
    let dd = walls.corner_distance_dir(p, theta, d, IR_HALF_APERTURE, COS_HALF, min);
    if dd != -1.0 && (min == -1.0 || dd < min) {
        min = dd;
    }
    for &c in others {
        let dd = robot_distance(p, theta, c);
        if dd != -1.0 && (min == -1.0 || dd < min) {
            min = dd;
        }
    }
    min
}

/// Distance from a sensor at `p` looking along `theta` to another robot's disc centred at `c`
/// (the official disc-in-cone rule), or −1 if unseen.
fn robot_distance(p: DVec2, theta: f64, c: DVec2) -> f64 {
    let phi = libm::atan2(c.y - p.y, c.x - p.x);
    let mut delta = (theta - phi).abs();
    if delta > PI {
        delta = 2.0 * PI - delta;
    }
    let dd = p.distance(c);
    // Inside the other disc (not reachable without a collision): treat as touching.
    if dd <= ROBOT_RADIUS {
        return 0.0;
    }
    let margin = libm::asin(ROBOT_RADIUS / dd);
    if delta > IR_HALF_APERTURE + margin {
        -1.0
    } else if delta <= IR_HALF_APERTURE {
        dd - ROBOT_RADIUS
    } else {
        let psi = delta - IR_HALF_APERTURE;
        let l2 = dd * libm::sin(psi);
        dd * libm::cos(psi) - (ROBOT_RADIUS * ROBOT_RADIUS - l2 * l2).max(0.0).sqrt()
    }
}

/// The ideal (noise-free) reading for a distance: `1/d`, or 100 when `d ≤ 0.01` or unseen.
pub fn ideal_value(distance: f64) -> f64 {
    if distance > 0.01 {
        1.0 / distance
    } else {
        100.0
    }
}

/// The reported reading: ideal plus noise, rounded to 0.1.
pub fn reading(distance: f64, noise: f64) -> f64 {
    round_tenth(ideal_value(distance) + noise)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_and_rounding() {
        assert_eq!(reading(0.4, 0.0), 2.5);
        assert_eq!(reading(0.005, 0.0), 100.0);
        assert_eq!(reading(-1.0, 0.0), 100.0);
        assert_eq!(reading(20.0, 0.0), 0.1);
        assert_eq!(reading(20.0, -0.25), -0.2);
    }

    #[test]
    fn other_robot_disc() {
        let p = DVec2::new(0.0, 0.0);
        assert!((robot_distance(p, 0.0, DVec2::new(2.0, 0.0)) - 1.5).abs() < 1e-12);
        assert_eq!(robot_distance(p, 0.0, DVec2::new(0.0, 2.0)), -1.0);
        // Centre just outside the cone but the disc inside it.
        let c = DVec2::new(2.0 * libm::cos(0.6), 2.0 * libm::sin(0.6));
        let d = robot_distance(p, 0.0, c);
        assert!(d > 1.5 && d < 2.0, "{d}");
    }
}
