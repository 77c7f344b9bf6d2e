//! `ratolab`: the RatoLab command-line tool — headless runs, batch benchmarks, trace replay,
//! file checks and conversions (and the CiberRato UDP server and client).
//!
//! Depends on `rato-session`, `rato-sim`, `rato-agent` (and `rato-net`); never on render or
//! wasm. One module per subcommand under `cmd/`; each has `pub struct Args` (clap) and
//! `pub fn run(args: Args) -> CliResult`.

mod cmd;
mod error;
mod load;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

use crate::error::CliResult;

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
// bad usage). Reserved: `serve`/`connect` (network helper), `generate` (editor helper).
subcommands! {
    /// One headless run of an agent on a lab; prints its statistics (JSON with --json).
    Run => run,
    /// Replay scripted motor commands; print one JSON line of measures per cycle.
    Drive => drive,
    /// Validate labs, grids, parameter files and micromouse mazes; exit 1 if any is invalid.
    Check => check,
    /// Convert a micromouse maze to CiberRato Lab + Grid XML, or normalise a lab.
    Convert => convert,
    /// Run an agent over many mazes × seeds in parallel and print the results table.
    Bench => bench,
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
    let cli = Cli::parse();
    match cli.command.run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            for line in &e.lines {
                eprintln!("{line}");
            }
            ExitCode::from(e.code)
        }
    }
}
