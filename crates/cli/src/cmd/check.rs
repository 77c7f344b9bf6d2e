//! `ratolab check`: validate labs, grids, parameter files and micromouse mazes.

use std::path::{Path, PathBuf};

use rato_sim::format::{self, Diagnostic, MicromouseOptions};

use crate::error::{CliError, CliResult};
use crate::load::{is_micromouse, read_text};

/// Validate files; print located errors and warnings; exit status 1 if any file is invalid.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Lab, grid or parameters XML, or micromouse text files.
    #[arg(required = true, value_name = "FILE")]
    pub files: Vec<PathBuf>,
    /// Print only problems, not one line per valid file.
    #[arg(long, short)]
    pub quiet: bool,
}

/// What kind of file a path holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Lab,
    Grid,
    Params,
    Micromouse,
}

/// The kind of an XML file from its root element name; `None` if it has none we know.
fn xml_kind(text: &str) -> Option<Kind> {
    let mut rest = text;
    while let Some(i) = rest.find('<') {
        rest = &rest[i + 1..];
        if rest.starts_with('?') || rest.starts_with('!') {
            continue;
        }
        let name: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        return match name.as_str() {
            "Lab" => Some(Kind::Lab),
            "Grid" => Some(Kind::Grid),
            "Parameters" => Some(Kind::Params),
            _ => None,
        };
    }
    None
}

/// Check one file: `Ok(summary line)` with its warnings, or its errors.
fn check_one(path: &Path) -> Result<(String, Vec<Diagnostic>), Vec<String>> {
    let name = path.display().to_string();
    let text = read_text(path).map_err(|e| e.lines)?;
    let kind = if is_micromouse(path, &text) {
        Some(Kind::Micromouse)
    } else {
        xml_kind(&text)
    };
    let errs = |e: format::FormatError| {
        e.diagnostics
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
    };
    match kind {
        Some(Kind::Lab) => {
            let p = format::parse_lab(&name, &text).map_err(errs)?;
            let lab = &p.value;
            let summary = format!(
                "lab '{}' {}x{}, {} walls, {} targets, {} beacons",
                lab.name,
                lab.width,
                lab.height,
                lab.walls.len(),
                lab.targets.len(),
                lab.beacons.len()
            );
            Ok((summary, p.warnings))
        }
        Some(Kind::Grid) => {
            let p = format::parse_grid(&name, &text).map_err(errs)?;
            Ok((
                format!("grid, {} start positions", p.value.positions.len()),
                p.warnings,
            ))
        }
        Some(Kind::Params) => {
            let p = format::parse_params(&name, &text).map_err(errs)?;
            Ok((
                format!("parameters, SimTime {}", p.value.sim_time),
                p.warnings,
            ))
        }
        Some(Kind::Micromouse) => {
            let p = format::parse_micromouse(&name, &text, &MicromouseOptions::default())
                .map_err(errs)?;
            let lab = &p.value.lab;
            Ok((
                format!("micromouse maze {}x{} units", lab.width, lab.height),
                p.warnings,
            ))
        }
        None => Err(vec![format!(
            "{name}:0:0: error: not a CiberRato Lab, Grid or Parameters file (no <Lab>, <Grid> or \
             <Parameters> root element) and not a micromouse text maze"
        )]),
    }
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    let mut invalid = 0usize;
    for path in &args.files {
        match check_one(path) {
            Ok((summary, warnings)) => {
                for w in &warnings {
                    eprintln!("{w}");
                }
                if !args.quiet {
                    println!("{}: ok: {summary}", path.display());
                }
            }
            Err(lines) => {
                invalid += 1;
                for l in &lines {
                    eprintln!("{l}");
                }
            }
        }
    }
    if invalid > 0 {
        eprintln!("{invalid} of {} files invalid", args.files.len());
        return Err(CliError::silent());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn root_element_decides_the_kind() {
        assert_eq!(
            xml_kind("<?xml version=\"1.0\"?>\n<!-- c --><Lab Name=\"x\">"),
            Some(Kind::Lab)
        );
        assert_eq!(xml_kind("<Grid>"), Some(Kind::Grid));
        assert_eq!(xml_kind(" <Parameters SimTime=\"1\"/>"), Some(Kind::Params));
        assert_eq!(xml_kind("<Robot/>"), None);
        assert_eq!(xml_kind("no xml"), None);
    }
}
