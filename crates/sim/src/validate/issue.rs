//! The validation report: every problem at once, each with a location, plus the disc paths.

use rato_types::Point;
use serde::{Deserialize, Serialize};

use super::disc_path::DiscPath;

/// How bad a problem is. Only errors block a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Severity {
    /// The maze cannot be run as it is.
    Error,
    /// Runnable, but probably not what the author meant.
    Warning,
}

/// The maze element a problem is about. Indices are 0-based; messages count from 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "kind", content = "index", rename_all = "snake_case")]
pub enum Subject {
    /// The lab as a whole (its size, its lack of starts or targets).
    Lab,
    /// `grid.positions[i]`: robot i + 1's start.
    Start(usize),
    /// `lab.targets[i]`.
    Target(usize),
    /// `lab.walls[i]`.
    Wall(usize),
    /// The zero-thickness lab border.
    Border,
}

impl Subject {
    /// A human name: "start 1", "target 1", "wall 3", "the lab border", "the lab".
    pub fn name(self) -> String {
        match self {
            Subject::Lab => "the lab".to_string(),
            Subject::Start(i) => format!("start {}", i + 1),
            Subject::Target(i) => format!("target {}", i + 1),
            Subject::Wall(i) => format!("wall {}", i + 1),
            Subject::Border => "the lab border".to_string(),
        }
    }
}

/// What is wrong.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IssueCode {
    /// Width or height not positive and finite.
    BadLabSize,
    /// A coordinate, heading or radius is NaN or infinite.
    NotFinite,
    /// The grid has no start position.
    NoStart,
    /// The lab has no target.
    NoTarget,
    /// A start or target centre lies outside the lab rectangle.
    OutsideLab,
    /// A start or target centre lies inside a wall polygon.
    InsideWall,
    /// A start or target centre is closer than the robot radius to a wall or the border.
    TooCloseToWall,
    /// A target radius is not larger than the robot radius: the ground sensor never fires.
    TargetTooSmall,
    /// No collision-free path for the robot disc from a start to a target.
    Unreachable,
    /// Two starts closer than a robot diameter: the robots overlap at the start.
    StartsOverlap,
    /// A start lies inside a target area: the target is found at once.
    StartInTarget,
}

/// One problem, located.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Issue {
    /// Error (blocks a run) or warning.
    pub severity: Severity,
    /// What is wrong.
    pub code: IssueCode,
    /// The element the problem is about.
    pub subject: Subject,
    /// The other element involved (the wall that is too close, the unreachable target, …).
    pub related: Option<Subject>,
    /// Where, in lab coordinates (the start or target centre, or the closest approach).
    pub at: Point,
    /// A complete human sentence, with coordinates in lab units.
    pub message: String,
}

/// The shortest robot path from one start to one target.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StartPath {
    /// Index into `grid.positions`.
    pub start: usize,
    /// Index into `lab.targets`.
    pub target: usize,
    /// The path (start first) and its length in lab units.
    pub path: DiscPath,
}

/// The result of validating a maze.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Report {
    /// Every problem found, errors and warnings, in a stable order (lab, starts, targets,
    /// reachability).
    pub issues: Vec<Issue>,
    /// One path per reachable (start, target) pair.
    pub paths: Vec<StartPath>,
    /// Sample step of the path search in lab units (its accuracy; see `disc_path`).
    pub resolution: f64,
}

impl Report {
    /// True when no issue is an error: a run may start.
    pub fn is_valid(&self) -> bool {
        !self.issues.iter().any(|i| i.severity == Severity::Error)
    }

    /// The errors only.
    pub fn errors(&self) -> impl Iterator<Item = &Issue> {
        self.issues.iter().filter(|i| i.severity == Severity::Error)
    }

    /// The path from `start` to `target`, if that pair is reachable.
    pub fn path(&self, start: usize, target: usize) -> Option<&DiscPath> {
        self.paths
            .iter()
            .find(|p| p.start == start && p.target == target)
            .map(|p| &p.path)
    }
}

/// A maze that must not be run, with every error.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the maze cannot be run: {}", .0.errors().map(|i| i.message.as_str()).collect::<Vec<_>>().join("; "))]
pub struct InvalidMaze(pub Report);

/// Formats a point as "(x, y)" with two decimals.
pub(crate) fn at(p: Point) -> String {
    format!("({:.2}, {:.2})", p.x, p.y)
}
