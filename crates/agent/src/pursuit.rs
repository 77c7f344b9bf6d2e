//! The speed-profile path follower of profile `swift`: pure pursuit along a polyline
//! ([`crate::smooth`]) at the highest speed the wheel limit allows for the curvature it steers.
//!
//! Each cycle the robot's estimated position is projected on the path (progress only moves
//! forward), a goal point is taken `lookahead` units further along it, and the arc through the
//! robot tangent to its heading and through that point gives the curvature κ = 2 sin α / d
//! (α the bearing error, d the distance). With a wheel base of one diameter, wheel speeds
//! v (1 ∓ κ/2) keep the outer wheel at the limit when v = top / (1 + |κ|/2): full speed on
//! straights, the largest radius the path allows in bends, and no stop at corners. When the
//! bearing error is beyond `turn_in_place_deg` (after a push off the path) it turns in place.
//!
//! The motor filter (out = ½ in + ½ previous out, spec §2.2) is inverted: the command is the
//! input that makes next cycle's output the wanted speed, so the robot answers in one cycle
//! instead of ramping over three.

use rato_types::{Point, Pose};

use crate::controller::{clip, heading_error_deg};
use crate::smooth::project;

/// Tunables of the pursuit follower and of the paths it is given.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct PursuitConfig {
    /// Clearance of a pulled path's legs from WALL and UNKNOWN cell centres, units. Default
    /// 0.6: with walls on the lattice the evidence grid paints a band 0.3 either side of each
    /// wall line (the cone's arcs), so a corridor's centre line is 0.625 from the nearest band
    /// cell while the real face is 0.9 away; wall ends are kept off by the posts' clearance.
    pub clearance: f64,
    /// Clearance of a leg from the maze lattice's vertices (wall posts), when walls lie on the
    /// lattice ([`crate::config::MappingConfig::wall_lines_only`]), units: the radius, the post's
    /// half diagonal (0.14) and a margin. Default 0.8.
    pub post_clearance: f64,
    /// Look-ahead distance along the path, units. Default 0.8.
    pub lookahead: f64,
    /// Top wheel power (the simulator's limit). Default 0.15.
    pub top_speed: f64,
    /// Bearing error beyond which the robot turns in place first, degrees. Default 60.
    pub turn_in_place_deg: f64,
    /// In-place turn gain, wheel power per degree of bearing error. Default 0.15 / 45.
    pub turn_gain: f64,
    /// Arrival: the top speed is this × the distance left to the path's end, per cycle.
    /// Default 0.3.
    pub arrive_gain: f64,
    /// Arrival: the speed never drops below this, units per cycle. Default 0.03.
    pub arrive_min_speed: f64,
    /// Invert the motor filter (see the module docs). Default true.
    pub invert_motor_filter: bool,
}

impl Default for PursuitConfig {
    fn default() -> Self {
        Self {
            clearance: 0.6,
            post_clearance: 0.8,
            lookahead: 0.8,
            top_speed: 0.15,
            turn_in_place_deg: 60.0,
            turn_gain: 0.15 / 45.0,
            arrive_gain: 0.3,
            arrive_min_speed: 0.03,
            invert_motor_filter: true,
        }
    }
}

/// A polyline being followed, and how far along it the robot is.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Pursuit {
    path: Vec<Point>,
    seg: usize,
}

impl Pursuit {
    /// Follows `path` from its first point.
    pub fn new(path: Vec<Point>) -> Self {
        Self { path, seg: 0 }
    }

    /// The polyline.
    pub fn path(&self) -> &[Point] {
        &self.path
    }

    /// The path's last point, if any.
    pub fn end(&self) -> Option<Point> {
        self.path.last().copied()
    }

    /// Moves the progress marker to the segment nearest to `p` among the current one and the
    /// next two (never backwards); returns the projection on it.
    fn advance(&mut self, p: Point) -> (usize, f64) {
        let n = self.path.len();
        if n < 2 {
            return (0, 0.0);
        }
        let last = n - 2;
        let mut best = (self.seg.min(last), f64::INFINITY, 0.0);
        for k in self.seg.min(last)..=(self.seg + 2).min(last) {
            let (t, d2) = project(p, self.path[k], self.path[k + 1]);
            if d2 < best.1 - 1e-12 {
                best = (k, d2, t);
            }
        }
        self.seg = best.0;
        (best.0, best.2)
    }

