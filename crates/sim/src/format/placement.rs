//! Placement warnings for a loaded maze: the editor's validation ([`crate::validate`]) run on
//! the files `check` and `run` read, its issues turned into located warnings (a start inside
//! a wall, a target the robot disc cannot reach, a start too close to a wall, …).
//!
//! They are warnings, not errors: the official simulator runs such mazes (the unreachable-target
//! benchmarks depend on it). Each is located where the start or target was written: the grid's
//! `<Position>`, the lab's `<Target>`, the micromouse `S` / `G`, or the built-in default grid.
//! Issues the parsers already report (outside the lab, no target, a target smaller than the
//! robot) are not repeated. Only the first [`MAX_VALIDATED`] starts and targets are validated,
//! which bounds the work whatever the files hold.

use rato_types::{Grid, Lab};

use super::bundle::DEFAULT_GRID_XML;
use super::diagnostic::Diagnostic;
use super::line_index::LineIndex;
use super::xml::element_positions;
use crate::validate::{validate, IssueCode, Subject};

/// Most starts and most targets validated (official grids have at most 5 positions).
pub const MAX_VALIDATED: usize = 16;

/// Where the parts of a maze came from.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Sources<'a> {
    /// The lab file: name and text.
    pub lab: (&'a str, &'a str),
    /// The lab is micromouse text (its start and goal are `S` and `G` in it).
    pub micromouse: bool,
    /// The grid file, if one was given (else the micromouse start or the default grid).
    pub grid: Option<(&'a str, &'a str)>,
    /// Validate starts (false: a lab checked without any grid; only its targets).
    pub starts: bool,
}

/// Located warnings for every placement problem of `lab` with `grid` (see the module docs).
pub(crate) fn placement_warnings(lab: &Lab, grid: &Grid, src: &Sources) -> Vec<Diagnostic> {
    let mut lab = lab.clone();
    lab.targets.truncate(MAX_VALIDATED);
    let mut grid = grid.clone();
    grid.positions
        .truncate(if src.starts { MAX_VALIDATED } else { 0 });
    let report = validate(&lab, &grid);
    let mut locator = Locator::new(src);
    report
        .issues
        .iter()
        .filter(|i| {
            !matches!(
                i.code,
                IssueCode::OutsideLab
                    | IssueCode::NoTarget
                    | IssueCode::NoStart
                    | IssueCode::TargetTooSmall
            )
        })
        .map(|i| {
            let (file, (line, col)) = locator.locate(i.subject);
            Diagnostic::warning(&file, line, col, sentence(&i.message))
        })
        .collect()
}

/// The validator's sentence in diagnostic style: lower-case start, no final period.
fn sentence(message: &str) -> String {
    let m = message.strip_suffix('.').unwrap_or(message);
    let mut chars = m.chars();
    match chars.next() {
        Some(c) => c.to_lowercase().chain(chars).collect(),
        None => String::new(),
    }
}

/// Finds (file, position) of starts and targets, parsing each file's positions once.
struct Locator<'a> {
    src: &'a Sources<'a>,
    starts: Option<Vec<(u32, u32)>>,
    targets: Option<Vec<(u32, u32)>>,
}

impl<'a> Locator<'a> {
    fn new(src: &'a Sources<'a>) -> Self {
        Self {
            src,
            starts: None,
            targets: None,
        }
    }

    fn locate(&mut self, subject: Subject) -> (String, (u32, u32)) {
        let (lab_file, lab_text) = self.src.lab;
        match subject {
            Subject::Start(i) => {
                let (file, text) = match self.src.grid {
                    Some(g) => g,
                    None if self.src.micromouse => {
                        return (lab_file.to_string(), char_pos(lab_text, 'S'));
                    }
                    None => ("default-grid.xml", DEFAULT_GRID_XML),
                };
                let list = self
                    .starts
                    .get_or_insert_with(|| element_positions(text, "Position"));
                (file.to_string(), list.get(i).copied().unwrap_or((1, 1)))
            }
            Subject::Target(_) if self.src.micromouse => {
                (lab_file.to_string(), char_pos(lab_text, 'G'))
            }
            Subject::Target(i) => {
                let list = self
                    .targets
                    .get_or_insert_with(|| element_positions(lab_text, "Target"));
                (lab_file.to_string(), list.get(i).copied().unwrap_or((1, 1)))
            }
            Subject::Lab | Subject::Wall(_) | Subject::Border => (lab_file.to_string(), (1, 1)),
        }
    }
}

/// Position of the first `c` in a micromouse text (1:1 when there is none, as with the
/// default start).
fn char_pos(text: &str, c: char) -> (u32, u32) {
    text.find(c)
        .map_or((1, 1), |at| LineIndex::new(text).position(at))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sentences_read_as_diagnostics() {
        assert_eq!(
            sentence("Start 1 at (1, 1) lies inside wall 3."),
            "start 1 at (1, 1) lies inside wall 3"
        );
        assert_eq!(sentence(""), "");
    }
}
