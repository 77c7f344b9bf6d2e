//! `ratolab check`: validate labs, grids, parameter files and micromouse mazes, with the same
//! detection and parsers as `run` (`rato_sim::format::check_text_with`).

use std::path::{Path, PathBuf};

use rato_sim::format::{self, Diagnostic};

use crate::error::{CliError, CliResult};
use crate::load::{read_text, LoadSettings};
use crate::output::{eprint_line, Stdout};

/// Validate files; print located errors and warnings; exit status 1 if any file is invalid.
/// Micromouse mazes, and labs with their grid (`X-grid.xml` beside `X-lab.xml`), also get
/// warnings for starts and targets the robot cannot use (inside a wall, unreachable).
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Lab, grid or parameters XML, or micromouse text files.
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<PathBuf>,
    /// Print only problems, not one line per valid file.
    #[arg(long, short)]
    pub quiet: bool,
    /// A micromouse maze without `S` or `G` starts in the bottom-left cell with the goal at
    /// the maze centre, as `run --default-start-goal` would run it.
    #[arg(long)]
    pub default_start_goal: bool,
}

/// The grid a lab is run with, for its placement warnings: `X-grid.xml` or `X_grid.xml` next
/// to `X-lab.xml` / `X_lab.xml` / `X.xml`, when it exists and is readable.
fn companion_grid(lab: &Path) -> Option<(String, String)> {
    let name = lab.file_name()?.to_str()?;
    let stem = name.strip_suffix(".xml")?;
    let stem = stem
        .strip_suffix("-lab")
        .or_else(|| stem.strip_suffix("_lab"))
        .unwrap_or(stem);
    ["-grid.xml", "_grid.xml"]
        .iter()
        .map(|suffix| lab.with_file_name(format!("{stem}{suffix}")))
        .find(|p| p.is_file())
        .and_then(|p| read_text(&p).ok().map(|t| (p.display().to_string(), t)))
}

/// Check one file: `Ok(summary line)` with its warnings, or every diagnostic.
fn check_one(
    path: &Path,
    settings: &LoadSettings,
) -> Result<(String, Vec<Diagnostic>), Vec<String>> {
    let name = path.display().to_string();
    let text = read_text(path).map_err(|e| e.lines)?;
    let grid = companion_grid(path);
    let grid_ref = grid.as_ref().map(|(n, t)| (n.as_str(), t.as_str()));
    let report = format::check_text_with(&name, &text, grid_ref, &settings.options());
    if report.is_valid() {
        Ok((report.summary, report.diagnostics))
    } else {
        Err(report.diagnostics.iter().map(ToString::to_string).collect())
    }
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    let settings = LoadSettings {
        quiet: args.quiet,
        default_start_goal: args.default_start_goal,
        validate: true,
    };
    let mut out = Stdout::new();
    let mut invalid = 0usize;
    for path in &args.files {
        match check_one(path, &settings) {
            Ok((summary, warnings)) => {
                for w in &warnings {
                    eprint_line(w);
                }
                if !args.quiet {
                    out.line(format_args!("{}: ok: {summary}", path.display()))?;
                }
            }
            Err(lines) => {
                invalid += 1;
                for l in &lines {
                    eprint_line(l);
                }
            }
        }
    }
    out.finish()?;
    if invalid > 0 {
        eprint_line(format_args!(
            "{invalid} of {} files invalid",
            args.files.len()
        ));
        return Err(CliError::silent());
    }
    Ok(())
}
