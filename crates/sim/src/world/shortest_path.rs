//! Shortest path for a disc (radius 0.5 for the robot) through a lab: the d(·) of the
//! competitive score (spec §9) and the physical lower bound of a return.
//!
//! Method: a visibility graph over the configuration space, as the official cbGraph does.
//! Around every convex wall corner the disc's centre follows an arc of radius r; the arc is
//! sampled by nodes **on** the circle every ≤ 22.5° (an inscribed polygon, tangent points
//! included), so paths through it are never longer than the true arc (error ≤ 0.5 % of an arc,
//! about 0.005 per 90° turn: the result is a slight under-estimate, i.e. a valid lower bound up
//! to the clearance tolerance). A straight segment is usable when it keeps at least
//! 0.999·r from every wall edge (the official 0.4995), chords between nodes of one corner at
//! 0.999·r·cos(11.25°). Segment-to-edge clearance uses parry2d's segment–segment distance.
//! Edges between nodes are kept only when nearly tangent at both ends (within one sampling
//! step), which is where shortest paths leave a circle. Dijkstra from the query's start;
//! the end point connects to the first reachable node in order of total length.

use super::wall_grid::WallGrid;
use glam::DVec2;
use parry2d_f64::math::Pose as PPose;
use parry2d_f64::query::details::distance_segment_segment;
use parry2d_f64::shape::Segment;
use rato_types::{Lab, Point};
use std::cell::RefCell;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::f64::consts::PI;

/// Angular sampling step of the corner arcs.
const STEP: f64 = PI / 8.0;
/// Largest node count the graph is built for (a 32×32 half-size micromouse maze has ~3700).
const MAX_NODES: usize = 12_000;
/// The official clearance factor (ROBOT_RADIUS·0.999).
const CLEAR: f64 = 0.999;

/// A shortest path: its length and its polyline (from the start to the end).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ShortestPath {
    /// Length in lab units.
    pub length: f64,
    /// Points from `from` to `to`.
    pub points: Vec<Point>,
}

/// Dijkstra results per start point: (start, distances, predecessors), most recent last.
type StartCache = Vec<(DVec2, Vec<f64>, Vec<usize>)>;

/// How many start points keep their Dijkstra result (one per robot of a full grid).
const CACHED_STARTS: usize = 8;

#[derive(Debug, Clone, Copy)]
struct Node {
    pos: DVec2,
    corner: usize,
    radial: DVec2,
}

/// The visibility graph of one lab for one disc radius; queries are cached per start point.
#[derive(Debug, Clone)]
pub struct PathGraph {
    radius: f64,
    width: f64,
    height: f64,
    /// Obstacle edges filed by their boxes grown by the clearance: every edge closer than
    /// the clearance to a point is filed in that point's cell.
    grid: WallGrid,
    obstacles: Vec<(DVec2, DVec2, DVec2, DVec2)>,
    nodes: Vec<Node>,
    adj: Vec<Vec<(usize, f64)>>,
    cache: RefCell<StartCache>,
}

