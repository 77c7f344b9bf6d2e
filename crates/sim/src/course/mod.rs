//! The Aveiro course challenges' reference files and offline scorers (spec §9.4, §9.5):
//! [`CourseReference`] builds `mapping.out` / `planning.out` as the official simulator writes
//! them at Time 0 in scoring modes 2 and 3; [`score_mapping`] and [`score_planning`] are the
//! official `mapping_score.awk` and `planning_score.awk` (both rule sets), with located errors
//! for malformed files.

mod awk;
pub mod mapping_score;
pub mod planning_score;
pub mod reference;
pub mod tour;

#[cfg(test)]
mod tests;

pub use awk::number as awk_number;
pub use mapping_score::{score_mapping, MappingScore};
pub use planning_score::{score_planning, PathFailure, PlanningRules, PlanningScore};
pub use reference::{cell_of, CharMap, CourseReference, ReferenceKind};
pub use tour::{Tour, MAX_TOUR_BEACONS};

/// Scoring modes RatoLab implements (0 competitive, 1 control, 2 mapping, 3 planning); the
/// iris line modes 4–7 are not implemented.
pub const MAX_SCORING_MODE: u32 = 3;
