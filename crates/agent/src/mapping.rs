//! Filling the occupancy grid from the IR sensors (paper §VI-B, spec §1.4).
//!
//! For each sensor, three sub-rays (bearing −30°, 0°, +30°) start at the sensor, 0.5 from the
//! robot centre. A filtered distance d under the range (1 unit) adds a wall observation at the
//! end point and ground observations on the cells before it; a farther reading adds ground only,
//! up to the range. Each ray samples 100 points and touches each cell at most once. One distance
//! is applied to all three sub-rays, as in the original. The cell under the robot is visited.

use rato_types::{Point, Pose, NUM_IR_SENSORS};

use crate::config::AgentConfig;
use crate::occupancy::OccupancyGrid;

/// Integrates one cycle of filtered IR distances (`None` = no reading yet) seen from `pose`.
pub fn integrate(
    grid: &mut OccupancyGrid,
    pose: Pose,
    distances: &[Option<f64>; NUM_IR_SENSORS],
    config: &AgentConfig,
) {
    let points = config.mapping.ray_points.max(2);
    let mut touched: Vec<usize> = Vec::with_capacity(16);
    for (i, d) in distances.iter().enumerate() {
        let Some(d) = d.filter(|d| d.is_finite() && *d >= 0.0) else {
            continue;
        };
        let bearing = pose.heading + config.sensing.ir_angles_deg[i].to_radians();
        let origin = Point::new(
            pose.x + config.sensing.sensor_offset * libm::cos(bearing),
            pose.y + config.sensing.sensor_offset * libm::sin(bearing),
        );
        for off in config.mapping.ray_offsets_deg {
            let dir = bearing + off.to_radians();
            let (c, s) = (libm::cos(dir), libm::sin(dir));
            let hit = d < config.mapping.ray_range;
            let len = if hit { d } else { config.mapping.ray_range };
            touched.clear();
            let end_point = Point::new(origin.x + len * c, origin.y + len * s);
            if let Some(end) = grid.index_of(end_point) {
                if hit
                    && config.mapping.wall_lines_only
                    && !near_lattice_line(end_point, config.mapping.square_size)
                {
                    // Not a possible wall position: free up to here, nothing learnt at the end.
                } else if hit {
                    grid.add_wall(end);
                } else {
                    grid.add_ground(end);
                }
                touched.push(end);
            }
            // Sampled as the original (`points` points, each cell once), but the points that
            // surely fall in the cell just tested are skipped: ~6 tests a ray instead of 100.
            let dt = len / (points - 1) as f64;
            let mut k = 0;
            while k < points {
                let t = len * k as f64 / (points - 1) as f64;
                let p = Point::new(origin.x + t * c, origin.y + t * s);
                let Some(idx) = grid.index_of(p) else {
                    k += 1;
                    continue;
                };
                k += 1 + grid.same_cell_run(p, (dt * c, dt * s));
                if touched.last() == Some(&idx) || touched.contains(&idx) {
                    continue;
                }
                touched.push(idx);
                grid.add_ground(idx);
            }
        }
    }
    visit_body(grid, pose, config);
}

/// Whether `p` lies within 0.3 of a maze-cell boundary line (odd multiples of half a square,
/// the start being a cell centre).
pub fn near_lattice_line(p: Point, square: f64) -> bool {
    let half = square / 2.0;
    let off = |v: f64| {
        let k = libm::round((v - half) / square);
        (v - half - k * square).abs()
    };
    off(p.x) < 0.3 || off(p.y) < 0.3
}

