//! Aggregating benchmark runs: one [`Row`] per maze and the totals, and the [`Summary`] of a
//! bench file. A bench and a merge of its shards aggregate with the same code.

use serde::Serialize;

use super::histogram::Histogram;
use super::record::RunRecord;

/// One maze's row of the table (also the JSON summary's `mazes` item). Cycles are simulator
/// cycles; medians and percentiles interpolate linearly between order statistics.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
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
    /// 90th percentile of return cycles / lower bound over the runs that returned.
    pub return_ratio_p90: Option<f64>,
    /// Median cycle at which the agent entered `FINISHED` (runs that did).
    pub median_finished_cycle: Option<f64>,
    /// Median exploration share (0–1): the fraction of the reachable floor mapped at the end.
    pub exploration_share: Option<f64>,
    /// Median agent `step` time over every cycle of every run, µs.
    pub step_us_median: Option<f64>,
    /// 99.9th percentile of the agent `step` time over every cycle of every run, µs.
    pub step_us_p999: Option<f64>,
    /// Longest agent `step` of any run, µs.
    pub step_us_max: Option<f64>,
    /// Median score (penalty: lower is better).
    pub median_score: Option<f64>,
    /// Final agent states and how many runs ended in each, sorted by name.
    pub final_states: Vec<(String, usize)>,
}

/// The last line of a bench file: the table and what is missing.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Summary {
    /// One row per maze, in run-list order (mazes with no run in this file are left out).
    pub mazes: Vec<Row>,
    /// Every run together.
    pub total: Row,
    /// Mazes with at least one run that could not be done.
    pub failed_mazes: Vec<String>,
    /// Runs done (whatever their outcome).
    pub runs_done: u64,
    /// Runs that could not be done.
    pub runs_failed: u64,
    /// Runs the file is meant to hold.
    pub runs_in_file: u64,
    /// Every run of the file was done or failed (none missing).
    pub complete: bool,
}

/// The `q`-quantile (0 ≤ q ≤ 1) of `v`, interpolating linearly between order statistics (the
/// median of an even count is the mean of the middle two); `None` when empty.
pub fn quantile(mut v: Vec<f64>, q: f64) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let pos = q.clamp(0.0, 1.0) * (v.len() - 1) as f64;
    let (lo, frac) = (pos.floor() as usize, pos - pos.floor());
    let hi = (lo + 1).min(v.len() - 1);
    Some(v[lo] + (v[hi] - v[lo]) * frac)
}

/// The median of `v`; `None` when empty.
pub fn median(v: Vec<f64>) -> Option<f64> {
    quantile(v, 0.5)
}

/// Microseconds from nanoseconds.
fn us(ns: f64) -> f64 {
    ns / 1e3
}

/// The median, 99.9th percentile and maximum of a step-time histogram, µs.
pub fn step_figures(h: &Histogram) -> [Option<f64>; 3] {
    [
        h.quantile_ns(0.5).map(us),
        h.quantile_ns(0.999).map(us),
        h.max_ns().map(|m| us(m as f64)),
    ]
}

