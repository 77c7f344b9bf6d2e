//! The C3/C4 planning score, exactly as the official `simulator/planning_score.awk` computes
//! it, in both rule sets (spec §9.5):
//!
//! - the path starts at `0 0`; each step's midpoint must be `X` in the reference map (a step
//!   through a wall, or onto a target's digit, scores 0); a point on a digit visits that
//!   target; the path ends at `0 0`;
//! - **2021** (nunolau): robDist = 2 · steps, raised to at least the optimum; score =
//!   optimum / robDist − unvisited / targets;
//! - **iris** (2023-11 on): robDist = the sum of the step lengths (0 scores 0); the same
//!   formula, capped at visited / targets.
//!
//! The targets are the indices of the reference's order line (plus any digit the path
//! reaches); the optimum is the numeric value of the reference's last line.
//!
//! One difference, on purpose: in the 2021 script an `exit 1` after "Error in path" (or "Path
//! does not start at 0 0") still runs its END block, which prints a second `Planning score`
//! line computed from the path read so far (the iris script guards END with `exiting`); here
//! the score of such a path is the first line's 0, as the rules say (spec §9.5).
//!
//! Unlike the awk, a malformed path file is an error located in the file: an empty file or
//! line, a line without two numbers, a step that is not one cell (2 units, along x or y) long.
//! A well-formed path that breaks a rule scores 0 with the reason, as the awk does.

use super::awk;
use super::mapping_score::{records, reference_size};
use crate::format::Diagnostic;
use std::collections::BTreeMap;

/// Which version of the scorer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PlanningRules {
    /// The 2021/22 scorer (nunolau): path length = 2 · steps, at least the optimum.
    #[default]
    Rules2021,
    /// The iris scorer (2023-11 and later): Euclidean length, capped at the visited share.
    Iris,
}

impl PlanningRules {
    /// `2021` or `iris`.
    pub fn name(self) -> &'static str {
        match self {
            PlanningRules::Rules2021 => "2021",
            PlanningRules::Iris => "iris",
        }
    }

    /// From `2021` / `iris`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "2021" => Some(PlanningRules::Rules2021),
            "iris" => Some(PlanningRules::Iris),
            _ => None,
        }
    }
}

/// A rule the path breaks (the score is then 0, as in the awk).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PathFailure {
    /// 1-based line of the path file.
    pub line: u32,
    /// The awk's message (`Path does not start at 0 0`, `Error in path`, …) with detail.
    pub reason: String,
}

/// A planning score.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanningScore {
    /// The official score.
    pub score: f64,
    /// The rules used.
    pub rules: PlanningRules,
    /// Steps of the path.
    pub steps: usize,
    /// The path length the formula used.
    pub path_length: f64,
    /// The optimum from the reference.
    pub optimum: f64,
    /// The reference's optimal order line, as written.
    pub order: String,
    /// Targets counted, and those not visited (keys as in the awk).
    pub targets: usize,
    /// Targets not visited.
    pub not_visited: Vec<String>,
    /// Why the score is 0, if a rule is broken.
    pub failure: Option<PathFailure>,
}

impl PlanningScore {
    /// The score as the awk prints it (`Planning score: N`).
    pub fn awk_line(&self) -> String {
        format!("Planning score: {}", awk::number(self.score))
    }
}

/// A checked path: points in lab units relative to the start, with their line numbers.
pub type PathPoints = Vec<(u32, f64, f64)>;

/// Parses and checks a path file: one `x y` per line (more fields ignored), consecutive
/// points one cell (2 units along x or y) apart.
pub fn parse_path(file: &str, text: &str) -> Result<PathPoints, Diagnostic> {
    let lines = records(text);
    if lines.iter().all(|l| l.trim().is_empty()) {
        return Err(Diagnostic::error(
            file,
            1,
            1,
            "the path is empty: expected one \"x y\" point per line, from 0 0 back to 0 0",
        ));
    }
    let mut points: PathPoints = Vec::with_capacity(lines.len());
    for (k, line) in lines.iter().enumerate() {
        let n = u32::try_from(k + 1).unwrap_or(u32::MAX);
        let fields = fields(line);
        if fields.is_empty() {
            return Err(Diagnostic::error(
                file,
                n,
                1,
                "empty line: every line is one \"x y\" point (the official scorer reads it as 0 0)",
            ));
        }
        let mut xy = [0.0; 2];
        for (slot, name) in xy.iter_mut().zip(["x", "y"]) {
            let idx = usize::from(name == "y");
            let Some(&(col, tok)) = fields.get(idx) else {
                let col = line.chars().count() + 1;
                return Err(Diagnostic::error(
                    file,
                    n,
                    u32::try_from(col).unwrap_or(u32::MAX),
                    format!("missing {name}: every line is one \"x y\" point"),
                ));
            };
            match tok.parse::<f64>() {
                Ok(v) if v.is_finite() => *slot = v,
                _ => {
                    return Err(Diagnostic::error(
                        file,
                        n,
                        col,
                        format!("{name} is {tok:?}, not a number"),
                    ))
                }
            }
        }
        if let Some(&(_, px, py)) = points.last() {
            let (dx, dy) = (xy[0] - px, xy[1] - py);
            let one_cell = (dx.abs() == 2.0 && dy == 0.0) || (dx == 0.0 && dy.abs() == 2.0);
            if !one_cell {
                return Err(Diagnostic::error(
                    file,
                    n,
                    1,
                    format!(
                        "the step from {} {} to {} {} is not one cell long (2 units along x or y)",
                        awk::number(px),
                        awk::number(py),
                        awk::number(xy[0]),
                        awk::number(xy[1])
                    ),
                ));
            }
        }
        points.push((n, xy[0], xy[1]));
    }
    Ok(points)
}

