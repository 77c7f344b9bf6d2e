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
    let g = &a.grid;
    AgentDebug {
        state: a.state.name().to_string(),
        states: AgentState::ALL
            .iter()
            .map(|s| s.name().to_string())
            .collect(),
        estimated_pose: a.pose.pose,
        occupancy: Some(g.view(Point::default(), VIEW_MARGIN)),
        exploration_path: match (&a.pursuit, a.state) {
            // The any-angle leg back to the target is the path being driven.
            (Some(p), AgentState::ReturnToObjective) => p.path().to_vec(),
            _ => centres(g, &a.exploration_cells),
        },
        known_path: centres(g, &a.known_cells),
        unknown_path: centres(g, &a.unknown_cells),
        return_path: a.return_waypoints.clone(),
        target: a.objective.map(|c| g.center(c)),
        start: Some(Point::default()),
        last_replan_reason: a.last_replan_reason.clone(),
    }
}
