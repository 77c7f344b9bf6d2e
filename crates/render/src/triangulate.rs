//! Ear-clipping triangulation of simple polygons (convex or concave), for walls of any shape.

use rato_types::Point;

/// Twice the signed area of a polygon (positive when counter-clockwise).
pub fn signed_area2(poly: &[Point]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| {
            let (a, b) = (poly[i], poly[(i + 1) % n]);
            a.x * b.y - b.x * a.y
        })
        .sum()
}

fn cross(o: Point, a: Point, b: Point) -> f64 {
    (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
}

fn inside_triangle(p: Point, a: Point, b: Point, c: Point) -> bool {
    cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0
}

/// Triangles (as index triples into `poly`) covering a simple polygon given in either
/// orientation. Fewer than 3 corners give no triangles; a self-intersecting polygon falls back
/// to a fan for whatever ear clipping could not remove, so it never loops or panics.
pub fn triangulate(poly: &[Point]) -> Vec<[usize; 3]> {
    let n = poly.len();
    if n < 3 {
        return Vec::new();
    }
    let mut idx: Vec<usize> = (0..n).collect();
    if signed_area2(poly) < 0.0 {
        idx.reverse();
    }
    let mut out = Vec::with_capacity(n - 2);
    let mut guard = 0usize;
    let mut i = 0usize;
    while idx.len() > 3 && guard < 2 * idx.len() {
        let m = idx.len();
        let (ia, ib, ic) = (idx[(i + m - 1) % m], idx[i % m], idx[(i + 1) % m]);
        let (a, b, c) = (poly[ia], poly[ib], poly[ic]);
        let convex = cross(a, b, c) > 1e-12;
        let empty = convex
            && idx
                .iter()
                .filter(|&&k| k != ia && k != ib && k != ic)
                .all(|&k| !inside_triangle(poly[k], a, b, c));
        if empty {
            out.push([ia, ib, ic]);
            idx.remove(i % m);
            guard = 0;
        } else {
            i = (i + 1) % m;
            guard += 1;
        }
    }
    // The remainder: a triangle, or (for a non-simple polygon) a fan.
    for k in 1..idx.len().saturating_sub(1) {
        out.push([idx[0], idx[k], idx[k + 1]]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pts(v: &[(f64, f64)]) -> Vec<Point> {
        v.iter().map(|&(x, y)| Point::new(x, y)).collect()
    }

    fn area_of(poly: &[Point], tris: &[[usize; 3]]) -> f64 {
        tris.iter()
            .map(|t| cross(poly[t[0]], poly[t[1]], poly[t[2]]).abs() / 2.0)
            .sum()
    }

    #[test]
    fn square_is_two_triangles_with_full_area() {
        let sq = pts(&[(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)]);
        let t = triangulate(&sq);
        assert_eq!(t.len(), 2);
        assert!((area_of(&sq, &t) - 4.0).abs() < 1e-12);
    }

    #[test]
    fn concave_l_shape_in_both_orientations() {
        let l = pts(&[
            (0.0, 0.0),
            (3.0, 0.0),
            (3.0, 1.0),
            (1.0, 1.0),
            (1.0, 3.0),
            (0.0, 3.0),
        ]);
        for poly in [l.clone(), l.iter().rev().copied().collect::<Vec<_>>()] {
            let t = triangulate(&poly);
            assert_eq!(t.len(), 4);
            assert!(
                (area_of(&poly, &t) - 5.0).abs() < 1e-12,
                "no triangle outside the L"
            );
            // The notch (2, 2) is outside every triangle.
            let notch = Point::new(2.0, 2.0);
            assert!(t.iter().all(|x| {
                let (a, b, c) = (poly[x[0]], poly[x[1]], poly[x[2]]);
                let s = cross(a, b, c).signum();
                !(cross(a, b, notch) * s > 0.0
                    && cross(b, c, notch) * s > 0.0
                    && cross(c, a, notch) * s > 0.0)
            }));
        }
    }

    #[test]
    fn degenerate_inputs() {
        assert!(triangulate(&pts(&[(0.0, 0.0), (1.0, 1.0)])).is_empty());
        // Collinear and self-intersecting polygons terminate.
        let _ = triangulate(&pts(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (3.0, 0.0)]));
        let bow = pts(&[(0.0, 0.0), (2.0, 2.0), (2.0, 0.0), (0.0, 2.0)]);
        assert_eq!(triangulate(&bow).len(), 2);
    }
}
