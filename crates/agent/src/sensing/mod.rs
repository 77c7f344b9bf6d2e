//! Sensing: filtered IR distances and the compass, read from one cycle's [`rato_types::Measures`].
//!
//! Never panics on odd measures: a missing or NaN reading leaves the previous filtered value.

pub mod ir_filter;

pub use ir_filter::{IrFilters, MeanFilter};