    /// The point `dist` units along the path from parameter `t` of segment `k`.
    fn along(&self, k: usize, t: f64, dist: f64) -> Point {
        let (a, b) = (self.path[k], self.path[k + 1]);
        let mut q = Point::new(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y));
        let mut left = dist;
        let mut j = k;
        loop {
            let end = self.path[j + 1];
            let d = q.distance(end);
            if d >= left {
                let f = if d > 0.0 { left / d } else { 0.0 };
                return Point::new(q.x + f * (end.x - q.x), q.y + f * (end.y - q.y));
            }
            left -= d;
            q = end;
            j += 1;
            if j + 1 >= self.path.len() {
                return q;
            }
        }
    }

    /// The look-ahead point for a robot at `p` (the path's end when it is near).
    pub fn goal(&mut self, p: Point, c: &PursuitConfig) -> Option<Point> {
        match self.path.len() {
            0 => None,
            1 => Some(self.path[0]),
            _ => {
                let (k, t) = self.advance(p);
                Some(self.along(k, t, c.lookahead))
            }
        }
    }

    /// Motor commands (left, right) for this cycle. `out` is the motor filter's current output
    /// (the pose estimator's copy); with `arrive` the speed falls with the distance left to the
    /// path's end (`arrive_gain`), so the robot stops there. `None` when the path is empty.
    pub fn command(
        &mut self,
        pose: Pose,
        out: (f64, f64),
        c: &PursuitConfig,
        arrive: bool,
    ) -> Option<(f64, f64)> {
        let g = self.goal(pose.position(), c)?;
        let top = if arrive {
            let left = self.end()?.distance(pose.position());
            (c.arrive_gain * left).clamp(c.arrive_min_speed, c.top_speed)
        } else {
            c.top_speed
        };
        let err_deg = heading_error_deg(pose, g);
        let (l, r) = if err_deg.abs() > c.turn_in_place_deg {
            let w = clip(err_deg * c.turn_gain, c.top_speed);
            (-w, w)
        } else {
            let d = pose.position().distance(g).max(1e-6);
            let kappa = 2.0 * libm::sin(err_deg.to_radians()) / d;
            let v = top / (1.0 + kappa.abs() / 2.0);
            (v * (1.0 - kappa / 2.0), v * (1.0 + kappa / 2.0))
        };
        if !c.invert_motor_filter {
            return Some((clip(l, c.top_speed), clip(r, c.top_speed)));
        }
        Some((
            clip(2.0 * l - out.0, c.top_speed),
            clip(2.0 * r - out.1, c.top_speed),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Drives the ideal differential robot (the simulator's motor filter, no noise) with the
    /// pursuit for `cycles`; returns the poses.
    fn drive(path: Vec<Point>, start: Pose, cycles: usize) -> Vec<Pose> {
        let c = PursuitConfig::default();
        let end = *path.last().unwrap();
        let mut p = Pursuit::new(path);
        let (mut pose, mut out) = (start, (0.0, 0.0));
        let mut poses = Vec::new();
        for _ in 0..cycles {
            let Some((l, r)) = p.command(pose, out, &c, false) else {
                break;
            };
            out = (0.5 * l + 0.5 * out.0, 0.5 * r + 0.5 * out.1);
            let lin = (out.0 + out.1) / 2.0;
            pose.x += lin * libm::cos(pose.heading);
            pose.y += lin * libm::sin(pose.heading);
            pose.heading += out.1 - out.0;
            poses.push(pose);
            if pose.position().distance(end) < 0.2 {
                break;
            }
        }
        poses
    }

    #[test]
    fn reaches_top_speed_on_a_straight() {
        let poses = drive(
            vec![Point::new(0.0, 0.0), Point::new(20.0, 0.0)],
            Pose::default(),
            40,
        );
        let speeds: Vec<f64> = poses
            .windows(2)
            .map(|w| w[0].position().distance(w[1].position()))
            .collect();
        // The input is clipped at the limit, so the filter's own ramp sets the pace up to it.
        assert!(
            speeds[10..].iter().all(|&v| (v - 0.15).abs() < 1e-3),
            "{speeds:?}"
        );
        assert!(poses.iter().all(|p| p.y.abs() < 1e-9));
    }

    #[test]
    fn a_right_angle_is_taken_without_stopping_and_close_to_the_path() {
        let path = vec![
            Point::new(0.0, 0.0),
            Point::new(6.0, 0.0),
            Point::new(6.0, 6.0),
        ];
        let poses = drive(path.clone(), Pose::default(), 120);
        let end = poses.last().unwrap().position();
        assert!(end.distance(Point::new(6.0, 6.0)) < 0.3, "{end:?}");
        let slowest = poses
            .windows(2)
            .skip(3)
            .map(|w| w[0].position().distance(w[1].position()))
            .fold(f64::INFINITY, f64::min);
        assert!(slowest > 0.05, "never stops at the corner: {slowest}");
        // The corner is cut by well under the clearance margin.
        for p in &poses {
            let d = p.y.abs().min((p.x - 6.0).abs());
            let inside = p.x < 6.0 && p.y > 0.0;
            assert!(!inside || d < 0.5, "{p:?}");
        }
    }
}
