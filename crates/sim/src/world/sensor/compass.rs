//! Compass and GPS (spec §4.2, §4.5).

use super::{round_tenth, whole_degrees};
use crate::world::kinematics::wrap_once;
use rato_types::Point;

/// Compass reading: heading plus noise (radians), wrapped once, in whole degrees −180..=180.
pub fn compass_reading(heading: f64, noise_rad: f64) -> f64 {
    whole_degrees(wrap_once(heading + noise_rad))
}

/// The official first-run GPS offset: `1000·rand()/2³¹` for the first two values of glibc's
/// unseeded `rand()` (1804289383 and 846930886), i.e. (840.187717…, 394.382926…).
pub fn official_gps_offset() -> Point {
    let scale = 1000.0 / 2_147_483_648.0;
    Point::new(1_804_289_383.0 * scale, 846_930_886.0 * scale)
}

/// GPS reading: position plus noise plus offset, each coordinate rounded to 0.1.
pub fn gps_reading(position: Point, noise: (f64, f64), offset: Point) -> Point {
    Point::new(
        round_tenth(position.x + noise.0 + offset.x),
        round_tenth(position.y + noise.1 + offset.y),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compass_rounds_and_wraps() {
        assert_eq!(compass_reading(0.0, 0.0), 0.0);
        assert_eq!(compass_reading(1.14592f64.to_radians(), 0.0), 1.0);
        assert_eq!(compass_reading(std::f64::consts::PI, 0.1), -174.0);
        assert_eq!(compass_reading(2.0 * std::f64::consts::PI, 0.0), 0.0);
    }

    #[test]
    fn gps_matches_trace_offset() {
        let o = official_gps_offset();
        assert!((o.x - 840.187717).abs() < 1e-6 && (o.y - 394.382927).abs() < 1e-6);
        let g = gps_reading(Point::new(5.0, 7.0), (0.0, 0.0), o);
        assert_eq!((g.x, g.y), (845.2, 401.4));
    }
}
