//! The CLI's error: what to print and which exit status to leave with.
//!
//! Exit status 1: a file or run problem (invalid input, unreadable file, failed run); 2: a
//! usage problem (bad arguments; clap also exits with 2). Never a panic.

use std::fmt;

use rato_sim::format::{Diagnostic, FormatError};

/// A failed subcommand.
#[derive(Debug)]
pub struct CliError {
    /// Exit status (1 or 2).
    pub code: u8,
    /// Lines to print on stderr (empty when the subcommand already printed its report).
    pub lines: Vec<String>,
}

impl CliError {
    /// A file or run problem (exit status 1).
    pub fn failed(message: impl Into<String>) -> Self {
        Self {
            code: 1,
            lines: vec![message.into()],
        }
    }

    /// A usage problem (exit status 2).
    pub fn usage(message: impl Into<String>) -> Self {
        Self {
            code: 2,
            lines: vec![message.into()],
        }
    }

    /// Exit status 1 with nothing more to say (the report was already printed).
    pub fn silent() -> Self {
        Self {
            code: 1,
            lines: Vec::new(),
        }
    }

    /// Located format diagnostics (exit status 1), one per line.
    pub fn diagnostics(diags: &[Diagnostic]) -> Self {
        Self {
            code: 1,
            lines: diags.iter().map(ToString::to_string).collect(),
        }
    }

    /// An I/O error on `path` (exit status 1).
    pub fn io(path: &std::path::Path, e: &std::io::Error) -> Self {
        Self::failed(format!("{}: error: {e}", path.display()))
    }
}

impl From<FormatError> for CliError {
    fn from(e: FormatError) -> Self {
        Self::diagnostics(&e.diagnostics)
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.lines.join("\n"))
    }
}

/// What a subcommand returns.
pub type CliResult = Result<(), CliError>;
