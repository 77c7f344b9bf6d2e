//! Read-only views of a session: the render [`Frame`], the panel [`Summary`], the per-robot
//! [`RunStats`] and the parity digest. Building a view never changes the session.

use rato_types::{Frame, PathKind, PathView, Pose, RobotView};

use crate::digest::Fnv1a;
use crate::session::Session;
use crate::slot::Slot;
use crate::stats::RunStats;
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
        let debug = self.slots.first().and_then(|s| s.debug());
        let (occupancy, paths) = match debug {
            Some(d) => {
                let paths = [
                    (PathKind::Exploration, d.exploration_path),
                    (PathKind::Known, d.known_path),
                    (PathKind::Unknown, d.unknown_path),
                    (PathKind::Return, d.return_path),
                ]
                .into_iter()
                .filter(|(_, p)| !p.is_empty())
                .map(|(kind, points)| PathView { kind, points })
                .collect();
                (d.occupancy, paths)
            }
            None => (None, Vec::new()),
        };
        Frame {
            cycle: self.sim.time(),
            lab: maze.lab.clone(),
            starts,
            robots,
            occupancy,
            paths,
        }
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
