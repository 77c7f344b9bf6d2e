//! `rato-sim`: the CiberRato simulator's ground truth, re-implemented from the official source
//! (`shared/spec/ciberrato.md`).
//!
//! - [`format`]: Lab / Grid / Parameters XML and micromouse text, parsed from `&str` into
//!   `rato-types` values with located diagnostics, and written back.
//! - [`world`]: robots, motors, collisions, sensors with seeded noise, scoring.
//! - [`course`]: the course challenges' reference maps (`mapping.out`, `planning.out`) and
//!   the official offline mapping / planning scorers.
//! - [`validate`] and [`generate`]: maze validation and random maze generation (editor support);
//!   [`edit`]: the maze editor's lattice model, undo / redo and share codes.
//!
//! Must not depend on any agent, renderer, WASM or wgpu crate; it depends on `rato-types`.
//! No wall-clock time, no global RNG: one seed reproduces a run bit for bit (native and WASM;
//! transcendental functions come from `libm` so both targets round alike).
#![warn(missing_docs)]

pub mod course;
pub mod edit;
pub mod format;
pub mod generate;
pub mod validate;
pub mod world;

pub use world::{
    shortest_disc_path, PathGraph, RegisterError, RobotId, RobotState, RobotStats, RobotTruth,
    ShortestPath, SimState, Simulator,
};
