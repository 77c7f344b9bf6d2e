//! The render `Frame`: one snapshot of a session for renderers and panels. Drawing a frame never
//! changes the session.

use serde::{Deserialize, Serialize};

use crate::debug::OccupancyView;
use crate::draw::DrawShape;
use crate::geometry::{Point, Pose};
use crate::lab::Lab;

/// A snapshot of everything a renderer may draw. Built by `rato-session`, drawn by `rato-render`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Frame {
    /// Current cycle.
    pub cycle: u32,
    /// The lab (walls, targets, beacons).
    pub lab: Lab,
    /// Start positions of the grid.
    pub starts: Vec<Pose>,
    /// Robots, robot 1 first.
    pub robots: Vec<RobotView>,
    /// The first agent's occupancy map, if it has one.
    pub occupancy: Option<OccupancyView>,
    /// Planned paths of the first agent (none once its run is over: they would be stale), and
    /// the ground-truth shortest disc path from start 1 to the first target.
    pub paths: Vec<PathView>,
    /// The first agent's current goal: the end of the path it is following (the cell it is
    /// exploring towards, the target, or home), while it has one.
    pub goal: Option<Point>,
    /// What user agents drew (lab frame), robot 1's shapes first.
    #[serde(default)]
    pub drawing: Vec<DrawShape>,
    /// The course challenge of robot 1 (scoring modes 2 and 3): the reference map and the
    /// agent's own map or path, as the scorer aligns them.
    #[serde(default)]
    pub course: Option<CourseView>,
}

/// One character of a course map (`mapping.out` / `planning.out` / an agent's map), placed
/// in the lab: a character is one lab unit square (a maze cell of 2 units is two characters).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CourseChar {
    /// The centre of the character's square, lab frame.
    pub at: Point,
    /// The character (`X`, `|`, `-`, `I` or a target digit).
    pub ch: u8,
    /// An agent's character that differs from the reference at the scorer's best shift.
    pub mismatch: bool,
}

/// Robot 1's course challenge as drawn: the reference the simulator built at Time 0 and the
/// agent's own map (mode 2) laid on it at the mapping scorer's best shift, or its path (mode 3).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct CourseView {
    /// The reference's non-space characters.
    pub reference: Vec<CourseChar>,
    /// The agent's map's non-space characters (mode 2), each marked when it mismatches.
    pub agent: Vec<CourseChar>,
    /// The agent's path file's points (mode 3), lab frame, from the start back to it.
    pub path: Vec<Point>,
}

/// One robot as drawn.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RobotView {
    /// True pose (simulator ground truth).
    pub pose: Pose,
    /// The agent's estimated pose, if it reports one.
    pub estimated: Option<Pose>,
    /// Collided in the last cycle.
    pub collided: bool,
    /// IR sensor angles in radians relative to the heading.
    pub ir_angles: Vec<f64>,
    /// Last IR readings (1/d).
    pub ir_values: Vec<f64>,
    /// Recent true positions, oldest first.
    pub trail: Vec<Point>,
}

/// Which planned path a polyline is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum PathKind {
    /// Flood-fill exploration path (drawn red).
    Exploration,
    /// A* over known cells (orange).
    Known,
    /// A* over known + unknown cells (purple).
    Unknown,
    /// Return path (green).
    Return,
    /// Shortest disc path from the simulator (validation / editor).
    Shortest,
}

/// A polyline of one kind.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PathView {
    /// Which path.
    pub kind: PathKind,
    /// Its points, in lab units.
    pub points: Vec<Point>,
}
