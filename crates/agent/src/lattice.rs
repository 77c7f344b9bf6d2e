//! Lattice localisation (an improvement beyond the paper, profile `tuned`): in row labs and
//! micromouse mazes every wall is a 0.2-thick slab centred on a maze-cell boundary, and the
//! start is a cell centre, so a wall seen straight across by a sensor pins one coordinate.
//!
//! With the heading within a tolerance of an axis:
//! - a side sensor at ±60° sees a wall parallel to the heading perpendicularly through its ±30°
//!   edge ray, at distance d: the wall face is d + 0.5·sin 60° from the centre → cross-track fix
//!   (one wall is enough, unlike the paper's two-wall centring);
//! - the front (0°) and back (180°) sensors see a wall across the heading at d: the face is
//!   0.5 + d away → along-track fix, which the paper never corrects.
//!
//! Each fix moves the coordinate a fraction `gain` of the way to the lattice-consistent value,
//! only if that value is within `max_fix` (so a corner or a far wall cannot drag the pose).

use rato_types::Pose;

use crate::controller::normalize_deg;

/// Wall half-thickness in row labs, units.
const HALF_WALL: f64 = 0.1;

/// Tunables of the lattice fixes.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct LatticeConfig {
    /// Heading tolerance around an axis, degrees.
    pub angle_tolerance_deg: f64,
    /// Side readings farther than this are ignored, units.
    pub max_side: f64,
    /// Front/back readings farther than this are ignored, units.
    pub max_front: f64,
    /// Largest correction applied, units.
    pub max_fix: f64,
    /// Fraction of the correction applied per cycle.
    pub gain: f64,
}

impl Default for LatticeConfig {
    fn default() -> Self {
        Self {
            angle_tolerance_deg: 3.0,
            max_side: 0.75,
            max_front: 0.6,
            max_fix: 0.2,
            gain: 0.25,
        }
    }
}

/// The shift moving `face` (a wall face coordinate seen from the `sign` side) onto the lattice.
fn fix(face: f64, sign: f64, square: f64) -> f64 {
    let half = square / 2.0;
    let boundary = face + sign * HALF_WALL;
    let k = libm::round((boundary - half) / square);
    half + k * square - boundary
}

/// Applies the lattice fixes to `pose` from the filtered distances of the sensors at
/// `angles_deg` (only ±60°, 0° and 180° sensors are used). Returns the applied shift.
pub fn update(
    pose: &mut Pose,
    dist: &[Option<f64>; 4],
    angles_deg: &[f64; 4],
    square: f64,
    c: &LatticeConfig,
) -> (f64, f64) {
    let deg = pose.heading.to_degrees();
    let Some(axis) = [0.0f64, 90.0, 180.0, -90.0]
        .into_iter()
        .find(|a| normalize_deg(deg - a).abs() <= c.angle_tolerance_deg)
    else {
        return (0.0, 0.0);
    };
    let (ux, uy) = (
        libm::round(libm::cos(axis.to_radians())),
        libm::round(libm::sin(axis.to_radians())),
    );
    let (nx, ny) = (-uy, ux);
    let along = pose.x * ux + pose.y * uy;
    let across = pose.x * nx + pose.y * ny;
    let side_offset = 0.5 * libm::sin(60f64.to_radians());
    let front_clear = (0..4)
        .filter(|&i| angles_deg[i] == 0.0)
        .all(|i| dist[i].is_none_or(|d| d > c.max_front + 0.2));
    let (mut d_across, mut n_across, mut d_along, mut n_along) = (0.0, 0, 0.0, 0);
    for i in 0..4 {
        let Some(d) = dist[i] else { continue };
        let a = angles_deg[i];
        if (a - 60.0).abs() < 1e-9 || (a + 60.0).abs() < 1e-9 {
            if d > c.max_side || !front_clear {
                continue;
            }
            let sign = if a > 0.0 { 1.0 } else { -1.0 };
            let f = fix(across + sign * (d + side_offset), sign, square);
            if f.abs() <= c.max_fix {
                d_across += f;
                n_across += 1;
            }
        } else if a == 0.0 || a == 180.0 {
            if d > c.max_front {
                continue;
            }
            let sign = if a == 0.0 { 1.0 } else { -1.0 };
            let f = fix(along + sign * (0.5 + d), sign, square);
            if f.abs() <= c.max_fix {
                d_along += f;
                n_along += 1;
            }
        }
    }
    let sa = if n_across > 0 {
        c.gain * d_across / n_across as f64
    } else {
        0.0
    };
    let sl = if n_along > 0 {
        c.gain * d_along / n_along as f64
    } else {
        0.0
    };
    let (dx, dy) = (sa * nx + sl * ux, sa * ny + sl * uy);
    pose.x += dx;
    pose.y += dy;
    (dx, dy)
}

#[cfg(test)]
mod tests {
    use super::*;

    const ANGLES: [f64; 4] = [60.0, 0.0, -60.0, 180.0];

    #[test]
    fn one_side_wall_pins_the_cross_track_coordinate() {
        let c = LatticeConfig {
            gain: 1.0,
            ..Default::default()
        };
        // True y = 0.1 (0.8 from the north face at 0.9): left reads 0.8 − 0.433; estimate 0.0.
        let d = 0.8 - 0.5 * 60f64.to_radians().sin();
        let mut p = Pose::new(4.0, 0.0, 0.0);
        update(&mut p, &[Some(d), None, None, None], &ANGLES, 2.0, &c);
        assert!((p.y - 0.1).abs() < 1e-9, "{p:?}");
        assert_eq!(p.x, 4.0);
    }

    #[test]
    fn the_front_wall_pins_the_along_track_coordinate_and_far_fixes_are_refused() {
        let c = LatticeConfig {
            gain: 1.0,
            ..Default::default()
        };
        // Heading north, true y = 0.45 so the front face (y = 0.9) is 0.45 − 0.5… read 0.0?
        // Use true y = 0.0: sensor 0.4 from the face. Estimate says y = 0.1.
        let mut p = Pose::new(0.0, 0.1, std::f64::consts::FRAC_PI_2);
        update(&mut p, &[None, Some(0.4), None, None], &ANGLES, 2.0, &c);
        assert!(p.y.abs() < 1e-9, "{p:?}");
        let mut q = Pose::new(0.0, 0.5, std::f64::consts::FRAC_PI_2);
        update(&mut q, &[None, Some(0.4), None, None], &ANGLES, 2.0, &c);
        assert_eq!(q.y, 0.5, "a 0.5 fix exceeds max_fix");
        let mut r = Pose::new(0.0, 0.1, 0.3);
        update(&mut r, &[None, Some(0.4), None, None], &ANGLES, 2.0, &c);
        assert_eq!(r.y, 0.1, "not axis-aligned");
    }
}
