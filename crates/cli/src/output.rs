//! Standard output and error without panics: `println!` panics when stdout fails
//! (`ratolab run > /dev/full`, exit 101) or its reader has gone (`ratolab check … | head -1`).
//!
//! Subcommands print through [`Stdout`] (buffered; every write returns a [`CliResult`]): a
//! failed write is `error: cannot write to stdout: …` with exit status 1, a broken pipe ends
//! the subcommand quietly with status 1, as a Unix tool stopped by `head` would. Messages to
//! stderr go through [`eprint_line`], which ignores failures (there is nowhere left to report
//! them). [`stdout_panic`] recognises the standard library's own panic for the subcommands that
//! still use `println!`, so that `main` can turn it into the same outcome.

use std::fmt::Display;
use std::io::{self, BufWriter, ErrorKind, Write};

use crate::error::{CliError, CliResult};

/// The CLI error for a failed write to stdout.
pub fn write_error(e: &io::Error) -> CliError {
    if e.kind() == ErrorKind::BrokenPipe {
        CliError::silent()
    } else {
        CliError::failed(format!("error: cannot write to stdout: {e}"))
    }
}

/// Locked stdout whose writes report errors instead of panicking. Call [`Stdout::finish`] at
/// the end: dropping it flushes too, but silently.
pub struct Stdout {
    inner: Box<dyn Write>,
}

impl Stdout {
    /// Locks stdout for the subcommand, line-buffered (lines appear as they are written,
    /// in step with the messages on stderr).
    pub fn new() -> Self {
        Self {
            inner: Box::new(io::stdout().lock()),
        }
    }

    /// Locks stdout with a large buffer, for many lines (`drive`'s one line per cycle).
    pub fn buffered() -> Self {
        Self {
            inner: Box::new(BufWriter::new(io::stdout().lock())),
        }
    }

    /// Writes `text` and a newline.
    pub fn line(&mut self, text: impl Display) -> CliResult {
        writeln!(self.inner, "{text}").map_err(|e| write_error(&e))
    }

    /// Writes `text` as it is.
    pub fn text(&mut self, text: &str) -> CliResult {
        self.inner
            .write_all(text.as_bytes())
            .map_err(|e| write_error(&e))
    }

    /// Flushes everything written (where a full disk shows up).
    pub fn finish(mut self) -> CliResult {
        self.inner.flush().map_err(|e| write_error(&e))
    }
}

/// Writes one line to stderr; a failure is ignored (nowhere else to say it).
pub fn eprint_line(text: impl Display) {
    let _ = writeln!(io::stderr().lock(), "{text}");
}

/// What a standard-library stdout panic (`println!` failing) means for the exit: `None` for
/// any other panic, `Some(None)` for a broken pipe (quiet), `Some(Some(message))` otherwise.
pub fn stdout_panic(message: &str) -> Option<Option<String>> {
    let reason = message.strip_prefix("failed printing to stdout: ")?;
    if reason.contains("Broken pipe") || reason.contains("os error 32") {
        Some(None)
    } else {
        Some(Some(format!("error: cannot write to stdout: {reason}")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stdout_panics_are_recognised() {
        assert_eq!(
            stdout_panic("failed printing to stdout: Broken pipe (os error 32)"),
            Some(None)
        );
        assert_eq!(
            stdout_panic("failed printing to stdout: No space left on device (os error 28)"),
            Some(Some(
                "error: cannot write to stdout: No space left on device (os error 28)".into()
            ))
        );
        assert_eq!(stdout_panic("index out of bounds"), None);
    }

    #[test]
    fn broken_pipe_is_quiet_and_others_are_errors() {
        let quiet = write_error(&io::Error::from(ErrorKind::BrokenPipe));
        assert_eq!((quiet.code, quiet.lines.len()), (1, 0));
        let full = write_error(&io::Error::other("disk full"));
        assert_eq!(full.code, 1);
        assert!(full.lines[0].contains("disk full"));
    }
}
