//! `ratolab generate`: a random maze (perfect maze plus an optional share of loops) written as
//! CiberRato Lab + Grid XML (and, with `--micromouse`, as micromouse text). The maze is
//! validated before anything is written; one seed always gives the same files.

use std::path::{Path, PathBuf};

use rato_sim::format::{self, Maze};
use rato_sim::generate::{generate, GenerateOptions};
use rato_sim::validate::require_valid;
use rato_types::SimParams;

use crate::error::{CliError, CliResult};
use crate::output::eprint_line;

/// Generate a maze of W × H cells (2 units each) into DIR as `BASE_lab.xml` and
/// `BASE_grid.xml` (BASE defaults to `generated-WxH-sN`).
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Cells across (1–64; the lab is 2·W units wide).
    #[arg(long, value_name = "W", default_value_t = 14)]
    pub width: usize,
    /// Cells up (1–64).
    #[arg(long, value_name = "H", default_value_t = 7)]
    pub height: usize,
    /// Share of the perfect maze's interior walls removed to make loops (0 to 1).
    #[arg(long, value_name = "P", default_value_t = 0.0)]
    pub loops: f64,
    /// RNG seed: the same seed gives the same maze.
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub seed: u64,
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Base name of the files (default `generated-WxH-sN`).
    #[arg(long, value_name = "BASE")]
    pub name: Option<String>,
    /// Also write `BASE.txt`, the maze as micromouse text.
    #[arg(long)]
    pub micromouse: bool,
}

fn write(path: &Path, text: &str) -> CliResult {
    std::fs::write(path, text).map_err(|e| CliError::io(path, &e))?;
    eprint_line(format_args!("wrote {}", path.display()));
    Ok(())
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    let opts = GenerateOptions {
        cols: args.width,
        rows: args.height,
        loops: args.loops,
        seed: args.seed,
    };
    let maze = generate(opts).map_err(|e| CliError::usage(format!("error: {e}")))?;
    let (lab, grid) = (maze.to_lab(), maze.to_grid());
    let report = require_valid(&lab, &grid)
        .map_err(|e| CliError::failed(format!("error: generated an invalid maze (a bug): {e}")))?;
    let base = args
        .name
        .clone()
        .unwrap_or_else(|| format!("generated-{}x{}-s{}", args.width, args.height, args.seed));
    if base.is_empty() || base.contains(['/', '\\']) {
        return Err(CliError::usage(format!(
            "error: --name {base:?} must be a plain file name"
        )));
    }
    std::fs::create_dir_all(&args.out).map_err(|e| CliError::io(&args.out, &e))?;
    write(
        &args.out.join(format!("{base}_lab.xml")),
        &format::write_lab(&lab),
    )?;
    write(
        &args.out.join(format!("{base}_grid.xml")),
        &format::write_grid(&grid),
    )?;
    if args.micromouse {
        let text = format::write_micromouse(&Maze {
            lab,
            grid,
            params: SimParams::default(),
        })?;
        write(&args.out.join(format!("{base}.txt")), &text)?;
    }
    if let Some(p) = report.path(0, 0) {
        eprint_line(format_args!(
            "{}: shortest path from the start to the target {:.2} units",
            maze.name, p.length
        ));
    }
    Ok(())
}
