//! The read-only debug view ([`rato_types::AgentDebug`]): map, pose, paths and state, in the
//! agent's own frame (its start at the origin); the session moves it into the lab frame.

use rato_types::{AgentDebug, Point};

use crate::agent::PathfinderAgent;
use crate::path::centres;
use crate::state::AgentState;

/// Cells of margin kept around the observed part of the map.
const VIEW_MARGIN: usize = 4;

/// Builds the debug view of `a`.
pub fn build(a: &PathfinderAgent) -> AgentDebug {
    let (g, plan) = (&a.belief.grid, &a.planner);
    let state = a.mode.state();
    AgentDebug {
        state: state.name().to_string(),
        states: AgentState::ALL
            .iter()
            .map(|s| s.name().to_string())
            .collect(),
        estimated_pose: a.belief.pose.pose,
        occupancy: Some(g.view(Point::default(), VIEW_MARGIN)),
        exploration_path: match (a.mode.pursuit(), state) {
            // The any-angle leg back to the target is the path being driven.
            (Some(p), AgentState::ReturnToObjective) => p.path().to_vec(),
            _ => centres(g, &plan.exploration_cells),
        },
        known_path: centres(g, &plan.known_cells),
        unknown_path: centres(g, &plan.unknown_cells),
        return_path: plan.return_waypoints.clone(),
        target: a.belief.objective.map(|c| g.center(c)),
        start: Some(Point::default()),
        last_replan_reason: plan.last_replan_reason.clone(),
    }
}
