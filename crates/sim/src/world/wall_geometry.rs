//! Wall geometry precomputed once per lab: the border and every wall polygon as edges, corners
//! and bounding boxes, with the three queries the official simulator makes of its walls
//! (spec §3.1): point-to-edge distance, a ray cast using the endpoint-bearing test, and the
//! nearest corner inside a cone.
//!
//! The official kernels are reproduced formula for formula (rather than delegated to
//! parry2d) because their results are compared with the official traces at the rounding
//! boundaries of the IR sensor (`round(1/d, 0.1)`) and the strict `< 0.5` collision test:
//! a distance that differs in the last bit flips a reading. Bounding-box culling and cheap
//! cross-product pre-tests only skip work that provably cannot change the result; every
//! near-tie falls back to the exact official test.
//!
//! Walls with `height <= 0` are iris floor lines: they neither block nor reflect (§3.1).
//! Depends only on `rato-types`, `glam` and `libm`.

use super::wall_grid::WallGrid;
use glam::DVec2;
use rato_types::Lab;
use std::f64::consts::PI;

/// Tolerance of the conservative pre-tests (lab units); near-ties use the exact official test.
const TIE_EPS: f64 = 1e-9;

/// One wall polygon, closed (the last corner joins the first).
#[derive(Debug, Clone)]
struct WallGeom {
    height: f64,
    corners: Vec<DVec2>,
    /// Unit direction of edge i, which runs from corner i-1 (cyclically) to corner i.
    edge_norm: Vec<DVec2>,
    min: DVec2,
    max: DVec2,
}

/// The walls of one lab, border first (zero thickness, clockwise: (0,0),(0,H),(W,H),(W,0)).
#[derive(Debug, Clone)]
pub struct WallSet {
    walls: Vec<WallGeom>,
    width: f64,
    height: f64,
    grid: WallGrid,
}

impl WallSet {
    /// Precompute the walls of `lab` (plus its border). Walls with fewer than 2 corners, with
    /// non-finite corners or with `height <= 0` are left out (they never block or reflect).
    pub fn new(lab: &Lab) -> Self {
        let (w, h) = (lab.width, lab.height);
        let mut walls = Vec::with_capacity(lab.walls.len() + 1);
        let border = [
            DVec2::new(0.0, 0.0),
            DVec2::new(0.0, h),
            DVec2::new(w, h),
            DVec2::new(w, 0.0),
        ];
        walls.push(WallGeom::new(4.0, border.to_vec()));
        for wall in &lab.walls {
            let ok = wall.corners.len() >= 2
                && wall.height > 0.0
                && wall
                    .corners
                    .iter()
                    .all(|c| c.x.is_finite() && c.y.is_finite());
            if ok {
                let corners = wall.corners.iter().map(|c| DVec2::new(c.x, c.y)).collect();
                walls.push(WallGeom::new(wall.height, corners));
            }
        }
        let boxes: Vec<_> = walls
            .iter()
            .enumerate()
            .skip(1)
            .map(|(i, g)| (i, g.min, g.max))
            .collect();
        let grid = WallGrid::new(w, h, &boxes);
        Self {
            walls,
            width: w,
            height: h,
            grid,
        }
    }

    /// Lab width and height.
    pub fn size(&self) -> (f64, f64) {
        (self.width, self.height)
    }

    /// All corners of all walls (border included), for the shortest-path graph.
    pub fn corner_rings(&self) -> impl Iterator<Item = &[DVec2]> {
        self.walls.iter().map(|w| w.corners.as_slice())
    }

    /// Distance from `p` to the nearest wall edge, border included (cbLab::wallDistance(p)).
    /// Starts from the official upper bound `width + height`.
    pub fn distance(&self, p: DVec2) -> f64 {
        let mut min = self.width + self.height;
        for wall in &self.walls {
            if wall.box_distance2(p) >= min * min {
                continue; // the box distance is a lower bound: this wall cannot lower `min`
            }
            let d = wall.distance(p);
            if d < min {
                min = d;
            }
        }
        min
    }

