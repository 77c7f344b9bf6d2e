//! Export of a [`Maze`] as micromouse text, for mazes on the 2-unit lattice (every wall an
//! axis-aligned 0.2-thick rectangle centred on cell boundaries and spanning whole cells, as
//! row-pattern labs and micromouse imports are). Floor lines (height ≤ 0) are left out; the
//! outer wall is always written. `S` marks the cell of start position 1, `G` the cell(s) the
//! first target's centre lies in (all four around a post, two on an edge).

use super::bundle::Maze;
use super::diagnostic::FormatError;
use super::micromouse::{Walls, MAX_CELLS};

const EPS: f64 = 1e-6;

fn err(msg: String) -> FormatError {
    FormatError::single("micromouse export", 1, 1, msg)
}

fn lattice(v: f64) -> Option<usize> {
    let k = (v / 2.0).round();
    ((v - 2.0 * k).abs() < EPS && k >= 0.0).then_some(k as usize)
}

/// Writes `maze` as micromouse text, or explains why it is not on the lattice.
pub fn write_micromouse(maze: &Maze) -> Result<String, FormatError> {
    let lab = &maze.lab;
    let (Some(cols), Some(rows)) = (lattice(lab.width), lattice(lab.height)) else {
        return Err(err(format!(
            "the lab is {}×{}: both sides must be multiples of the 2-unit cell",
            lab.width, lab.height
        )));
    };
    if cols == 0 || rows == 0 || cols > MAX_CELLS || rows > MAX_CELLS {
        return Err(err(format!(
            "the lab is {cols}×{rows} cells; 1 to {MAX_CELLS} per side can be written"
        )));
    }
    let mut w = Walls {
        rows,
        cols,
        h: vec![vec![false; cols]; rows + 1],
        v: vec![vec![false; cols + 1]; rows],
    };
    for c in 0..cols {
        w.h[0][c] = true;
        w.h[rows][c] = true;
    }
    for r in 0..rows {
        w.v[r][0] = true;
        w.v[r][cols] = true;
    }
    for (i, wall) in lab.walls.iter().enumerate().filter(|(_, w)| w.height > 0.0) {
        mark(&mut w, wall).ok_or_else(|| {
            err(format!(
                "wall {i} is not a 0.2-thick rectangle on the 2-unit cell boundaries"
            ))
        })?;
    }
    let start = maze
        .grid
        .positions
        .first()
        .ok_or_else(|| err("the grid has no start position".into()))?;
    let s = cell_of(&w, start.position.x, start.position.y)
        .ok_or_else(|| err("start position 1 is outside the lab".into()))?;
    if lab.targets.len() != 1 {
        return Err(err(format!(
            "micromouse text has one goal area; this lab has {} targets",
            lab.targets.len()
        )));
    }
    let t = lab.targets[0].center;
    let goals = goal_cells(&w, t.x, t.y);
    if goals.is_empty() {
        return Err(err("the target is outside the lab".into()));
    }
    Ok(render(&w, s, &goals))
}

/// Marks the boundary segments one lattice wall covers; `None` if it is not a lattice wall.
fn mark(w: &mut Walls, wall: &rato_types::Wall) -> Option<()> {
    if wall.corners.len() != 4 {
        return None;
    }
    let xs = wall.corners.iter().map(|p| p.x);
    let ys = wall.corners.iter().map(|p| p.y);
    let (x0, x1) = (
        xs.clone().fold(f64::INFINITY, f64::min),
        xs.fold(f64::NEG_INFINITY, f64::max),
    );
    let (y0, y1) = (
        ys.clone().fold(f64::INFINITY, f64::min),
        ys.fold(f64::NEG_INFINITY, f64::max),
    );
    let axis_aligned = wall.corners.iter().all(|p| {
        ((p.x - x0).abs() < EPS || (p.x - x1).abs() < EPS)
            && ((p.y - y0).abs() < EPS || (p.y - y1).abs() < EPS)
    });
    if !axis_aligned {
        return None;
    }
    if (x1 - x0 - 0.2).abs() < EPS {
        let k = lattice((x0 + x1) / 2.0)?;
        let (a, b) = (lattice(y0)?, lattice(y1)?);
        if k > w.cols || b > w.rows || a >= b {
            return None;
        }
        for j in a..b {
            w.v[w.rows - 1 - j][k] = true;
        }
        Some(())
    } else if (y1 - y0 - 0.2).abs() < EPS {
        let j = lattice((y0 + y1) / 2.0)?;
        let (a, b) = (lattice(x0)?, lattice(x1)?);
        if j > w.rows || b > w.cols || a >= b {
            return None;
        }
        for c in a..b {
            w.h[w.rows - j][c] = true;
        }
        Some(())
    } else {
        None
    }
}

/// (text row from the top, column) of the cell containing (x, y).
fn cell_of(w: &Walls, x: f64, y: f64) -> Option<(usize, usize)> {
    if !(0.0..=2.0 * w.cols as f64).contains(&x) || !(0.0..=2.0 * w.rows as f64).contains(&y) {
        return None;
    }
    let c = ((x / 2.0).floor() as usize).min(w.cols - 1);
    let j = ((y / 2.0).floor() as usize).min(w.rows - 1);
    Some((w.rows - 1 - j, c))
}

/// Every cell whose closed square contains (x, y).
fn goal_cells(w: &Walls, x: f64, y: f64) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for r in 0..w.rows {
        for c in 0..w.cols {
            let (cx, cy) = (2.0 * c as f64 + 1.0, 2.0 * (w.rows - 1 - r) as f64 + 1.0);
            if (x - cx).abs() <= 1.0 + EPS && (y - cy).abs() <= 1.0 + EPS {
                out.push((r, c));
            }
        }
    }
    out
}

fn render(w: &Walls, s: (usize, usize), goals: &[(usize, usize)]) -> String {
    let mut out = String::new();
    for i in 0..=w.rows {
        for c in 0..w.cols {
            out.push('o');
            out.push_str(if w.h[i][c] { "---" } else { "   " });
        }
        out.push_str("o\n");
        if i == w.rows {
            break;
        }
        for k in 0..=w.cols {
            out.push(if w.v[i][k] { '|' } else { ' ' });
            if k < w.cols {
                let mark = if (i, k) == s {
                    " S "
                } else if goals.contains(&(i, k)) {
                    " G "
                } else {
                    "   "
                };
                out.push_str(mark);
            }
        }
        out.push('\n');
    }
    out
}
