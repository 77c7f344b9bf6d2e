//! Loading mazes from files for `run`, `drive` and `bench`: a CiberRato lab (with optional grid
//! and parameters) or a micromouse text maze, or the built-in default lab. Warnings go to
//! stderr; errors come back located.

use std::io::Read;
use std::path::{Path, PathBuf};

use clap::ValueEnum;
use rato_sim::format::{self, Maze, MicromouseOptions};
use rato_types::SimParams;

use crate::error::CliError;
use crate::output::eprint_line;

/// Largest input file read, bytes: the format module's limit (4 MiB), applied to the bytes
/// actually read, so `/dev/zero`, a FIFO or a growing file cannot exhaust memory.
pub const MAX_FILE_BYTES: usize = format::MAX_TEXT_BYTES;

/// Which noise the run uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, serde::Serialize, serde::Deserialize)]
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
    /// The preset's name on the command line (`maze`, `default`, `none`).
    pub fn name(self) -> &'static str {
        match self {
            Noise::Maze => "maze",
            Noise::Default => "default",
            Noise::None => "none",
        }
    }

    /// Apply the preset to `params`.
    pub fn apply(self, params: &mut SimParams) {
        let reference = match self {
            Noise::Maze => return,
            Noise::Default => SimParams::default(),
            Noise::None => SimParams::noiseless(),
        };
        *params = params.clone().with_noise_of(&reference);
    }
}

/// Read a file as text (size-capped on the bytes read; non-UTF-8 decoded as the format
/// module does). Any readable file works: a regular file, a FIFO, `/dev/stdin`.
pub fn read_text(path: &Path) -> Result<String, CliError> {
    let file = std::fs::File::open(path).map_err(|e| CliError::io(path, &e))?;
    read_bounded(path, file)
}

/// Reads at most [`MAX_FILE_BYTES`] bytes from `reader` (named `path` in messages) and decodes
/// them; one byte more is an error, whatever the source claims its size is.
pub fn read_bounded(path: &Path, reader: impl Read) -> Result<String, CliError> {
    let mut bytes = Vec::new();
    let limit = u64::try_from(MAX_FILE_BYTES).unwrap_or(u64::MAX);
    reader
        .take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| CliError::io(path, &e))?;
    if bytes.len() > MAX_FILE_BYTES {
        return Err(CliError::failed(format!(
            "{}:1:1: error: the file is larger than the {MAX_FILE_BYTES}-byte limit for labs, \
             grids, parameters and traces (stopped reading there)",
            path.display()
        )));
    }
    Ok(format::decode_text(&path.display().to_string(), &bytes)?)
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
    /// A micromouse maze without `S` or `G` starts in the bottom-left cell with the goal at
    /// the maze centre (the classic convention), instead of being an error.
    #[arg(long)]
    pub default_start_goal: bool,
    /// Scoring mode, as the official `--scoring`: 0 competitive (2016), 1 C1 control, 2 C2
    /// mapping, 3 C3/C4 planning (default: the parameters' `ScoringMode`, else 0).
    #[arg(long, value_name = "N", value_parser = scoring_mode)]
    pub scoring: Option<u32>,
}

/// Parses `--scoring N`: 0 to 3 (the iris line modes 4–7 are not implemented).
pub fn scoring_mode(s: &str) -> Result<u32, String> {
    match s.parse::<u32>() {
        Ok(n) if n <= rato_sim::course::MAX_SCORING_MODE => Ok(n),
        Ok(4..=7) => Err(
            "modes 4 to 7 (the iris line-following editions) are not implemented; use 0 to 3"
                .into(),
        ),
        _ => Err("expected a scoring mode 0, 1, 2 or 3".into()),
    }
}

impl MazeArgs {
    /// Loads the maze and applies the noise preset; warnings go to stderr unless `quiet`.
    pub fn load(&self, quiet: bool) -> Result<Maze, CliError> {
        let files = MazeFiles {
            lab: self.lab.clone(),
            grid: self.grid.clone(),
            params: self.params.clone(),
        };
        let settings = LoadSettings {
            quiet,
            default_start_goal: self.default_start_goal,
            validate: true,
        };
        let mut maze = load_maze_with(&files, &settings)?;
        self.noise.apply(&mut maze.params);
        if let Some(mode) = self.scoring {
            maze.params.scoring_mode = mode;
        }
        Ok(maze)
    }
}

/// How [`load_maze_with`] loads and reports.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct LoadSettings {
    /// Do not print the warnings.
    pub quiet: bool,
    /// A micromouse maze without `S` or `G` takes the classic default
    /// (`--default-start-goal`).
    pub default_start_goal: bool,
    /// Warn about starts and targets the robot cannot use (inside a wall, unreachable):
    /// `run`, `drive`, `serve` and `check` do.
    pub validate: bool,
}

impl LoadSettings {
    /// The format module's options for these settings.
    pub fn options(&self) -> format::LoadOptions {
        format::LoadOptions {
            micromouse: MicromouseOptions {
                default_start_goal: self.default_start_goal,
            },
            validate: self.validate,
        }
    }
}

/// Load a maze with [`format::load_maze_with`] (one rule for every subcommand: micromouse or
/// Lab XML from the content, a grid and parameters applied over the lab's own); without a
/// lab file, the built-in default lab and grid.
pub fn load_maze_with(files: &MazeFiles, settings: &LoadSettings) -> Result<Maze, CliError> {
    let named = |p: &PathBuf| read_text(p).map(|t| (p.display().to_string(), t));
    let grid = files.grid.as_ref().map(named).transpose()?;
    let params = files.params.as_ref().map(named).transpose()?;
    let lab = match &files.lab {
        Some(path) => named(path)?,
        None => (
            "default-lab.xml".to_string(),
            format::DEFAULT_LAB_XML.to_string(),
        ),
    };
    let parsed = format::load_maze_with(
        &lab.0,
        &lab.1,
        pair(&grid),
        pair(&params),
        &settings.options(),
    )?;
    if !settings.quiet {
        for w in &parsed.warnings {
            eprint_line(w);
        }
    }
    Ok(parsed.value)
}

fn pair(file: &Option<(String, String)>) -> Option<(&str, &str)> {
    file.as_ref().map(|(n, t)| (n.as_str(), t.as_str()))
}
