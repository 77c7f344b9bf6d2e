//! The course challenges' offline scorers for the browser ("Upload my map / path"): thin
//! wrappers of `rato_sim::course`, the same code `ratolab score` runs.

use rato_sim::course::{score_mapping, score_planning, PlanningRules};
use wasm_bindgen::prelude::*;

/// A score for the page: the awk's line, the number and the details.
#[derive(serde::Serialize)]
struct Scored {
    line: String,
    score: f64,
    detail: String,
    /// Mapping: the best shift (reference row offset, agent column offset).
    shift: Option<(i64, i64)>,
}

fn to_js(s: &Scored) -> Result<JsValue, JsError> {
    serde_wasm_bindgen::to_value(s).map_err(|e| JsError::new(&e.to_string()))
}

/// Scores the agent map `text` (file name `file`) against a `mapping.out` or `planning.out`
/// text, as mapping_score.awk; a malformed map is a located error.
#[wasm_bindgen(js_name = scoreMapping)]
pub fn score_mapping_js(reference: &str, file: &str, text: &str) -> Result<JsValue, JsError> {
    let s = score_mapping(reference, file, text).map_err(|d| JsError::new(&d.to_string()))?;
    to_js(&Scored {
        line: s.awk_line(),
        score: s.score,
        detail: format!(
            "best shift {} rows, {} columns (raw {}); {} characters marked",
            s.shift.0, s.shift.1, s.raw, s.marked
        ),
        shift: Some(s.shift),
    })
}

/// Scores the path file `text` (file name `file`) against a `planning.out` text with the
/// rules `2021` or `iris`, as planning_score.awk; a malformed path is a located error.
#[wasm_bindgen(js_name = scorePlanning)]
pub fn score_planning_js(
    reference: &str,
    file: &str,
    text: &str,
    rules: &str,
) -> Result<JsValue, JsError> {
    let rules = PlanningRules::parse(rules)
        .ok_or_else(|| JsError::new(&format!("unknown rules {rules:?}: 2021 or iris")))?;
    let s = score_planning("planning.out", reference, file, text, rules)
        .map_err(|d| JsError::new(&d.to_string()))?;
    let mut detail = format!(
        "rules {}: {} steps, length {}, optimum {}, targets visited {}/{}",
        s.rules.name(),
        s.steps,
        rato_sim::course::awk_number(s.path_length),
        rato_sim::course::awk_number(s.optimum),
        s.targets - s.not_visited.len(),
        s.targets
    );
    if let Some(f) = &s.failure {
        detail = format!("{file}:{}: {}; {detail}", f.line, f.reason);
    }
    to_js(&Scored {
        line: s.awk_line(),
        score: s.score,
        detail,
        shift: None,
    })
}
