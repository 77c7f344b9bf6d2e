//! Expansion of `<Row Pos Pattern>` maze text into wall polygons (spec §6.1, §6.2).
//!
//! Two grammars, exactly as the official loaders read them:
//! - [`RowGrammar::Classic`] (2016 and 2021): even `Pos` rows read only `|` (a 0.2 × 2 vertical
//!   wall at x = 2(c+1)/3); odd rows read `-` runs at columns c ≡ 0 (mod 3), closed by a space or
//!   by a `-` at exactly column 39; a run still open at the end of the string is dropped.
//! - [`RowGrammar::Iris`] (2022+): `|`, `/`, `\` in any row, `-` runs in both parities (runs in
//!   even rows are height-0 floor lines), and the Row's optional `Height` (default 4).
//!
//! Columns count characters. Quirks are reproduced and reported as warnings with the column.
//! This module does no XML; it turns one pattern string into walls.

use rato_types::{Point, Wall};

/// Cell size of row-pattern labs (`PATHCUBESIZE`), in lab units.
pub const CELL: f64 = 2.0;
/// Wall height used for row walls when the Row gives none (and always in the classic grammar).
pub const ROW_WALL_HEIGHT: f64 = 4.0;
/// The column at which a `-` closes (or opens and closes) a horizontal run.
pub const COLUMN_39: usize = 39;

/// Which official row grammar to apply.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RowGrammar {
    /// Pick [`RowGrammar::Iris`] when any Row uses something only iris reads (a `Height`
    /// attribute, `/` or `\`, `|` in an odd row, a `-` run in an even row), else
    /// [`RowGrammar::Classic`]. This is the default.
    #[default]
    Auto,
    /// The 2016/2021 grammar.
    Classic,
    /// The iris (2022+) grammar.
    Iris,
}

/// One row to expand.
#[derive(Debug, Clone, Copy)]
pub struct RowSpec<'a> {
    /// `Pos` (row index; even = cell row, odd = wall line).
    pub pos: i64,
    /// The `Pattern` text.
    pub pattern: &'a str,
    /// The iris `Height` attribute, if given.
    pub height: Option<f64>,
}

/// A quirk or oddity found while expanding, at a character column (0-based) of the pattern.
#[derive(Debug, Clone, PartialEq)]
pub struct RowNote {
    /// 0-based character column in the pattern.
    pub column: usize,
    /// What happened.
    pub message: String,
}

/// Expands one row, appending walls in the official order (left to right as found).
/// `lab_cells` is the lab width in cells (for the column-39 note).
pub fn expand_row(
    row: &RowSpec,
    grammar: RowGrammar,
    lab_cells: usize,
    walls: &mut Vec<Wall>,
) -> Vec<RowNote> {
    let iris = grammar == RowGrammar::Iris;
    let mut notes = Vec::new();
    let height = if iris {
        row.height.unwrap_or(ROW_WALL_HEIGHT)
    } else {
        ROW_WALL_HEIGHT
    };
    let odd = row.pos.rem_euclid(2) == 1;
    let p = row.pos as f64;
    let mut open: Option<usize> = None;
    let mut count = 0usize;
    for (col, ch) in row.pattern.chars().enumerate() {
        count = col + 1;
        let vertical_here = ch == '|' && (iris || !odd);
        if vertical_here {
            if col % 3 != 2 {
                notes.push(note(col, format!("'|' at column {col} is off the cell boundaries (walls sit at columns 3k+2); wall placed at x = {:.4}", 2.0 * (col as f64 + 1.0) / 3.0)));
            }
            walls.push(vertical(col, p, height, iris));
            continue;
        }
        if iris && (ch == '/' || ch == '\\') {
            if col % 3 != 0 {
                notes.push(note(col, format!("'{ch}' at column {col} is off the cell corners (diagonals sit at columns 3k)")));
            }
            walls.push(diagonal(col, p, height, ch == '/'));
            continue;
        }
        if !iris && ch == '|' {
            notes.push(note(col, "'|' in an odd (wall-line) row is ignored by the 2016/2021 grammar (iris would draw it)".to_string()));
            continue;
        }
        if !odd && !iris {
            if ch == '-' && col % 3 == 0 {
                notes.push(note(col, "'-' in an even (cell) row is ignored by the 2016/2021 grammar (iris draws a floor line)".to_string()));
            }
            continue;
        }
        if col % 3 != 0 {
            continue;
        }
        if ch == '-' && open.is_none() {
            open = Some(col);
        }
        let closes_39 = ch == '-' && col == COLUMN_39;
        if (ch == ' ' && open.is_some()) || closes_39 {
            let start = open.take().unwrap_or(col);
            let end = if ch == '-' { col } else { col - 3 };
            if closes_39 && lab_cells != 14 {
                notes.push(note(col, format!("'-' at column 39 closes the run (official rule for 14-cell labs) although this lab is {lab_cells} cells wide")));
            }
            let h = if odd { height } else { 0.0 };
            walls.push(horizontal(start, end, p, h, iris));
        } else if odd && ch != '-' && ch != ' ' {
            notes.push(note(
                col,
                format!("'{ch}' at column {col} neither starts nor ends a horizontal wall"),
            ));
        }
    }
    if let Some(start) = open {
        notes.push(note(start, format!("the horizontal run starting at column {start} is still open at the end of the pattern and is dropped, as the official loader does (end it with a space)")));
    }
    let expected = 3 * lab_cells.max(1) - 1;
    if count > expected + 1 {
        notes.push(note(expected, format!("the pattern has {count} characters; a lab {lab_cells} cells wide needs {expected}, the rest lies outside the lab")));
    }
    notes
}