/// Aggregate runs into a row; `steps` is the merged step-time histogram of the same runs.
pub fn row(name: &str, runs: &[&RunRecord], steps: &Histogram) -> Row {
    let n = runs.len();
    let stats = || runs.iter().map(|r| &r.stats);
    let successes = stats().filter(|r| r.success).count();
    let pct = |k: usize| {
        if n == 0 {
            0.0
        } else {
            100.0 * k as f64 / n as f64
        }
    };
    let of = |f: &dyn Fn(&RunRecord) -> Option<f64>| runs.iter().filter_map(|r| f(r)).collect();
    let mut states: Vec<(String, usize)> = Vec::new();
    for r in stats() {
        match states.iter_mut().find(|(s, _)| *s == r.final_state) {
            Some((_, k)) => *k += 1,
            None => states.push((r.final_state.clone(), 1)),
        }
    }
    states.sort();
    let ratios: Vec<f64> = of(&|r| r.return_ratio);
    let [step_us_median, step_us_p999, step_us_max] = step_figures(steps);
    Row {
        name: name.to_string(),
        runs: n,
        successes,
        success_rate: pct(successes),
        collisions: stats().map(|r| r.collisions).sum(),
        collision_free_rate: pct(stats().filter(|r| r.collisions == 0).count()),
        finished_rate: pct(stats().filter(|r| r.finish_cycle.is_some()).count()),
        median_arrival_cycle: median(of(&|r| {
            r.stats
                .arrival_cycle
                .filter(|_| r.stats.visited)
                .map(f64::from)
        })),
        median_exploration_cycles: median(of(&|r| r.stats.exploration_cycles().map(f64::from))),
        median_return_cycles: median(of(&|r| r.stats.return_cycles.map(f64::from))),
        return_lower_bound_cycles: median(of(&|r| {
            r.stats.return_cycles_lower_bound.map(f64::from)
        })),
        return_ratio: median(ratios.clone()),
        return_ratio_p90: quantile(ratios, 0.9),
        median_finished_cycle: median(of(&|r| r.finished_cycle.map(f64::from))),
        exploration_share: median(of(&|r| r.exploration_share)),
        step_us_median,
        step_us_p999,
        step_us_max,
        median_score: median(stats().map(|r| r.score).collect()),
        final_states: states,
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use rato_session::RunStats;

    /// A run record for tests: `ret` return cycles (lower bound 100) or no return.
    pub fn record(index: u64, success: bool, collisions: u32, ret: Option<u32>) -> RunRecord {
        let stats = RunStats {
            lab: "l".into(),
            seed: index,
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
        };
        let mut h = Histogram::default();
        h.record(2_000 + index * 1_000);
        RunRecord {
            index,
            maze: "m".into(),
            return_ratio: stats.return_ratio(),
            finished_cycle: stats.finish_cycle.filter(|_| success),
            exploration_share: Some(0.5),
            reachable_area: Some(10.0),
            step_us_median: None,
            step_us_p999: None,
            step_us_max: None,
            step_ns: h.to_sparse(),
            stats,
        }
    }

    #[test]
    fn quantiles_interpolate() {
        assert_eq!(median(vec![]), None);
        assert_eq!(median(vec![3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(vec![4.0, 1.0, 2.0, 3.0]), Some(2.5));
        assert_eq!(quantile(vec![1.0, 2.0, 3.0, 4.0, 5.0], 0.9), Some(4.6));
        assert_eq!(quantile(vec![7.0], 0.9), Some(7.0));
    }

    #[test]
    fn rows_aggregate() {
        let runs = [
            record(1, true, 0, Some(150)),
            record(2, true, 2, Some(250)),
            record(3, false, 0, None),
        ];
        let refs: Vec<&RunRecord> = runs.iter().collect();
        let mut steps = Histogram::default();
        for r in &runs {
            steps.merge(&r.histogram().unwrap_or_default());
        }
        let r = row("m", &refs, &steps);
        assert_eq!((r.runs, r.successes, r.collisions), (3, 2, 2));
        assert!((r.success_rate - 66.666).abs() < 0.01);
        assert!((r.finished_rate - 66.666).abs() < 0.01);
        assert_eq!(
            r.median_arrival_cycle,
            Some(100.0),
            "only runs that visited"
        );
        assert_eq!(r.median_return_cycles, Some(200.0));
        assert_eq!(r.return_ratio, Some(2.0));
        assert_eq!(r.return_ratio_p90, Some(2.4));
        assert_eq!(r.median_finished_cycle, Some(500.0));
        assert_eq!(r.exploration_share, Some(0.5));
        assert_eq!(r.step_us_max, Some(5.0));
        let med = r.step_us_median.unwrap_or(0.0);
        assert!((med - 4.0).abs() < 0.1, "{med}");
        assert_eq!(
            r.final_states,
            vec![("EXPLORING".to_string(), 1), ("FINISHED".to_string(), 2)]
        );
    }
}