/// Marks the robot-centre cell visited (and, with `mark_footprint`, every cell whose centre lies
/// within 0.25 of the robot centre: cells the body surely covers).
pub fn visit_body(grid: &mut OccupancyGrid, pose: Pose, config: &AgentConfig) {
    if let Some(idx) = grid.index_of(pose.position()) {
        grid.visit(idx);
    }
    if !config.mapping.mark_footprint {
        return;
    }
    let r = 0.25;
    let cs = grid.cell_size();
    let n = (r / cs).ceil() as i32 + 1;
    for dy in -n..=n {
        for dx in -n..=n {
            let p = Point::new(pose.x + dx as f64 * cs, pose.y + dy as f64 * cs);
            if let Some(idx) = grid.index_of(p) {
                if grid.center(idx).distance(pose.position()) <= r {
                    grid.visit(idx);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use rato_types::CellState;

    /// The ray loop as the original wrote it: every one of the `points` samples tested.
    fn integrate_every_point(
        grid: &mut OccupancyGrid,
        pose: Pose,
        distances: &[Option<f64>; NUM_IR_SENSORS],
        config: &AgentConfig,
    ) {
        let points = config.mapping.ray_points.max(2);
        let mut touched: Vec<usize> = Vec::new();
        for (i, d) in distances.iter().enumerate() {
            let Some(d) = d.filter(|d| d.is_finite() && *d >= 0.0) else {
                continue;
            };
            let bearing = pose.heading + config.sensing.ir_angles_deg[i].to_radians();
            let origin = Point::new(
                pose.x + config.sensing.sensor_offset * libm::cos(bearing),
                pose.y + config.sensing.sensor_offset * libm::sin(bearing),
            );
            for off in config.mapping.ray_offsets_deg {
                let dir = bearing + off.to_radians();
                let (c, s) = (libm::cos(dir), libm::sin(dir));
                let hit = d < config.mapping.ray_range;
                let len = if hit { d } else { config.mapping.ray_range };
                touched.clear();
                let end_point = Point::new(origin.x + len * c, origin.y + len * s);
                if let Some(end) = grid.index_of(end_point) {
                    if hit
                        && config.mapping.wall_lines_only
                        && !near_lattice_line(end_point, config.mapping.square_size)
                    {
                    } else if hit {
                        grid.add_wall(end);
                    } else {
                        grid.add_ground(end);
                    }
                    touched.push(end);
                }
                for k in 0..points {
                    let t = len * k as f64 / (points - 1) as f64;
                    let q = Point::new(origin.x + t * c, origin.y + t * s);
                    let Some(idx) = grid.index_of(q) else {
                        continue;
                    };
                    if touched.contains(&idx) {
                        continue;
                    }
                    touched.push(idx);
                    grid.add_ground(idx);
                }
            }
        }
        visit_body(grid, pose, config);
    }

    proptest! {
        /// Skipping the points that surely share a cell changes nothing: the same evidence in
        /// every cell as testing all of them, for poses anywhere (grid edges included), cell
        /// boundaries hit exactly (axis-aligned headings), and readings of any length.
        #[test]
        fn skipping_points_gives_the_every_point_grid(
            x in -3.0f64..3.0, y in -3.0f64..3.0,
            quarter in 0u8..4, heading in -3.2f64..3.2, aligned in any::<bool>(),
            d in proptest::collection::vec(proptest::option::of(0.0f64..1.6), 4),
            swift in any::<bool>(),
        ) {
            let c = if swift { AgentConfig::swift() } else { AgentConfig::paper() };
            let heading = if aligned { quarter as f64 * std::f64::consts::FRAC_PI_2 } else { heading };
            let (x, y) = if aligned { ((x * 4.0).round() / 4.0, (y * 4.0).round() / 4.0) } else { (x, y) };
            let pose = Pose::new(x, y, heading);
            let d = [d[0], d[1], d[2], d[3]];
            let mut fast = OccupancyGrid::around_start(4.0, 4.0, 4, c.mapping.wall_margin);
            let mut every = fast.clone();
            integrate(&mut fast, pose, &d, &c);
            integrate_every_point(&mut every, pose, &d, &c);
            prop_assert_eq!(fast, every);
        }
    }

    #[test]
    fn a_near_front_reading_paints_wall_ahead_and_ground_before() {
        let c = AgentConfig::paper();
        let mut g = OccupancyGrid::around_start(4.0, 4.0, 4, c.mapping.wall_margin);
        // Facing +x, front sensor (index 1) sees a wall 0.4 ahead: face at x = 0.9.
        integrate(&mut g, Pose::default(), &[None, Some(0.4), None, None], &c);
        let wall = g.index_of(Point::new(0.91, 0.0)).unwrap();
        assert_eq!(g.state(wall), CellState::Wall);
        let free = g.index_of(Point::new(0.7, 0.0)).unwrap();
        assert_eq!(g.state(free), CellState::Ground);
        let centre = g.index_of(Point::new(0.01, 0.01)).unwrap();
        assert_eq!(g.state(centre), CellState::Ground);
        let behind = g.index_of(Point::new(-1.2, 0.0)).unwrap();
        assert_eq!(g.state(behind), CellState::Unknown);
        let beyond = g.index_of(Point::new(1.4, 0.0)).unwrap();
        assert_eq!(g.state(beyond), CellState::Unknown);
    }

    #[test]
    fn a_far_reading_marks_ground_up_to_the_range() {
        let c = AgentConfig::paper();
        let mut g = OccupancyGrid::around_start(4.0, 4.0, 4, c.mapping.wall_margin);
        integrate(&mut g, Pose::default(), &[None, Some(2.5), None, None], &c);
        let end = g.index_of(Point::new(1.45, 0.0)).unwrap();
        assert_eq!(g.state(end), CellState::Ground);
        let past = g.index_of(Point::new(1.8, 0.0)).unwrap();
        assert_eq!(g.state(past), CellState::Unknown);
    }
}
