//! Every constant of the pathfinder agent in one [`AgentConfig`], with named profiles.
//!
//! The default profile, `paper`, holds the values of the seed paper's author's final code
//! (`shared/spec/seed-agent.md` §1.1), plus the documented fixes that make it run reliably (fast
//! planners, the post-visit trap guard). Further profiles switch on improvements; `paper`
//! stays reproducible. Pure data: no dependency beyond `rato-types`.

/// Position-correction (side-wall centring) thresholds (spec §1.7, paper §VII-C).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct CorrectionConfig {
    /// Whether the correction runs at all. Default true.
    pub enabled: bool,
    /// The heading must be within this many degrees of an axis. Code 2°, paper 3°.
    pub angle_tolerance_deg: f64,
    /// |left − right| filtered distance must be below this (units). Code 0.1, paper 0.05.
    pub max_side_difference: f64,
    /// Expected left + right distance when centred in a corridor (units). 0.93.
    pub expected_side_sum: f64,
    /// Tolerance on the sum (units). Code 0.05; the paper checks the sum without a stated margin.
    pub side_sum_tolerance: f64,
    /// Consecutive cycles the conditions must hold (fires once per streak). Code 4, paper 3.
    pub cycles: u32,
    /// Snap only if the coordinate is within this distance of a cell centre line (units). 0.5.
    pub max_snap_distance: f64,
}

impl Default for CorrectionConfig {
    fn default() -> Self {
        Self::code()
    }
}

impl CorrectionConfig {
    /// The final code's thresholds (the default).
    pub fn code() -> Self {
        Self {
            enabled: true,
            angle_tolerance_deg: 2.0,
            max_side_difference: 0.1,
            expected_side_sum: 0.93,
            side_sum_tolerance: 0.05,
            cycles: 4,
            max_snap_distance: 0.5,
        }
    }

    /// The thresholds printed in the paper (3°, 0.05, three times in a row).
    pub fn paper_text() -> Self {
        Self {
            angle_tolerance_deg: 3.0,
            max_side_difference: 0.05,
            cycles: 3,
            ..Self::code()
        }
    }
}

/// All constants of the pathfinder agent, grouped by concern (each group's `Default` is the
/// seed paper's author's final value, the `paper` profile). Lengths in robot units (the
/// diameter is 1) unless a name says `cells` (occupancy-grid cells) or `squares` (maze cells);
/// angles in degrees; times in cycles.
///
/// Measured history of the values is in `crates/agent/BENCH.md`.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct AgentConfig {
    /// Profile name this config came from (for reports).
    pub name: String,
    /// The IR sensors and how their readings are filtered.
    pub sensing: SensingConfig,
    /// The occupancy grid and how readings are written into it.
    pub mapping: MappingConfig,
    /// Position corrections from the side walls and the maze lattice.
    pub localisation: LocalisationConfig,
    /// The planners: clearances, exploration goals, the known-versus-unknown test.
    pub planning: PlanningConfig,
    /// The followers: PD, in-place rotation, pure pursuit, the reverse reflex.
    pub control: ControlConfig,
    /// The guards: obstacles, stuck, blocked paths, contacts, the unreachable verdict.
    pub guards: GuardConfig,
    /// Ground coverage (the ground sensor's footprint).
    pub coverage: CoverageConfig,
    /// The course challenges (scoring modes 2 and 3; [`crate::course`]).
    pub course: CourseConfig,
}

/// The Aveiro course challenges ([`crate::course`]): in scoring mode 2 (C2) the agent maps
/// every reachable cell and hands in its map; in mode 3 (C3/C4) it also finds the targets and
/// drives and hands in the shortest closed tour through them. Other modes are unaffected.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct CourseConfig {
    /// Whether the agent takes part. Default false (paper, tuned: the 2016 agent); `swift`
    /// true.
    pub enabled: bool,
    /// Columns of the `mapping.out` it writes (4 · cells − 1: 55 for the course's 14-cell-wide
    /// labs; CiberRato tells an agent nothing about the lab's size).
    pub map_width: usize,
    /// Rows of the `mapping.out` (27 for the course's 7-cell-high labs).
    pub map_height: usize,
}

impl Default for CourseConfig {
    fn default() -> Self {
        Self {
            enabled: false,
            map_width: 55,
            map_height: 27,
        }
    }
}

