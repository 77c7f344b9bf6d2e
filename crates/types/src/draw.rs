//! Debug drawing of user agents (the browser's JavaScript and Python agents): cells, polylines
//! and labels an agent draws in its own frame, kept by the session and drawn as one more layer.

use serde::{Deserialize, Serialize};

use crate::geometry::Point;

/// One drawn shape. Coordinates are in the frame they were given in: the agent's own frame in
/// a [`DrawCommand`], the lab frame in a [`crate::Frame`]. Externally tagged (`{"cell": {…}}`):
/// the render frame travels as postcard, which has no internally tagged enums.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DrawShape {
    /// A maze cell (2 × 2 units) centred at `(x, y)` units, filled with `color`.
    Cell {
        /// Cell centre, east.
        x: f64,
        /// Cell centre, north.
        y: f64,
        /// sRGB + straight alpha bytes.
        color: [u8; 4],
    },
    /// A polyline through `points`.
    Line {
        /// At least two points.
        points: Vec<Point>,
        /// sRGB + straight alpha bytes.
        color: [u8; 4],
    },
    /// A label whose text starts at `(x, y)`.
    Text {
        /// Anchor, east.
        x: f64,
        /// Anchor, north.
        y: f64,
        /// At most [`MAX_TEXT_CHARS`] characters.
        text: String,
        /// sRGB + straight alpha bytes.
        color: [u8; 4],
    },
}

/// One drawing command of a user agent: add a shape (`{"add": {"cell": {…}}}`), or clear
/// everything it drew (`"clear"`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DrawCommand {
    /// Add a shape (agent frame).
    Add(DrawShape),
    /// Remove every shape of this agent.
    Clear,
}

/// Most shapes one agent may keep at a time (older ones are refused, not silently dropped).
pub const MAX_SHAPES: usize = 20_000;
/// Most points of one polyline.
pub const MAX_LINE_POINTS: usize = 10_000;
/// Most characters of one label.
pub const MAX_TEXT_CHARS: usize = 200;

impl DrawShape {
    /// Why this shape cannot be drawn (non-finite coordinates, too many points, …), if it cannot.
    pub fn problem(&self) -> Option<String> {
        let finite = |x: f64, y: f64| x.is_finite() && y.is_finite();
        match self {
            DrawShape::Cell { x, y, .. } if !finite(*x, *y) => Some(format!(
                "draw.cell: coordinates must be finite numbers, got ({x}, {y})"
            )),
            DrawShape::Text { x, y, .. } if !finite(*x, *y) => Some(format!(
                "draw.text: coordinates must be finite numbers, got ({x}, {y})"
            )),
            DrawShape::Text { text, .. } if text.chars().count() > MAX_TEXT_CHARS => Some(format!(
                "draw.text: at most {MAX_TEXT_CHARS} characters, got {}",
                text.chars().count()
            )),
            DrawShape::Line { points, .. } if points.len() < 2 => Some(format!(
                "draw.line: needs at least two points, got {}",
                points.len()
            )),
            DrawShape::Line { points, .. } if points.len() > MAX_LINE_POINTS => Some(format!(
                "draw.line: at most {MAX_LINE_POINTS} points, got {}",
                points.len()
            )),
            DrawShape::Line { points, .. } if points.iter().any(|p| !finite(p.x, p.y)) => {
                Some("draw.line: every point must have finite coordinates".to_string())
            }
            _ => None,
        }
    }

    /// The same shape moved by `(dx, dy)` (the agent frame is the lab frame shifted to the
    /// robot's start: compass headings are absolute).
    pub fn shifted(&self, dx: f64, dy: f64) -> DrawShape {
        match self {
            DrawShape::Cell { x, y, color } => DrawShape::Cell {
                x: x + dx,
                y: y + dy,
                color: *color,
            },
            DrawShape::Line { points, color } => DrawShape::Line {
                points: points
                    .iter()
                    .map(|p| Point::new(p.x + dx, p.y + dy))
                    .collect(),
                color: *color,
            },
            DrawShape::Text { x, y, text, color } => DrawShape::Text {
                x: x + dx,
                y: y + dy,
                text: text.clone(),
                color: *color,
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn problems_are_named_and_shift_moves_every_point() {
        let red = [255, 0, 0, 255];
        assert!(DrawShape::Cell {
            x: f64::NAN,
            y: 0.0,
            color: red
        }
        .problem()
        .is_some_and(|p| p.contains("draw.cell")));
        let one = DrawShape::Line {
            points: vec![Point::new(0.0, 0.0)],
            color: red,
        };
        assert!(one.problem().is_some_and(|p| p.contains("two points")));
        let long = DrawShape::Text {
            x: 0.0,
            y: 0.0,
            text: "x".repeat(201),
            color: red,
        };
        assert!(long.problem().is_some());
        let line = DrawShape::Line {
            points: vec![Point::new(0.0, 0.0), Point::new(1.0, 2.0)],
            color: red,
        };
        assert_eq!(line.problem(), None);
        assert_eq!(
            line.shifted(3.0, 4.0),
            DrawShape::Line {
                points: vec![Point::new(3.0, 4.0), Point::new(4.0, 6.0)],
                color: red
            }
        );
    }
}
