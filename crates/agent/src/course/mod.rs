//! The Aveiro course challenges (spec §9.4, §9.5), as options of the pathfinder
//! ([`crate::config::CourseConfig`]): in scoring mode 2 (C2 mapping) it explores until nothing
//! reachable is left unknown and hands in its own map ([`map`]); in scoring mode 3 (C3/C4
//! planning) it also notes the cell of every target its ground sensor reports, then computes
//! the shortest closed tour from the start through all of them on its own map ([`tour`]),
//! drives it and hands in the path file. In scoring mode 1 (C1 control) it drives laps of
//! the simulator's control loop — the right-hand rule from the start, first move east —
//! deciding each next cell on its own map ([`laps`]). Without a compass (C1, C5) the heading
//! is integrated and kept by wall alignment ([`heading`]). The behaviour states are in
//! `behaviour::course`; everything here is pure and built from the agent's belief only.

pub mod heading;
pub mod laps;
pub mod map;
pub mod tour;

use std::collections::{BTreeMap, BTreeSet};

use rato_types::{CourseOutput, Point};

use crate::behaviour::Search;
use crate::config::AgentConfig;
use crate::occupancy::OccupancyGrid;

pub use map::{agent_map, AgentMap};
pub use tour::{shortest_tour, Tour};

/// Which challenge the agent takes part in, from the simulator's scoring mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Challenge {
    /// C1, scoring mode 1: laps of the control loop, no collision.
    Control,
    /// C2, scoring mode 2: map every reachable cell.
    Mapping,
    /// C3 / C4, scoring mode 3: find the targets and the shortest closed tour through them.
    Planning,
}

impl Challenge {
    /// The challenge of `scoring_mode`, when the profile takes part (`None` otherwise).
    pub fn of(config: &AgentConfig, scoring_mode: u32) -> Option<Self> {
        if !config.course.enabled {
            return None;
        }
        match scoring_mode {
            1 => Some(Challenge::Control),
            2 => Some(Challenge::Mapping),
            3 => Some(Challenge::Planning),
            _ => None,
        }
    }
}

/// A course run's own data, carried by the course behaviour states.
#[derive(Debug, Clone)]
pub struct CourseRun {
    /// The challenge.
    pub challenge: Challenge,
    /// The exploration's data (the EXPLORING_OBJECTIVE machinery is reused as it is).
    pub search: Search,
    /// The profile's constants with ground coverage off (the course targets fill a whole
    /// maze cell, so driving over cell centres finds them).
    pub explore_config: AgentConfig,
    /// Ground-sensor reports: (target index, maze cell i, j) → cycles seen there.
    pub votes: BTreeMap<(i32, i64, i64), u32>,
    /// Maze cells whose centre the robot has passed within [`VISIT_RADIUS`] (the ground sensor
    /// has seen them: a course target fills its cell).
    pub visited: BTreeSet<(i64, i64)>,
    /// The cell being driven to after exploration, the cycle the leg began and its budget.
    pub leg: Option<((i64, i64), u32, u32)>,
    /// The map, once exploration is over.
    pub map: Option<AgentMap>,
    /// The tour, once computed (planning).
    pub tour: Option<Tour>,
    /// The lap being driven (control).
    pub lap: laps::Lap,
}

impl CourseRun {
    /// A run of `challenge` by an agent with constants `config`.
    pub fn new(challenge: Challenge, config: &AgentConfig) -> Self {
        let mut explore_config = config.clone();
        explore_config.coverage.enabled = false;
        Self {
            challenge,
            search: Search::default(),
            explore_config,
            votes: BTreeMap::new(),
            visited: BTreeSet::new(),
            leg: None,
            map: None,
            tour: None,
            lap: laps::Lap::default(),
        }
    }

    /// Notes a ground-sensor report of target `index` with the robot at `robot`.
    pub fn saw_target(&mut self, index: i32, robot: Point, square: f64) {
        let cell = maze_cell(robot, square);
        *self.votes.entry((index, cell.0, cell.1)).or_default() += 1;
    }

    /// Notes the maze cell the robot at `robot` stands in, if it is near its centre.
    pub fn passed(&mut self, robot: Point, square: f64) {
        let cell = maze_cell(robot, square);
        let centre = Point::new(cell.0 as f64 * square, cell.1 as f64 * square);
        if robot.distance(centre) <= VISIT_RADIUS {
            self.visited.insert(cell);
        }
    }

    /// The free cells of `map` the robot has not passed over, in row-major order.
    pub fn unvisited(&self, map: &AgentMap) -> Vec<(i64, i64)> {
        let (cx, cy) = map.centre();
        let mut out = Vec::new();
        for ly in (cy % 2..map.height as i64).step_by(2) {
            for lx in (cx % 2..map.width as i64).step_by(2) {
                let cell = ((lx - cx) / 2, (ly - cy) / 2);
                if matches!(map.get(lx, ly), Some(b'X' | b'I')) && !self.visited.contains(&cell) {
                    out.push(cell);
                }
            }
        }
        out
    }

    /// Each reported target's cell (the one it was reported from most often), by index.
    pub fn targets(&self) -> Vec<(i64, i64)> {
        let mut best: BTreeMap<i32, ((i64, i64), u32)> = BTreeMap::new();
        for (&(k, i, j), &n) in &self.votes {
            let e = best.entry(k).or_insert(((i, j), 0));
            if n > e.1 {
                *e = ((i, j), n);
            }
        }
        best.values().map(|&(c, _)| c).collect()
    }
}

/// A maze cell counts as passed over when the robot centre comes this close to its centre
/// (units; the course targets have radius 1, the ground sensor fires inside).
pub const VISIT_RADIUS: f64 = 0.6;

/// The maze cell (i, j) relative to the start of a point of the agent frame.
pub fn maze_cell(p: Point, square: f64) -> (i64, i64) {
    (
        libm::round(p.x / square) as i64,
        libm::round(p.y / square) as i64,
    )
}

/// The agent's map now: the final one once exploration is over, else read off the grid.
pub fn current_map(run: Option<&CourseRun>, grid: &OccupancyGrid, c: &AgentConfig) -> AgentMap {
    match run.and_then(|r| r.map.clone()) {
        Some(m) => m,
        None => agent_map(
            grid,
            c.mapping.square_size,
            c.course.map_width,
            c.course.map_height,
        ),
    }
}

/// What the agent hands in for `challenge` now ([`rato_types::Agent::course_output`]): the
/// map; or the tour's path file (before the tour is computed, the best tour through the
/// targets found so far on the map so far).
pub fn output(
    challenge: Challenge,
    run: Option<&CourseRun>,
    grid: &OccupancyGrid,
    c: &AgentConfig,
) -> CourseOutput {
    let square = c.mapping.square_size;
    match challenge {
        // C1 is scored in the simulator: nothing to hand in.
        Challenge::Control => CourseOutput::default(),
        Challenge::Mapping => CourseOutput {
            map: Some(current_map(run, grid, c).text()),
            path: None,
        },
        Challenge::Planning => {
            let path = match run.and_then(|r| r.tour.as_ref()) {
                Some(t) => t.path_text(square),
                None => {
                    let targets = run.map(CourseRun::targets).unwrap_or_default();
                    shortest_tour(&current_map(run, grid, c), &targets).path_text(square)
                }
            };
            CourseOutput {
                map: None,
                path: Some(path),
            }
        }
    }
}
