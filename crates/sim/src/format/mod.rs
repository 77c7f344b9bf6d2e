//! Lab / Grid / Parameters XML and micromouse text: parsing with located diagnostics, writing.
//!
//! Everything takes `&str` (the host reads files; [`decode_text`] turns bytes into text with a
//! size limit and a located UTF-8 error) and returns [`Parsed`] values with warnings, or a
//! [`FormatError`] listing every problem as `file:line:col: error: message`. Parsers never panic
//! on any input. The formats and their official quirks are in `shared/spec/ciberrato.md` §5–§7;
//! each module's docs say which rules it reproduces.
//!
//! - [`parse_lab`] / [`write_lab`]: Lab XML, rows expanded to polygons (modules `lab_xml`,
//!   `row_pattern`, `winding`, `writer`).
//! - [`parse_grid`] / [`write_grid`], [`parse_params`] / [`write_params`].
//! - [`parse_micromouse`] / [`write_micromouse`]: micromouse text mazes.
//! - [`default_maze`], [`load_maze`]: ready-to-run bundles; [`check_file`], [`convert`]: the CLI's
//!   `check` and `convert`.
//!
//! Depends only on `rato-types` and `roxmltree`; no I/O, no clock.

mod bundle;
mod check;
mod diagnostic;
mod grid_xml;
mod lab_xml;
mod line_index;
mod micromouse;
mod micromouse_writer;
mod params_xml;
mod placement;
pub mod row_pattern;
mod winding;
mod writer;
mod xml;

pub use bundle::{
    default_maze, load_maze, load_maze_with, LoadOptions, Maze, DEFAULT_GRID_XML, DEFAULT_LAB_XML,
};
pub use check::{
    check_file, check_text, check_text_with, companion_path, convert, detect_kind, CheckReport,
    Conversion, FileKind, OutputFormat,
};
pub use diagnostic::{Diagnostic, FormatError, Parsed, Severity, MAX_DIAGNOSTICS};
pub use grid_xml::parse_grid;
pub use lab_xml::{
    parse_lab, parse_lab_with, LabOptions, DEFAULT_BEACON_HEIGHT, DEFAULT_LAB_NAME,
    DEFAULT_LAB_SIDE, DEFAULT_TARGET_RADIUS, DEFAULT_WALL_HEIGHT, MAX_PATTERN_CHARS, MAX_WALLS,
};
pub use micromouse::{
    looks_like_micromouse, parse_micromouse, scaled_params, MicromouseOptions, GOAL_RADIUS,
    MAX_CELLS,
};
pub use micromouse_writer::write_micromouse;
pub use params_xml::{
    parse_params, parse_params_onto, static_defaults, BUILTIN_SIMPARAM_XML, MAX_MOTORS_NOISE,
    MAX_SIM_TIME,
};
pub use placement::MAX_VALIDATED;
pub use row_pattern::RowGrammar;
pub use winding::{order_counter_clockwise, turning_sum, Winding};
pub use writer::{write_grid, write_lab, write_params};
pub use xml::{decode_text, MAX_COORD, MAX_TEXT_BYTES, MAX_XML_DEPTH, MAX_XML_NODES};
