//! Located diagnostics shared by every parser: [`Diagnostic`], [`Parsed`], [`FormatError`].
//!
//! Lines and columns are 1-based; columns count characters (Unicode scalar values, which is
//! what Qt's code units are for every character the sample labs contain), not bytes.

use std::fmt;

/// How serious a [`Diagnostic`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    /// The file cannot be used.
    Error,
    /// The file is used, but something in it is ignored, dropped or surprising (usually an
    /// official-parser quirk that RatoLab reproduces).
    Warning,
}

impl fmt::Display for Severity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
        })
    }
}

/// One located problem in an input file. Displays as `file:line:col: error: message`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Diagnostic {
    /// The file name as given by the caller (only used for messages).
    pub file: String,
    /// 1-based line (a problem of the whole file is reported at 1:1, or where it shows).
    pub line: u32,
    /// 1-based column in characters.
    pub column: u32,
    /// Error or warning.
    pub severity: Severity,
    /// What is wrong and why, in one sentence.
    pub message: String,
}

impl Diagnostic {
    /// An error at `line:column` of `file`.
    pub fn error(file: &str, line: u32, column: u32, message: impl Into<String>) -> Self {
        Self {
            file: file.to_string(),
            line,
            column,
            severity: Severity::Error,
            message: message.into(),
        }
    }

    /// A warning at `line:column` of `file`.
    pub fn warning(file: &str, line: u32, column: u32, message: impl Into<String>) -> Self {
        Self {
            file: file.to_string(),
            line,
            column,
            severity: Severity::Warning,
            message: message.into(),
        }
    }

    /// True for [`Severity::Error`].
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: {}: {}",
            self.file, self.line, self.column, self.severity, self.message
        )
    }
}

/// A successfully parsed value plus the warnings met on the way.
#[derive(Debug, Clone, PartialEq)]
pub struct Parsed<T> {
    /// The parsed value.
    pub value: T,
    /// Warnings (never errors), in file order.
    pub warnings: Vec<Diagnostic>,
}

impl<T> Parsed<T> {
    /// Transform the value, keeping the warnings.
    pub fn map<U>(self, f: impl FnOnce(T) -> U) -> Parsed<U> {
        Parsed {
            value: f(self.value),
            warnings: self.warnings,
        }
    }
}

/// A file that could not be used: every diagnostic found (at least one error; warnings found
/// before the failure are kept too).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}", render(diagnostics))]
pub struct FormatError {
    /// All diagnostics, errors and warnings, in file order.
    pub diagnostics: Vec<Diagnostic>,
}

fn render(diagnostics: &[Diagnostic]) -> String {
    let lines: Vec<String> = diagnostics.iter().map(|d| d.to_string()).collect();
    lines.join("\n")
}

impl FormatError {
    /// A failure with a single error.
    pub fn single(file: &str, line: u32, column: u32, message: impl Into<String>) -> Self {
        Self {
            diagnostics: vec![Diagnostic::error(file, line, column, message)],
        }
    }

    /// The errors only.
    pub fn errors(&self) -> impl Iterator<Item = &Diagnostic> {
        self.diagnostics.iter().filter(|d| d.is_error())
    }

    /// The first error (there always is one for errors built by this module).
    pub fn first_error(&self) -> Option<&Diagnostic> {
        self.errors().next()
    }
}

/// Most errors, and most warnings, kept for one file; further ones are counted in a final note.
pub const MAX_DIAGNOSTICS: usize = 200;

/// A diagnostics collector used while parsing one file (bounded: at most
/// [`MAX_DIAGNOSTICS`] errors and as many warnings are kept, so hostile input cannot flood
/// memory).
#[derive(Debug, Clone)]
pub(crate) struct Diags {
    pub file: String,
    pub list: Vec<Diagnostic>,
    suppressed: usize,
    /// Where the first diagnostic beyond the cap was (the note about them points there).
    first_suppressed: Option<(u32, u32)>,
    errors: usize,
    warnings: usize,
}

impl Diags {
    pub fn new(file: &str) -> Self {
        Self {
            file: file.to_string(),
            list: Vec::new(),
            suppressed: 0,
            first_suppressed: None,
            errors: 0,
            warnings: 0,
        }
    }

    /// Errors and warnings are capped separately, so an error is never hidden by warnings.
    fn push(&mut self, d: Diagnostic) {
        let count = if d.is_error() {
            &mut self.errors
        } else {
            &mut self.warnings
        };
        *count += 1;
        if *count <= MAX_DIAGNOSTICS {
            self.list.push(d);
        } else {
            self.suppressed += 1;
            self.first_suppressed.get_or_insert((d.line, d.column));
        }
    }

    pub fn error(&mut self, pos: (u32, u32), message: impl Into<String>) {
        self.push(Diagnostic::error(&self.file, pos.0, pos.1, message));
    }

    pub fn warn(&mut self, pos: (u32, u32), message: impl Into<String>) {
        self.push(Diagnostic::warning(&self.file, pos.0, pos.1, message));
    }

    pub fn has_errors(&self) -> bool {
        self.errors > 0
    }

    fn into_list(mut self) -> Vec<Diagnostic> {
        if self.suppressed > 0 {
            let note = format!(
                "{} more diagnostic(s) not shown, the first here",
                self.suppressed
            );
            let (line, column) = self.first_suppressed.unwrap_or((1, 1));
            self.list
                .push(Diagnostic::warning(&self.file, line, column, note));
        }
        self.list
    }

    /// `Ok(Parsed)` when no error was recorded, else `Err` with everything.
    pub fn finish<T>(self, value: T) -> Result<Parsed<T>, FormatError> {
        if self.has_errors() {
            Err(FormatError {
                diagnostics: self.into_list(),
            })
        } else {
            Ok(Parsed {
                value,
                warnings: self.into_list(),
            })
        }
    }

    /// Give up now with everything collected so far.
    pub fn fail(self) -> FormatError {
        FormatError {
            diagnostics: self.into_list(),
        }
    }
}
