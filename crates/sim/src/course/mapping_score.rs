//! The C2 mapping score, exactly as the official `simulator/mapping_score.awk` (gawk) computes
//! it: for each shift (di, dj) ∈ [−2, 2]², every non-space character of the agent's map line
//! L at column i + dj is compared with the reference line L + di at column i: +10 if equal,
//! −5 otherwise; the best shift's total (the first in di-then-dj order on a tie) times
//! 0.85^(|di| + |dj|).
//!
//! The awk's edges are reproduced: reference lines that are not of the map's width (the tour
//! lines of a `planning.out`) are skipped, the agent's last column is compared only from the
//! second character on (awk arrays start at 1 and `map[0]`, once referenced, counts in
//! `length(map)`), and the empty `map[0]` counts −5 for the shifts dj < 0.
//!
//! Unlike the awk, a malformed agent map is an error located in the file, not a score: the
//! wrong number of lines or of characters in a line, or a character other than space, `X`,
//! `|`, `-` and `I`.

use super::awk;
use crate::format::Diagnostic;

/// The shifts tried in each direction.
pub const MARGIN: i64 = 2;
/// The discount per unit of shift.
pub const DISCOUNT: f64 = 0.85;
/// Characters an agent's map may contain.
pub const MAP_CHARS: &str = " X|-I";

/// A mapping score.
#[derive(Debug, Clone, PartialEq)]
pub struct MappingScore {
    /// The official score: the best shift's total × 0.85^(|di| + |dj|).
    pub score: f64,
    /// The best shift's total before the discount.
    pub raw: i64,
    /// The best shift: reference row offset di and agent column offset dj.
    pub shift: (i64, i64),
    /// Characters of the agent's map that are not spaces.
    pub marked: usize,
}

impl MappingScore {
    /// The score as the awk prints it (`mapping score:N`).
    pub fn awk_line(&self) -> String {
        format!("mapping score:{}", awk::number(self.score))
    }
}

/// The lines of a text as awk reads records (a final newline ends the last record).
pub(super) fn records(text: &str) -> Vec<&str> {
    let mut lines: Vec<&str> = text.split('\n').collect();
    if text.is_empty() || text.ends_with('\n') {
        lines.pop();
    }
    lines
}

/// The map size of a reference text: its first line's width and the number of leading lines
/// of that width.
pub fn reference_size(reference: &str) -> (usize, usize) {
    let lines = records(reference);
    let width = lines.first().map_or(0, |l| l.chars().count());
    let height = lines
        .iter()
        .take_while(|l| l.chars().count() == width)
        .count();
    (width, height)
}

/// Checks that `text` (named `file`) is a map of `width` × `height` characters of
/// [`MAP_CHARS`]; returns its lines.
pub fn check_map(
    file: &str,
    text: &str,
    width: usize,
    height: usize,
) -> Result<Vec<Vec<char>>, Diagnostic> {
    let lines = records(text);
    if lines.is_empty() {
        return Err(Diagnostic::error(
            file,
            1,
            1,
            format!("the map is empty: expected {height} lines of {width} characters"),
        ));
    }
    let mut out = Vec::with_capacity(lines.len());
    for (k, line) in lines.iter().enumerate() {
        let n = line_no(k);
        let chars: Vec<char> = line.chars().collect();
        if let Some((col, &c)) = chars
            .iter()
            .enumerate()
            .find(|(_, c)| !MAP_CHARS.contains(**c))
        {
            let what = match c {
                '\r' => "a carriage return (a Windows line ending; save the file with \\n only)"
                    .to_string(),
                '\t' => "a tab (use spaces)".to_string(),
                c => format!("{c:?}"),
            };
            return Err(Diagnostic::error(
                file,
                n,
                line_no(col),
                format!("unknown character {what}: a map has only spaces, X, |, - and I"),
            ));
        }
        if chars.len() != width {
            return Err(Diagnostic::error(
                file,
                n,
                line_no(chars.len().min(width)),
                format!(
                    "line {n} has {} characters, the map is {width} wide (pad with spaces)",
                    chars.len()
                ),
            ));
        }
        out.push(chars);
    }
    if out.len() != height {
        let (line, col) = if out.len() > height {
            (line_no(height), 1)
        } else {
            (line_no(out.len() - 1), line_no(width))
        };
        return Err(Diagnostic::error(
            file,
            line,
            col,
            format!(
                "the map has {} lines, the lab's map has {height} ({width} × {height} characters)",
                out.len()
            ),
        ));
    }
    Ok(out)
}

fn line_no(k: usize) -> u32 {
    u32::try_from(k + 1).unwrap_or(u32::MAX)
}

/// Scores the agent's map `agent` (file name `file`, for errors) against `reference` (the text
/// of a `mapping.out` or `planning.out`).
pub fn score_mapping(reference: &str, file: &str, agent: &str) -> Result<MappingScore, Diagnostic> {
    let (width, height) = reference_size(reference);
    let map = check_map(file, agent, width, height)?;
    let reference: Vec<Vec<char>> = records(reference)
        .iter()
        .map(|l| l.chars().collect())
        .collect();
    Ok(score_lines(&reference, &map, width))
}

/// The awk's sums over every shift, on checked lines.
pub fn score_lines(reference: &[Vec<char>], map: &[Vec<char>], width: usize) -> MappingScore {
    let span = (2 * MARGIN + 1) as usize;
    let mut totals = vec![0i64; span * span];
    for (k, agent) in map.iter().enumerate() {
        let line = k as i64 + 1;
        let nmap = agent.len() as i64;
        // length(map) once map[0] has been referenced (it is, on the first compared shift).
        let len = if nmap > 0 { nmap + 1 } else { 0 };
        for di in -MARGIN..=MARGIN {
            let r = line + di;
            if r < 1 {
                continue;
            }
            let Some(refline) = reference.get((r - 1) as usize) else {
                continue;
            };
            if refline.len() != width {
                continue;
            }
            for dj in -MARGIN..=MARGIN {
                let slot = ((di + MARGIN) as usize) * span + (dj + MARGIN) as usize;
                for (i0, &want) in refline.iter().enumerate() {
                    let k = i0 as i64 + 1 + dj;
                    if k < 0 || k >= len {
                        continue;
                    }
                    // map[0] is the empty string: never a space, never equal.
                    let got = if k == 0 {
                        None
                    } else {
                        Some(agent[(k - 1) as usize])
                    };
                    if got != Some(' ') {
                        totals[slot] += if got == Some(want) { 10 } else { -5 };
                    }
                }
            }
        }
    }
    let mut best = (-200_000i64, (0i64, 0i64));
    for di in -MARGIN..=MARGIN {
        for dj in -MARGIN..=MARGIN {
            let t = totals[((di + MARGIN) as usize) * span + (dj + MARGIN) as usize];
            if t > best.0 {
                best = (t, (di, dj));
            }
        }
    }
    let (raw, shift) = best;
    let dist = shift.0.abs() + shift.1.abs();
    MappingScore {
        score: raw as f64 * awk::power(DISCOUNT, dist.unsigned_abs()),
        raw,
        shift,
        marked: map.iter().flatten().filter(|&&c| c != ' ').count(),
    }
}