    /// Distance along the ray from `p` in direction `theta` (radians) to the nearest wall
    /// edge, or −1 if none (cbLab::wallDistance(p, θ)); walls lower than `min_height` are
    /// ignored (pass 0 for all walls; beacons pass their height).
    pub fn ray_distance(&self, p: DVec2, theta: f64, min_height: f64) -> f64 {
        self.ray_distance_dir(p, theta, None, min_height)
    }

    /// [`ray_distance`](Self::ray_distance) with the direction vector (cos θ, sin θ) already
    /// known to the caller (saves the trigonometry on the IR hot path).
    pub fn ray_distance_dir(
        &self,
        p: DVec2,
        theta: f64,
        dir: Option<DVec2>,
        min_height: f64,
    ) -> f64 {
        let ray = Ray::new(p, theta, dir);
        let border = &self.walls[0];
        let inside = p.x >= 0.0 && p.y >= 0.0 && p.x <= self.width && p.y <= self.height;
        let bound = if inside && border.height >= min_height {
            border.ray_distance(&ray)
        } else {
            -1.0
        };
        if bound < 0.0 {
            return self.ray_distance_all(&ray, min_height);
        }
        // From inside, every ray meets the border: walk the grid only up to the nearest hit.
        let mut min = bound;
        let mut seen = [u32::MAX; 32];
        let mut n_seen = 0;
        self.grid.traverse(p, ray.d, bound, |w| {
            if seen[..n_seen].contains(&w) {
                return min;
            }
            if n_seen < seen.len() {
                seen[n_seen] = w;
                n_seen += 1;
            }
            let wall = &self.walls[w as usize];
            if wall.height >= min_height && wall.ray_may_hit(&ray) {
                let d = wall.ray_distance(&ray);
                if d != -1.0 && d < min {
                    min = d;
                }
            }
            min
        });
        min
    }

    /// [`ray_distance`](Self::ray_distance) by testing every wall (no grid).
    fn ray_distance_all(&self, ray: &Ray, min_height: f64) -> f64 {
        let mut min = -1.0;
        for wall in &self.walls {
            if wall.height < min_height || !wall.ray_may_hit(ray) {
                continue;
            }
            let d = wall.ray_distance(ray);
            if d != -1.0 && (min == -1.0 || d < min) {
                min = d;
            }
        }
        min
    }

    /// Distance from `p` to the nearest corner whose bearing is within `margin` radians of
    /// `dir`, or −1 (cbLab::cornerDistance). Corners farther than `bound` (when ≥ 0) are not
    /// needed by the caller and may be skipped.
    pub fn corner_distance(&self, p: DVec2, dir: f64, margin: f64, bound: f64) -> f64 {
        let d = DVec2::new(libm::cos(dir), libm::sin(dir));
        self.corner_distance_dir(p, dir, d, margin, libm::cos(margin), bound)
    }

    /// [`corner_distance`](Self::corner_distance) with (cos dir, sin dir) and cos(margin)
    /// supplied by the caller; they only steer pre-tests (ties use the exact bearing test).
    pub fn corner_distance_dir(
        &self,
        p: DVec2,
        dir: f64,
        d: DVec2,
        margin: f64,
        cos_margin: f64,
        bound: f64,
    ) -> f64 {
        let mut min = -1.0;
        for wall in &self.walls {
            let limit = if min != -1.0 { min } else { bound };
            if limit >= 0.0 && wall.box_distance2(p) >= limit * limit {
                continue;
            }
            for &c in &wall.corners {
                let v = c - p;
                let dist2 = v.length_squared();
                let limit = if min != -1.0 { min } else { bound };
                if limit >= 0.0 && dist2 >= limit * limit {
                    continue;
                }
                if !corner_in_cone(p, c, v, d, dir, margin, cos_margin) {
                    continue;
                }
                let dist = p.distance(c);
                if min == -1.0 || dist < min {
                    min = dist;
                }
            }
        }
        min
    }
}

/// The official cone test (bearing difference ≤ margin), with a cheap decisive pre-test.
fn corner_in_cone(
    p: DVec2,
    c: DVec2,
    v: DVec2,
    d: DVec2,
    dir: f64,
    margin: f64,
    cos_m: f64,
) -> bool {
    let len = v.length();
    let dot = v.dot(d);
    if dot > len * (cos_m + TIE_EPS) {
        return true;
    }
    if dot < len * (cos_m - TIE_EPS) {
        return false;
    }
    let theta = angle(p, c);
    let mut delta = (theta - dir).abs();
    if delta > PI {
        delta = 2.0 * PI - delta;
    }
    delta <= margin
}

