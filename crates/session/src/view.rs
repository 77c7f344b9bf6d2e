//! Read-only views of a session: the render [`Frame`], the panel [`Summary`], the per-robot
//! [`RunStats`] and the parity digest. Building a view never changes the session.

use rato_types::{
    AgentDebug, DrawShape, Frame, PathKind, PathView, Point, Pose, RobotView, ROBOT_RADIUS,
};

use crate::digest::Fnv1a;
use crate::session::Session;
use crate::slot::Slot;
use crate::stats::{cycles_lower_bound, RunStats};
use crate::summary::{RobotSummary, Summary};

impl Session {
    /// The render snapshot: lab, starts, robots (true and estimated pose, IR, trail) and the
    /// first agent's occupancy map and planned paths.
    pub fn frame(&self) -> Frame {
        let maze = &self.maze;
        let starts = maze
            .grid
            .positions
            .iter()
            .map(|g| Pose::new(g.position.x, g.position.y, g.heading_deg.to_radians()))
            .collect();
        let robots = self.slots.iter().map(|s| self.robot_view(s)).collect();
        let first = self.slots.first();
        let debug = first.and_then(|s| s.debug());
        // Once the first robot's run (or the session) is over, its plans are stale.
        let live = first.is_some_and(|s| !s.finished) && !self.is_over();
        let (occupancy, mut paths, goal) = match debug {
            Some(d) => {
                let goal = if live { current_goal(&d) } else { None };
                let paths = [
                    (PathKind::Exploration, d.exploration_path),
                    (PathKind::Known, d.known_path),
                    (PathKind::Unknown, d.unknown_path),
                    (PathKind::Return, d.return_path),
                ]
                .into_iter()
                .filter(|(_, p)| live && !p.is_empty())
                .map(|(kind, points)| PathView { kind, points })
                .collect();
                (d.occupancy, paths, goal)
            }
            None => (None, Vec::new(), None),
        };
        let shortest = self.shortest_path();
        if !shortest.is_empty() {
            paths.push(PathView {
                kind: PathKind::Shortest,
                points: shortest.to_vec(),
            });
        }
        Frame {
            cycle: self.sim.time(),
            lab: maze.lab.clone(),
            starts,
            robots,
            occupancy,
            paths,
            goal,
            drawing: self.drawing(),
            course: self.course_view(),
        }
    }

    /// The ground-truth shortest path of the robot disc from grid position 1 to the first
    /// target's centre (`rato_sim::validate::shortest_disc_path`), computed once per session;
    /// empty when the lab has no start, no target, or no way there.
    pub fn shortest_path(&self) -> &[Point] {
        self.shortest.get_or_init(|| {
            let lab = &self.maze.lab;
            let (Some(start), Some(target)) =
                (self.maze.grid.positions.first(), lab.targets.first())
            else {
                return Vec::new();
            };
            rato_sim::validate::shortest_disc_path(lab, start.position, target.center, ROBOT_RADIUS)
                .map(|p| p.points)
                .unwrap_or_default()
        })
    }

    /// What user agents drew, in the lab frame, robot 1's shapes first.
    pub fn drawing(&self) -> Vec<DrawShape> {
        self.slots
            .iter()
            .flat_map(|s| s.drawing.iter().map(|d| d.shifted(s.origin.x, s.origin.y)))
            .collect()
    }

    fn robot_view(&self, slot: &Slot) -> RobotView {
        let truth = self.sim.robot(slot.id);
        RobotView {
            pose: truth.pose,
            estimated: slot.estimated_pose(),
            collided: truth.collided,
            ir_angles: truth.ir_angles.to_vec(),
            ir_values: slot.measures.ir.iter().map(|v| v.unwrap_or(0.0)).collect(),
            trail: slot.trail.iter().copied().collect(),
        }
    }

    /// The panel summary.
    pub fn summary(&self) -> Summary {
        Summary {
            cycle: self.sim.time(),
            sim_time: self.maze.params.sim_time,
            scoring_mode: self.maze.params.scoring_mode,
            over: self.is_over(),
            robots: self.slots.iter().map(|s| self.robot_summary(s)).collect(),
        }
    }