/// The IR sensors and their filters.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct SensingConfig {
    /// IR sensor angles in degrees, CCW from the heading; index 0 left (+60), 1 front (0),
    /// 2 right (−60), 3 back (180), as the paper registers them.
    pub ir_angles_deg: [f64; 4],
    /// Mean-filter window per IR sensor, in samples. Default 3 each.
    pub ir_filter_sizes: [usize; 4],
    /// Distance used for a reading ≤ 0 ("infinite"), units. Default 2.5.
    pub ir_infinite_distance: f64,
    /// Sensor distance from the robot centre, units. Default 0.5.
    pub sensor_offset: f64,
    /// Map with the latest raw IR distances instead of the filtered ones while the heading has
    /// turned more than this many degrees over the filter window (a fix beyond the paper: the
    /// mean of readings taken at different headings paints walls across open corridors when the
    /// robot turns in place). `None` = always filtered (paper). `tuned`: 10°.
    pub raw_mapping_turn_deg: Option<f64>,
}

impl Default for SensingConfig {
    fn default() -> Self {
        Self {
            ir_angles_deg: [60.0, 0.0, -60.0, 180.0],
            ir_filter_sizes: [3; 4],
            ir_infinite_distance: 2.5,
            sensor_offset: 0.5,
            raw_mapping_turn_deg: None,
        }
    }
}

/// The occupancy grid and the ray filling (paper §VI).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct MappingConfig {
    /// Occupancy cells per robot unit. Default 4 (0.25-unit cells).
    pub cells_per_unit: usize,
    /// Half-width of the occupancy grid around the start, units. Default 132: any lab up to
    /// 64 × 64 maze cells (128 units) fits whatever the start position.
    pub grid_half_width_units: f64,
    /// Half-height of the occupancy grid around the start, units. Default 132.
    pub grid_half_height_units: f64,
    /// A grid that grows with what the robot has seen: it starts with twice this many cells
    /// each side of the start and always holds the observed map and the robot plus this many
    /// cells each side (more than the search margin, the clearance radius, the sensors' reach
    /// and a burst of missed cycles), growing by twice it where it would not, up to the
    /// `grid_half_*` extent. Planning, copies and checkpoints then cost what was seen.
    /// `None` = the whole extent from the start (paper, tuned: the original's fixed grid).
    /// `swift`: 48.
    pub grow_margin_cells: Option<usize>,
    /// A cell is WALL if wall_counter > this × ground_counter. Default 0.15.
    pub wall_margin: f64,
    /// Sub-ray offsets per sensor, degrees. Default −30, 0, +30.
    pub ray_offsets_deg: [f64; 3],
    /// Points sampled along each sub-ray. Default 100.
    pub ray_points: usize,
    /// Mapping range of a sub-ray from the sensor, units. Default 1.0.
    pub ray_range: f64,
    /// Also mark every cell under the robot's body as visited (improvement). Paper: false (only
    /// the centre cell).
    pub mark_footprint: bool,
    /// Walls exist only on maze-cell boundaries (row labs, micromouse): a hit whose end point is
    /// farther than 0.3 from every boundary line of the start-centred lattice adds no wall
    /// observation (it is one of the cone's ±30° sub-rays painting the arc short of the real
    /// wall). Paper: false.
    pub wall_lines_only: bool,
    /// Maze-cell side, units. Default 2.0.
    pub square_size: f64,
}

impl Default for MappingConfig {
    fn default() -> Self {
        Self {
            cells_per_unit: 4,
            grid_half_width_units: 132.0,
            grid_half_height_units: 132.0,
            grow_margin_cells: None,
            wall_margin: 0.15,
            ray_offsets_deg: [-30.0, 0.0, 30.0],
            ray_points: 100,
            ray_range: 1.0,
            mark_footprint: false,
            wall_lines_only: false,
            square_size: 2.0,
        }
    }
}

/// Position corrections.
#[derive(Debug, Clone, PartialEq, Default, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct LocalisationConfig {
    /// Side-wall position correction (spec §1.7).
    pub correction: CorrectionConfig,
    /// Lattice localisation ([`crate::lattice`]); `None` disables it (paper).
    pub lattice: Option<crate::lattice::LatticeConfig>,
}

