//! The run list of a benchmark and its shards.
//!
//! Runs are numbered maze-major: run `i` is maze `i / seeds` with seed `first_seed + i % seeds`
//! (mazes in the order given: manifests first, then PATH arguments). Shard `K/N` (K from 1 to N)
//! holds the runs with `i % N == K − 1`: round-robin, so every shard gets a similar mix of
//! small and large mazes, and the slices do not depend on which files load.

use std::str::FromStr;

use serde::{Deserialize, Serialize};

/// Most seeds per maze (`--seeds`).
pub const MAX_SEEDS: u64 = 1_000_000;

/// Most runs in one benchmark (mazes × seeds, before sharding).
pub const MAX_RUNS: u64 = 1_000_000;

/// One slice of the run list: `index` of `count`, 1-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// 1 ≤ index ≤ count.
    pub index: u64,
    /// Number of shards, ≥ 1.
    pub count: u64,
}

impl FromStr for Shard {
    type Err = String;

    /// `K/N` with 1 ≤ K ≤ N (for a 0-based Slurm array, pass `$((SLURM_ARRAY_TASK_ID + 1))/N`).
    fn from_str(s: &str) -> Result<Shard, String> {
        let (k, n) = s
            .split_once('/')
            .ok_or_else(|| format!("'{s}' is not K/N (e.g. 2/8: the 2nd of 8 shards)"))?;
        let parse = |v: &str, what: &str| {
            v.trim()
                .parse::<u64>()
                .map_err(|_| format!("'{v}' in '{s}' is not a whole number ({what})"))
        };
        let (index, count) = (parse(k, "K")?, parse(n, "N")?);
        if count == 0 {
            return Err(format!("'{s}': N must be at least 1"));
        }
        if index == 0 || index > count {
            return Err(format!(
                "'{s}': K must be between 1 and {count} (shards are numbered from 1; for a \
                 0-based Slurm array pass $((SLURM_ARRAY_TASK_ID + 1))/{count})"
            ));
        }
        Ok(Shard { index, count })
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// One run: which maze (index into the maze list) and which seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Run {
    /// Index into the maze list.
    pub maze: usize,
    /// Simulator seed.
    pub seed: u64,
}

/// The whole run list (every shard).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Plan {
    mazes: usize,
    seeds: u64,
    first_seed: u64,
}

impl Plan {
    /// The plan of `mazes` × `seeds` runs from `first_seed`; an error when there are no seeds,
    /// more than [`MAX_SEEDS`] seeds or [`MAX_RUNS`] runs, or the last seed would pass
    /// `u64::MAX`.
    pub fn new(mazes: usize, seeds: u64, first_seed: u64) -> Result<Plan, String> {
        if seeds == 0 || seeds > MAX_SEEDS {
            return Err(format!(
                "--seeds {seeds}: must be between 1 and {MAX_SEEDS}"
            ));
        }
        if first_seed.checked_add(seeds - 1).is_none() {
            return Err(format!(
                "--first-seed {first_seed} with --seeds {seeds}: the last seed would pass {} \
                 (at most --first-seed {})",
                u64::MAX,
                u64::MAX - (seeds - 1)
            ));
        }
        let total = (mazes as u64).checked_mul(seeds).filter(|&t| t <= MAX_RUNS);
        if total.is_none() {
            return Err(format!(
                "{mazes} mazes × {seeds} seeds is more than {MAX_RUNS} runs; split the maze set"
            ));
        }
        Ok(Plan {
            mazes,
            seeds,
            first_seed,
        })
    }

    /// Runs in the whole plan.
    pub fn total(&self) -> u64 {
        self.mazes as u64 * self.seeds
    }

    /// Run `index` (< [`Plan::total`]).
    pub fn run(&self, index: u64) -> Run {
        Run {
            maze: (index / self.seeds) as usize,
            seed: self.first_seed + index % self.seeds,
        }
    }

    /// The index of the run of maze `maze` with `seed`, if the plan has it.
    pub fn index_of(&self, maze: usize, seed: u64) -> Option<u64> {
        let k = seed.checked_sub(self.first_seed)?;
        (maze < self.mazes && k < self.seeds).then(|| maze as u64 * self.seeds + k)
    }

    /// The indices of the runs of `shard` (every run when `None`), ascending.
    pub fn indices(&self, shard: Option<Shard>) -> Vec<u64> {
        match shard {
            None => (0..self.total()).collect(),
            Some(s) => (s.index - 1..self.total())
                .step_by(s.count as usize)
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_parse_with_clear_errors() {
        assert_eq!("2/8".parse(), Ok(Shard { index: 2, count: 8 }));
        for (bad, says) in [
            ("0/8", "numbered from 1"),
            ("9/8", "between 1 and 8"),
            ("1/0", "at least 1"),
            ("3", "not K/N"),
            ("a/2", "not a whole number"),
        ] {
            let err = bad.parse::<Shard>().err().unwrap_or_default();
            assert!(err.contains(says), "{bad}: {err}");
        }
    }

    #[test]
    fn shards_partition_the_run_list() {
        let Ok(plan) = Plan::new(3, 4, 10) else {
            panic!("a small plan");
        };
        assert_eq!(plan.total(), 12);
        assert_eq!(plan.run(5), Run { maze: 1, seed: 11 });
        assert_eq!(plan.index_of(1, 11), Some(5));
        assert_eq!(plan.index_of(1, 14), None);
        let mut all: Vec<u64> = (1..=5)
            .flat_map(|k| plan.indices(Some(Shard { index: k, count: 5 })))
            .collect();
        all.sort_unstable();
        assert_eq!(all, plan.indices(None));
        assert_eq!(
            plan.indices(Some(Shard {
                index: 5,
                count: 20
            })),
            vec![4]
        );
        assert!(plan
            .indices(Some(Shard {
                index: 13,
                count: 20
            }))
            .is_empty());
    }

    #[test]
    fn seeds_are_validated_without_huge_allocations() {
        for (mazes, seeds, first, says) in [
            (1, u64::MAX, 1, "between 1 and"),
            (1, 0, 1, "between 1 and"),
            (1, 2, u64::MAX, "would pass"),
            (2_000, 1_000, 1, "more than"),
        ] {
            let err = Plan::new(mazes, seeds, first).err().unwrap_or_default();
            assert!(err.contains(says), "{seeds} {first}: {err}");
        }
        assert!(
            Plan::new(1, 1, u64::MAX).is_ok(),
            "the very last seed alone"
        );
        let Ok(p) = Plan::new(1, 2, u64::MAX - 1) else {
            panic!("the last two seeds");
        };
        assert_eq!(p.run(1).seed, u64::MAX);
    }
}
