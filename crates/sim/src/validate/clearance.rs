//! Exact clearance geometry: distances from points and segments to the lab's walls, measured the
//! way CiberRato measures collisions (spec §3.1–3.2): the distance to a wall is the distance to
//! its edges, the zero-thickness border counts, and walls of height ≤ 0 (iris floor lines) are
//! not obstacles. Unlike CiberRato, a point *inside* a wall polygon has clearance 0 here: the
//! simulator never puts a robot there, but an editor can, and it must be reported.

use rato_types::{Lab, Point, Wall};

/// What a clearance is measured against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Obstacle {
    /// The zero-thickness lab border.
    Border,
    /// `lab.walls[index]`.
    Wall(usize),
}

/// The nearest obstacle to a point and how far it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nearest {
    /// Which obstacle.
    pub obstacle: Obstacle,
    /// Distance in lab units (0 when the point is inside a wall or outside the lab).
    pub distance: f64,
    /// The point lies inside the obstacle (inside a wall polygon, or outside the lab).
    pub inside: bool,
}

/// True for walls that block a robot (height > 0; iris floor lines do not).
pub fn is_solid(wall: &Wall) -> bool {
    wall.height > 0.0 && !wall.corners.is_empty()
}

/// Distance from `p` to the segment `a`–`b`.
pub fn point_segment_distance(p: Point, a: Point, b: Point) -> f64 {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p.x - a.x) * dx + (p.y - a.y) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    p.distance(Point::new(a.x + t * dx, a.y + t * dy))
}

fn cross(o: Point, a: Point, b: Point) -> f64 {
    (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
}

/// True when the closed segments `p`–`q` and `a`–`b` intersect (proper or touching).
fn segments_intersect(p: Point, q: Point, a: Point, b: Point) -> bool {
    let d1 = cross(a, b, p);
    let d2 = cross(a, b, q);
    let d3 = cross(p, q, a);
    let d4 = cross(p, q, b);
    ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
}

/// Distance between the segments `p`–`q` and `a`–`b` (0 when they cross).
pub fn segment_segment_distance(p: Point, q: Point, a: Point, b: Point) -> f64 {
    if segments_intersect(p, q, a, b) {
        return 0.0;
    }
    point_segment_distance(p, a, b)
        .min(point_segment_distance(q, a, b))
        .min(point_segment_distance(a, p, q))
        .min(point_segment_distance(b, p, q))
}

/// The edges of a wall: a closed polygon for 3+ corners, one segment for 2, a point for 1.
pub fn edges(wall: &Wall) -> impl Iterator<Item = (Point, Point)> + '_ {
    let n = wall.corners.len();
    let count = match n {
        0 => 0,
        1 | 2 => 1,
        _ => n,
    };
    (0..count).map(move |i| (wall.corners[i], wall.corners[(i + 1) % n]))
}

