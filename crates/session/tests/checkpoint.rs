//! Issue 14 item 1: restoring a checkpoint taken at cycle c and stepping k cycles gives the
//! uninterrupted run at c + k — digest, frame, summary, statistics and the event trace — over
//! random generated labs, seeds, c and k, with every agent that can be copied.

use proptest::prelude::*;
use rato_session::{Event, Session};
use rato_sim::format::Maze;
use rato_sim::generate::{generate, GenerateOptions};
use rato_types::SimParams;

/// A random small lab (3..=6 × 2..=5 cells) with CiberRato's default noise.
fn random_maze(cols: usize, rows: usize, loops: f64, maze_seed: u64) -> Maze {
    let edit = generate(GenerateOptions {
        cols,
        rows,
        loops,
        seed: maze_seed,
    })
    .unwrap_or_else(|e| panic!("{e}"));
    Maze {
        lab: edit.to_lab(),
        grid: edit.to_grid(),
        params: SimParams {
            sim_time: 5000,
            ..SimParams::default()
        },
    }
}

fn session(maze: &Maze, seed: u64, agent: &str) -> Session {
    Session::from_names(maze.clone(), seed, &[agent], Default::default())
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Everything a view of the session shows, as one comparable value.
fn observed(s: &Session) -> (u32, u64, String, String, Vec<Event>) {
    (
        s.time(),
        s.digest(),
        format!("{:?}", s.frame()),
        format!("{:?} {:?}", s.summary(), s.run_stats()),
        s.events().to_vec(),
    )
}

/// Steps `c`, checkpoints, steps `k` (the reference); then restores the checkpoint into a
/// *fresh* session of the same run and into the stepped one, steps `k` in each.
fn check_restore(maze: &Maze, seed: u64, agent: &str, c: u32, k: u32) {
    let mut reference = session(maze, seed, agent);
    reference.step_n(c);
    let cp = reference
        .checkpoint()
        .unwrap_or_else(|| panic!("agent {agent} cannot be checkpointed"));
    assert_eq!(cp.time(), reference.time());
    reference.step_n(k);
    let want = observed(&reference);

    let mut fresh = session(maze, seed, agent);
    fresh.restore(&cp).unwrap_or_else(|e| panic!("{e}"));
    fresh.step_n(k);
    assert_eq!(observed(&fresh), want, "fresh session, c {c}, k {k}");

    // Restoring twice from the same checkpoint (the stored copy is left untouched).
    reference.restore(&cp).unwrap_or_else(|e| panic!("{e}"));
    reference.step_n(k);
    assert_eq!(observed(&reference), want, "second restore, c {c}, k {k}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn restore_then_step_equals_uninterrupted_reactive(
        cols in 3usize..=6, rows in 2usize..=5, loops in 0.0f64..0.5, maze_seed in any::<u64>(),
        seed in any::<u64>(), c in 0u32..400, k in 0u32..300,
    ) {
        check_restore(&random_maze(cols, rows, loops, maze_seed), seed, "reactive", c, k);
    }
}

proptest! {
    // The pathfinder profiles (a checkpoint copies the agent's whole map and planner state).
    #![proptest_config(ProptestConfig { cases: 4, ..ProptestConfig::default() })]

    #[test]
    fn restore_then_step_equals_uninterrupted_pathfinder(
        cols in 3usize..=5, rows in 2usize..=4, loops in 0.0f64..0.5, maze_seed in any::<u64>(),
        seed in any::<u64>(), c in 0u32..250, k in 0u32..150,
        agent in proptest::sample::select(rato_session::names()),
    ) {
        check_restore(&random_maze(cols, rows, loops, maze_seed), seed, agent, c, k);
    }
}

#[test]
fn a_checkpoint_of_another_run_is_refused_and_leaves_the_session_alone() {
    let maze = random_maze(4, 3, 0.1, 7);
    let mut a = session(&maze, 1, "reactive");
    a.step_n(20);
    let cp = a.checkpoint().unwrap_or_else(|| panic!("no checkpoint"));
    let mut b = session(&maze, 2, "reactive");
    b.step_n(5);
    let before = observed(&b);
    let err = b
        .restore(&cp)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(err.contains("seed 1") && err.contains("seed 2"), "{err}");
    assert_eq!(observed(&b), before);
}
