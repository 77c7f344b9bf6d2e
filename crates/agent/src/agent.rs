//! [`PathfinderAgent`]: the agent itself (skeleton).

use rato_types::{Actions, Agent, Measures, RobotSpec, SimParams};

use crate::config::AgentConfig;

/// The seed paper's pathfinder agent.
#[derive(Debug, Clone)]
pub struct PathfinderAgent {
    config: AgentConfig,
}

impl PathfinderAgent {
    /// A fresh agent with the given constants.
    pub fn new(config: AgentConfig) -> Self {
        Self { config }
    }
}

impl Agent for PathfinderAgent {
    fn spec(&self) -> RobotSpec {
        RobotSpec { name: "pathfinder".into(), ir_angles_deg: self.config.ir_angles_deg }
    }

    fn start(&mut self, _params: &SimParams) {}

    fn step(&mut self, _m: &Measures) -> Actions {
        Actions::stop()
    }
}
