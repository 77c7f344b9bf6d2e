//! The benchmark table as aligned text and as Markdown, one row per maze and the totals.

use super::row::Row;

/// Column headers; `cells` gives one row's values in the same order.
const HEADERS: [&str; COLUMNS] = [
    "maze",
    "runs",
    "success",
    "collisions",
    "no-coll",
    "ended",
    "arrival",
    "explore",
    "return",
    "lower bd",
    "ratio",
    "ratio p90",
    "to FINISHED",
    "mapped",
    "step µs",
    "p99.9 µs",
    "max µs",
    "score",
];

const COLUMNS: usize = 18;

fn cells(r: &Row) -> [String; COLUMNS] {
    let f0 = |v: Option<f64>| v.map_or("-".into(), |x| format!("{x:.0}"));
    let f1 = |v: Option<f64>| v.map_or("-".into(), |x| format!("{x:.1}"));
    let f2 = |v: Option<f64>| v.map_or("-".into(), |x| format!("{x:.2}"));
    [
        r.name.clone(),
        r.runs.to_string(),
        format!("{:.1}%", r.success_rate),
        r.collisions.to_string(),
        format!("{:.0}%", r.collision_free_rate),
        format!("{:.0}%", r.finished_rate),
        f0(r.median_arrival_cycle),
        f0(r.median_exploration_cycles),
        f0(r.median_return_cycles),
        r.return_lower_bound_cycles
            .map_or("-".into(), |c| c.to_string()),
        f2(r.return_ratio),
        f2(r.return_ratio_p90),
        f0(r.median_finished_cycle),
        r.exploration_share
            .map_or("-".into(), |x| format!("{:.0}%", 100.0 * x)),
        f1(r.step_us_median),
        f1(r.step_us_p999),
        f0(r.step_us_max),
        r.median_score.map_or("-".into(), |x| format!("{x:.0}")),
    ]
}

/// The table as aligned text: one row per maze, then the totals.
pub fn text(rows: &[Row], total: &Row) -> String {
    let all: Vec<[String; COLUMNS]> = rows
        .iter()
        .chain(std::iter::once(total))
        .map(cells)
        .collect();
    let mut widths = HEADERS.map(|h| h.chars().count());
    for c in &all {
        for (w, s) in widths.iter_mut().zip(c) {
            *w = (*w).max(s.chars().count());
        }
    }
    let fmt_line = |c: &[String]| {
        let mut s = String::new();
        for (i, (cell, w)) in c.iter().zip(widths).enumerate() {
            if i == 0 {
                s.push_str(&format!("{cell:<w$}"));
            } else {
                s.push_str(&format!("  {cell:>w$}"));
            }
        }
        s.trim_end().to_string() + "\n"
    };
    let head: Vec<String> = HEADERS.iter().map(|h| (*h).to_string()).collect();
    let mut out = fmt_line(&head);
    let rule: usize = widths.iter().sum::<usize>() + 2 * (widths.len() - 1);
    out.push_str(&"-".repeat(rule));
    out.push('\n');
    for (i, c) in all.iter().enumerate() {
        if i == rows.len() {
            out.push_str(&"-".repeat(rule));
            out.push('\n');
        }
        out.push_str(&fmt_line(c));
    }
    out
}

/// One line listing how many runs ended in each final agent state.
pub fn final_states_line(row: &Row) -> String {
    let parts: Vec<String> = row
        .final_states
        .iter()
        .map(|(s, k)| format!("{s} {k}"))
        .collect();
    format!("final states: {}", parts.join(", "))
}

/// The table as Markdown.
pub fn markdown(rows: &[Row], total: &Row) -> String {
    let mut out = format!("| {} |\n", HEADERS.join(" | "));
    out.push_str(&format!("|{}\n", "---|".repeat(HEADERS.len())));
    for r in rows {
        out.push_str(&format!("| {} |\n", cells(r).join(" | ")));
    }
    let mut t = cells(total);
    t[0] = format!("**{}**", t[0]);
    out.push_str(&format!("| {} |\n", t.join(" | ")));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cmd::bench::histogram::Histogram;
    use crate::cmd::bench::record::RunRecord;
    use crate::cmd::bench::row::{row, tests::record};

    #[test]
    fn tables_render() {
        let runs = [record(1, true, 0, Some(150)), record(2, false, 0, None)];
        let refs: Vec<&RunRecord> = runs.iter().collect();
        let r = row("m", &refs, &Histogram::default());
        assert_eq!(
            final_states_line(&r),
            "final states: EXPLORING 1, FINISHED 1"
        );
        let t = text(std::slice::from_ref(&r), &r);
        assert!(t.lines().count() == 5 && t.contains("50.0%"), "{t}");
        assert!(t.contains("ratio p90") && t.contains("mapped"), "{t}");
        let md = markdown(std::slice::from_ref(&r), &r);
        assert!(md.starts_with("| maze |") && md.contains("**m**"), "{md}");
        assert_eq!(
            md.lines().nth(1).map(|l| l.matches('|').count()),
            Some(COLUMNS + 1)
        );
    }
}