    fn robot_summary(&self, slot: &Slot) -> RobotSummary {
        let truth = self.sim.robot(slot.id);
        let stats = self.sim.stats(slot.id);
        let estimated = slot.estimated_pose();
        let m = &slot.measures;
        RobotSummary {
            id: slot.id,
            agent: slot.agent_name.clone(),
            state: slot
                .status
                .as_ref()
                .map(|s| s.state.clone())
                .unwrap_or_default(),
            states: slot.states.clone(),
            sim_state: truth.state.name().to_string(),
            leds: m.leds,
            score: stats.score as f64,
            collisions: stats.collisions,
            ir: m.ir,
            compass: m.compass,
            ground: m.ground,
            bumper: m.collision,
            estimated_pose: estimated,
            true_pose: truth.pose,
            pose_error: slot.pose_error(truth.pose),
            heading_error_deg: estimated
                .map(|e| wrap_deg((e.heading - truth.pose.heading).to_degrees())),
            visited: stats.visited,
            success: stats.success,
            finished: slot.finished,
            return_ratio: match (stats.return_cycles, stats.return_distance_lower_bound) {
                (Some(r), Some(d)) => cycles_lower_bound(d)
                    .filter(|&lb| lb > 0)
                    .map(|lb| f64::from(r) / f64::from(lb)),
                _ => None,
            },
        }
    }

    /// Per-robot statistics, robot 1 first (`wall_ms` is 0: the CLI measures it).
    pub fn run_stats(&self) -> Vec<RunStats> {
        self.slots.iter().map(|s| self.robot_stats(s)).collect()
    }

    fn robot_stats(&self, slot: &Slot) -> RunStats {
        let state = slot.status.as_ref().map(|s| s.state.as_str());
        RunStats::from_sim(&self.sim, slot.id, self.seed, &slot.agent_name, state)
    }

    /// FNV-1a over the cycle, every robot's true pose bits, collision count and LEDs, and the
    /// state of every cell of every agent's map: equal digests mean equal runs (native vs WASM).
    pub fn digest(&self) -> u64 {
        let mut h = Fnv1a::new();
        h.u64(u64::from(self.sim.time()));
        for slot in &self.slots {
            let truth = self.sim.robot(slot.id);
            h.u64(u64::from(slot.id));
            h.f64(truth.pose.x)
                .f64(truth.pose.y)
                .f64(truth.pose.heading);
            h.u64(u64::from(truth.collisions));
            let leds = slot.measures.leds;
            h.bytes(&[
                u8::from(leds.visiting),
                u8::from(leds.returning),
                u8::from(leds.end),
            ]);
            if let Some(occ) = slot.debug().and_then(|d| d.occupancy) {
                h.u64(occ.width as u64).u64(occ.height as u64);
                h.f64(occ.origin.x).f64(occ.origin.y);
                let cells: Vec<u8> = occ.cells.iter().map(|c| *c as u8).collect();
                h.bytes(&cells);
            }
        }
        h.finish()
    }
}

/// Wrap degrees into (−180, 180].
fn wrap_deg(d: f64) -> f64 {
    let mut d = libm::fmod(d, 360.0);
    if d > 180.0 {
        d -= 360.0;
    } else if d <= -180.0 {
        d += 360.0;
    }
    d
}

/// The end of the path the agent is following: home while returning to the start, the target
/// while heading back to it or exploring a final path, else the exploration goal (the nearest
/// unknown cell); the paths are tried in that order of relevance for the agent's state.
fn current_goal(d: &AgentDebug) -> Option<Point> {
    let order = match d.state.as_str() {
        "PREPARE_TO_RETURN" | "RETURN_TO_START" => [
            &d.return_path,
            &d.known_path,
            &d.unknown_path,
            &d.exploration_path,
        ],
        "RETURN_TO_OBJECTIVE" => [
            &d.known_path,
            &d.unknown_path,
            &d.exploration_path,
            &d.return_path,
        ],
        "EXPLORING_FINAL_PATH" => [
            &d.unknown_path,
            &d.known_path,
            &d.exploration_path,
            &d.return_path,
        ],
        _ => [
            &d.exploration_path,
            &d.unknown_path,
            &d.known_path,
            &d.return_path,
        ],
    };
    order.into_iter().find_map(|p| p.last().copied())
}
