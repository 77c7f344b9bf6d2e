//! Edit operations and the undo / redo history of the editor.

use rato_types::{Beacon, GridPosition, Point, Target};
use serde::{Deserialize, Serialize};

use super::lattice::{Edge, WALL_HEIGHT};
use super::maze::{EditMaze, MAX_STARTS};

/// Undo steps kept; older ones are dropped.
pub const HISTORY_LIMIT: usize = 200;

/// One edit. Positions are in lab units and are clamped into the lab; headings in degrees.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "op", rename_all = "snake_case")]
pub enum Op {
    /// Puts or removes the wall on a lattice segment.
    SetWall {
        /// The segment.
        edge: Edge,
        /// Wall present afterwards.
        on: bool,
    },
    /// Flips a lattice segment.
    ToggleWall {
        /// The segment.
        edge: Edge,
    },
    /// Moves target `index` (and a beacon standing on it); with no targets, places one.
    MoveTarget {
        /// Target index (0 for the editor's target).
        index: usize,
        /// New centre.
        to: Point,
    },
    /// Sets the radius of target `index` (must be positive and finite).
    SetTargetRadius {
        /// Target index.
        index: usize,
        /// New radius in units.
        radius: f64,
    },
    /// Adds a start position (at most [`MAX_STARTS`]).
    AddStart {
        /// Position.
        at: Point,
        /// Heading in degrees.
        heading_deg: f64,
    },
    /// Moves start `index`.
    MoveStart {
        /// Start index (robot index − 1).
        index: usize,
        /// New position.
        to: Point,
    },
    /// Sets the heading of start `index`, normalised to (−180, 180].
    SetHeading {
        /// Start index.
        index: usize,
        /// Heading in degrees.
        heading_deg: f64,
    },
    /// Removes start `index` (later robots move up).
    RemoveStart {
        /// Start index.
        index: usize,
    },
    /// Resizes the lab to `cols` × `rows` cells (see [`EditMaze::resize`]).
    Resize {
        /// Cells across.
        cols: usize,
        /// Cells up.
        rows: usize,
    },
    /// Removes every wall (lattice and extra); starts and targets stay.
    Clear,
    /// Renames the maze.
    Rename {
        /// New name.
        name: String,
    },
    /// Replaces the whole maze (generate, import, open from the library).
    Replace {
        /// The new maze.
        maze: Box<EditMaze>,
    },
}

