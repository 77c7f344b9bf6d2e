//! `ratolab convert`: micromouse text → CiberRato Lab + Grid (+ Parameters) XML, or a lab,
//! grid or parameters file → its normalised XML (row patterns expanded to polygons).

use std::path::{Path, PathBuf};

use rato_sim::format::{self, MicromouseOptions};

use crate::error::{CliError, CliResult};
use crate::load::{is_micromouse, read_text};

/// Convert IN to OUT. A micromouse maze becomes `OUT` (the lab) plus a grid and a parameters
/// file next to it: `X_lab.xml` → `X_grid.xml`, `X_params.xml`; any other `X.xml` →
/// `X_grid.xml`, `X_params.xml`. A CiberRato file is written back normalised.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Input: micromouse text maze, or lab / grid / parameters XML.
    #[arg(value_name = "IN")]
    pub input: PathBuf,
    /// Output file (`-` for stdout; a micromouse conversion then prints only the lab).
    #[arg(value_name = "OUT")]
    pub output: PathBuf,
    /// Where to write the grid of a micromouse conversion (default: next to OUT).
    #[arg(long, value_name = "FILE")]
    pub grid: Option<PathBuf>,
    /// Where to write the parameters of a micromouse conversion (default: next to OUT).
    #[arg(long, value_name = "FILE")]
    pub params: Option<PathBuf>,
}

/// `X_lab.xml` → `X_<what>.xml`; `X.xml` → `X_<what>.xml`.
fn sibling(out: &Path, what: &str) -> PathBuf {
    let stem = out.file_stem().and_then(|s| s.to_str()).unwrap_or("maze");
    let base = stem
        .strip_suffix("_lab")
        .or_else(|| stem.strip_suffix("-lab"))
        .unwrap_or(stem);
    out.with_file_name(format!("{base}_{what}.xml"))
}

fn write(path: &Path, text: &str) -> CliResult {
    if path.as_os_str() == "-" {
        print!("{text}");
        return Ok(());
    }
    std::fs::write(path, text).map_err(|e| CliError::io(path, &e))?;
    eprintln!("wrote {}", path.display());
    Ok(())
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    let name = args.input.display().to_string();
    let text = read_text(&args.input)?;
    if is_micromouse(&args.input, &text) {
        let parsed = format::parse_micromouse(&name, &text, &MicromouseOptions::default())?;
        parsed.warnings.iter().for_each(|w| eprintln!("{w}"));
        let maze = parsed.value;
        write(&args.output, &format::write_lab(&maze.lab))?;
        if args.output.as_os_str() != "-" {
            let grid = args
                .grid
                .clone()
                .unwrap_or_else(|| sibling(&args.output, "grid"));
            write(&grid, &format::write_grid(&maze.grid))?;
            let params = args
                .params
                .clone()
                .unwrap_or_else(|| sibling(&args.output, "params"));
            write(&params, &format::write_params(&maze.params))?;
        }
        return Ok(());
    }
    let root = text.find("<Lab").map(|_| "Lab");
    let root = root.or_else(|| text.find("<Grid").map(|_| "Grid"));
    let root = root.or_else(|| text.find("<Parameters").map(|_| "Parameters"));
    let out = match root {
        Some("Grid") if !text.contains("<Lab") => {
            let p = format::parse_grid(&name, &text)?;
            p.warnings.iter().for_each(|w| eprintln!("{w}"));
            format::write_grid(&p.value)
        }
        Some("Parameters") if !text.contains("<Lab") => {
            let p = format::parse_params(&name, &text)?;
            p.warnings.iter().for_each(|w| eprintln!("{w}"));
            format::write_params(&p.value)
        }
        _ => {
            let p = format::parse_lab(&name, &text)?;
            p.warnings.iter().for_each(|w| eprintln!("{w}"));
            format::write_lab(&p.value)
        }
    };
    write(&args.output, &out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn siblings_follow_the_naming_rule() {
        assert_eq!(
            sibling(Path::new("a/x_lab.xml"), "grid"),
            PathBuf::from("a/x_grid.xml")
        );
        assert_eq!(
            sibling(Path::new("x.xml"), "params"),
            PathBuf::from("x_params.xml")
        );
    }
}
