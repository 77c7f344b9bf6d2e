//! The server's stderr log: registrations and run-state changes, and a rate-limited line per
//! ignored datagram (so a flood cannot flood the terminal too).

use std::net::SocketAddr;

use super::inbox::Source;

/// Stderr log with a cap on repeated "ignored datagram" lines.
pub struct Log {
    verbose: bool,
    /// Datagrams ignored so far.
    pub ignored: u64,
    /// Registrations refused so far.
    pub refused: u64,
}

impl Log {
    pub fn new(verbose: bool) -> Self {
        Self {
            verbose,
            ignored: 0,
            refused: 0,
        }
    }

    pub fn info(&self, msg: String) {
        if self.verbose {
            eprintln!("serve: {msg}");
        }
    }

    /// Log a refused registration: the first 20, then every 1000th.
    pub fn refuse(&mut self, msg: String) {
        self.refused += 1;
        if self.refused <= 20 || self.refused.is_multiple_of(1000) {
            self.info(format!("refusal #{}: {msg}", self.refused));
        }
    }

    /// Log an ignored datagram: the first 20, then every 1000th.
    pub fn ignore(&mut self, source: Source, from: SocketAddr, why: &str) {
        self.ignored += 1;
        if self.ignored <= 20 || self.ignored.is_multiple_of(1000) {
            let why: String = why.chars().take(160).collect();
            eprintln!(
                "serve: ignored datagram #{} on {source:?} from {from}: {why}",
                self.ignored
            );
        }
    }
}