impl PathGraph {
    /// Build the graph of `lab` (walls with height > 0 and the border) for a disc of `radius`.
    pub fn new(lab: &Lab, radius: f64) -> Self {
        let (w, h) = (lab.width, lab.height);
        let border = vec![
            DVec2::new(0.0, 0.0),
            DVec2::new(0.0, h),
            DVec2::new(w, h),
            DVec2::new(w, 0.0),
        ];
        let mut rings = vec![border];
        for wall in lab
            .walls
            .iter()
            .filter(|w| w.height > 0.0 && w.corners.len() >= 2)
        {
            let ring: Vec<DVec2> = wall.corners.iter().map(|c| DVec2::new(c.x, c.y)).collect();
            if ring.iter().all(|c| c.is_finite()) {
                rings.push(ring);
            }
        }
        let mut obstacles = Vec::new();
        for ring in &rings {
            for i in 0..ring.len() {
                let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
                obstacles.push((a, b, a.min(b), a.max(b)));
            }
        }
        let pad = DVec2::splat(radius * CLEAR + 1e-6);
        let boxes: Vec<_> = obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| (i, o.2 - pad, o.3 + pad))
            .collect();
        let grid = WallGrid::new(w, h, &boxes);
        let mut g = Self {
            radius,
            width: w,
            height: h,
            grid,
            obstacles,
            nodes: Vec::new(),
            adj: Vec::new(),
            cache: RefCell::new(Vec::new()),
        };
        let mut corner_id = 0;
        for (k, ring) in rings.iter().enumerate().skip(1) {
            let ccw = signed_area(ring) >= 0.0;
            let n = ring.len();
            for i in 0..n {
                let (prev, c, next) = if ccw {
                    (ring[(i + n - 1) % n], ring[i], ring[(i + 1) % n])
                } else {
                    (ring[(i + 1) % n], ring[i], ring[(i + n - 1) % n])
                };
                let (e_in, e_out) = (c - prev, next - c);
                let turn = libm::atan2(e_in.perp_dot(e_out), e_in.dot(e_out));
                if turn <= 1e-12 || e_in.length() == 0.0 || e_out.length() == 0.0 {
                    continue; // reflex or flat corner: the disc never wraps it
                }
                let n_in = libm::atan2(e_in.y, e_in.x) - PI / 2.0;
                let m = (turn / STEP).ceil().max(1.0) as usize;
                for s in 0..=m {
                    let phi = n_in + turn * s as f64 / m as f64;
                    let radial = DVec2::new(libm::cos(phi), libm::sin(phi));
                    let pos = c + radial * radius;
                    if inside(pos, w, h) && g.clear_at(pos, radius * CLEAR) {
                        g.nodes.push(Node {
                            pos,
                            corner: corner_id,
                            radial,
                        });
                    }
                }
                corner_id += 1;
            }
            let _ = k;
        }
        if g.nodes.len() > MAX_NODES {
            // Pathologically large labs: keep the graph bounded (queries then only find
            // direct, straight paths) rather than spend minutes on O(n²) edges.
            g.nodes.clear();
        }
        g.build_edges();
        g
    }

    /// Distance from `p` to the nearest obstacle edge.
    /// Is `p` (inside the lab) at least `min_clear` (≤ the filing clearance) from every edge?
    fn clear_at(&self, p: DVec2, min_clear: f64) -> bool {
        self.grid.items_at(p).all(|i| {
            point_segment(
                p,
                self.obstacles[i as usize].0,
                self.obstacles[i as usize].1,
            ) >= min_clear
        })
    }

    /// Does segment p–q (inside the lab) keep at least `min_clear` from every wall edge?
    /// Walks the grid cells along the segment, stopping at the first blocking edge.
    fn segment_free(&self, p: DVec2, q: DVec2, min_clear: f64) -> bool {
        let len = p.distance(q);
        if len == 0.0 {
            return self.clear_at(p, min_clear);
        }
        let seg = Segment::new(p, q);
        let id = PPose::identity();
        let mut free = true;
        self.grid.traverse(p, (q - p) / len, len, |i| {
            let (a, b, _, _) = self.obstacles[i as usize];
            if free && distance_segment_segment(&id, &seg, &Segment::new(a, b)) < min_clear {
                free = false;
            }
            if free {
                len
            } else {
                -1.0
            }
        });
        free
    }

    fn tangent_ok(node: &Node, dir: DVec2) -> bool {
        node.radial.dot(dir).abs() <= libm::sin(STEP) + 1e-9
    }

    fn build_edges(&mut self) {
        let n = self.nodes.len();
        let mut adj = vec![Vec::new(); n];
        let full = self.radius * CLEAR;
        let chord = full * libm::cos(STEP / 2.0);
        for i in 0..n {
            for j in i + 1..n {
                let (a, b) = (self.nodes[i], self.nodes[j]);
                let d = b.pos - a.pos;
                let len = d.length();
                if len == 0.0 {
                    continue;
                }
                let dir = d / len;
                let same = a.corner == b.corner;
                let tangent = Self::tangent_ok(&a, dir) && Self::tangent_ok(&b, dir);
                if !same && !tangent {
                    continue;
                }
                if self.segment_free(a.pos, b.pos, if same { chord } else { full }) {
                    adj[i].push((j, len));
                    adj[j].push((i, len));
                }
            }
        }
        self.adj = adj;
    }

    /// Dijkstra from `from` over the nodes (cached for the last few start points).
    fn distances_from(&self, from: DVec2) -> (Vec<f64>, Vec<usize>) {
        if let Some((_, d, prev)) = self.cache.borrow().iter().find(|(p, _, _)| *p == from) {
            return (d.clone(), prev.clone());
        }
        let n = self.nodes.len();
        let mut dist = vec![f64::INFINITY; n];
        let mut prev = vec![usize::MAX; n];
        let mut heap = BinaryHeap::new();
        let full = self.radius * CLEAR;
        if self.clear_at(from, full) {
            for (i, node) in self.nodes.iter().enumerate() {
                let d = node.pos - from;
                let len = d.length();
                if len > 0.0
                    && Self::tangent_ok(node, d / len)
                    && self.segment_free(from, node.pos, full)
                {
                    dist[i] = len;
                    heap.push(Entry(len, i));
                }
            }
        }
        while let Some(Entry(d, i)) = heap.pop() {
            if d > dist[i] {
                continue;
            }
            for &(j, w) in &self.adj[i] {
                if d + w < dist[j] {
                    dist[j] = d + w;
                    prev[j] = i;
                    heap.push(Entry(d + w, j));
                }
            }
        }
        let mut cache = self.cache.borrow_mut();
        if cache.len() >= CACHED_STARTS {
            cache.remove(0);
        }
        cache.push((from, dist.clone(), prev.clone()));
        (dist, prev)
    }

    /// The shortest path from `from` to `to`, if the disc can get there.
    pub fn path(&self, from: Point, to: Point) -> Option<ShortestPath> {
        let (f, t) = (DVec2::new(from.x, from.y), DVec2::new(to.x, to.y));
        let full = self.radius * CLEAR;
        let (w, h) = (self.width, self.height);
        if !inside(f, w, h)
            || !inside(t, w, h)
            || !self.clear_at(t, full)
            || !self.clear_at(f, full)
        {
            return None;
        }
        if self.segment_free(f, t, full) {
            return Some(ShortestPath {
                length: f.distance(t),
                points: vec![from, to],
            });
        }
        let (dist, prev) = self.distances_from(f);
        let mut order: Vec<(f64, usize)> = dist
            .iter()
            .enumerate()
            .filter(|(_, d)| d.is_finite())
            .map(|(i, d)| (d + self.nodes[i].pos.distance(t), i))
            .collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (total, i) in order {
            let node = &self.nodes[i];
            let d = t - node.pos;
            let len = d.length();
            if len > 0.0 && !Self::tangent_ok(node, d / len) {
                continue;
            }
            if self.segment_free(node.pos, t, full) {
                let mut pts = vec![to];
                let mut k = i;
                while k != usize::MAX {
                    pts.push(Point::new(self.nodes[k].pos.x, self.nodes[k].pos.y));
                    k = prev[k];
                }
                pts.push(from);
                pts.reverse();
                return Some(ShortestPath {
                    length: total,
                    points: pts,
                });
            }
        }
        None
    }

    /// Number of graph nodes (tangent points sampled around convex corners).
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// The shortest path length from `from` to `to`, if reachable.
    pub fn distance(&self, from: Point, to: Point) -> Option<f64> {
        self.path(from, to).map(|p| p.length)
    }
}