/// Bearing of `to` seen from `from` (cbPoint::angle).
fn angle(from: DVec2, to: DVec2) -> f64 {
    libm::atan2(to.y - from.y, to.x - from.x)
}

/// A ray with its direction wrapped into [−π, π] as the official kernel does.
struct Ray {
    p: DVec2,
    theta: f64,
    tan: f64,
    d: DVec2,
    /// Component-wise inverse of `d` (for the slab test).
    inv: DVec2,
}

impl Ray {
    /// `dir`, when given, is (cos θ, sin θ) computed by the caller (it only steers the
    /// conservative pre-tests, so any rounding-level difference is harmless).
    fn new(p: DVec2, mut theta: f64, dir: Option<DVec2>) -> Self {
        if theta.abs() > 64.0 * PI {
            // Not reachable from valid data (headings wrap every cycle); keeps the loops finite
            // for absurd user angles. NaN stays NaN and hits nothing.
            theta = theta.rem_euclid(2.0 * PI);
        }
        while theta > PI {
            theta -= 2.0 * PI;
        }
        while theta < -PI {
            theta += 2.0 * PI;
        }
        let d = dir.unwrap_or_else(|| DVec2::new(libm::cos(theta), libm::sin(theta)));
        Self {
            p,
            theta,
            tan: libm::tan(theta),
            d,
            inv: DVec2::new(1.0 / d.x, 1.0 / d.y),
        }
    }
}

impl WallGeom {
    fn new(height: f64, corners: Vec<DVec2>) -> Self {
        let n = corners.len();
        let mut edge_norm = Vec::with_capacity(n);
        let (mut min, mut max) = (DVec2::splat(f64::INFINITY), DVec2::splat(f64::NEG_INFINITY));
        for i in 0..n {
            let a = corners[(i + n - 1) % n];
            let b = corners[i];
            let len = a.distance(b);
            edge_norm.push(DVec2::new((b.x - a.x) / len, (b.y - a.y) / len));
            min = min.min(b);
            max = max.max(b);
        }
        Self {
            height,
            corners,
            edge_norm,
            min,
            max,
        }
    }

    /// Squared distance from `p` to the bounding box (0 inside): a lower bound of the square of
    /// every edge distance.
    fn box_distance2(&self, p: DVec2) -> f64 {
        let dx = (self.min.x - p.x).max(p.x - self.max.x).max(0.0);
        let dy = (self.min.y - p.y).max(p.y - self.max.y).max(0.0);
        dx * dx + dy * dy
    }

    /// cbWall::distance(p): minimum over faces, nearest point clamped to the face.
    fn distance(&self, p: DVec2) -> f64 {
        let n = self.corners.len();
        let mut a = self.corners[n - 1];
        let mut min = p.distance(a);
        for i in 0..n {
            let b = self.corners[i];
            let nrm = self.edge_norm[i];
            let dist = if nrm.x * (p.x - a.x) + nrm.y * (p.y - a.y) < 0.0 {
                p.distance(a)
            } else if nrm.x * (p.x - b.x) + nrm.y * (p.y - b.y) > 0.0 {
                p.distance(b)
            } else {
                (nrm.y * (p.x - a.x) - nrm.x * (p.y - a.y)).abs()
            };
            if dist < min {
                min = dist;
            }
            a = b;
        }
        min
    }

    /// Conservative slab test: false only when the ray clearly misses the bounding box.
    fn ray_may_hit(&self, ray: &Ray) -> bool {
        let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
        let axes = [
            (
                ray.p.x,
                ray.d.x,
                ray.inv.x,
                self.min.x - TIE_EPS,
                self.max.x + TIE_EPS,
            ),
            (
                ray.p.y,
                ray.d.y,
                ray.inv.y,
                self.min.y - TIE_EPS,
                self.max.y + TIE_EPS,
            ),
        ];
        for (o, dir, inv, lo, hi) in axes {
            if dir.abs() < 1e-12 {
                if o < lo || o > hi {
                    return false;
                }
            } else {
                let (ta, tb) = ((lo - o) * inv, (hi - o) * inv);
                let (ta, tb) = if ta > tb { (tb, ta) } else { (ta, tb) };
                t0 = t0.max(ta);
                t1 = t1.min(tb);
                if t0 > t1 + TIE_EPS {
                    return false;
                }
            }
        }
        true
    }