/// Even-odd point-in-polygon test (false for walls with fewer than 3 corners).
pub fn inside_polygon(p: Point, corners: &[Point]) -> bool {
    if corners.len() < 3 {
        return false;
    }
    let mut inside = false;
    let mut j = corners.len() - 1;
    for i in 0..corners.len() {
        let (a, b) = (corners[i], corners[j]);
        if (a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x {
            inside = !inside;
        }
        j = i;
    }
    inside
}

/// Clearance from `p` to one wall: 0 inside the polygon, else the distance to its edges.
pub fn wall_distance(wall: &Wall, p: Point) -> f64 {
    if inside_polygon(p, &wall.corners) {
        return 0.0;
    }
    edges(wall)
        .map(|(a, b)| point_segment_distance(p, a, b))
        .fold(f64::INFINITY, f64::min)
}

/// True when `p` lies in the closed lab rectangle.
pub fn inside_lab(lab: &Lab, p: Point) -> bool {
    p.x >= 0.0 && p.y >= 0.0 && p.x <= lab.width && p.y <= lab.height
}

/// Distance from `p` to the lab border (0 outside the lab).
pub fn border_distance(lab: &Lab, p: Point) -> f64 {
    if !inside_lab(lab, p) {
        return 0.0;
    }
    p.x.min(p.y).min(lab.width - p.x).min(lab.height - p.y)
}

/// The nearest obstacle (border or solid wall) to `p`; ties go to the border, then the lower
/// wall index.
pub fn nearest(lab: &Lab, p: Point) -> Nearest {
    let mut best = Nearest {
        obstacle: Obstacle::Border,
        distance: border_distance(lab, p),
        inside: !inside_lab(lab, p),
    };
    for (i, wall) in lab.walls.iter().enumerate().filter(|(_, w)| is_solid(w)) {
        let inside = inside_polygon(p, &wall.corners);
        let distance = if inside { 0.0 } else { wall_distance(wall, p) };
        if distance < best.distance || (inside && !best.inside) {
            best = Nearest {
                obstacle: Obstacle::Wall(i),
                distance,
                inside,
            };
        }
    }
    best
}

/// The smallest clearance along the segment `a`–`b`, against the border and every solid wall
/// (assumes both ends lie inside the lab; a segment inside a wall polygon must cross an edge
/// unless an end is inside, which [`nearest`] reports).
pub fn segment_clearance(lab: &Lab, a: Point, b: Point) -> f64 {
    let border = [
        Point::new(0.0, 0.0),
        Point::new(lab.width, 0.0),
        Point::new(lab.width, lab.height),
        Point::new(0.0, lab.height),
    ];
    let mut best = border_distance(lab, a).min(border_distance(lab, b));
    for i in 0..4 {
        best = best.min(segment_segment_distance(
            a,
            b,
            border[i],
            border[(i + 1) % 4],
        ));
    }
    for wall in lab.walls.iter().filter(|w| is_solid(w)) {
        if inside_polygon(a, &wall.corners) || inside_polygon(b, &wall.corners) {
            return 0.0;
        }
        for (c, d) in edges(wall) {
            best = best.min(segment_segment_distance(a, b, c, d));
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: f64, y0: f64, x1: f64, y1: f64) -> Wall {
        Wall {
            height: 4.0,
            corners: vec![
                Point::new(x0, y0),
                Point::new(x1, y0),
                Point::new(x1, y1),
                Point::new(x0, y1),
            ],
        }
    }

    fn lab(walls: Vec<Wall>) -> Lab {
        Lab {
            width: 10.0,
            height: 6.0,
            walls,
            ..Lab::default()
        }
    }

    #[test]
    fn point_to_segment() {
        let d = point_segment_distance(
            Point::new(1.0, 1.0),
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
        );
        assert!((d - 1.0).abs() < 1e-12);
        let d = point_segment_distance(
            Point::new(3.0, 0.0),
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
        );
        assert!((d - 1.0).abs() < 1e-12);
    }

    #[test]
    fn crossing_segments_have_zero_distance() {
        let d = segment_segment_distance(
            Point::new(0.0, 0.0),
            Point::new(2.0, 2.0),
            Point::new(0.0, 2.0),
            Point::new(2.0, 0.0),
        );
        assert_eq!(d, 0.0);
        let d = segment_segment_distance(
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
            Point::new(0.0, 1.5),
            Point::new(2.0, 1.5),
        );
        assert!((d - 1.5).abs() < 1e-12);
    }

    #[test]
    fn nearest_names_the_wall_and_inside() {
        let l = lab(vec![square(4.0, 0.0, 4.2, 3.0), square(7.0, 2.0, 8.0, 3.0)]);
        let n = nearest(&l, Point::new(3.5, 2.0));
        assert_eq!(n.obstacle, Obstacle::Wall(0));
        assert!((n.distance - 0.5).abs() < 1e-12);
        let n = nearest(&l, Point::new(7.5, 2.5));
        assert_eq!(n.obstacle, Obstacle::Wall(1));
        assert!(n.inside);
        let n = nearest(&l, Point::new(1.0, 5.8));
        assert_eq!(n.obstacle, Obstacle::Border);
        assert!((n.distance - 0.2).abs() < 1e-12);
        assert!(nearest(&l, Point::new(-1.0, 2.0)).inside);
    }

    #[test]
    fn floor_lines_are_not_obstacles() {
        let mut w = square(4.0, 0.0, 4.2, 6.0);
        w.height = 0.0;
        let l = lab(vec![w]);
        assert_eq!(nearest(&l, Point::new(4.1, 3.0)).obstacle, Obstacle::Border);
        assert!(segment_clearance(&l, Point::new(2.0, 3.0), Point::new(6.0, 3.0)) > 1.9);
    }

    #[test]
    fn segment_clearance_sees_the_wall_it_passes() {
        let l = lab(vec![square(4.0, 0.0, 4.2, 3.0)]);
        let c = segment_clearance(&l, Point::new(2.0, 3.6), Point::new(6.0, 3.6));
        assert!((c - 0.6).abs() < 1e-12);
        assert_eq!(
            segment_clearance(&l, Point::new(2.0, 1.0), Point::new(6.0, 1.0)),
            0.0
        );
    }
}
