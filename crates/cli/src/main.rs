//! `ratolab`: the RatoLab command-line tool — headless runs, batch benchmarks, trace replay,
//! file checks and conversions (and the CiberRato UDP server and client).
//!
//! Depends on `rato-session`, `rato-sim`, `rato-agent` (and `rato-net`); never on render or
//! wasm. One module per subcommand under `cmd/`; each has `pub struct Args` (clap) and
//! `pub fn run(args: Args) -> CliResult`.

mod cmd;
mod error;
mod load;
mod output;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::error::{CliError, CliResult};

/// Declares the subcommands: one line `Variant => module,` per subcommand, each with its doc
/// comment (the one-line help). The module `cmd::module` provides `Args` and `run`.
macro_rules! subcommands {
    ($($(#[$doc:meta])* $variant:ident => $module:ident,)*) => {
        #[derive(Subcommand)]
        enum Command {
            $($(#[$doc])* $variant(cmd::$module::Args),)*
        }

        impl Command {
            fn run(self) -> CliResult {
                match self {
                    $(Command::$variant(args) => cmd::$module::run(args),)*
                }
            }
        }
    };
}

// ADDING A SUBCOMMAND is a 2-line edit: one line here (`Name => module,` with a `///` help
// line above it) and `pub mod module;` in `cmd/mod.rs`. The module must provide
// `#[derive(clap::Args)] pub struct Args` and `pub fn run(args: Args) -> crate::error::CliResult`
// (errors: `crate::error::CliError::{failed, usage, diagnostics}`; exit 1 for bad files, 2 for
// bad usage; print through `crate::output::Stdout` and `eprint_line`, never `println!`).
// Reserved: `serve`/`connect` (network helper), `generate` (editor helper).
subcommands! {
    /// One headless run of an agent on a lab; prints its statistics (JSON with --json).
    Run => run,
    /// Print a .ratorun replay file's statistics, its state at a cycle, or --verify it.
    Replay => replay,
    /// Replay scripted motor commands; print one JSON line of measures per cycle.
    Drive => drive,
    /// Validate labs, grids, parameter files and micromouse mazes; exit 1 if any is invalid.
    Check => check,
    /// Convert a micromouse maze to CiberRato Lab + Grid XML, or normalise a lab.
    Convert => convert,
    /// Run an agent over many mazes × seeds in parallel and print the results table.
    Bench => bench,
    /// Score a course challenge offline: a C2 map or a C3/C4 path file, as the official awks.
    Score => score,
    /// Generate a random maze (perfect maze plus loops) as Lab + Grid XML.
    Generate => generate,
    /// Serve a lab over CiberRato's UDP protocol (existing agents and the official Viewer).
    Serve => serve,
    /// Drive a robot of a CiberRato simulator (official or `serve`) with a RatoLab agent.
    Connect => connect,
}

/// RatoLab: the CiberRato maze-robot simulator and the 2016 pathfinder agent, headless.
#[derive(Parser)]
#[command(name = "ratolab", version, about, propagate_version = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return usage_exit(&e),
    };
    let outcome = run_guarded(move || cli.command.run());
    match outcome {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            for line in &e.lines {
                output::eprint_line(line);
            }
            ExitCode::from(e.code)
        }
    }
}

/// Prints clap's help, version or usage error; a failed write is exit 1 as for any output.
fn usage_exit(e: &clap::Error) -> ExitCode {
    match e.print() {
        Ok(()) => ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2)),
        Err(io) => {
            let failed = output::write_error(&io);
            failed.lines.iter().for_each(output::eprint_line);
            ExitCode::from(failed.code)
        }
    }
}

/// Runs a subcommand; the standard library's panic for a failed `println!` (in code that
/// does not yet print through [`output::Stdout`]) becomes the same outcome as a failed
/// [`output::Stdout`] write: exit 1, with a message unless the pipe was closed. Every other
/// panic is a bug and unwinds as usual.
fn run_guarded(run: impl FnOnce() -> CliResult) -> CliResult {
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if panic_text(info.payload())
            .and_then(output::stdout_panic)
            .is_none()
        {
            default_hook(info);
        }
    }));
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(run)) {
        Ok(outcome) => outcome,
        Err(payload) => match panic_text(payload.as_ref()).and_then(output::stdout_panic) {
            Some(None) => Err(CliError::silent()),
            Some(Some(message)) => Err(CliError::failed(message)),
            None => std::panic::resume_unwind(payload),
        },
    }
}

fn panic_text(payload: &(dyn std::any::Any + Send)) -> Option<&str> {
    payload
        .downcast_ref::<String>()
        .map(String::as_str)
        .or_else(|| payload.downcast_ref::<&str>().copied())
}
