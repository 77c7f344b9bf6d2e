//! `rato-agent`: the seed paper's pathfinder agent for CiberRato (RazerNaga, 2016), rebuilt.
//!
//! It explores an unknown maze until its ground sensor finds the target area, makes sure it
//! knows the best way back (the known-versus-unknown path test), and returns to its start.
//!
//! One cycle ([`agent`]): the Measures are read once into a [`sensing::Percept`]; the
//! [`belief::Belief`] (pose filter [`pose`], occupancy grid [`occupancy`] filled by [`mapping`],
//! ground coverage, side-wall [`correction`] and [`lattice`] localisation) is updated from it;
//! the current [`behaviour::Mode`] — a state of the paper's machine carrying its own data —
//! decides, asking the [`planner::Planner`] for paths (planners [`search`], [`flood_fill`],
//! [`astar`]; waypoints [`path`]; any-angle paths [`smooth`]) and driving them with the PD
//! follower ([`controller`]) or pure pursuit ([`pursuit`]); the reverse reflex and the
//! corrections follow. [`config`] holds every constant and the profile table; [`state`] the
//! state names. No module depends on the agent type itself except [`agent`] and the debug view.
//!
//! ## Profiles ([`AgentConfig::profile`], one table: [`PROFILES`])
//! - `swift` (recommended, the default of the CLI and the web app): `tuned`'s mapping and
//!   localisation, plus
//!   - planner searches bounded to the map's observed bounding box plus 24 cells
//!     ([`search::SearchScratch::window`]) and O(1) clearance tests from wall counts the grid
//!     keeps ([`OccupancyGrid::wall_within`]): thinking time follows what the robot has seen;
//!   - the known-versus-unknown test in one search that prefers known cells
//!     ([`astar::astar_prefer_known`]), rerun only when a wall spoils its path or a wall is
//!     undone: the next goal is the first UNKNOWN cell of the shortest way back that needs the
//!     fewest of them;
//!   - the legs over known cells (back to the target, and home) pulled taut into any-angle
//!     paths ([`smooth`]: maze-cell centres and cell-side midpoints as anchors, wall and
//!     UNKNOWN cells and the lattice's posts kept clear) and driven by pure pursuit at the
//!     largest speed the wheel limit allows for the curvature, with the motor filter inverted
//!     ([`pursuit`]); after two contacts a leg falls back to cell-centre waypoints;
//!   - braking on the target and re-acquiring it (the simulator counts a return only if the
//!     ReturningLed comes on inside the target), a look round the target spot when the ground
//!     sensor does not fire at the end of the leg back, home reached at 0.5 (CiberRato counts
//!     a return within 1.0), and an intermittent-contact guard on return legs;
//!   - exploration still drives cell-centre waypoints with the PD follower (see `BENCH.md`).
//! - `paper`: the author's final constants (spec §1.1), flood-fill clearance 2 → 0 as
//!   the paper describes, plus these documented fixes of the original's failures: binary-heap
//!   planners on flat arrays with a fixed tie-break ([`search`]); known/optimistic paths
//!   recomputed only when a map cell changed state; the **post-visit trap** (an exploration goal
//!   inside the robot's own maze cell gave an empty waypoint list, so the original stood or
//!   oscillated forever) is turned into an in-place look-around after which unseen cells of that
//!   cell get a wall observation; a stuck guard (no progress for 60 cycles → look around); the
//!   blocked-path guard (`behaviour::guards`: a wall seen or bumped across the next waypoint is painted
//!   and return paths are replanned — the original never replanned them); the reflex never
//!   reverses into a wall behind; an empty known path never counts as best; and the terminal
//!   state TARGET_UNREACHABLE once nothing is left to explore (after look-arounds and a
//!   last-resort search through weakly evidenced walls, at most 2 such trips between two
//!   ordinary goals, so an outer wall seen only from afar cannot send the robot round the
//!   perimeter forever); and **ground coverage** ([`coverage`](crate::config::AgentConfig::coverage)):
//!   the ground sensor fires only within 0.5 of the target centre, and a target need not lie on
//!   a maze-cell centre (micromouse: the central post point of the goal area), so the cells
//!   within 0.5 of every robot-centre position are *covered* and, once nothing UNKNOWN is left,
//!   the nearest uncovered lattice vertex the robot centre can reach (clearance 0.75 from WALL;
//!   path through visited cells or with clearance 0.5) is driven to with an unsnapped final
//!   waypoint. Without it the original never finds an off-centre target.
//! - `paper-text`: `paper` with the position-correction thresholds printed in the paper.
//! - `tuned`: walls only on the maze lattice, lattice localisation ([`lattice`]), exploration
//!   of maze-cell cores only, footprint marking, full forward power, derivative reset,
//!   clearance-aware A*, and local coverage: an *enclosed* uncovered vertex (walls at all 8 of its
//!   8 neighbour vertices: a small room such as a micromouse goal area) within 10 moves is
//!   visited before unknown cells.
//!
//! Every profile counts the simulator cycles a Measures stands for from its `Time` (a real-time
//! client can miss some; the simulator keeps applying the last command), see
//! [`pose::PoseEstimator::update_over`]; in-process runs see one cycle per Measures, so the
//! `paper` golden runs are unchanged.
//!
//! **`paper` explores unlike the original** on the Default lab (the original turned north into
//! the first side opening and reached the target at cycle 1 527; `paper` drives straight along
//! the y = 7 corridor and arrives at cycle 240; the return matches, 173 against 177 cycles).
//! The flood fill's goal is the nearest UNKNOWN cell at cost ≥ 10 in the neighbour order east,
//! west, south, north with a FIFO tie-break ([`search`]); the original re-sorted a vector open
//! list after every expansion with `std::sort`, which orders equal costs arbitrarily, so the
//! original's choice among the many equally near unknown cells of its first flood fill is not
//! reproducible from the paper or the constants: our tie-break is documented and fixed instead
//! of imitating an unstable sort. (Not reproduced; recorded as a known difference.)
//!
//! Depends only on `rato-types` (plus `serde` and `libm`): never on `rato-sim`, so it can see
//! nothing but [`rato_types::Measures`]. Deterministic: no clocks, no RNG, no hash maps.
#![warn(missing_docs)]

pub mod agent;
pub mod astar;
pub mod behaviour;
pub mod belief;
pub mod config;
pub mod controller;
pub mod correction;
pub mod course;
mod debug_view;
pub mod flood_fill;
pub mod lattice;
pub mod mapping;
pub mod occupancy;
pub mod path;
pub mod planner;
pub mod pose;
pub mod pursuit;
pub mod search;
pub mod sensing;
pub mod smooth;
pub mod state;

pub use agent::PathfinderAgent;
pub use config::{AgentConfig, CorrectionConfig, Profile, PROFILES, RECOMMENDED};
pub use occupancy::OccupancyGrid;
pub use search::{SearchScratch, Traverse};
pub use state::AgentState;