    /// cbWall::distance(p, θ): the endpoint-bearing test per face, then the line intersection.
    fn ray_distance(&self, ray: &Ray) -> f64 {
        let n = self.corners.len();
        let mut min = -1.0;
        let mut a = self.corners[n - 1];
        for &b in &self.corners {
            if let Some(dist) = face_hit(ray, a, b) {
                if min == -1.0 || dist < min {
                    min = dist;
                }
            }
            a = b;
        }
        min
    }
}

/// Does the ray hit face a→b by the official rule, and at what distance?
fn face_hit(ray: &Ray, a: DVec2, b: DVec2) -> Option<f64> {
    let (u, v) = (a - ray.p, b - ray.p);
    let (cu, cv) = (ray.d.perp_dot(u), ray.d.perp_dot(v));
    let tol_u = TIE_EPS * (1.0 + u.x.abs() + u.y.abs());
    let tol_v = TIE_EPS * (1.0 + v.x.abs() + v.y.abs());
    // Both endpoints clearly on one side of the ray's line: the bearings cannot straddle θ.
    if (cu > tol_u && cv > tol_v) || (cu < -tol_u && cv < -tol_v) {
        return None;
    }
    let clear_cross = (cu > tol_u && cv < -tol_v) || (cu < -tol_u && cv > tol_v);
    if clear_cross {
        // The line crosses the face at a well-defined point; it is hit iff it lies ahead.
        let e = b - a;
        let t = u.perp_dot(e) / ray.d.perp_dot(e);
        if t < -TIE_EPS {
            return None;
        }
        if t > TIE_EPS {
            return Some(intersection_distance(ray, a, b));
        }
    }
    official_face_hit(ray, a, b)
}

/// The exact official face test with bearings (used for near-ties only). The skip condition
/// is kept literally as in the official source, hence no range `contains`.
#[allow(clippy::manual_range_contains)]
fn official_face_hit(ray: &Ray, a: DVec2, b: DVec2) -> Option<f64> {
    let theta = ray.theta;
    let alpha = angle(ray.p, a);
    let beta = angle(ray.p, b);
    let delta = beta - alpha;
    let skip = (delta > PI && theta > alpha && theta < beta)
        || (delta < -PI && theta > beta && theta < alpha)
        || (delta <= PI && delta > 0.0 && (theta < alpha || theta > beta))
        || (delta >= -PI && delta < 0.0 && (theta < beta || theta > alpha));
    if skip {
        return None;
    }
    if alpha == beta {
        // Coincident lines: the nearer endpoint, only when looking exactly along them.
        return (theta == alpha).then(|| ray.p.distance(a).min(ray.p.distance(b)));
    }
    Some(intersection_distance(ray, a, b))
}

/// Distance from the ray origin to the intersection of the ray's line with the face's line,
/// computed with the official slope formulas (so results agree to the last bit).
fn intersection_distance(ray: &Ray, a: DVec2, b: DVec2) -> f64 {
    let p = ray.p;
    let (x, y);
    if ray.theta == PI / 2.0 {
        x = p.x;
        y = ((b.y - a.y) / (b.x - a.x)) * (x - a.x) + a.y;
    } else if a.x == b.x {
        x = a.x;
        y = ray.tan * (x - p.x) + p.y;
    } else {
        let m1 = ray.tan;
        let b1 = p.y - m1 * p.x;
        let m2 = (b.y - a.y) / (b.x - a.x);
        let b2 = a.y - m2 * a.x;
        x = (b1 - b2) / (m2 - m1);
        y = (m2 * b1 - m1 * b2) / (m2 - m1);
    }
    ((x - p.x) * (x - p.x) + (y - p.y) * (y - p.y)).sqrt()
}

#[cfg(test)]
mod tests;
