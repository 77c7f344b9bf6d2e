//! Sensing: filtered IR distances and the compass, read once per cycle from
//! [`rato_types::Measures`] into a [`Percept`].
//!
//! Never panics on odd measures: a missing or NaN reading leaves the previous filtered value.

pub mod ir_filter;
pub mod percept;

pub use ir_filter::{IrFilters, MeanFilter};
pub use percept::{Percept, Senses, BACK, CONTACT_MEMORY, FRONT, LEFT, RIGHT};
