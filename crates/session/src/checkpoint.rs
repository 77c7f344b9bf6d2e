//! Checkpoints of a [`Session`]: the simulator's mutable state ([`SimCheckpoint`]: robots,
//! noise streams, latency FIFOs, scores, queued actions), a copy of every agent
//! ([`rato_types::Agent::snapshot`]: belief, planner, controller), and each robot's session
//! bookkeeping (last Measures and Actions, status, trail, plot history, LEDs, targets and
//! collisions seen) plus the undrained event trace. Restoring a checkpoint taken at cycle c
//! and stepping k cycles gives the run that was checkpointed, at c + k, bit for bit
//! (`tests/checkpoint.rs`).

use rato_sim::world::{CheckpointMismatch, SimCheckpoint};

use crate::event::Event;
use crate::session::Session;
use crate::slot::Slot;

/// The complete state of a [`Session`] at one cycle ([`Session::checkpoint`]).
pub struct Checkpoint {
    sim: SimCheckpoint,
    slots: Vec<Slot>,
    events: Vec<Event>,
}

impl Checkpoint {
    /// The cycle the checkpoint was taken at.
    pub fn time(&self) -> u32 {
        self.sim.time()
    }
}

impl std::fmt::Debug for Checkpoint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Checkpoint")
            .field("time", &self.time())
            .field("robots", &self.slots.len())
            .finish_non_exhaustive()
    }
}

/// Why [`Session::restore`] refused a checkpoint.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum RestoreError {
    /// The checkpoint was taken from another run (seed or grid).
    Mismatch(CheckpointMismatch),
    /// The checkpoint holds another number of robots, or other agents.
    Robots {
        /// Robots (agent names) in the checkpoint.
        checkpoint: Vec<String>,
        /// Robots (agent names) of the session.
        session: Vec<String>,
    },
    /// The stored copy of an agent could not be copied again.
    Agent(String),
}

impl std::fmt::Display for RestoreError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RestoreError::Mismatch(e) => e.fmt(f),
            RestoreError::Robots {
                checkpoint,
                session,
            } => write!(
                f,
                "the checkpoint's agents [{}] are not the session's [{}]",
                checkpoint.join(", "),
                session.join(", ")
            ),
            RestoreError::Agent(name) => write!(f, "agent '{name}' cannot be copied"),
        }
    }
}

impl std::error::Error for RestoreError {}

impl Session {
    /// The complete state of this cycle, or `None` when an agent cannot be copied (its
    /// [`rato_types::Agent::snapshot`] is `None`: such a run can only be re-simulated from
    /// cycle 0).
    pub fn checkpoint(&self) -> Option<Checkpoint> {
        Some(Checkpoint {
            sim: self.sim.checkpoint(),
            slots: self
                .slots
                .iter()
                .map(Slot::snapshot)
                .collect::<Option<_>>()?,
            events: self.events.clone(),
        })
    }

    /// Returns to the state of `checkpoint`, taken from this session or one built from the
    /// same maze, seed and agents; the checkpoint stays usable (its agents are copied again).
    /// On an error the session is unchanged.
    pub fn restore(&mut self, checkpoint: &Checkpoint) -> Result<(), RestoreError> {
        let names = |slots: &[Slot]| -> Vec<String> {
            slots
                .iter()
                .map(|s| format!("{}:{}", s.id, s.agent_name))
                .collect()
        };
        if names(&checkpoint.slots) != names(&self.slots) {
            return Err(RestoreError::Robots {
                checkpoint: names(&checkpoint.slots),
                session: names(&self.slots),
            });
        }
        let slots = checkpoint
            .slots
            .iter()
            .map(|s| {
                s.snapshot()
                    .ok_or_else(|| RestoreError::Agent(s.agent_name.clone()))
            })
            .collect::<Result<Vec<_>, _>>()?;
        self.sim
            .restore(&checkpoint.sim)
            .map_err(RestoreError::Mismatch)?;
        self.slots = slots;
        self.events.clone_from(&checkpoint.events);
        Ok(())
    }
}
