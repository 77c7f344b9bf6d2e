//! The maze editor's model: a wall lattice on 2-unit cells plus kept non-lattice walls
//! ([`EditMaze`]), edit operations with undo / redo ([`Editor`], [`Op`]) and the compact share
//! code for URLs ([`share`]). The web editor drives it through the WASM handle; the UI itself
//! is TypeScript. Validation is [`crate::validate`] on [`EditMaze::to_lab`] / `to_grid`.

mod history;
pub mod lattice;
mod maze;
pub mod share;
#[cfg(test)]
mod tests;

pub use history::{normalise_deg, EditError, Editor, Op, HISTORY_LIMIT};
pub use lattice::{Edge, Lattice, Orient};
pub use maze::{cell_centre, EditMaze, MAX_STARTS};