/// The planners.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct PlanningConfig {
    /// Flood fill ignores UNKNOWN cells nearer than this many grid cells. Default 10.
    pub explore_min_cost_cells: u32,
    /// Clearance radii (cells) the flood fill tries in order, largest first: a cell is usable if
    /// its (2r+1)² neighbourhood holds no WALL. Paper text: robot diameter first (2), then the
    /// minimal size (0). (The author's final code used only 0.) With 0 the flood fill can leak
    /// through one-cell holes of the evidence grid's wall lines; the blocked-path and stuck
    /// guards close such holes.
    pub flood_clearance_cells: Vec<usize>,
    /// Within this many grid cells of the search start the clearance rule is relaxed to 0, so a
    /// robot standing next to over-marked wall arcs can still leave (fix; the original had no
    /// clearance at all in its final code). Default 2.
    pub clearance_relax_cells: u32,
    /// Clearance radii A* tries in order. Paper: 0 only (A* never had a clearance check).
    pub astar_clearance_cells: Vec<usize>,
    /// Planner searches stay inside the map's observed bounding box grown by this many grid
    /// cells ([`crate::search::SearchScratch::window`]): their cost follows what the robot has
    /// seen, not the grid's allocation (a failed search over UNKNOWN space otherwise floods the
    /// whole 1 056 × 1 056 grid). `None` = the whole grid (paper, tuned). `swift`: 24 (three
    /// maze squares: room for optimistic paths round the known region).
    pub search_margin_cells: Option<usize>,
    /// EXPLORING_FINAL_PATH makes the known-versus-unknown test with one search: the shortest
    /// optimistic path preferring known cells ([`crate::astar::astar_prefer_known`]) — proven
    /// when it is all GROUND — instead of a known and an optimistic A*. The next goal is its
    /// first UNKNOWN cell: a cell that can still shorten the way back, on the path that needs
    /// the fewest such cells. False in paper and tuned; true in swift.
    pub prefer_known_paths: bool,
    /// Cycles to stand still once the best path is confirmed. Default 10.
    pub settle_cycles: u32,
    /// Cycles allowed per maze square in the time-left check. Default 25.
    pub cycles_per_square: f64,
}

impl Default for PlanningConfig {
    fn default() -> Self {
        Self {
            explore_min_cost_cells: 10,
            flood_clearance_cells: vec![2, 0],
            clearance_relax_cells: 2,
            astar_clearance_cells: vec![0],
            search_margin_cells: None,
            prefer_known_paths: false,
            settle_cycles: 10,
            cycles_per_square: 25.0,
        }
    }
}

/// The followers and the reflex.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct ControlConfig {
    /// Waypoint reached within this distance, units. Default 0.2.
    pub waypoint_reached: f64,
    /// Home reached within this distance of the start, units. Default 0.1; `swift` 0.5
    /// (CiberRato counts a return that ends within 1.0 of the start, spec §9; the margin covers
    /// the pose error).
    pub home_reached: f64,
    /// Forward power of the point follower. Default 0.13.
    pub base_speed: f64,
    /// Motor clip, ±. Default 0.15.
    pub max_speed: f64,
    /// Heading error (degrees) is divided by this. Default 20.
    pub norm_factor: f64,
    /// Proportional gain. Default 0.2.
    pub kp: f64,
    /// Derivative gain. Default 0.2.
    pub kd: f64,
    /// Reset the PD derivative memory when the waypoint or state changes (spec §4 guard).
    /// Paper: false (the original shares it across waypoints and states).
    pub reset_derivative: bool,
    /// In-place rotation gain, motor power per degree of error. Default 0.15/90.
    pub rotate_gain: f64,
    /// In-place rotation is done when |error| ≤ this, degrees. Default 2.
    pub rotate_tolerance_deg: f64,
    /// Reverse reflex when the front distance is ≤ this (or bumped), units. Default 0.2.
    pub reverse_distance: f64,
    /// Power of the reverse reflex (both motors). Default −0.1.
    pub reverse_power: f64,
    /// Keep the robot's own cell centre as the first waypoint when the straight line to the
    /// next one passes closer than this (units) to a WALL cell ([`crate::path::waypoints`]; a
    /// fix of corner-cutting collisions at wall ends). `None` = the paper's rule (always drop
    /// it). `tuned`: 0.45.
    pub corner_clearance: Option<f64>,
    /// Drive the legs over known cells (back to the target, and home) along an any-angle path
    /// pulled taut over the known map with this follower ([`crate::smooth`],
    /// [`crate::pursuit`]); `None` = cell-centre waypoints with the PD follower (paper, tuned).
    pub pursuit: Option<crate::pursuit::PursuitConfig>,
}

impl Default for ControlConfig {
    fn default() -> Self {
        Self {
            waypoint_reached: 0.2,
            home_reached: 0.1,
            base_speed: 0.13,
            max_speed: 0.15,
            norm_factor: 20.0,
            kp: 0.2,
            kd: 0.2,
            reset_derivative: false,
            rotate_gain: 0.15 / 90.0,
            rotate_tolerance_deg: 2.0,
            reverse_distance: 0.2,
            reverse_power: -0.1,
            corner_clearance: None,
            pursuit: None,
        }
    }
}

