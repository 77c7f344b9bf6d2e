//! Stale Measures in-process: a real-time client misses cycles (its answer is late, the
//! simulator keeps applying its previous Actions). A wrapper lets the agent see only some
//! Measures and repeats its last Actions for the others; the recommended agent, which counts the
//! cycles each Measures stands for from its `Time`, must still find the target and come home
//! without a collision.

mod common;

use rato_session::{agents, Session, SessionOptions};
use rato_types::{Actions, Agent, AgentDebug, AgentStatus, Measures, RobotSpec, SimParams};

/// Passes one Measures in `every` to the agent only when `keep(time)`; repeats the last
/// Actions otherwise (motors only: LEDs are commands, not state).
struct Lossy {
    inner: Box<dyn Agent>,
    last: Actions,
    keep: fn(u32) -> bool,
    dropped: u32,
}

impl Agent for Lossy {
    fn spec(&self) -> RobotSpec {
        self.inner.spec()
    }
    fn start(&mut self, p: &SimParams) {
        self.inner.start(p)
    }
    fn step(&mut self, m: &Measures) -> Actions {
        if m.time > 0 && !(self.keep)(m.time) {
            self.dropped += 1;
            return Actions {
                left_motor: self.last.left_motor,
                right_motor: self.last.right_motor,
                ..Actions::default()
            };
        }
        self.last = self.inner.step(m);
        self.last.clone()
    }
    fn debug(&self) -> Option<AgentDebug> {
        self.inner.debug()
    }
    fn status(&self) -> Option<AgentStatus> {
        self.inner.status()
    }
}

fn run_lossy(keep: fn(u32) -> bool, seed: u64) -> rato_session::RunStats {
    let agent = Lossy {
        inner: agents::by_name(agents::DEFAULT_AGENT).expect("recommended agent"),
        last: Actions::default(),
        keep,
        dropped: 0,
    };
    let maze = common::default_maze(SimParams::default());
    let mut s = Session::with_options(
        maze,
        seed,
        vec![(agents::DEFAULT_AGENT.to_string(), Box::new(agent))],
        SessionOptions::default(),
    )
    .expect("session");
    s.run_to_end();
    s.run_stats().remove(0)
}

#[test]
fn the_recommended_agent_succeeds_with_every_fourth_measures_missed() {
    let st = run_lossy(|t| t % 4 != 0, 1);
    assert!(st.success, "{st:?}");
    assert_eq!(st.collisions, 0, "{st:?}");
}

#[test]
fn the_recommended_agent_succeeds_with_bursts_of_missed_measures() {
    // Three cycles missed in a row every 25 (a client stalled for 150 ms at 50 ms cycles).
    let st = run_lossy(|t| t % 25 >= 3, 2);
    assert!(st.success, "{st:?}");
    assert_eq!(st.collisions, 0, "{st:?}");
}
