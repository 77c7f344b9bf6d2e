//! The lab data model: walls as polygons, targets, beacons, and the start grid (spec §6, §7).
//!
//! Parsing and writing the XML (and micromouse text) lives in `rato-sim`; this is the data.

use serde::{Deserialize, Serialize};

use crate::geometry::Point;

/// A CiberRato lab: a `width` × `height` rectangle (origin bottom-left) with polygon walls.
/// The zero-thickness border (0,0)–(width,height) is implicit and not in `walls`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Lab {
    /// The lab's `Name`.
    pub name: String,
    /// Width in lab units (x extent).
    pub width: f64,
    /// Height in lab units (y extent).
    pub height: f64,
    /// Wall polygons, every one with its corners counter-clockwise (row patterns expanded).
    pub walls: Vec<Wall>,
    /// Target areas (discs), in file order; the ground sensor reports their index.
    pub targets: Vec<Target>,
    /// Beacons, in file order.
    pub beacons: Vec<Beacon>,
}

/// A wall: a convex or concave polygon with a height.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Wall {
    /// Wall height (beacon occlusion; 0 marks an iris floor line that neither blocks nor reflects).
    pub height: f64,
    /// Corners in counter-clockwise order (at least 3, or 2 for a degenerate line).
    pub corners: Vec<Point>,
}

/// A target area: a disc on the floor.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Target {
    /// Centre of the area.
    pub center: Point,
    /// Radius in lab units.
    pub radius: f64,
}

/// A beacon: a point light visible above walls lower than itself.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Beacon {
    /// Position.
    pub position: Point,
    /// Height (walls at least this high hide it).
    pub height: f64,
}

/// The start grid: robot start positions, robot 1 first.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Grid {
    /// Start positions; robot k (1-based) starts at `positions[k - 1]`.
    pub positions: Vec<GridPosition>,
}

/// One start position.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct GridPosition {
    /// Start position in lab units.
    pub position: Point,
    /// Start heading in **degrees** (as in the file), CCW from +x.
    pub heading_deg: f64,
}
