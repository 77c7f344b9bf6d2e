//! Aggregating benchmark runs per maze and printing the table (text and Markdown).

use rato_session::RunStats;
use serde::Serialize;

/// One maze's row of the table (also the JSON `mazes` item).
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    /// Maze name.
    pub name: String,
    /// Runs (seeds).
    pub runs: usize,
    /// Successful runs.
    pub successes: usize,
    /// Success rate in percent.
    pub success_rate: f64,
    /// Collision onsets over all runs.
    pub collisions: u32,
    /// Runs without a collision, percent.
    pub collision_free_rate: f64,
    /// Runs whose robot finished (EndLed, or ReturningLed off-target) before SimTime, percent:
    /// on an unreachable target, the runs that ended in a terminal state.
    pub finished_rate: f64,
    /// Median cycle of the first target visit (runs that visited).
    pub median_arrival_cycle: Option<f64>,
    /// Median cycles before the return started (runs where it started): exploration until the
    /// target is found plus the search for the best way back.
    pub median_exploration_cycles: Option<f64>,
    /// Median return cycles (successful returns).
    pub median_return_cycles: Option<f64>,
    /// Median return lower bound in cycles (disc shortest path at 0.15 per cycle).
    pub return_lower_bound_cycles: Option<f64>,
    /// Median of return cycles / lower bound over the runs that returned.
    pub return_ratio: Option<f64>,
    /// Median score (penalty: lower is better).
    pub median_score: Option<f64>,
    /// Final agent states and how many runs ended in each, sorted by name.
    pub final_states: Vec<(String, usize)>,
}

/// The median of `v` (mean of the middle two for an even count); `None` when empty.
pub fn median(mut v: Vec<f64>) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    Some(if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    })
}

/// Aggregate runs into a row.
pub fn row(name: &str, runs: &[&RunStats]) -> Row {
    let n = runs.len();
    let successes = runs.iter().filter(|r| r.success).count();
    let pct = |k: usize| {
        if n == 0 {
            0.0
        } else {
            100.0 * k as f64 / n as f64
        }
    };
    let collision_free = runs.iter().filter(|r| r.collisions == 0).count();
    let mut states: Vec<(String, usize)> = Vec::new();
    for r in runs {
        match states.iter_mut().find(|(s, _)| *s == r.final_state) {
            Some((_, k)) => *k += 1,
            None => states.push((r.final_state.clone(), 1)),
        }
    }
    states.sort();
    Row {
        name: name.to_string(),
        runs: n,
        successes,
        success_rate: pct(successes),
        collisions: runs.iter().map(|r| r.collisions).sum(),
        collision_free_rate: pct(collision_free),
        finished_rate: pct(runs.iter().filter(|r| r.finish_cycle.is_some()).count()),
        median_arrival_cycle: median(
            runs.iter()
                .filter_map(|r| r.arrival_cycle.filter(|_| r.visited))
                .map(f64::from)
                .collect(),
        ),
        median_exploration_cycles: median(
            runs.iter()
                .filter_map(|r| r.exploration_cycles())
                .map(f64::from)
                .collect(),
        ),
        median_return_cycles: median(
            runs.iter()
                .filter_map(|r| r.return_cycles)
                .map(f64::from)
                .collect(),
        ),
        return_lower_bound_cycles: median(
            runs.iter()
                .filter_map(|r| r.return_cycles_lower_bound)
                .map(f64::from)
                .collect(),
        ),
        return_ratio: median(runs.iter().filter_map(|r| r.return_ratio()).collect()),
        median_score: median(runs.iter().map(|r| r.score).collect()),
        final_states: states,
    }
}

const HEADERS: [&str; 12] = [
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
    "score",
];

fn cells(r: &Row) -> [String; 12] {
    let f0 = |v: Option<f64>| v.map_or("-".into(), |x| format!("{x:.0}"));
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
        r.return_ratio.map_or("-".into(), |x| format!("{x:.2}")),
        r.median_score.map_or("-".into(), |x| format!("{x:.0}")),
    ]
}

/// The table as aligned text: one row per maze, then the totals.
pub fn text(rows: &[Row], total: &Row) -> String {
    let all: Vec<[String; 12]> = rows
        .iter()
        .chain(std::iter::once(total))
        .map(cells)
        .collect();
    let mut widths = HEADERS.map(str::len);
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

    fn stats(success: bool, collisions: u32, ret: Option<u32>) -> RunStats {
        RunStats {
            lab: "l".into(),
            seed: 1,
            agent: "a".into(),
            visited: success,
            returned: success,
            success,
            collisions,
            arrival_cycle: Some(100),
            return_start_cycle: Some(300),
            finish_cycle: ret.map(|r| 300 + r),
            return_cycles: ret,
            return_distance_lower_bound: Some(15.0),
            return_cycles_lower_bound: Some(100),
            score: 10.0,
            final_state: if success {
                "FINISHED".into()
            } else {
                "EXPLORING".into()
            },
            cycles_simulated: 600,
            wall_ms: 1.0,
        }
    }

    #[test]
    fn medians() {
        assert_eq!(median(vec![]), None);
        assert_eq!(median(vec![3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(vec![4.0, 1.0, 2.0, 3.0]), Some(2.5));
    }

    #[test]
    fn rows_aggregate_and_render() {
        let runs = [
            stats(true, 0, Some(150)),
            stats(true, 2, Some(250)),
            stats(false, 0, None),
        ];
        let refs: Vec<&RunStats> = runs.iter().collect();
        let r = row("m", &refs);
        assert_eq!((r.runs, r.successes, r.collisions), (3, 2, 2));
        assert!((r.success_rate - 66.666).abs() < 0.01);
        assert!((r.finished_rate - 66.666).abs() < 0.01);
        assert_eq!(
            r.median_arrival_cycle,
            Some(100.0),
            "only runs that visited"
        );
        assert_eq!(r.median_return_cycles, Some(200.0));
        assert_eq!(
            final_states_line(&r),
            "final states: EXPLORING 1, FINISHED 2"
        );
        assert_eq!(r.return_ratio, Some(2.0));
        assert_eq!(
            r.final_states,
            vec![("EXPLORING".to_string(), 1), ("FINISHED".to_string(), 2)]
        );
        let t = text(std::slice::from_ref(&r), &r);
        assert!(t.lines().count() == 5 && t.contains("66.7%"), "{t}");
        let md = markdown(std::slice::from_ref(&r), &r);
        assert!(md.starts_with("| maze |") && md.contains("**m**"), "{md}");
    }
}
