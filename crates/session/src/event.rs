//! The compact event trace of a session: state changes, targets found, collisions, LEDs,
//! replans, the end of a robot's run.

use serde::{Deserialize, Serialize};

/// One event, stamped with the cycle at whose end it was observed and the robot (1-based
/// grid position) it concerns.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Event {
    /// Cycle (`Measures.time`) at whose end the event was seen.
    pub cycle: u32,
    /// Robot id (grid position, 1-based).
    pub robot: u32,
    /// What happened.
    #[serde(flatten)]
    pub kind: EventKind,
}

/// What happened.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "event", rename_all = "snake_case")]
pub enum EventKind {
    /// The agent's state changed (state names as the agent reports them).
    State {
        /// Previous state.
        from: String,
        /// New state.
        to: String,
    },
    /// The robot's centre entered a target area for the first time (ground sensor truth: the
    /// robot fully inside target `target`).
    TargetFound {
        /// Target index in the lab.
        target: i32,
    },
    /// A collision began (onset only; a robot pressed against a wall for 20 cycles is one event).
    Collision,
    /// An LED was switched on or off.
    Led {
        /// `visiting`, `returning` or `end`.
        led: String,
        /// New value.
        on: bool,
    },
    /// The agent replanned.
    Replan {
        /// The agent's reason, as it reports it.
        reason: String,
    },
    /// The simulator finished this robot's run (EndLed, or ReturningLed off-target).
    Finished,
    /// A user agent drew (its own frame), in this order (`Session::draw`).
    Draw {
        /// The commands, as given.
        commands: Vec<rato_types::DrawCommand>,
    },
}

impl EventKind {
    /// Whether this event belongs to the *small* trace kept for golden files: everything but
    /// replans (which can number in the hundreds) and drawings.
    pub fn is_milestone(&self) -> bool {
        !matches!(self, EventKind::Replan { .. } | EventKind::Draw { .. })
    }
}