fn note(column: usize, message: String) -> RowNote {
    RowNote { column, message }
}

fn rect(x0: f64, x1: f64, y0: f64, y1: f64, height: f64) -> Wall {
    Wall {
        height,
        corners: vec![
            Point::new(x0, y0),
            Point::new(x1, y0),
            Point::new(x1, y1),
            Point::new(x0, y1),
        ],
    }
}

/// `|` at column `col` of row `pos`: the official 2021 and iris formulas (they round alike for
/// boundary columns but are kept separate so both match their simulator bit for bit).
fn vertical(col: usize, pos: f64, height: f64, iris: bool) -> Wall {
    let k = (col as f64 + 1.0) / 3.0;
    let y0 = (pos * 0.5) * CELL;
    let y1 = (pos * 0.5 + 1.0) * CELL;
    let (x0, x1) = if iris {
        (k * CELL - 0.1, k * CELL + 0.1)
    } else {
        ((k - 0.05) * CELL, (k + 0.05) * CELL)
    };
    rect(x0, x1, y0, y1, height)
}

/// A `-` run from cell column `start` to `end` (pattern columns, multiples of 3).
fn horizontal(start: usize, end: usize, pos: f64, height: f64, iris: bool) -> Wall {
    let x0 = (start as f64 / 3.0) * CELL;
    let x1 = (end as f64 / 3.0 + 1.0) * CELL;
    let (y0, y1) = if iris {
        (
            (pos + 1.0) * 0.5 * CELL - 0.1,
            (pos + 1.0) * 0.5 * CELL + 0.1,
        )
    } else {
        (
            ((pos + 1.0) * 0.5 - 0.05) * CELL,
            ((pos + 1.0) * 0.5 + 0.05) * CELL,
        )
    };
    rect(x0, x1, y0, y1, height)
}

