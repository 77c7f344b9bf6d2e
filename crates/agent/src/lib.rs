//! `rato-agent`: the seed paper's pathfinder agent for CiberRato (RazerNaga, 2016), rebuilt.
//!
//! It explores an unknown maze until its ground sensor finds the target area, makes sure it
//! knows the best way back (the known-versus-unknown path test), and returns to its start.
//!
//! Depends only on `rato-types` (plus `serde` and `libm`): never on `rato-sim`, so it can see
//! nothing but [`rato_types::Measures`].
#![warn(missing_docs)]

pub mod agent;
pub mod config;

pub use agent::PathfinderAgent;
pub use config::{AgentConfig, CorrectionConfig, PROFILES};
