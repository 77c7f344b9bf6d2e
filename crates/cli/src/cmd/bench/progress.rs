//! Progress on stderr: an indicatif bar on a terminal; otherwise (a Slurm log, a pipe) one plain
//! line at every tenth of the runs and at least every minute.

use std::io::IsTerminal;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

use crate::output::eprint_line;

/// How often a plain progress line is printed at the least.
const LOG_EVERY: Duration = Duration::from_secs(60);

/// Progress of the runs of one bench.
pub struct Progress {
    bar: Option<ProgressBar>,
    total: u64,
    done: u64,
    failed: u64,
    started: Instant,
    logged: Instant,
    next_tenth: u64,
}

impl Progress {
    /// Progress over `total` runs.
    pub fn new(total: u64) -> Progress {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::new(total);
            if let Ok(style) = ProgressStyle::with_template(
                "{bar:40} {pos}/{len} runs  {elapsed} (eta {eta})  {msg}",
            ) {
                bar.set_style(style);
            }
            bar
        });
        let now = Instant::now();
        Progress {
            bar,
            total,
            done: 0,
            failed: 0,
            started: now,
            logged: now,
            next_tenth: 1,
        }
    }

    /// One more run ended (`ok`: done; else it could not be done).
    pub fn inc(&mut self, ok: bool) {
        self.done += 1;
        if !ok {
            self.failed += 1;
        }
        let failed = if self.failed > 0 {
            format!(", {} failed", self.failed)
        } else {
            String::new()
        };
        if let Some(bar) = &self.bar {
            bar.inc(1);
            if !ok {
                bar.set_message(failed);
            }
            return;
        }
        let tenth = self.total.div_ceil(10).max(1);
        let at_tenth = self.done >= self.next_tenth * tenth || self.done == self.total;
        if at_tenth || self.logged.elapsed() >= LOG_EVERY {
            while self.next_tenth * tenth <= self.done {
                self.next_tenth += 1;
            }
            self.logged = Instant::now();
            eprint_line(format!(
                "bench: {}/{} runs{failed}, {:.0} s",
                self.done,
                self.total,
                self.started.elapsed().as_secs_f64()
            ));
        }
    }

    /// Removes the bar (before the table is printed).
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
