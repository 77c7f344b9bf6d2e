//! Loading mazes from files for `run`, `drive` and `bench`: a CiberRato lab (with optional grid
//! and parameters) or a micromouse text maze, or the built-in default lab. Warnings go to
//! stderr; errors come back located.

use std::path::{Path, PathBuf};

use clap::ValueEnum;
use rato_sim::format::{self, Maze, MicromouseOptions};
use rato_types::SimParams;

use crate::error::CliError;

/// Largest input file read, bytes (the parsers also guard; this keeps memory bounded).
pub const MAX_FILE_BYTES: u64 = 16 * 1024 * 1024;

/// Which noise the run uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Noise {
    /// The maze's parameters as loaded (CiberRato's defaults unless a params file says otherwise).
    Maze,
    /// CiberRato's default noise (motors 1.5 %, IR 0.1, compass 2°, beacon 2°).
    Default,
    /// Every noise source off.
    None,
}

impl Noise {
    /// Apply the preset to `params`.
    pub fn apply(self, params: &mut SimParams) {
        let reference = match self {
            Noise::Maze => return,
            Noise::Default => SimParams::default(),
            Noise::None => SimParams::noiseless(),
        };
        params.compass_noise_deg = reference.compass_noise_deg;
        params.beacon_noise_deg = reference.beacon_noise_deg;
        params.obstacle_noise = reference.obstacle_noise;
        params.motors_noise_percent = reference.motors_noise_percent;
        params.gps_lin_noise = reference.gps_lin_noise;
        params.gps_dir_noise_deg = reference.gps_dir_noise_deg;
    }
}

/// Read a file as text (size-capped; non-UTF-8 decoded as the format module does).
pub fn read_text(path: &Path) -> Result<String, CliError> {
    let meta = std::fs::metadata(path).map_err(|e| CliError::io(path, &e))?;
    if meta.len() > MAX_FILE_BYTES {
        return Err(CliError::failed(format!(
            "{}: error: file is {} bytes, more than the {} bytes accepted",
            path.display(),
            meta.len(),
            MAX_FILE_BYTES
        )));
    }
    let bytes = std::fs::read(path).map_err(|e| CliError::io(path, &e))?;
    Ok(format::decode_text(&path.display().to_string(), &bytes)?)
}

/// Whether a file is a micromouse text maze (by extension: `.txt` / `.maz`... text mazes; any
/// file that does not start with `<` after whitespace also counts).
pub fn is_micromouse(path: &Path, text: &str) -> bool {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    ext == "txt" || (ext != "xml" && !text.trim_start().starts_with('<'))
}

/// The files of one maze.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct MazeFiles {
    /// Lab XML or micromouse text; `None` is the built-in default lab and grid.
    pub lab: Option<PathBuf>,
    /// Grid XML (start positions).
    pub grid: Option<PathBuf>,
    /// Parameters XML.
    pub params: Option<PathBuf>,
}

/// The maze-selection options shared by `run`, `drive` and `serve` (`#[command(flatten)]`).
#[derive(Debug, Clone, clap::Args)]
pub struct MazeArgs {
    /// Lab XML or micromouse text maze (default: the built-in default lab and grid).
    #[arg(long, value_name = "FILE")]
    pub lab: Option<PathBuf>,
    /// Grid XML with the start positions (one robot per position; not needed for a micromouse
    /// maze).
    #[arg(long, value_name = "FILE")]
    pub grid: Option<PathBuf>,
    /// Parameters XML (default: CiberRato's defaults; SimTime scaled for micromouse mazes).
    #[arg(long, value_name = "FILE")]
    pub params: Option<PathBuf>,
    /// Simulator seed (motor, IR, compass, beacon and GPS noise).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Noise preset applied over the parameters.
    #[arg(long, value_enum, default_value_t = Noise::Maze)]
    pub noise: Noise,
}

impl MazeArgs {
    /// Loads the maze and applies the noise preset; warnings go to stderr unless `quiet`.
    pub fn load(&self, quiet: bool) -> Result<Maze, CliError> {
        let files = MazeFiles {
            lab: self.lab.clone(),
            grid: self.grid.clone(),
            params: self.params.clone(),
        };
        let mut maze = load_maze(&files, quiet)?;
        self.noise.apply(&mut maze.params);
        Ok(maze)
    }
}

/// Load a maze; warnings are printed on stderr unless `quiet`.
pub fn load_maze(files: &MazeFiles, quiet: bool) -> Result<Maze, CliError> {
    let grid = files
        .grid
        .as_ref()
        .map(|p| read_text(p).map(|t| (p.display().to_string(), t)));
    let grid = grid.transpose()?;
    let params = files
        .params
        .as_ref()
        .map(|p| read_text(p).map(|t| (p.display().to_string(), t)));
    let params = params.transpose()?;
    let mut warnings = Vec::new();
    let maze = match &files.lab {
        None => {
            let mut maze = format::default_maze();
            if let Some((name, text)) = &grid {
                let parsed = format::parse_grid(name, text)?;
                warnings.extend(parsed.warnings);
                maze.grid = parsed.value;
            }
            if let Some((name, text)) = &params {
                let parsed = format::parse_params(name, text)?;
                warnings.extend(parsed.warnings);
                maze.params = parsed.value;
            }
            maze
        }
        Some(path) => {
            let name = path.display().to_string();
            let text = read_text(path)?;
            if is_micromouse(path, &text) {
                let parsed = format::parse_micromouse(&name, &text, &MicromouseOptions::default())?;
                warnings.extend(parsed.warnings);
                let mut maze = parsed.value;
                if let Some((gname, gtext)) = &grid {
                    let g = format::parse_grid(gname, gtext)?;
                    warnings.extend(g.warnings);
                    maze.grid = g.value;
                }
                if let Some((pname, ptext)) = &params {
                    let p = format::parse_params(pname, ptext)?;
                    warnings.extend(p.warnings);
                    maze.params = p.value;
                }
                maze
            } else {
                let g = grid.as_ref().map(|(n, t)| (n.as_str(), t.as_str()));
                let p = params.as_ref().map(|(n, t)| (n.as_str(), t.as_str()));
                let parsed = format::load_maze(&name, &text, g, p)?;
                warnings.extend(parsed.warnings);
                parsed.value
            }
        }
    };
    if !quiet {
        for w in &warnings {
            eprintln!("{w}");
        }
    }
    Ok(maze)
}