/// awk's default field splitting: runs of blanks separate, leading blanks skipped; each
/// field with its 1-based column.
fn fields(line: &str) -> Vec<(u32, &str)> {
    let mut out = Vec::new();
    let mut start: Option<usize> = None;
    let mut col = 0u32;
    let mut start_col = 0u32;
    for (i, c) in line.char_indices() {
        col += 1;
        let blank = c == ' ' || c == '\t' || c == '\r';
        match (blank, start) {
            (false, None) => {
                start = Some(i);
                start_col = col;
            }
            (true, Some(s)) => {
                out.push((start_col, &line[s..i]));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((start_col, &line[s..]));
    }
    out
}

/// The reference as the planning awk reads it.
struct Reference<'a> {
    lines: Vec<&'a str>,
    width: usize,
    height: usize,
}

impl Reference<'_> {
    /// `mapref[Y][X]`: row Y from the bottom, column X, both 1-based.
    fn at(&self, x_rel: f64, y_rel: f64) -> Option<char> {
        let y = y_rel + self.height.div_ceil(2) as f64;
        let x = x_rel + self.width.div_ceil(2) as f64;
        if y < 1.0 || x < 1.0 || y > self.height as f64 || y.fract() != 0.0 || x.fract() != 0.0 {
            return None;
        }
        let line = self.lines.get(self.height - y as usize)?;
        line.chars().nth(x as usize - 1)
    }
}

/// Scores the path `path` (file `file`) against the text of a `planning.out` (named
/// `reference_file`, for errors) with `rules`.
pub fn score_planning(
    reference_file: &str,
    reference: &str,
    file: &str,
    path: &str,
    rules: PlanningRules,
) -> Result<PlanningScore, Diagnostic> {
    let (width, height) = reference_size(reference);
    let lines = records(reference);
    if lines.len() < height + 2 || width == 0 {
        return Err(Diagnostic::error(
            reference_file,
            u32::try_from(lines.len().max(1)).unwrap_or(u32::MAX),
            1,
            "this reference has no optimal tour (its lab has fewer than 2 beacons, or it is a \
             mapping.out): planning is scored against a planning.out with its order and length",
        ));
    }
    let points = parse_path(file, path)?;
    let order = lines[height].to_string();
    let optimum = awk::numeric_value(fields(lines[lines.len() - 1]).first().map_or("", |f| f.1));
    let mut visited: BTreeMap<String, bool> = fields(&order)
        .into_iter()
        .map(|(_, t)| (t.to_string(), false))
        .collect();
    let map = Reference {
        lines,
        width,
        height,
    };
    let mut failure = None;
    let mut path_length = 0.0;
    let (first_line, x0, y0) = points[0];
    if x0 != 0.0 || y0 != 0.0 {
        failure = Some(PathFailure {
            line: first_line,
            reason: "Path does not start at 0 0".into(),
        });
    } else {
        visited.insert("0".into(), true);
        for w in points.windows(2) {
            let ((_, px, py), (n, x, y)) = (w[0], w[1]);
            let (mx, my) = (px + (x - px) / 2.0, py + (y - py) / 2.0);
            if map.at(mx, my) != Some('X') {
                failure = Some(PathFailure {
                    line: n,
                    reason: format!(
                        "Error in path: the step from {} {} to {} {} crosses {} in the reference map",
                        awk::number(px),
                        awk::number(py),
                        awk::number(x),
                        awk::number(y),
                        match map.at(mx, my) {
                            Some(' ') | None => "a wall or unknown ground".to_string(),
                            Some(c) => format!("'{c}'"),
                        }
                    ),
                });
                break;
            }
            if let Some(d) = map.at(x, y).and_then(|c| c.to_digit(10)) {
                visited.insert(d.to_string(), true);
            }
            path_length +=
                libm::sqrt(4.0 * ((x - px) / 2.0).powi(2) + 4.0 * ((y - py) / 2.0).powi(2));
        }
    }
    let &(last_line, xl, yl) = points.last().unwrap_or(&points[0]);
    if failure.is_none() && (xl != 0.0 || yl != 0.0) {
        failure = Some(PathFailure {
            line: last_line,
            reason: "Path does not finish at 0 0".into(),
        });
    }
    let steps = points.len() - 1;
    let targets = visited.len();
    let not_visited: Vec<String> = visited
        .iter()
        .filter(|(_, &v)| !v)
        .map(|(k, _)| k.clone())
        .collect();
    let nv = not_visited.len() as f64;
    let n = targets.max(1) as f64;
    let (score, path_length) = if failure.is_some() {
        (0.0, path_length)
    } else {
        match rules {
            PlanningRules::Rules2021 => {
                let rob = (2 * steps) as f64;
                let rob = if rob < optimum { optimum } else { rob };
                (optimum / rob - nv / n, rob)
            }
            PlanningRules::Iris => {
                if path_length == 0.0 {
                    (0.0, 0.0)
                } else {
                    let s = optimum / path_length - nv / n;
                    let cap = (n - nv) / n;
                    (if s > cap { cap } else { s }, path_length)
                }
            }
        }
    };
    Ok(PlanningScore {
        score,
        rules,
        steps,
        path_length,
        optimum,
        order: order.trim().to_string(),
        targets,
        not_visited,
        failure,
    })
}
