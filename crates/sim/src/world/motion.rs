//! Motion of one running cycle (spec §2.3, §3): every robot that is not removed proposes its
//! next pose through its motor filters (with noise); collisions are detected on the proposed
//! centres (walls: strictly closer than 0.5 to an edge; robots: next centres closer than 1.0
//! and "moving towards" the other's current centre); non-blocked robots then commit, a
//! colliding one keeping its position but taking its new heading. A proposed pose that is not
//! finite (only absurd motor noise gets there) is not taken: the pose is never NaN.

use super::kinematics::next_pose;
use super::robot::Robot;
use super::simulator::Simulator;
use rato_types::{Point, ROBOT_RADIUS};

impl Simulator {
    pub(super) fn next_positions(&mut self) {
        let sigma = self.maze.params.motors_noise_percent;
        for r in self.robots.iter_mut().flatten().filter(|r| !r.removed) {
            let gl = r.noise.motor_left.normal(100.0, sigma) / 100.0;
            let gr = r.noise.motor_right.normal(100.0, sigma) / 100.0;
            let out_r = r.motors[1].step(gr);
            let out_l = r.motors[0].step(gl);
            let (next, vel) = next_pose(r.pose, out_l, out_r);
            // Finite outputs can still overflow a coordinate: such a move is not taken.
            let finite = next.x.is_finite() && next.y.is_finite() && next.heading.is_finite();
            (r.next, r.vel) = if finite { (next, vel) } else { (r.pose, 0.0) };
        }
    }

    pub(super) fn check_collisions(&mut self) {
        for r in self.robots.iter_mut().flatten().filter(|r| !r.removed) {
            r.collision_wall = self.walls.distance(r.next.position().into_dvec()) < ROBOT_RADIUS;
            r.collision_robot = false;
        }
        let n = self.robots.len();
        for i in 0..n {
            for j in i + 1..n {
                let (a, b) = self.robots.split_at_mut(j);
                let (Some(ra), Some(rb)) = (a[i].as_mut(), b[0].as_mut()) else {
                    continue;
                };
                if ra.removed || rb.removed {
                    continue;
                }
                if ra.next.position().distance(rb.next.position()) >= 2.0 * ROBOT_RADIUS {
                    continue;
                }
                let a_hits = moving_towards(ra, rb.pose.position());
                let b_hits = moving_towards(rb, ra.pose.position());
                ra.collision_robot |= a_hits;
                rb.collision_robot |= b_hits;
            }
        }
    }

    pub(super) fn commit(&mut self) {
        for r in self.robots.iter_mut().flatten().filter(|r| !r.removed) {
            if r.blocked() {
                continue;
            }
            if r.collided() {
                r.pose.heading = r.next.heading;
            } else {
                r.pose = r.next;
            }
        }
    }
}

/// cbRobot::isMovingTowards: the bearing to `p` relative to the heading, by the sign of v.
fn moving_towards(r: &Robot, p: Point) -> bool {
    let c = r.pose.position();
    if c == p {
        return false;
    }
    let alpha = (libm::atan2(p.y - c.y, p.x - c.x) - r.pose.heading).abs();
    let half = std::f64::consts::FRAC_PI_2;
    if r.vel > 0.0 {
        alpha < half || alpha > 3.0 * half
    } else if r.vel < 0.0 {
        alpha > half && alpha < 3.0 * half
    } else {
        false
    }
}

trait IntoDVec {
    fn into_dvec(self) -> glam::DVec2;
}

impl IntoDVec for Point {
    fn into_dvec(self) -> glam::DVec2 {
        glam::DVec2::new(self.x, self.y)
    }
}