/// The guards (documented fixes of the original's failures, `behaviour::guards`).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct GuardConfig {
    /// Replan when the filtered front distance is below this, units. Default 0.4.
    pub obstacle_limit: f64,
    /// Cycles an unreachable-looking exploration goal is probed by rotating in place before it is
    /// given up (the fix for the post-visit trap; 0 disables the guard). Default 24.
    pub probe_cycles: u32,
    /// Look-arounds in place before an empty flood fill is believed and the agent ends in
    /// TARGET_UNREACHABLE (spurious wall rings from over-marked arcs wash out meanwhile).
    /// Default 3.
    pub unreachable_confirm_probes: u32,
    /// The blocked-path guard: paint the wall the front sensor or bumper reports across a
    /// waypoint ahead, and replan return paths (fix). Default true.
    pub blocked_path_guard: bool,
    /// Cycles without moving 0.5 units in an exploring state before the robot stops to look
    /// around in place (stuck guard; 0 disables). Default 60.
    pub stuck_cycles: u32,
    /// The return legs' stuck guard also fires on intermittent contacts: `(window, count)` =
    /// at least `count` bumped cycles among the last `window` (a robot grinding on a wall end
    /// with a contact every 2–3 cycles never makes 8 in a row). `None` = consecutive contacts
    /// only (paper, tuned). `swift`: (20, 4).
    pub contact_guard: Option<(u32, u32)>,
    /// Before giving up on an unreachable-looking target, look from up close at the lattice
    /// walls that close the explored region (`behaviour::second_look`; walls on the lattice
    /// only). Default false; `swift`: true.
    pub second_look: bool,
}

impl Default for GuardConfig {
    fn default() -> Self {
        Self {
            obstacle_limit: 0.4,
            probe_cycles: 24,
            unreachable_confirm_probes: 3,
            blocked_path_guard: true,
            stuck_cycles: 60,
            contact_guard: None,
            second_look: false,
        }
    }
}

/// Ground coverage (fix): the ground sensor fires only within 0.5 of the target centre, and a
/// target need not sit on a maze-cell centre (micromouse: the central post point). Cells
/// within [`Self::radius`] of every robot-centre position are *covered*; once no UNKNOWN cell
/// is left to explore, the nearest uncovered GROUND cell the robot centre can reach (clearance
/// [`Self::goal_clearance_cells`] from WALL) is visited with an unsnapped final waypoint.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct CoverageConfig {
    /// Whether coverage runs. Default true (paper too: a documented fix of a failure).
    pub enabled: bool,
    /// Coverage radius around the robot centre, units (the ground sensor's reach). Default 0.5.
    pub radius: f64,
    /// Clearance (cells) a coverage goal needs from WALL cells, so the robot can stand there
    /// without the front reflex backing it off. Default 3.
    pub goal_clearance_cells: usize,
    /// Clearance (cells) of the path to a coverage goal (the robot radius). Default 2.
    pub path_clearance_cells: usize,
    /// Coverage goals only within 0.25 of a maze-lattice vertex (the corner point of four maze
    /// cells: a micromouse goal area's post-free centre); cell centres are driven over anyway.
    /// False = any uncovered cell: a full sweep of open areas, measured far too slow (the
    /// unreachable-target lab's open 14 × 7 field took > 5000 cycles). Default true.
    pub vertices_only: bool,
    /// Uncovered cells within this many moves are visited *before* unknown cells (open areas
    /// are covered while the robot is there); 0 = coverage only as the last resort. Default 0;
    /// `tuned` 10 (12 was measured worse: see `BENCH.md`).
    pub local_cells: u32,
}

impl Default for CoverageConfig {
    fn default() -> Self {
        Self {
            enabled: true,
            radius: 0.5,
            goal_clearance_cells: 3,
            path_clearance_cells: 2,
            vertices_only: true,
            local_cells: 0,
        }
    }
}

/// One named profile: its name, a one-line summary (CLI help, web picker) and its constants.
#[derive(Debug, Clone, Copy)]
pub struct Profile {
    /// The name [`AgentConfig::profile`] accepts, e.g. `swift`.
    pub name: &'static str,
    /// What the profile is, in one line.
    pub summary: &'static str,
    /// Builds its constants.
    pub build: fn() -> AgentConfig,
}

