//! The agent's states (paper §IV, §VII; spec §1.8), plus one documented terminal state for
//! mazes whose target cannot be reached.

/// One state of the pathfinder agent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AgentState {
    /// Waiting for the start button; maps what it sees.
    #[default]
    Stopped,
    /// Looking for the target area (flood fill to the nearest unknown cell).
    ExploringObjective,
    /// Target found: exploring until the known return path is provably the best one.
    ExploringFinalPath,
    /// Driving back to the target over known cells.
    ReturnToObjective,
    /// On the target: rotating in place toward the first return waypoint.
    PrepareToReturn,
    /// ReturningLed on: following the return path home.
    ReturnToStart,
    /// Home: EndLed on, motors off.
    Finished,
    /// Terminal: everything reachable was explored and no target area was found (EndLed on,
    /// motors off). Not one of the paper's seven states.
    TargetUnreachable,
}

impl AgentState {
    /// Every state, in display order.
    pub const ALL: [AgentState; 8] = [
        AgentState::Stopped,
        AgentState::ExploringObjective,
        AgentState::ExploringFinalPath,
        AgentState::ReturnToObjective,
        AgentState::PrepareToReturn,
        AgentState::ReturnToStart,
        AgentState::Finished,
        AgentState::TargetUnreachable,
    ];

    /// The state's name as the paper writes it, e.g. `EXPLORING_OBJECTIVE`.
    pub fn name(self) -> &'static str {
        match self {
            AgentState::Stopped => "STOPPED",
            AgentState::ExploringObjective => "EXPLORING_OBJECTIVE",
            AgentState::ExploringFinalPath => "EXPLORING_FINAL_PATH",
            AgentState::ReturnToObjective => "RETURN_TO_OBJECTIVE",
            AgentState::PrepareToReturn => "PREPARE_TO_RETURN",
            AgentState::ReturnToStart => "RETURN_TO_START",
            AgentState::Finished => "FINISHED",
            AgentState::TargetUnreachable => "TARGET_UNREACHABLE",
        }
    }

    /// Whether the robot drives in this state (the pose advances, the reflex applies).
    pub fn is_moving(self) -> bool {
        !matches!(
            self,
            AgentState::Stopped | AgentState::Finished | AgentState::TargetUnreachable
        )
    }

    /// Whether the run is over for the agent.
    pub fn is_terminal(self) -> bool {
        matches!(self, AgentState::Finished | AgentState::TargetUnreachable)
    }
}
