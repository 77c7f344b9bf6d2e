//! Ground sensor (spec §4.3): the index of the **last** target that fully contains the robot
//! (`dist(centre, target) ≤ radius − 0.5`), else −1. Scoring uses the first one instead.

use rato_types::{Point, Target, ROBOT_RADIUS};

/// Does `target` fully contain a robot centred at `p` (cbTarget::contains)?
pub fn contains(target: &Target, p: Point) -> bool {
    target.center.distance(p) <= target.radius - ROBOT_RADIUS
}

/// Ground reading: last containing target index, or −1.
pub fn ground_reading(targets: &[Target], p: Point) -> i32 {
    let mut v = -1;
    for (i, t) in targets.iter().enumerate() {
        if contains(t, p) {
            v = i32::try_from(i).unwrap_or(i32::MAX);
        }
    }
    v
}

/// The first containing target (scoring's `targetAtPos`), if any.
pub fn target_at(targets: &[Target], p: Point) -> Option<usize> {
    targets.iter().position(|t| contains(t, p))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boundary_at_radius_minus_half() {
        let t = [Target {
            center: Point::new(25.0, 7.0),
            radius: 1.0,
        }];
        assert_eq!(ground_reading(&t, Point::new(24.5, 7.0)), 0);
        assert_eq!(ground_reading(&t, Point::new(24.49, 7.0)), -1);
        assert_eq!(ground_reading(&t, Point::new(25.5, 7.0)), 0);
        let two = [
            t[0],
            Target {
                center: Point::new(25.0, 7.0),
                radius: 2.0,
            },
        ];
        assert_eq!(ground_reading(&two, Point::new(25.0, 7.0)), 1);
        assert_eq!(target_at(&two, Point::new(25.0, 7.0)), Some(0));
    }
}
