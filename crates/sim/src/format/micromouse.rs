//! Micromouse text mazes (the public maze archives' format: `o---o` posts, `|` walls, `S`
//! start and `G` goal cells; 16 × 16 classic, 32 × 32 half-size, any other size) imported as a
//! CiberRato [`Maze`].
//!
//! Import rules:
//! - a cell is 2 × 2 units (as in row-pattern labs); the lab is 2·cols × 2·rows, origin at the
//!   bottom-left corner of the maze (the text's first line is the north edge);
//! - interior walls are 0.2-thick rectangles of height 4 centred on the cell boundaries,
//!   consecutive segments merged into runs; the outer wall is the lab's own border (a gap in it
//!   is reported and closed);
//! - the start pose is the centre of the `S` cell, facing its open side (first open of north,
//!   east, south, west);
//! - one target of radius 1 (and a beacon of height 4 above it) at the centre of the goal area
//!   (the mean of the `G` cell centres; the central post of a classic 2 × 2 goal);
//! - parameters are the defaults with SimTime scaled to the maze size: a micromouse contest's
//!   10-minute allowance for a 16 × 16 maze (12 000 cycles of 50 ms) scaled by the cell count,
//!   i.e. `SimTime = max(1800, ⌈12000·cells/256⌉ rounded up to 100)` (8 × 8: 3000, 16 × 16:
//!   12 000, 32 × 32: 48 000), and KeyTime = ¾ SimTime. (CiberRato's own 1800 cycles for 98
//!   cells leaves an explorer ~18 cycles per cell, too little to search a 16 × 16 maze and
//!   return; the contest rule is what micromouse users expect.)
//!
//! Without `S` or `G` the import fails, unless [`MicromouseOptions::default_start_goal`] asks
//! for the classic convention: start in the bottom-left cell, goal at the maze centre.

use rato_types::{Beacon, Grid, GridPosition, Lab, Point, SimParams, Target, Wall};

use super::bundle::Maze;
use super::diagnostic::{Diags, FormatError, Parsed};
use super::row_pattern::ROW_WALL_HEIGHT;
use super::xml::{too_big, MAX_TEXT_BYTES};

/// Largest accepted maze side, in cells.
pub const MAX_CELLS: usize = 256;
/// Target radius of an imported goal, in lab units.
pub const GOAL_RADIUS: f64 = 1.0;

/// How the messages for a missing `S` / `G` name the default (the CLI flag and this crate's
/// option).
const DEFAULT_HINT: &str = "ask for the classic default, start in the bottom-left cell and \
goal at the maze centre (`ratolab --default-start-goal`, `MicromouseOptions::default_start_goal`)";

/// How to import a micromouse maze.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct MicromouseOptions {
    /// When `S` or `G` is missing, use the classic convention (start bottom-left, goal at the
    /// centre) instead of failing. Default false.
    pub default_start_goal: bool,
}

/// True when `text` looks like a micromouse maze rather than XML (first non-blank character
/// is a post `o` or `+`).
pub fn looks_like_micromouse(text: &str) -> bool {
    matches!(text.trim_start().chars().next(), Some('o' | '+'))
}

/// The parsed wall grid of a maze: `h[i][c]` is the wall on post line `i` (0 = north edge)
/// above cell column `c`; `v[r][k]` is the wall left of boundary `k` in cell row `r` (0 = top).
pub(crate) struct Walls {
    pub rows: usize,
    pub cols: usize,
    pub h: Vec<Vec<bool>>,
    pub v: Vec<Vec<bool>>,
}

