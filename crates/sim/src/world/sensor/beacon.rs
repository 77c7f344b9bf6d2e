//! Beacon sensor (spec §4.4): bearing of the beacon relative to the heading, hidden by walls
//! at least as high as the beacon (a ray from the robot centre), noisy, then the aperture test;
//! whole degrees. Noise is drawn only when the line of sight is clear.

use super::whole_degrees;
use crate::world::kinematics::wrap_once;
use crate::world::wall_geometry::WallSet;
use glam::DVec2;
use rato_types::{Beacon, Pose};

/// The beacon's line of sight from `pose`: `Some(relative bearing in radians)` when visible.
pub fn beacon_bearing(walls: &WallSet, pose: Pose, beacon: &Beacon) -> Option<f64> {
    let c = DVec2::new(pose.x, pose.y);
    let b = DVec2::new(beacon.position.x, beacon.position.y);
    let angle = libm::atan2(b.y - c.y, b.x - c.x);
    let delta = wrap_once(angle - pose.heading);
    let dist = c.distance(b);
    let shadow = walls.ray_distance(c, angle, beacon.height);
    if shadow != -1.0 && shadow < dist {
        return None;
    }
    Some(delta)
}

/// The reading from a visible bearing, a noise draw (radians) and the aperture (half-angle,
/// radians): whole degrees, or `None` (NotVisible) outside the aperture.
pub fn beacon_reading(bearing: f64, noise_rad: f64, aperture: f64) -> Option<f64> {
    let value = wrap_once(bearing + noise_rad);
    (value.abs() <= aperture).then(|| whole_degrees(value))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rato_types::{Lab, Point, Wall};

    #[test]
    fn occlusion_by_high_walls_only() {
        let c = |x, y| Point::new(x, y);
        let mut lab = Lab {
            width: 10.0,
            height: 6.0,
            ..Lab::default()
        };
        lab.walls.push(Wall {
            height: 1.0,
            corners: vec![c(4.0, 2.0), c(5.0, 2.0), c(5.0, 4.0), c(4.0, 4.0)],
        });
        let ws = WallSet::new(&lab);
        let pose = Pose::new(2.0, 3.0, 0.0);
        let low = Beacon {
            position: c(8.0, 3.0),
            height: 2.0,
        };
        assert_eq!(beacon_bearing(&ws, pose, &low), Some(0.0));
        let lower = Beacon {
            position: c(8.0, 3.0),
            height: 0.5,
        };
        assert_eq!(beacon_bearing(&ws, pose, &lower), None);
        assert_eq!(beacon_reading(0.0, 0.0, std::f64::consts::PI), Some(0.0));
        assert_eq!(beacon_reading(2.0, 0.0, 1.5), None);
    }
}
