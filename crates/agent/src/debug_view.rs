//! The read-only debug view ([`rato_types::AgentDebug`]): map, pose, paths and state, shifted
//! from the agent's frame into the lab frame by the display origin (display only).

use rato_types::{AgentDebug, Point, Pose};

use crate::agent::PathfinderAgent;
use crate::path::centres;
use crate::state::AgentState;

/// Cells of margin kept around the observed part of the map.
const VIEW_MARGIN: usize = 4;

fn shift(points: &[Point], o: Point) -> Vec<Point> {
    points
        .iter()
        .map(|p| Point::new(p.x + o.x, p.y + o.y))
        .collect()
}

/// Builds the debug view of `a` with the agent origin at lab point `o`.
pub fn build(a: &PathfinderAgent, o: Point) -> AgentDebug {
    let g = &a.grid;
    let p = a.pose.pose;
    AgentDebug {
        state: a.state.name().to_string(),
        states: AgentState::ALL
            .iter()
            .map(|s| s.name().to_string())
            .collect(),
        estimated_pose: Pose::new(p.x + o.x, p.y + o.y, p.heading),
        occupancy: Some(g.view(o, VIEW_MARGIN)),
        exploration_path: match (&a.pursuit, a.state) {
            // The any-angle leg back to the target is the path being driven.
            (Some(p), AgentState::ReturnToObjective) => shift(p.path(), o),
            _ => shift(&centres(g, &a.exploration_cells), o),
        },
        known_path: shift(&centres(g, &a.known_cells), o),
        unknown_path: shift(&centres(g, &a.unknown_cells), o),
        return_path: shift(&a.return_waypoints, o),
        target: a.objective.map(|c| {
            let t = g.center(c);
            Point::new(t.x + o.x, t.y + o.y)
        }),
        start: Some(o),
        last_replan_reason: a.last_replan_reason.clone(),
    }
}
