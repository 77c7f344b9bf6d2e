//! The RMI C1 control loop (mode 1, spec §9.3): from the robot's start cell, assuming a first
//! move east, follow the right-hand wall (relative turns right, straight, left; the first whose
//! centre-to-centre segment is wall-free wins) until back at the start cell.

use super::wall_geometry::WallSet;
use glam::DVec2;
use rato_types::Point;

/// cbLab::reachable: the ray from `i` towards `f` meets no wall before `f`.
pub fn reachable(walls: &WallSet, i: DVec2, f: DVec2) -> bool {
    let dir = libm::atan2(f.y - i.y, f.x - i.x);
    let d = walls.ray_distance(i, dir, 0.0);
    !(d >= 0.0 && d < i.distance(f))
}

/// The loop of cells (⌊x/2⌋, ⌊y/2⌋) starting at the robot's cell, or just the start cell
/// when the lab has no loop (the official simulator exits instead).
pub fn control_loop(walls: &WallSet, start: Point) -> Vec<(i64, i64)> {
    let first = ((start.x / 2.0) as i64, (start.y / 2.0) as i64);
    let mut path = vec![first];
    let mut cell = (first.0 + 1, first.1);
    let mut dir: i64 = 0;
    let (w, h) = walls.size();
    let limit = 4 * ((w / 2.0).max(1.0) as usize + 1) * ((h / 2.0).max(1.0) as usize + 1);
    while cell != first {
        if path.len() > limit {
            return vec![first];
        }
        path.push(cell);
        let centre = DVec2::new(cell.0 as f64 * 2.0 + 1.0, cell.1 as f64 * 2.0 + 1.0);
        let mut moved = false;
        for d in [-90i64, 0, 90] {
            let a = ((d + dir) as f64).to_radians();
            let to = centre + DVec2::new(libm::cos(a), libm::sin(a)) * 2.0;
            if reachable(walls, centre, to) {
                cell = (
                    cell.0 + libm::round(libm::cos(a)) as i64,
                    cell.1 + libm::round(libm::sin(a)) as i64,
                );
                dir = (dir + d + 360) % 360;
                moved = true;
                break;
            }
        }
        if !moved {
            return vec![first];
        }
    }
    path
}

#[cfg(test)]
mod tests {
    use super::*;
    use rato_types::Lab;

    #[test]
    fn open_room_loop_follows_the_border() {
        let lab = Lab {
            width: 6.0,
            height: 4.0,
            ..Lab::default()
        };
        let ws = WallSet::new(&lab);
        let path = control_loop(&ws, Point::new(1.0, 1.0));
        assert_eq!(path, vec![(0, 0), (1, 0), (2, 0), (2, 1), (1, 1), (0, 1)]);
    }
}