/// `/` (rising) or `\` (falling) across the cell whose left edge is at column `col`: a band
/// 0.2 wide. Corners are listed counter-clockwise (iris lists `\` clockwise; the winding does
/// not change any distance, ray or corner computation).
fn diagonal(col: usize, pos: f64, height: f64, rising: bool) -> Wall {
    // Offsets across the band: the official code uses cos for x and sin for y (they differ
    // in the last bit at π/4).
    let hx = 0.1 * libm::cos(std::f64::consts::FRAC_PI_4);
    let hy = 0.1 * libm::sin(std::f64::consts::FRAC_PI_4);
    let xa = (col as f64 / 3.0) * CELL;
    let xb = ((col as f64 + 3.0) / 3.0) * CELL;
    let ylo = (pos * 0.5) * CELL;
    let yhi = (pos * 0.5 + 1.0) * CELL;
    let corners = if rising {
        vec![
            Point::new(xa - hx, ylo + hy),
            Point::new(xa + hx, ylo - hy),
            Point::new(xb + hx, yhi - hy),
            Point::new(xb - hx, yhi + hy),
        ]
    } else {
        vec![
            Point::new(xb - hx, ylo - hy),
            Point::new(xb + hx, ylo + hy),
            Point::new(xa + hx, yhi + hy),
            Point::new(xa - hx, yhi - hy),
        ]
    };
    Wall { height, corners }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn expand(
        pos: i64,
        pattern: &str,
        grammar: RowGrammar,
        cells: usize,
    ) -> (Vec<Wall>, Vec<RowNote>) {
        let mut walls = Vec::new();
        let notes = expand_row(
            &RowSpec {
                pos,
                pattern,
                height: None,
            },
            grammar,
            cells,
            &mut walls,
        );
        (walls, notes)
    }

    fn xs(w: &Wall) -> (f64, f64, f64, f64) {
        (
            w.corners[0].x,
            w.corners[2].x,
            w.corners[0].y,
            w.corners[2].y,
        )
    }

    #[test]
    fn spec_small_example() {
        let (w, n) = expand(2, "     |  ", RowGrammar::Classic, 3);
        assert_eq!(w.len(), 1);
        let (x0, x1, y0, y1) = xs(&w[0]);
        assert!(
            (x0 - 3.9).abs() < 1e-12 && (x1 - 4.1).abs() < 1e-12 && y0 == 2.0 && y1 == 4.0,
            "{w:?}"
        );
        assert!(n.is_empty(), "{n:?}");
        let (w, _) = expand(1, "--+     ", RowGrammar::Classic, 3);
        assert_eq!(w.len(), 1);
        let (x0, x1, y0, y1) = xs(&w[0]);
        assert!(x0 == 0.0 && x1 == 2.0 && (y0 - 1.9).abs() < 1e-12 && (y1 - 2.1).abs() < 1e-12);
        let (w, _) = expand(0, "        ", RowGrammar::Classic, 3);
        assert!(w.is_empty());
    }

    #[test]
    fn open_run_is_dropped_with_a_warning() {
        // 3-cell lab, run reaching the last cell with no trailing space: dropped.
        let (w, n) = expand(1, "      --", RowGrammar::Classic, 3);
        assert!(w.is_empty());
        assert_eq!(n.len(), 1);
        assert_eq!(n[0].column, 6);
        assert!(n[0].message.contains("dropped"));
    }

    #[test]
    fn column_39_closes_including_that_cell() {
        let mut p: String = " ".repeat(39);
        p.push_str("--");
        let (w, n) = expand(1, &p, RowGrammar::Classic, 14);
        assert_eq!(w.len(), 1, "one-cell wall opened and closed at 39");
        let (x0, x1, _, _) = xs(&w[0]);
        assert!(x0 == 26.0 && x1 == 28.0);
        assert!(n.is_empty());
        // In a 16-cell lab the rule still applies, and is reported.
        let (w, n) = expand(1, &p, RowGrammar::Classic, 16);
        assert_eq!(w.len(), 1);
        assert!(n.iter().any(|n| n.column == 39));
    }

    #[test]
    fn separators_are_ignored_and_columns_count_chars() {
        let (w, n) = expand(1, "  ·--·  ", RowGrammar::Classic, 3);
        assert_eq!(w.len(), 1);
        let (x0, x1, _, _) = xs(&w[0]);
        assert!(x0 == 2.0 && x1 == 4.0, "{w:?}");
        assert!(n.is_empty());
    }

    #[test]
    fn classic_ignores_iris_only_marks_and_warns() {
        let (w, n) = expand(1, "  |     ", RowGrammar::Classic, 3);
        assert!(w.is_empty());
        assert_eq!(n.len(), 1);
        let (w, _) = expand(1, "  |     ", RowGrammar::Iris, 3);
        assert_eq!(w.len(), 1);
    }

    #[test]
    fn iris_even_row_runs_are_floor_lines_and_diagonals_are_bands() {
        let (w, _) = expand(2, "--+  /  \\  ", RowGrammar::Iris, 4);
        assert_eq!(w.len(), 3);
        let floor = w.iter().find(|w| w.height == 0.0).expect("floor line");
        assert!((floor.corners[0].y - 2.9).abs() < 1e-12);
        for d in w.iter().filter(|w| w.height != 0.0) {
            let c = &d.corners;
            let area2: f64 = (0..4)
                .map(|i| c[i].x * c[(i + 1) % 4].y - c[(i + 1) % 4].x * c[i].y)
                .sum();
            assert!(
                (area2 / 2.0 - 0.2 * 8f64.sqrt()).abs() < 1e-9,
                "band 0.2 x 2√2, ccw: {area2}"
            );
        }
    }
}