/// Imports a micromouse text maze.
pub fn parse_micromouse(
    file: &str,
    text: &str,
    opts: &MicromouseOptions,
) -> Result<Parsed<Maze>, FormatError> {
    if text.len() > MAX_TEXT_BYTES {
        return Err(too_big(file, text.len()));
    }
    let mut d = Diags::new(file);
    let lines: Vec<(usize, Vec<char>)> = text
        .split('\n')
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end().chars().collect::<Vec<char>>()))
        .skip_while(|(_, l)| l.is_empty())
        .collect();
    let last = lines
        .iter()
        .rposition(|(_, l)| !l.is_empty())
        .map_or(0, |p| p + 1);
    let lines = &lines[..last];
    let Some((first_no, first)) = lines.first() else {
        return Err(FormatError::single(file, 1, 1, "the file is empty"));
    };
    let width = first.len();
    if width < 5
        || !(width - 1).is_multiple_of(4)
        || lines.len() < 3
        || lines.len().is_multiple_of(2)
    {
        return Err(FormatError::single(
            file,
            u(*first_no),
            1,
            format!("not a micromouse maze: expected 2·rows+1 lines of 4·cols+1 characters ('o---o' posts), found {} line(s), the first {width} characters long", lines.len()),
        ));
    }
    let (rows, cols) = ((lines.len() - 1) / 2, (width - 1) / 4);
    if rows > MAX_CELLS || cols > MAX_CELLS {
        return Err(FormatError::single(
            file,
            u(*first_no),
            1,
            format!("the maze is {cols}×{rows} cells; at most {MAX_CELLS} per side are accepted"),
        ));
    }
    let mut w = Walls {
        rows,
        cols,
        h: vec![vec![false; cols]; rows + 1],
        v: vec![vec![false; cols + 1]; rows],
    };
    let mut starts = Vec::new();
    let mut goals = Vec::new();
    for (idx, (no, line)) in lines.iter().enumerate() {
        if line.len() > width {
            d.error(
                (u(*no), u(width + 1)),
                format!(
                    "line is {} characters long; the first line has {width}",
                    line.len()
                ),
            );
            continue;
        }
        let at = |c: usize| line.get(c).copied().unwrap_or(' ');
        if idx % 2 == 0 {
            if line.len() < width {
                // Point at the line's last character, not at a column it does not have.
                d.error(
                    (u(*no), u(line.len().max(1))),
                    format!(
                        "post line is {} characters long; it needs {width} ('o' posts every 4 columns, as the first line)",
                        line.len()
                    ),
                );
                continue;
            }
            post_line(&mut d, *no, idx / 2, &at, &mut w);
        } else {
            cell_line(&mut d, *no, idx / 2, &at, &mut w, &mut starts, &mut goals);
        }
    }
    if d.has_errors() {
        return Err(d.fail());
    }
    check_border(&mut d, lines, &w);
    let maze = build(&mut d, file, &w, &starts, &goals, opts);
    match maze {
        Some(m) => d.finish(m),
        None => Err(d.fail()),
    }
}

fn u(v: usize) -> u32 {
    u32::try_from(v).unwrap_or(u32::MAX)
}

fn post_line(d: &mut Diags, no: usize, i: usize, at: &dyn Fn(usize) -> char, w: &mut Walls) {
    for c in 0..=w.cols {
        let ch = at(4 * c);
        if ch != 'o' && ch != '+' {
            d.error(
                (u(no), u(4 * c + 1)),
                format!("expected a post 'o' at column {}, found {ch:?}", 4 * c + 1),
            );
        }
        if c == w.cols {
            break;
        }
        let seg: String = (1..4).map(|k| at(4 * c + k)).collect();
        match seg.as_str() {
            "---" => w.h[i][c] = true,
            "   " => {}
            _ => d.error(
                (u(no), u(4 * c + 2)),
                format!(
                    "unknown wall segment {seg:?}: a horizontal wall is '---', an opening '   '"
                ),
            ),
        }
    }
}

fn cell_line(
    d: &mut Diags,
    no: usize,
    r: usize,
    at: &dyn Fn(usize) -> char,
    w: &mut Walls,
    starts: &mut Vec<(usize, usize, (u32, u32))>,
    goals: &mut Vec<(usize, usize)>,
) {
    for k in 0..=w.cols {
        match at(4 * k) {
            '|' => w.v[r][k] = true,
            ' ' => {}
            ch => d.error(
                (u(no), u(4 * k + 1)),
                format!("unknown character {ch:?} on a wall position: expected '|' or a space"),
            ),
        }
        if k == w.cols {
            break;
        }
        for j in 1..4 {
            match at(4 * k + j) {
                ' ' => {}
                'S' => starts.push((r, k, (u(no), u(4 * k + j + 1)))),
                'G' => goals.push((r, k)),
                ch => d.error((u(no), u(4 * k + j + 1)), format!("unknown micromouse character {ch:?} in a cell: expected 'S', 'G' or a space")),
            }
        }
    }
}

fn check_border(d: &mut Diags, lines: &[(usize, Vec<char>)], w: &Walls) {
    let mut gaps = 0;
    let mut first = None;
    for c in 0..w.cols {
        for i in [0, w.rows] {
            if !w.h[i][c] {
                gaps += 1;
                first.get_or_insert((lines[2 * i].0, 4 * c + 2));
            }
        }
    }
    for r in 0..w.rows {
        for k in [0, w.cols] {
            if !w.v[r][k] {
                gaps += 1;
                first.get_or_insert((lines[2 * r + 1].0, 4 * k + 1));
            }
        }
    }
    if let Some((no, col)) = first {
        d.warn(
            (u(no), u(col)),
            format!("the outer wall has {gaps} opening(s); the lab border closes them"),
        );
    }
}

/// Centre of cell (text row `r` from the top, column `c`), in lab units.
fn cell_centre(w: &Walls, r: usize, c: usize) -> Point {
    Point::new(2.0 * c as f64 + 1.0, 2.0 * (w.rows - 1 - r) as f64 + 1.0)
}

