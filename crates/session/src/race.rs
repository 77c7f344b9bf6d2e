//! Races: up to [`MAX_RACERS`] agents on the same maze and seed, either as robots of one lab
//! (grid positions 1..N, robot–robot collisions, as CiberRato runs a competition heat) or as
//! independent runs from the same start (ghosts: no interaction). This module ranks them.

use serde::Serialize;

use crate::stats::RunStats;

/// At most this many agents race.
pub const MAX_RACERS: usize = 4;

/// One racer's line of the results table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RaceRow {
    /// 1-based lane: the grid position in one lab, the racer's number among ghosts.
    pub lane: u32,
    /// The run's statistics at the shown cycle (`ratolab run --json`'s fields).
    #[serde(flatten)]
    pub stats: RunStats,
    /// Return cycles over their physical lower bound ([`RunStats::return_ratio`]).
    pub return_ratio: Option<f64>,
    /// The best of the race (only once the race is over).
    pub winner: bool,
}

/// The results table: one row per racer, the winner marked once `over`.
pub fn results(stats: Vec<RunStats>, scoring_mode: u32, over: bool) -> Vec<RaceRow> {
    let best = if over {
        winner(&stats, scoring_mode)
    } else {
        None
    };
    stats
        .into_iter()
        .enumerate()
        .map(|(i, s)| RaceRow {
            lane: i as u32 + 1,
            return_ratio: s.return_ratio(),
            winner: best == Some(i),
            stats: s,
        })
        .collect()
}

/// The winner as CiberRato ranks a heat: the best score (scoring mode 1, the C1 control laps:
/// the highest; every other mode's score is a penalty: the lowest), then the earlier finish,
/// then fewer collisions; `None` for no racer or a tie on all three.
pub fn winner(stats: &[RunStats], scoring_mode: u32) -> Option<usize> {
    let key = |s: &RunStats| {
        let score = if scoring_mode == 1 { -s.score } else { s.score };
        (score, s.finish_cycle.unwrap_or(u32::MAX), s.collisions)
    };
    let mut order: Vec<usize> = (0..stats.len()).collect();
    order.sort_by(|&a, &b| {
        let (ka, kb) = (key(&stats[a]), key(&stats[b]));
        ka.0.total_cmp(&kb.0)
            .then(ka.1.cmp(&kb.1))
            .then(ka.2.cmp(&kb.2))
    });
    let first = *order.first()?;
    match order.get(1) {
        Some(&second) if key(&stats[first]) == key(&stats[second]) => None,
        _ => Some(first),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(score: f64, finish: Option<u32>, collisions: u32) -> RunStats {
        RunStats {
            lab: "lab".into(),
            seed: 1,
            agent: "a".into(),
            visited: true,
            returned: finish.is_some(),
            success: finish.is_some(),
            collisions,
            arrival_cycle: Some(10),
            return_start_cycle: Some(20),
            finish_cycle: finish,
            return_cycles: finish.map(|f| f - 20),
            return_distance_lower_bound: Some(1.5),
            return_cycles_lower_bound: Some(10),
            score,
            final_state: "FINISHED".into(),
            cycles_simulated: 100,
            wall_ms: 0.0,
        }
    }

    #[test]
    fn the_lowest_penalty_wins_then_the_earlier_finish_then_fewer_collisions() {
        let heat = [run(300.0, Some(90), 0), run(250.0, Some(95), 3)];
        assert_eq!(winner(&heat, 0), Some(1));
        let heat = [run(250.0, Some(95), 0), run(250.0, Some(90), 3)];
        assert_eq!(winner(&heat, 0), Some(1));
        let heat = [run(250.0, Some(90), 2), run(250.0, Some(90), 1)];
        assert_eq!(winner(&heat, 0), Some(1));
        let heat = [run(250.0, Some(90), 1), run(250.0, Some(90), 1)];
        assert_eq!(winner(&heat, 0), None);
        assert_eq!(winner(&[], 0), None);
    }

    #[test]
    fn control_laps_rank_the_highest_score_first() {
        let heat = [run(300.0, None, 0), run(250.0, None, 0)];
        assert_eq!(winner(&heat, 1), Some(0));
        assert_eq!(winner(&heat, 0), Some(1));
    }

    #[test]
    fn the_winner_is_marked_only_once_the_race_is_over() {
        let heat = vec![run(300.0, Some(90), 0), run(250.0, Some(95), 3)];
        let rows = results(heat.clone(), 0, false);
        assert!(rows.iter().all(|r| !r.winner));
        let rows = results(heat, 0, true);
        assert_eq!(
            rows.iter().map(|r| r.winner).collect::<Vec<_>>(),
            [false, true]
        );
        assert_eq!(rows[1].lane, 2);
        assert_eq!(rows[1].return_ratio, Some(7.5));
    }
}
