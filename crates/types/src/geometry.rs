//! Plain geometry shared by every crate: points and poses in the lab frame.

use serde::{Deserialize, Serialize};

/// A point (or vector) in the lab frame, in lab units.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Point {
    /// East coordinate.
    pub x: f64,
    /// North coordinate.
    pub y: f64,
}

impl Point {
    /// A point from its coordinates.
    pub const fn new(x: f64, y: f64) -> Self {
        Self { x, y }
    }

    /// Euclidean distance to `other`.
    pub fn distance(self, other: Point) -> f64 {
        ((self.x - other.x).powi(2) + (self.y - other.y).powi(2)).sqrt()
    }
}

/// A robot pose: position in lab units and heading in radians (CCW from +x, in (−π, π]).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Pose {
    /// East coordinate of the robot centre.
    pub x: f64,
    /// North coordinate of the robot centre.
    pub y: f64,
    /// Heading in radians, counter-clockwise from +x.
    pub heading: f64,
}

impl Pose {
    /// A pose from its parts (heading in radians).
    pub const fn new(x: f64, y: f64, heading: f64) -> Self {
        Self { x, y, heading }
    }

    /// The position part.
    pub const fn position(self) -> Point {
        Point::new(self.x, self.y)
    }
}
