//! The server's view of the simulator: run state to Buttons, robot truth to the viewer status,
//! simulator statistics to `RunStats`. The only file that reads `rato_sim::world` types.

use rato_session::digest::Fnv1a;
use rato_session::RunStats;
use rato_sim::world::{RobotId, RobotState, SimState, Simulator};
use rato_types::Buttons;

use crate::codec::viewer::RobotStatus;

/// The Buttons every Measures carries: Start = the next state is RUNNING, Stop = STOPPED, both
/// off once FINISHED (spec §8.4).
pub fn buttons(state: SimState) -> Buttons {
    Buttons {
        start: state == SimState::Running,
        stop: state == SimState::Stopped,
    }
}

/// The robot is done: finished (EndLed, or ReturningLed off a target) or removed.
pub fn finished(sim: &Simulator, id: RobotId) -> bool {
    matches!(
        sim.robot(id).state,
        RobotState::Finished | RobotState::Removed
    )
}

/// The `<Robot>` status a viewer receives for robot `id`.
pub fn status(sim: &Simulator, id: RobotId, name: &str, removed: bool) -> RobotStatus {
    let truth = sim.robot(id);
    let st = sim.stats(id);
    let visited_mask = st
        .visited_targets
        .iter()
        .map(|&v| if v { '1' } else { '0' })
        .collect();
    RobotStatus {
        name: name.to_string(),
        id,
        time: sim.time(),
        score: st.score,
        arrival_time: st.arrival_time,
        returning_time: st.returning_time,
        collisions: st.collisions,
        collision: truth.collided,
        visited_mask,
        state: if removed {
            RobotState::Removed.name()
        } else {
            truth.state.name()
        },
        x: truth.pose.x,
        y: truth.pose.y,
        dir_deg: truth.pose.heading.to_degrees(),
    }
}

/// The statistics of robot `id` as `ratolab run --json` reports them (the agent's own state
/// name is not known over the network, so `final_state` is the simulator's robot state;
/// `agent` is the registered name here, cleared by [`crate::stats::ServedStats::new`]; the
/// driver fills in seed, lab label and wall time).
pub fn run_stats(sim: &Simulator, id: RobotId, name: &str) -> RunStats {
    RunStats::from_sim(sim, id, 0, name, None)
}

/// FNV-1a digest of the simulator's truth: the Time, then for every registered robot its id,
/// pose, motor outputs and IR values (bit patterns), collision flag and count, state and LEDs.
/// Equal for a served lock-step run and the in-process session of the same seed after the same
/// number of cycles (the robots' names are left out: they may differ).
pub fn truth_digest(sim: &Simulator) -> u64 {
    let mut h = Fnv1a::new();
    h.u64(u64::from(sim.time()));
    for id in sim.robot_ids() {
        let Some(r) = sim.try_robot(id) else {
            continue;
        };
        h.u64(u64::from(id))
            .f64(r.pose.x)
            .f64(r.pose.y)
            .f64(r.pose.heading);
        for v in r.motor_outputs.iter().chain(&r.ir_values) {
            h.f64(*v);
        }
        h.u64(u64::from(r.collided))
            .u64(u64::from(r.collisions))
            .bytes(r.state.name().as_bytes())
            .u64(u64::from(r.leds.end))
            .u64(u64::from(r.leds.returning))
            .u64(u64::from(r.leds.visiting));
    }
    h.finish()
}
