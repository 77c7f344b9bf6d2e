//! The agent's read-only debug view: what it believes, for renderers, panels and tests.

use serde::{Deserialize, Serialize};

use crate::geometry::{Point, Pose};

/// State of one occupancy-map cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[repr(u8)]
pub enum CellState {
    /// Never observed.
    #[default]
    Unknown = 0,
    /// Observed free.
    Ground = 1,
    /// Observed wall.
    Wall = 2,
}

/// A snapshot of the agent's occupancy grid (agent frame until [`AgentDebug::shifted`]).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct OccupancyView {
    /// Lab coordinates of the grid's bottom-left corner (cell (0, 0)'s corner).
    pub origin: Point,
    /// Side of one cell in lab units (0.25 for the seed agent: 4 cells per unit).
    pub cell_size: f64,
    /// Columns (x).
    pub width: usize,
    /// Rows (y).
    pub height: usize,
    /// `width * height` cell states, row-major from the bottom row (index = y * width + x).
    pub cells: Vec<CellState>,
}

/// Everything an agent exposes for observation. All positions are the agent's own estimates in
/// its own frame (its start at the origin, the lab's axes); [`AgentDebug::shifted`] moves them
/// into the lab frame.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct AgentDebug {
    /// Name of the current state, e.g. `EXPLORING_OBJECTIVE`.
    pub state: String,
    /// Names of all states of this agent, in display order.
    pub states: Vec<String>,
    /// Estimated pose.
    pub estimated_pose: Pose,
    /// The occupancy map.
    pub occupancy: Option<OccupancyView>,
    /// Flood-fill path to the nearest unknown cell (exploration).
    pub exploration_path: Vec<Point>,
    /// A* path over known free cells.
    pub known_path: Vec<Point>,
    /// A* path over known free + unknown cells (optimistic).
    pub unknown_path: Vec<Point>,
    /// Planned return path.
    pub return_path: Vec<Point>,
    /// Believed target position, once found.
    pub target: Option<Point>,
    /// Start position.
    pub start: Option<Point>,
    /// Why the agent last replanned.
    pub last_replan_reason: String,
}

/// A cheap per-cycle status of an agent, for event traces and panels (no map, no paths).
///
/// The session asks for it every cycle, so an agent with a large map should override
/// [`crate::Agent::status`] instead of relying on the default, which clones [`AgentDebug`].
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct AgentStatus {
    /// Name of the current state, e.g. `EXPLORING_OBJECTIVE`.
    pub state: String,
    /// Estimated pose (agent frame until [`AgentStatus::shifted`]), if the agent keeps one.
    pub estimated_pose: Option<Pose>,
    /// How many times the agent has replanned so far (0 if it does not count).
    pub replans: u64,
    /// Why the agent last replanned (empty if never or not tracked).
    pub last_replan_reason: String,
}

fn shift(p: Point, by: Point) -> Point {
    Point::new(p.x + by.x, p.y + by.y)
}

fn shift_pose(p: Pose, by: Point) -> Pose {
    Pose::new(p.x + by.x, p.y + by.y, p.heading)
}

impl AgentDebug {
    /// The view moved from the agent's frame into the lab frame, the agent's start lying at
    /// `by` (the heading needs no turn: the compass gives the agent the lab's axes).
    pub fn shifted(mut self, by: Point) -> Self {
        self.estimated_pose = shift_pose(self.estimated_pose, by);
        if let Some(o) = self.occupancy.as_mut() {
            o.origin = shift(o.origin, by);
        }
        for path in [
            &mut self.exploration_path,
            &mut self.known_path,
            &mut self.unknown_path,
            &mut self.return_path,
        ] {
            for p in path.iter_mut() {
                *p = shift(*p, by);
            }
        }
        self.target = self.target.map(|t| shift(t, by));
        self.start = self.start.map(|s| shift(s, by));
        self
    }
}

impl AgentStatus {
    /// The status moved from the agent's frame into the lab frame (see [`AgentDebug::shifted`]).
    pub fn shifted(mut self, by: Point) -> Self {
        self.estimated_pose = self.estimated_pose.map(|p| shift_pose(p, by));
        self
    }
}

impl From<&AgentDebug> for AgentStatus {
    fn from(d: &AgentDebug) -> Self {
        Self {
            state: d.state.clone(),
            estimated_pose: Some(d.estimated_pose),
            replans: 0,
            last_replan_reason: d.last_replan_reason.clone(),
        }
    }
}
