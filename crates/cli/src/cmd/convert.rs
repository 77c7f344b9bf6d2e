//! `ratolab convert`: micromouse text → CiberRato Lab + Grid (+ Parameters) XML, or a lab,
//! grid or parameters file → its normalised XML (row patterns expanded to polygons).

use std::path::{Path, PathBuf};

use rato_sim::format::{self, MicromouseOptions, OutputFormat};

use crate::error::{CliError, CliResult};
use crate::load::read_text;
use crate::output::{eprint_line, Stdout};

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
    /// A micromouse maze without `S` or `G` starts in the bottom-left cell with the goal at
    /// the maze centre (the classic convention), instead of being an error.
    #[arg(long)]
    pub default_start_goal: bool,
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
        let mut out = Stdout::new();
        out.text(text)?;
        return out.finish();
    }
    std::fs::write(path, text).map_err(|e| CliError::io(path, &e))?;
    eprint_line(format_args!("wrote {}", path.display()));
    Ok(())
}

/// Run the subcommand.
pub fn run(args: Args) -> CliResult {
    let name = args.input.display().to_string();
    let text = read_text(&args.input)?;
    let opts = MicromouseOptions {
        default_start_goal: args.default_start_goal,
    };
    let done = format::convert(&name, &text, OutputFormat::Xml, &opts)?;
    done.warnings.iter().for_each(eprint_line);
    write(&args.output, &done.main)?;
    if args.output.as_os_str() == "-" {
        return Ok(());
    }
    if let Some(grid) = &done.grid {
        let path = args
            .grid
            .clone()
            .unwrap_or_else(|| sibling(&args.output, "grid"));
        write(&path, grid)?;
    }
    if let Some(params) = &done.params {
        let path = args
            .params
            .clone()
            .unwrap_or_else(|| sibling(&args.output, "params"));
        write(&path, params)?;
    }
    Ok(())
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
