//! Per-run statistics of one robot: exactly the fields of `ratolab run --json`.

use serde::{Deserialize, Serialize};

/// Top speed of a CiberRato robot, units per cycle (both wheels at 0.15).
pub const TOP_SPEED: f64 = rato_types::MAX_MOTOR_POWER;

/// The outcome of one robot's run. Cycles are simulator cycles (`Measures.time`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunStats {
    /// The lab: its `Name` from the session, replaced by the file path in the CLI.
    pub lab: String,
    /// The simulator seed.
    pub seed: u64,
    /// The agent's registry name (`paper`, `reactive`, …).
    pub agent: String,
    /// Every target was visited (VisitingLed on the target, or the return started on it).
    pub visited: bool,
    /// EndLed switched on after the return started, with the robot centre within 1.0 of its
    /// start position.
    pub returned: bool,
    /// Visited and returned before SimTime.
    pub success: bool,
    /// Collision onsets (wall or robot).
    pub collisions: u32,
    /// Cycle of the first target visit.
    pub arrival_cycle: Option<u32>,
    /// Cycle at which the return started (ReturningLed on the target).
    pub return_start_cycle: Option<u32>,
    /// Cycle at which the robot finished (EndLed, or ReturningLed off-target).
    pub finish_cycle: Option<u32>,
    /// `finish_cycle − return_start_cycle`, when both exist.
    pub return_cycles: Option<u32>,
    /// Shortest path of a radius-0.5 disc to the start position from where the return started
    /// (from the centre of target 0 before a return), units; `None` if unreachable.
    pub return_distance_lower_bound: Option<f64>,
    /// `ceil(return_distance_lower_bound / 0.15)`: the physical lower bound of the return.
    pub return_cycles_lower_bound: Option<u32>,
    /// The competitive score (a penalty: lower is better).
    pub score: f64,
    /// The agent's final state name (the simulator robot state if the agent reports none).
    pub final_state: String,
    /// Cycles the session ran.
    pub cycles_simulated: u32,
    /// Wall-clock milliseconds of the run; measured by the CLI, 0 inside the session (which
    /// never reads a clock).
    pub wall_ms: f64,
}

impl RunStats {
    /// The statistics of robot `id` of `sim` after its run: what `ratolab run --json` prints,
    /// and `ratolab serve --json` for each robot of a networked run (which knows no agent
    /// state: `agent_state` `None` reports the simulator's robot state). `wall_ms` is 0.
    pub fn from_sim(
        sim: &rato_sim::world::Simulator,
        id: rato_sim::world::RobotId,
        seed: u64,
        agent: &str,
        agent_state: Option<&str>,
    ) -> RunStats {
        let st = sim.stats(id);
        let lb = st.return_distance_lower_bound;
        let final_state = match agent_state {
            Some(s) if !s.is_empty() => s.to_string(),
            _ => sim.robot(id).state.name().to_string(),
        };
        RunStats {
            lab: sim.lab().name.clone(),
            seed,
            agent: agent.to_string(),
            visited: st.visited,
            returned: st.returned,
            success: st.success,
            collisions: st.collisions,
            arrival_cycle: st.arrival_cycle,
            return_start_cycle: st.return_start_cycle,
            finish_cycle: st.finish_cycle,
            return_cycles: st.return_cycles,
            return_distance_lower_bound: lb,
            return_cycles_lower_bound: lb.and_then(cycles_lower_bound),
            score: st.score as f64,
            final_state,
            cycles_simulated: sim.time(),
            wall_ms: 0.0,
        }
    }

    /// Cycles spent before the return began (the exploration phase): `return_start_cycle`, or
    /// `None` when the return never started.
    pub fn exploration_cycles(&self) -> Option<u32> {
        self.return_start_cycle
    }

    /// `return_cycles / return_cycles_lower_bound`, when both exist.
    pub fn return_ratio(&self) -> Option<f64> {
        match (self.return_cycles, self.return_cycles_lower_bound) {
            (Some(r), Some(lb)) if lb > 0 => Some(f64::from(r) / f64::from(lb)),
            _ => None,
        }
    }
}

/// The physical lower bound of a return over `distance` units at top speed, in whole cycles.
pub fn cycles_lower_bound(distance: f64) -> Option<u32> {
    if !distance.is_finite() || distance < 0.0 {
        return None;
    }
    let cycles = libm::ceil(distance / TOP_SPEED - 1e-9);
    if cycles > f64::from(u32::MAX) {
        None
    } else {
        Some(cycles as u32)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lower_bound_rounds_up() {
        // The seed paper's Default lab: 20.00 units, 134 cycles.
        assert_eq!(cycles_lower_bound(20.0), Some(134));
        assert_eq!(cycles_lower_bound(25.65), Some(171));
        assert_eq!(cycles_lower_bound(0.3), Some(2));
        assert_eq!(cycles_lower_bound(f64::NAN), None);
    }
}
