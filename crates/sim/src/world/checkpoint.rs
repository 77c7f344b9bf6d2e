//! Checkpoints of a [`Simulator`]: everything a cycle can change (time, state, robots with
//! their motors, latency FIFOs, noise streams and score state, queued actions, the last
//! Measures), without the maze, the wall geometry and the path graph, which never change.
//! Restoring a checkpoint and stepping k cycles is exactly the run that was checkpointed,
//! stepped k cycles (`tests/checkpoint.rs` in `rato-session`).

use super::robot::Robot;
use super::{RobotId, SimState, Simulator};
use rato_types::{Actions, Measures, Point};

/// The mutable state of a [`Simulator`] at one cycle ([`Simulator::checkpoint`]).
#[derive(Debug, Clone)]
pub struct SimCheckpoint {
    seed: u64,
    state: SimState,
    time: u32,
    robots: Vec<Option<Robot>>,
    queued: Vec<Vec<Actions>>,
    measures: Vec<Measures>,
    said: Vec<(RobotId, String)>,
    gps_offset: Point,
}

impl SimCheckpoint {
    /// The cycle the checkpoint was taken at.
    pub fn time(&self) -> u32 {
        self.time
    }
}

/// A checkpoint from another simulator (another seed or grid) was given to
/// [`Simulator::restore`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "the checkpoint belongs to another run (seed {checkpoint_seed}, {checkpoint_positions} grid \
     positions; this simulator: seed {seed}, {positions})"
)]
pub struct CheckpointMismatch {
    /// Seed of the checkpoint.
    pub checkpoint_seed: u64,
    /// Grid positions of the checkpoint.
    pub checkpoint_positions: usize,
    /// Seed of the simulator.
    pub seed: u64,
    /// Grid positions of the simulator.
    pub positions: usize,
}

impl Simulator {
    /// The complete mutable state of this cycle.
    pub fn checkpoint(&self) -> SimCheckpoint {
        SimCheckpoint {
            seed: self.seed(),
            state: self.state,
            time: self.time,
            robots: self.robots.clone(),
            queued: self.queued.clone(),
            measures: self.measures.clone(),
            said: self.said.clone(),
            gps_offset: self.gps_offset,
        }
    }

    /// Returns to the state of `checkpoint` (taken from this simulator, or one built from the
    /// same maze and seed). The checkpoint is left as it was, so it can be restored again.
    pub fn restore(&mut self, checkpoint: &SimCheckpoint) -> Result<(), CheckpointMismatch> {
        if checkpoint.seed != self.seed() || checkpoint.robots.len() != self.robots.len() {
            return Err(CheckpointMismatch {
                checkpoint_seed: checkpoint.seed,
                checkpoint_positions: checkpoint.robots.len(),
                seed: self.seed(),
                positions: self.robots.len(),
            });
        }
        self.state = checkpoint.state;
        self.time = checkpoint.time;
        self.robots.clone_from(&checkpoint.robots);
        self.queued.clone_from(&checkpoint.queued);
        self.measures.clone_from(&checkpoint.measures);
        self.said.clone_from(&checkpoint.said);
        self.gps_offset = checkpoint.gps_offset;
        Ok(())
    }
}
