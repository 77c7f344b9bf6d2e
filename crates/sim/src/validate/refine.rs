//! Turning a sample-cell path into a short exact polyline: greedy string pulling, then rounds
//! of "split every segment and slide every corner towards its neighbours' midpoint" so that the
//! turns approach the clearance arcs (a single corner per 90° turn would cost 2r − πr/2 ≈ 0.21
//! units; after two rounds the excess is a few hundredths). Every kept segment is checked
//! exactly (clearance ≥ the radius against the border and every solid wall), and no step makes
//! the path longer (|ac| + |cb| is convex in c and equals |ab| at the midpoint).

use rato_types::{Lab, Point, Wall};

use super::clearance::{edges, inside_polygon, is_solid, segment_segment_distance};

/// The solid walls of a lab with their bounding boxes, for fast exact segment checks.
pub struct Obstacles<'a> {
    width: f64,
    height: f64,
    radius: f64,
    walls: Vec<([f64; 4], &'a Wall)>,
}

impl<'a> Obstacles<'a> {
    /// The solid walls of `lab`, for a disc of `radius`.
    pub fn new(lab: &'a Lab, radius: f64) -> Self {
        let walls = lab
            .walls
            .iter()
            .filter(|w| is_solid(w))
            .map(|w| {
                let mut b = [f64::MAX, f64::MAX, f64::MIN, f64::MIN];
                for c in &w.corners {
                    b = [b[0].min(c.x), b[1].min(c.y), b[2].max(c.x), b[3].max(c.y)];
                }
                (b, w)
            })
            .collect();
        Obstacles {
            width: lab.width,
            height: lab.height,
            radius,
            walls,
        }
    }

    /// True when the disc can move along `a`–`b` (clearance ≥ radius, 1e-9 slack).
    pub fn clear(&self, a: Point, b: Point) -> bool {
        let r = self.radius - 1e-9;
        let inside =
            |p: Point| p.x >= r && p.y >= r && self.width - p.x >= r && self.height - p.y >= r;
        if !inside(a) || !inside(b) {
            return false;
        }
        let (x0, y0, x1, y1) = (
            a.x.min(b.x) - r,
            a.y.min(b.y) - r,
            a.x.max(b.x) + r,
            a.y.max(b.y) + r,
        );
        self.walls.iter().all(|(bb, w)| {
            bb[0] > x1
                || bb[2] < x0
                || bb[1] > y1
                || bb[3] < y0
                || (!inside_polygon(a, &w.corners)
                    && !inside_polygon(b, &w.corners)
                    && edges(w).all(|(c, d)| segment_segment_distance(a, b, c, d) >= r))
        })
    }

    /// Greedy string pulling: from each kept point, jump to the farthest following point in
    /// clear sight (steps between neighbouring samples are kept even if not clear).
    pub fn string_pull(&self, points: &[Point]) -> Vec<Point> {
        let mut out = vec![points[0]];
        let mut anchor = 0;
        while anchor + 1 < points.len() {
            let mut reach = anchor + 1;
            for j in anchor + 2..points.len() {
                if self.clear(points[anchor], points[j]) {
                    reach = j;
                } else {
                    break;
                }
            }
            out.push(points[reach]);
            anchor = reach;
        }
        out
    }

    /// Shortens a string-pulled path (see the module docs); the ends stay.
    pub fn shorten(&self, mut points: Vec<Point>, rounds: usize) -> Vec<Point> {
        for _ in 0..rounds {
            if points.len() < 3 {
                break;
            }
            let mut split = Vec::with_capacity(points.len() * 2);
            for w in points.windows(2) {
                split.push(w[0]);
                split.push(mid(w[0], w[1]));
            }
            split.push(points[points.len() - 1]);
            for _ in 0..2 {
                for i in 1..split.len() - 1 {
                    let (a, v, b) = (split[i - 1], split[i], split[i + 1]);
                    let m = mid(a, b);
                    let mut t = 1.0;
                    for _ in 0..6 {
                        let c = Point::new(v.x + (m.x - v.x) * t, v.y + (m.y - v.y) * t);
                        if self.clear(a, c) && self.clear(c, b) {
                            split[i] = c;
                            break;
                        }
                        t *= 0.5;
                    }
                }
            }
            points = self.string_pull(&split);
        }
        points
    }
}

fn mid(a: Point, b: Point) -> Point {
    Point::new((a.x + b.x) / 2.0, (a.y + b.y) / 2.0)
}
