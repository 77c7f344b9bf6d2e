//! Polyline simplification for drawing: a path or trail of thousands of lab points becomes the
//! few points that differ at screen resolution (Ramer–Douglas–Peucker with a tolerance in lab
//! units, typically a fraction of a CSS pixel). CPU only; never changes its input.

use rato_types::Point;

/// The points of `pts` that keep every dropped point within `tolerance` (lab units) of the
/// simplified line; the first and last points are always kept, order is preserved.
pub fn simplify(pts: &[Point], tolerance: f64) -> Vec<Point> {
    if pts.len() <= 2 || tolerance.is_nan() || tolerance <= 0.0 {
        return pts.to_vec();
    }
    let mut keep = vec![false; pts.len()];
    keep[0] = true;
    keep[pts.len() - 1] = true;
    // Explicit stack of (first, last) spans: no recursion depth limit on long trails.
    let mut stack = vec![(0usize, pts.len() - 1)];
    while let Some((a, b)) = stack.pop() {
        if b <= a + 1 {
            continue;
        }
        let (mut far, mut dmax) = (a, -1.0);
        for (i, p) in pts.iter().enumerate().take(b).skip(a + 1) {
            let d = distance_to_segment(*p, pts[a], pts[b]);
            if d > dmax {
                (far, dmax) = (i, d);
            }
        }
        if dmax > tolerance {
            keep[far] = true;
            stack.push((a, far));
            stack.push((far, b));
        }
    }
    pts.iter()
        .zip(keep)
        .filter_map(|(p, k)| k.then_some(*p))
        .collect()
}

/// Distance from `p` to the segment `a`–`b` (lab units).
pub fn distance_to_segment(p: Point, a: Point, b: Point) -> f64 {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let len2 = dx * dx + dy * dy;
    if len2 <= 0.0 {
        return p.distance(a);
    }
    let t = (((p.x - a.x) * dx + (p.y - a.y) * dy) / len2).clamp(0.0, 1.0);
    p.distance(Point::new(a.x + t * dx, a.y + t * dy))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_runs_collapse_to_their_ends_and_turns_stay() {
        // An L of 0.25-unit grid steps (like an A* path): 9 points, one real turn.
        let mut pts: Vec<Point> = (0..5).map(|i| Point::new(i as f64 * 0.25, 0.0)).collect();
        pts.extend((1..5).map(|i| Point::new(1.0, i as f64 * 0.25)));
        let s = simplify(&pts, 0.01);
        assert_eq!(
            s,
            vec![
                Point::new(0.0, 0.0),
                Point::new(1.0, 0.0),
                Point::new(1.0, 1.0)
            ]
        );
    }

    #[test]
    fn every_dropped_point_stays_within_the_tolerance() {
        let pts: Vec<Point> = (0..400)
            .map(|i| {
                let a = i as f64 * 0.05;
                Point::new(a.cos() * (3.0 + 0.1 * a), a.sin() * (3.0 + 0.1 * a))
            })
            .collect();
        let tol = 0.02;
        let s = simplify(&pts, tol);
        assert!(s.len() < pts.len() / 2, "{} of {}", s.len(), pts.len());
        assert_eq!(s.first(), pts.first());
        assert_eq!(s.last(), pts.last());
        for p in &pts {
            let d = s
                .windows(2)
                .map(|w| distance_to_segment(*p, w[0], w[1]))
                .fold(f64::INFINITY, f64::min);
            assert!(d <= tol + 1e-12, "{p:?} is {d} from the simplified line");
        }
    }

    #[test]
    fn short_inputs_and_zero_tolerance_are_returned_as_is() {
        assert!(simplify(&[], 0.1).is_empty());
        let two = [Point::new(0.0, 0.0), Point::new(1.0, 1.0)];
        assert_eq!(simplify(&two, 0.1), two.to_vec());
        let three = [
            Point::new(0.0, 0.0),
            Point::new(0.5, 0.0),
            Point::new(1.0, 0.0),
        ];
        assert_eq!(simplify(&three, 0.0).len(), 3);
    }
}