/// Every profile, the recommended one ([`RECOMMENDED`]) first: the one table that the CLI
/// help, `rato_session::agents::by_name` and the web picker read.
pub const PROFILES: &[Profile] = &[
    Profile {
        name: "swift",
        summary: "recommended: tuned's mapping, planners bounded to what was seen, a smooth \
                  any-angle return at top speed",
        build: AgentConfig::swift,
    },
    Profile {
        name: "paper",
        summary: "the seed paper's author's final code (2016), with its documented failure fixes",
        build: AgentConfig::paper,
    },
    Profile {
        name: "paper-text",
        summary: "paper with the position-correction thresholds printed in the paper",
        build: AgentConfig::paper_text,
    },
    Profile {
        name: "tuned",
        summary: "round-1 improvements: lattice walls and localisation, full power, clearance A*",
        build: AgentConfig::tuned,
    },
];

/// The recommended profile's name (the default of the CLI and the web app).
pub const RECOMMENDED: &str = "swift";

impl AgentConfig {
    /// The seed paper's author's final values (every group's default).
    pub fn paper() -> Self {
        Self {
            name: "paper".into(),
            ..Self::default()
        }
    }

    /// The paper's printed thresholds where they differ from the code (position correction).
    pub fn paper_text() -> Self {
        let mut c = Self::paper();
        c.name = "paper-text".into();
        c.localisation.correction = CorrectionConfig::paper_text();
        c
    }

    /// Improvements beyond the paper: walls only on the maze lattice, lattice localisation,
    /// footprint marking, full forward power (0.15), derivative reset, clearance-aware A*.
    pub fn tuned() -> Self {
        let mut c = Self::paper();
        c.name = "tuned".into();
        c.sensing.raw_mapping_turn_deg = Some(10.0);
        c.mapping.mark_footprint = true;
        c.mapping.wall_lines_only = true;
        c.localisation.lattice = Some(crate::lattice::LatticeConfig::default());
        c.planning.astar_clearance_cells = vec![2, 0];
        c.control.base_speed = 0.15;
        c.control.reset_derivative = true;
        c.control.corner_clearance = Some(0.45);
        c.coverage.local_cells = 10;
        c
    }

    /// The recommended profile (see the crate docs): `tuned`'s mapping and localisation with
    /// planner searches bounded to the observed map, the one-search known-versus-unknown test
    /// and any-angle legs driven by pure pursuit.
    pub fn swift() -> Self {
        let mut c = Self::tuned();
        c.name = "swift".into();
        c.mapping.grow_margin_cells = Some(48);
        c.planning.search_margin_cells = Some(24);
        c.planning.prefer_known_paths = true;
        c.control.pursuit = Some(crate::pursuit::PursuitConfig::default());
        c.control.home_reached = 0.5;
        c.guards.contact_guard = Some((20, 4));
        c.guards.second_look = true;
        c.course.enabled = true;
        c
    }

    /// A named profile (see [`PROFILES`]), or `None` for an unknown name.
    pub fn profile(name: &str) -> Option<Self> {
        PROFILES
            .iter()
            .find(|p| p.name == name)
            .map(|p| (p.build)())
    }

    /// Occupancy cells per maze square (8 by default).
    pub fn cells_per_square(&self) -> f64 {
        self.mapping.square_size * self.mapping.cells_per_unit as f64
    }

    /// Side of one occupancy cell, units (0.25 by default).
    pub fn cell_size(&self) -> f64 {
        1.0 / self.mapping.cells_per_unit.max(1) as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_listed_profile_resolves_and_unknown_does_not() {
        for p in PROFILES {
            let c = AgentConfig::profile(p.name).expect("listed profile");
            assert_eq!(c.name, p.name);
        }
        assert_eq!(PROFILES[0].name, RECOMMENDED);
        assert!(AgentConfig::profile("nope").is_none());
    }

    #[test]
    fn paper_holds_the_final_code_constants() {
        let c = AgentConfig::paper();
        assert_eq!(
            (
                c.control.kp,
                c.control.kd,
                c.control.base_speed,
                c.control.max_speed
            ),
            (0.2, 0.2, 0.13, 0.15)
        );
        assert_eq!(c.sensing.ir_angles_deg, [60.0, 0.0, -60.0, 180.0]);
        assert_eq!(c.cells_per_square(), 8.0);
        assert_eq!(c.localisation.correction.cycles, 4);
        assert_eq!(AgentConfig::paper_text().localisation.correction.cycles, 3);
    }
}
