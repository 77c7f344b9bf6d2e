//! `rato-types`: the shared vocabulary of RatoLab.
//!
//! It holds CiberRato's own agent contract — the per-cycle [`Measures`] an agent receives and
//! the [`Actions`] it returns — plus the simulation [`SimParams`], the lab data model
//! ([`Lab`], [`Grid`]), plain geometry ([`Point`], [`Pose`]), the [`Agent`] trait, the agent's
//! read-only [`AgentDebug`] view and the render [`Frame`].
//!
//! Must not depend on anything but `serde`: every other crate depends on this one.
//!
//! Conventions (exactly CiberRato's): lengths in robot diameters (the robot is a disc of
//! diameter 1); lab frame with origin bottom-left, x east, y north; headings in radians,
//! counter-clockwise from +x, in (−π, π] internally and degrees in files and messages; time in
//! cycles (50 ms each by default).
#![warn(missing_docs)]

pub mod actions;
pub mod agent;
pub mod debug;
pub mod draw;
pub mod frame;
pub mod geometry;
pub mod lab;
pub mod measures;
pub mod params;

pub use actions::Actions;
pub use agent::{Agent, CourseOutput, RobotSpec};
pub use debug::{AgentDebug, AgentStatus, CellState, OccupancyView};
pub use draw::{DrawCommand, DrawShape};
pub use frame::{CourseChar, CourseView, Frame, PathKind, PathView, RobotView};
pub use geometry::{Point, Pose};
pub use lab::{Beacon, Grid, GridPosition, Lab, Target, Wall};
pub use measures::{BeaconReading, Buttons, Leds, Measures, Message, ScoreReading};
pub use params::SimParams;

/// Robot radius, in lab units (the robot diameter is the unit of length).
pub const ROBOT_RADIUS: f64 = 0.5;
/// Maximum absolute motor power; commanded powers are clamped to ±this (units per cycle).
pub const MAX_MOTOR_POWER: f64 = 0.15;
/// Number of IR obstacle sensors on a CiberRato robot.
pub const NUM_IR_SENSORS: usize = 4;
/// Side of one maze cell of a row-pattern lab, in lab units.
pub const MAZE_CELL_SIZE: f64 = 2.0;