fn build(
    d: &mut Diags,
    file: &str,
    w: &Walls,
    starts: &[(usize, usize, (u32, u32))],
    goals: &[(usize, usize)],
    opts: &MicromouseOptions,
) -> Option<Maze> {
    let start = match starts {
        [] if opts.default_start_goal => (w.rows - 1, 0),
        [] => {
            d.error(
                (1, 1),
                format!("no start cell 'S': mark one, or {DEFAULT_HINT}"),
            );
            return None;
        }
        [(r, c, _), rest @ ..] => {
            if let Some((_, _, at)) = rest.first() {
                d.warn(
                    *at,
                    format!("{} start cells 'S'; the first is used", starts.len()),
                );
            }
            (*r, *c)
        }
    };
    let centre = if goals.is_empty() {
        if !opts.default_start_goal {
            d.error(
                (1, 1),
                format!("no goal cell 'G': mark the goal cells, or {DEFAULT_HINT}"),
            );
            return None;
        }
        Point::new(w.cols as f64, w.rows as f64)
    } else {
        let n = goals.len() as f64;
        let (sx, sy) = goals
            .iter()
            .map(|&(r, c)| cell_centre(w, r, c))
            .fold((0.0, 0.0), |a, p| (a.0 + p.x, a.1 + p.y));
        Point::new(sx / n, sy / n)
    };
    let heading_deg = start_heading(w, start.0, start.1)?;
    let p0 = cell_centre(w, start.0, start.1);
    let name = file.rsplit(['/', '\\']).next().unwrap_or(file);
    let name = name.strip_suffix(".txt").unwrap_or(name);
    let lab = Lab {
        name: format!("micromouse {name}"),
        width: 2.0 * w.cols as f64,
        height: 2.0 * w.rows as f64,
        walls: walls(w),
        targets: vec![Target {
            center: centre,
            radius: GOAL_RADIUS,
        }],
        beacons: vec![Beacon {
            position: centre,
            height: ROW_WALL_HEIGHT,
        }],
    };
    let grid = Grid {
        positions: vec![GridPosition {
            position: p0,
            heading_deg,
        }],
    };
    Some(Maze {
        lab,
        grid,
        params: scaled_params(w.rows * w.cols),
    })
}

/// First open side of the start cell among north, east, south, west, as a heading in degrees.
/// An enclosed start cell faces north (with a warning).
fn start_heading(w: &Walls, r: usize, c: usize) -> Option<f64> {
    let open = [
        (!w.h[r][c], 90.0),
        (!w.v[r][c + 1], 0.0),
        (!w.h[r + 1][c], -90.0),
        (!w.v[r][c], 180.0),
    ];
    Some(open.iter().find(|(o, _)| *o).map_or(90.0, |(_, h)| *h))
}

/// The default parameters with SimTime (and KeyTime) scaled to `cells` (see module docs).
pub fn scaled_params(cells: usize) -> SimParams {
    let base = SimParams::default();
    let scaled = (12_000 * cells as u64).div_ceil(256).div_ceil(100) * 100;
    let sim_time = u32::try_from(scaled.max(1800)).unwrap_or(u32::MAX);
    SimParams {
        sim_time,
        key_time: sim_time / 4 * 3,
        ..base
    }
}

fn rect(x0: f64, x1: f64, y0: f64, y1: f64) -> Wall {
    let corners = vec![
        Point::new(x0, y0),
        Point::new(x1, y0),
        Point::new(x1, y1),
        Point::new(x0, y1),
    ];
    Wall {
        height: ROW_WALL_HEIGHT,
        corners,
    }
}

/// Interior walls as merged runs: horizontals first (north to south), then verticals.
fn walls(w: &Walls) -> Vec<Wall> {
    let mut out = Vec::new();
    for i in 1..w.rows {
        let y = 2.0 * (w.rows - i) as f64;
        for (a, b) in runs(&w.h[i]) {
            out.push(rect(2.0 * a as f64, 2.0 * b as f64, y - 0.1, y + 0.1));
        }
    }
    for k in 1..w.cols {
        let x = 2.0 * k as f64;
        let column: Vec<bool> = (0..w.rows).rev().map(|r| w.v[r][k]).collect();
        for (a, b) in runs(&column) {
            out.push(rect(x - 0.1, x + 0.1, 2.0 * a as f64, 2.0 * b as f64));
        }
    }
    out
}

/// Maximal runs of `true` as half-open index ranges `[a, b)`.
fn runs(v: &[bool]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, &on) in v.iter().chain(std::iter::once(&false)).enumerate() {
        match (on, start) {
            (true, None) => start = Some(i),
            (false, Some(a)) => {
                out.push((a, i));
                start = None;
            }
            _ => {}
        }
    }
    out
}