/// Why an edit was refused (the maze is unchanged).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error, Serialize, Deserialize)]
pub enum EditError {
    /// A number was NaN or infinite, or a radius not positive.
    #[error("{0} must be a finite number (and a radius positive)")]
    BadNumber(&'static str),
    /// The segment is on the border or outside the lattice.
    #[error("there is no interior wall segment there")]
    NotInterior,
    /// Already [`MAX_STARTS`] starts.
    #[error("at most {MAX_STARTS} start positions")]
    TooManyStarts,
    /// No start with that index.
    #[error("there is no start {0}")]
    NoSuchStart(usize),
    /// No target with that index.
    #[error("there is no target {0}")]
    NoSuchTarget(usize),
}

fn finite(p: Point, what: &'static str) -> Result<(), EditError> {
    (p.x.is_finite() && p.y.is_finite())
        .then_some(())
        .ok_or(EditError::BadNumber(what))
}

fn clamp_into(m: &EditMaze, p: Point) -> Point {
    Point::new(
        p.x.clamp(0.0, m.width.max(0.0)),
        p.y.clamp(0.0, m.height.max(0.0)),
    )
}

/// Normalises degrees to (−180, 180].
pub fn normalise_deg(d: f64) -> f64 {
    let r = d.rem_euclid(360.0);
    if r > 180.0 {
        r - 360.0
    } else {
        r
    }
}

impl Op {
    /// Applies the edit to `m`, or refuses it with `m` unchanged.
    pub fn apply(self, m: &mut EditMaze) -> Result<(), EditError> {
        match self {
            Op::SetWall { edge, on } => m
                .lattice
                .set(edge, on)
                .then_some(())
                .ok_or(EditError::NotInterior)?,
            Op::ToggleWall { edge } => {
                let on = !m.lattice.wall(edge);
                m.lattice
                    .set(edge, on)
                    .then_some(())
                    .ok_or(EditError::NotInterior)?
            }
            Op::MoveTarget { index, to } => {
                finite(to, "the target position")?;
                let to = clamp_into(m, to);
                if m.targets.is_empty() && index == 0 {
                    m.targets.push(Target {
                        center: to,
                        radius: 1.0,
                    });
                    m.beacons.push(Beacon {
                        position: to,
                        height: WALL_HEIGHT,
                    });
                } else if !m.move_target(index, to) {
                    return Err(EditError::NoSuchTarget(index));
                }
            }
            Op::SetTargetRadius { index, radius } => {
                if !(radius.is_finite() && radius > 0.0) {
                    return Err(EditError::BadNumber("the target radius"));
                }
                m.targets
                    .get_mut(index)
                    .ok_or(EditError::NoSuchTarget(index))?
                    .radius = radius;
            }
            Op::AddStart { at, heading_deg } => {
                finite(at, "the start position")?;
                if !heading_deg.is_finite() {
                    return Err(EditError::BadNumber("the heading"));
                }
                if m.starts.len() >= MAX_STARTS {
                    return Err(EditError::TooManyStarts);
                }
                let position = clamp_into(m, at);
                m.starts.push(GridPosition {
                    position,
                    heading_deg: normalise_deg(heading_deg),
                });
            }
            Op::MoveStart { index, to } => {
                finite(to, "the start position")?;
                let to = clamp_into(m, to);
                m.starts
                    .get_mut(index)
                    .ok_or(EditError::NoSuchStart(index))?
                    .position = to;
            }
            Op::SetHeading { index, heading_deg } => {
                if !heading_deg.is_finite() {
                    return Err(EditError::BadNumber("the heading"));
                }
                m.starts
                    .get_mut(index)
                    .ok_or(EditError::NoSuchStart(index))?
                    .heading_deg = normalise_deg(heading_deg);
            }
            Op::RemoveStart { index } => {
                if index >= m.starts.len() {
                    return Err(EditError::NoSuchStart(index));
                }
                m.starts.remove(index);
            }
            Op::Resize { cols, rows } => m.resize(cols, rows),
            Op::Clear => {
                m.lattice.clear();
                m.extra_walls.clear();
            }
            Op::Rename { name } => m.name = name,
            Op::Replace { maze } => *m = *maze,
        }
        Ok(())
    }
}

/// The maze being edited with its undo / redo history. A gesture (a drag) between
/// [`begin`](Self::begin) and [`end`](Self::end) is one undo step.
#[derive(Debug, Clone)]
pub struct Editor {
    maze: EditMaze,
    undo: Vec<EditMaze>,
    redo: Vec<EditMaze>,
    gesture: Option<bool>,
}

impl Editor {
    /// An editor on `maze`, with an empty history.
    pub fn new(maze: EditMaze) -> Self {
        Editor {
            maze,
            undo: Vec::new(),
            redo: Vec::new(),
            gesture: None,
        }
    }

    /// The current maze.
    pub fn maze(&self) -> &EditMaze {
        &self.maze
    }

    /// Applies an edit. `Ok(true)` if the maze changed (one undo step, or part of the open
    /// gesture), `Ok(false)` if it was already so; on error nothing changes.
    pub fn apply(&mut self, op: Op) -> Result<bool, EditError> {
        let mut next = self.maze.clone();
        op.apply(&mut next)?;
        if next == self.maze {
            return Ok(false);
        }
        let previous = std::mem::replace(&mut self.maze, next);
        if self.gesture != Some(true) {
            self.undo.push(previous);
            if self.undo.len() > HISTORY_LIMIT {
                self.undo.remove(0);
            }
            if self.gesture.is_some() {
                self.gesture = Some(true);
            }
        }
        self.redo.clear();
        Ok(true)
    }

    /// Starts a gesture: the edits until [`end`](Self::end) undo as one.
    pub fn begin(&mut self) {
        self.gesture = Some(false);
    }

    /// Ends the gesture.
    pub fn end(&mut self) {
        self.gesture = None;
    }

    /// Undoes one step; false when there is nothing to undo.
    pub fn undo(&mut self) -> bool {
        self.gesture = None;
        match self.undo.pop() {
            Some(m) => {
                self.redo.push(std::mem::replace(&mut self.maze, m));
                true
            }
            None => false,
        }
    }

    /// Redoes one step; false when there is nothing to redo.
    pub fn redo(&mut self) -> bool {
        self.gesture = None;
        match self.redo.pop() {
            Some(m) => {
                self.undo.push(std::mem::replace(&mut self.maze, m));
                true
            }
            None => false,
        }
    }

    /// Steps available to undo.
    pub fn undo_len(&self) -> usize {
        self.undo.len()
    }

    /// Steps available to redo.
    pub fn redo_len(&self) -> usize {
        self.redo.len()
    }
}
