//! Random maze generation (perfect maze plus an optional share of loops).