/// Shortest path for a disc of `radius` from `from` to `to` in `lab` (builds the graph; use
/// [`PathGraph`] to answer many queries).
pub fn shortest_disc_path(lab: &Lab, from: Point, to: Point, radius: f64) -> Option<ShortestPath> {
    PathGraph::new(lab, radius).path(from, to)
}

#[derive(PartialEq)]
struct Entry(f64, usize);
impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

fn signed_area(ring: &[DVec2]) -> f64 {
    (0..ring.len())
        .map(|i| ring[i].perp_dot(ring[(i + 1) % ring.len()]))
        .sum::<f64>()
        / 2.0
}

fn inside(p: DVec2, w: f64, h: f64) -> bool {
    p.x > 0.0 && p.y > 0.0 && p.x < w && p.y < h
}

fn point_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let e = b - a;
    let l2 = e.length_squared();
    let t = if l2 > 0.0 {
        ((p - a).dot(e) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    p.distance(a + e * t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rato_types::Wall;

    fn lab_with_wall() -> Lab {
        let c = Point::new;
        // A 10×6 room with a wall from the floor up to y = 4 at x ∈ [4.9, 5.1].
        Lab {
            width: 10.0,
            height: 6.0,
            walls: vec![Wall {
                height: 4.0,
                corners: vec![c(4.9, 0.0), c(5.1, 0.0), c(5.1, 4.0), c(4.9, 4.0)],
            }],
            ..Lab::default()
        }
    }

    #[test]
    fn straight_when_clear() {
        let lab = Lab {
            width: 10.0,
            height: 6.0,
            ..Lab::default()
        };
        let p = shortest_disc_path(&lab, Point::new(1.0, 1.0), Point::new(9.0, 5.0), 0.5)
            .expect("path");
        assert!((p.length - 80f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn around_a_wall_end_close_to_exact() {
        let lab = lab_with_wall();
        let (a, b) = (Point::new(2.0, 1.0), Point::new(8.0, 1.0));
        let p = shortest_disc_path(&lab, a, b, 0.5).expect("path");
        // Exact: tangents from a and b to the two corner circles (r = 0.5) plus the arcs.
        let exact = exact_around(
            DVec2::new(2.0, 1.0),
            DVec2::new(4.9, 4.0),
            DVec2::new(5.1, 4.0),
            DVec2::new(8.0, 1.0),
            0.5,
        );
        assert!(
            p.length <= exact + 1e-9 && p.length > exact - 0.02,
            "{} vs {exact}",
            p.length
        );
        // Unreachable when the gap above the wall is too narrow.
        let mut closed = lab.clone();
        closed.walls[0].corners[2].y = 5.2;
        closed.walls[0].corners[3].y = 5.2;
        assert!(shortest_disc_path(&closed, a, b, 0.5).is_none());
    }

    /// Length of the path a → around circle(c1) → circle(c2) → b (both circles wrapped over
    /// the top), computed analytically for this symmetric case.
    fn exact_around(a: DVec2, c1: DVec2, c2: DVec2, b: DVec2, r: f64) -> f64 {
        let tangent = |p: DVec2, c: DVec2| {
            let d = p.distance(c);
            let t = (d * d - r * r).sqrt();
            (t, libm::atan2(c.y - p.y, c.x - p.x) + libm::asin(r / d))
        };
        let (t1, dir1) = tangent(a, c1);
        let (t2, _) = tangent(b, c2);
        // Leaving direction dir1 from a; the arc on c1 turns from dir1 to 0 (horizontal).
        let arc = dir1 * r;
        t1 + arc + c1.distance(c2) + arc + t2
    }
}
