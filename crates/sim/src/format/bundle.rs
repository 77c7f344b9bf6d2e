//! A lab bundle ready to simulate ([`Maze`] = lab + grid + parameters), the built-in default
//! maze (spec §6.3, §7) and [`load_maze`], which detects micromouse text vs CiberRato XML.

use std::sync::OnceLock;

use rato_types::{Grid, Lab, SimParams};

use super::check::unknown;
use super::diagnostic::{Diags, FormatError, Parsed};
use super::grid_xml::parse_grid;
use super::lab_xml::parse_lab;
use super::micromouse::{looks_like_micromouse, parse_micromouse, MicromouseOptions};
use super::params_xml::parse_params_onto;
use super::placement::{placement_warnings, Sources};
use super::xml::element_positions;

/// CiberRato's built-in default lab: the 28 × 14 "Default LAB" row maze with its beacon and
/// target (radius 1) at (25, 7). Identical to the official `Labs/PathFinder/pathFinderDefault_lab.xml`
/// (and to `mazes/default-lab.xml`).
pub const DEFAULT_LAB_XML: &str = include_str!("default_lab.xml");
/// The 2016/2021 built-in default grid: 5 positions (5,7), (9,11), (7,9), (7,5), (9,3), all
/// heading 0 (`mazes/default-grid.xml`).
pub const DEFAULT_GRID_XML: &str = include_str!("default_grid.xml");

/// A lab with its start grid and parameters: everything a simulation needs.
#[derive(Debug, Clone, PartialEq)]
pub struct Maze {
    /// Walls, targets, beacons.
    pub lab: Lab,
    /// Start positions (robot 1 at index 0).
    pub grid: Grid,
    /// Simulation parameters.
    pub params: SimParams,
}

/// The built-in default maze: [`DEFAULT_LAB_XML`], [`DEFAULT_GRID_XML`] and
/// [`SimParams::default`] — what the official simulator runs when started with no arguments.
pub fn default_maze() -> Maze {
    static CELL: OnceLock<Maze> = OnceLock::new();
    CELL.get_or_init(|| {
        // Built-in constants, checked by the unit tests below: parsing cannot fail.
        let lab = parse_lab("default-lab.xml", DEFAULT_LAB_XML)
            .map(|p| p.value)
            .unwrap_or_default();
        let grid = parse_grid("default-grid.xml", DEFAULT_GRID_XML)
            .map(|p| p.value)
            .unwrap_or_default();
        Maze {
            lab,
            grid,
            params: SimParams::default(),
        }
    })
    .clone()
}

/// Options for [`load_maze_with`].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct LoadOptions {
    /// How micromouse text is imported.
    pub micromouse: MicromouseOptions,
    /// Also warn about starts and targets the robot cannot use (inside or too close to a wall,
    /// a target the robot disc cannot reach: [`crate::validate`]'s checks, located in the
    /// files). Default false: it costs a path search (the editor runs its own validation).
    pub validate: bool,
}

/// Loads a maze from a lab file (CiberRato Lab XML or micromouse text, detected from the
/// content), an optional grid and optional parameters, each as `(file name, text)`.
///
/// - Grid: the given one; else the micromouse file's own start; else the default grid.
/// - Params: the given file applied over the micromouse scaled parameters (micromouse) or over
///   [`SimParams::default`] (XML).
///
/// Warnings of all files are returned together; a start position outside the lab is a warning.
pub fn load_maze(
    lab_file: &str,
    lab_text: &str,
    grid: Option<(&str, &str)>,
    params: Option<(&str, &str)>,
) -> Result<Parsed<Maze>, FormatError> {
    load_maze_with(lab_file, lab_text, grid, params, &LoadOptions::default())
}

/// [`load_maze`] with options.
pub fn load_maze_with(
    lab_file: &str,
    lab_text: &str,
    grid: Option<(&str, &str)>,
    params: Option<(&str, &str)>,
    opts: &LoadOptions,
) -> Result<Parsed<Maze>, FormatError> {
    let mut warnings = Vec::new();
    let micromouse = looks_like_micromouse(lab_text);
    if !micromouse && !lab_text.trim_start().starts_with('<') {
        return Err(unknown(lab_file, lab_text));
    }
    let mut maze = if micromouse {
        let p = parse_micromouse(lab_file, lab_text, &opts.micromouse)?;
        warnings.extend(p.warnings);
        p.value
    } else {
        let p = parse_lab(lab_file, lab_text)?;
        warnings.extend(p.warnings);
        Maze {
            lab: p.value,
            grid: default_maze().grid,
            params: SimParams::default(),
        }
    };
    if let Some((file, text)) = grid {
        let p = parse_grid(file, text)?;
        warnings.extend(p.warnings);
        maze.grid = p.value;
    }
    if let Some((file, text)) = params {
        let p = parse_params_onto(file, text, maze.params.clone())?;
        warnings.extend(p.warnings);
        maze.params = p.value;
    }
    let (grid_file, grid_text) = match grid {
        Some(g) => g,
        None if micromouse => (lab_file, ""),
        None => ("default-grid.xml", DEFAULT_GRID_XML),
    };
    let mut d = Diags::new(grid_file);
    let mut located: Option<Vec<(u32, u32)>> = None;
    for (i, p) in maze.grid.positions.iter().enumerate() {
        let (x, y) = (p.position.x, p.position.y);
        if x < 0.0 || y < 0.0 || x > maze.lab.width || y > maze.lab.height {
            let list = located.get_or_insert_with(|| element_positions(grid_text, "Position"));
            d.warn(
                list.get(i).copied().unwrap_or((1, 1)),
                format!(
                    "start position {} at ({x}, {y}) is outside the {}×{} lab",
                    i + 1,
                    maze.lab.width,
                    maze.lab.height
                ),
            );
        }
    }
    if opts.validate {
        let src = Sources {
            lab: (lab_file, lab_text),
            micromouse,
            grid,
            starts: true,
        };
        warnings.extend(placement_warnings(&maze.lab, &maze.grid, &src));
    }
    warnings.extend(d.list);
    Ok(Parsed {
        value: maze,
        warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_maze_is_the_official_one() {
        let lab = parse_lab("d", DEFAULT_LAB_XML).expect("default lab parses");
        assert!(lab.warnings.is_empty(), "{:?}", lab.warnings);
        let m = default_maze();
        assert_eq!(m.lab.name, "Default LAB");
        assert_eq!((m.lab.width, m.lab.height), (28.0, 14.0));
        assert_eq!(m.lab.walls.len(), 54);
        assert_eq!(m.lab.targets[0].center, rato_types::Point::new(25.0, 7.0));
        assert_eq!(m.lab.targets[0].radius, 1.0);
        assert_eq!(m.lab.beacons[0].height, 4.0);
        let starts: Vec<(f64, f64)> = m
            .grid
            .positions
            .iter()
            .map(|p| (p.position.x, p.position.y))
            .collect();
        assert_eq!(
            starts,
            vec![(5.0, 7.0), (9.0, 11.0), (7.0, 9.0), (7.0, 5.0), (9.0, 3.0)]
        );
        assert_eq!(m.params, SimParams::default());
    }

    #[test]
    fn load_maze_defaults_to_the_default_grid() {
        let m = load_maze("d.xml", DEFAULT_LAB_XML, None, None)
            .expect("loads")
            .value;
        assert_eq!(m, default_maze());
        let p = "<Parameters SimTime=\"5000\"/>";
        let m = load_maze("d.xml", DEFAULT_LAB_XML, None, Some(("p.xml", p)))
            .expect("loads")
            .value;
        assert_eq!(m.params.sim_time, 5000);
    }
}
