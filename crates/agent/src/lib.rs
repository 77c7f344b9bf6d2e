//! `rato-agent`: the seed paper's pathfinder agent for CiberRato (RazerNaga, 2016), rebuilt.
//!
//! It explores an unknown maze until its ground sensor finds the target area, makes sure it
//! knows the best way back (the known-versus-unknown path test), and returns to its start.
//!
//! Module map: [`config`] (every constant, named profiles), [`sensing`] (IR mean filters),
//! [`pose`] (motor-model dead reckoning on the compass heading), [`occupancy`] and [`mapping`]
//! (the evidence grid and its ray filling), [`search`], [`flood_fill`] and [`astar`] (planners),
//! [`path`] (waypoint discretisation), [`controller`] (PD follower, rotation, reflex),
//! [`correction`] (side-wall centring), [`state`] and the private state machine, [`agent`]
//! (the [`rato_types::Agent`] implementation) and the debug view.
//!
//! Depends only on `rato-types` (plus `serde` and `libm`): never on `rato-sim`, so it can see
//! nothing but [`rato_types::Measures`]. Deterministic: no clocks, no RNG, no hash maps.
#![warn(missing_docs)]

pub mod agent;
pub mod astar;
pub mod blocked;
pub mod config;
pub mod controller;
pub mod correction;
mod debug_view;
mod decisions;
pub mod flood_fill;
pub mod lattice;
pub mod mapping;
pub mod occupancy;
pub mod path;
pub mod pose;
mod recovery;
pub mod search;
pub mod sensing;
pub mod state;

pub use agent::PathfinderAgent;
pub use config::{AgentConfig, CorrectionConfig, PROFILES};
pub use occupancy::OccupancyGrid;
pub use search::{SearchScratch, Traverse};
pub use state::AgentState;
