//! The official wall-corner ordering (`cbWall::orderCornersAntiClockwise`, spec §3.1): sum the
//! turning angles; +2π (within 0.001) keeps the order, −2π reverses it, anything else (a
//! self-intersecting, degenerate or collinear polygon) means the wall is dropped.

use rato_types::Point;

/// The outcome of ordering one wall's corners.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Winding {
    /// Already counter-clockwise: kept as given.
    CounterClockwise,
    /// Clockwise: the corner list was reversed.
    Reversed,
    /// Fewer than 3 corners: the official loader drops the wall.
    TooFewCorners,
    /// The turning angles sum to this many radians instead of ±2π: dropped.
    NotSimple(f64),
}

/// The official `cbPoint::angle`: ±π/2 when x is exactly 0 (−π/2 for the zero vector), else
/// `atan2(y, x)`.
fn angle(x: f64, y: f64) -> f64 {
    if x == 0.0 {
        if y > 0.0 {
            std::f64::consts::FRAC_PI_2
        } else {
            -std::f64::consts::FRAC_PI_2
        }
    } else {
        libm::atan2(y, x)
    }
}

/// Angle of `(x, y)` rotated by `-by` (the official `rotate(-ang).angle()`).
fn relative_angle(x: f64, y: f64, by: f64) -> f64 {
    let (s, c) = (libm::sin(-by), libm::cos(-by));
    angle(x * c - y * s, x * s + y * c)
}

/// Sum of the turning angles around the closed polygon, in radians.
pub fn turning_sum(corners: &[Point]) -> f64 {
    let n = corners.len();
    if n == 0 {
        return 0.0;
    }
    let edge = |a: Point, b: Point| (b.x - a.x, b.y - a.y);
    let (ex, ey) = edge(corners[n - 1], corners[0]);
    let mut ang = angle(ex, ey);
    let mut sum = 0.0;
    for c in 0..n - 1 {
        let (dx, dy) = edge(corners[c], corners[c + 1]);
        sum += relative_angle(dx, dy, ang);
        ang = angle(dx, dy);
    }
    sum += relative_angle(ex, ey, ang);
    sum
}

/// Orders `corners` counter-clockwise in place, as the official loader does.
pub fn order_counter_clockwise(corners: &mut [Point]) -> Winding {
    if corners.len() < 3 {
        return Winding::TooFewCorners;
    }
    let two_pi = 2.0 * std::f64::consts::PI;
    let sum = turning_sum(corners);
    if (sum - two_pi).abs() < 0.001 {
        Winding::CounterClockwise
    } else if (sum + two_pi).abs() < 0.001 {
        corners.reverse();
        Winding::Reversed
    } else {
        Winding::NotSimple(sum)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(v: &[(f64, f64)]) -> Vec<Point> {
        v.iter().map(|&(x, y)| Point::new(x, y)).collect()
    }

    #[test]
    fn square_both_ways() {
        let mut ccw = pts(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
        assert_eq!(order_counter_clockwise(&mut ccw), Winding::CounterClockwise);
        let mut cw = pts(&[(0.0, 0.0), (0.0, 1.0), (1.0, 1.0), (1.0, 0.0)]);
        assert_eq!(order_counter_clockwise(&mut cw), Winding::Reversed);
        assert_eq!(cw, pts(&[(1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.0, 0.0)]));
    }

    #[test]
    fn concave_is_kept_bowtie_and_lines_are_dropped() {
        let mut l = pts(&[
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, 2.0),
            (0.0, 2.0),
        ]);
        assert_eq!(order_counter_clockwise(&mut l), Winding::CounterClockwise);
        let mut bow = pts(&[(0.0, 0.0), (1.0, 1.0), (1.0, 0.0), (0.0, 1.0)]);
        assert!(matches!(
            order_counter_clockwise(&mut bow),
            Winding::NotSimple(_)
        ));
        let mut two = pts(&[(0.0, 0.0), (1.0, 1.0)]);
        assert_eq!(order_counter_clockwise(&mut two), Winding::TooFewCorners);
        let mut line = pts(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)]);
        assert!(matches!(
            order_counter_clockwise(&mut line),
            Winding::NotSimple(_)
        ));
    }
}
