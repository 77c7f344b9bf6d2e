//! The replay test: a run's recorded Measures, fed to a fresh agent with no simulator, give
//! identical Actions — proof that the agent depends on its sensors only.

mod common;

use rato_session::{agents, Session, SessionOptions};
use rato_types::SimParams;

fn replay(agent_name: &str, seed: u64) {
    let maze = common::default_maze(SimParams::default());
    let params = maze.params.clone();
    let options = SessionOptions {
        record_io: true,
        ..SessionOptions::default()
    };
    let mut session =
        Session::from_names(maze, seed, &[agent_name], options).unwrap_or_else(|e| panic!("{e}"));
    session.run_to_end();
    let io = session.io(0);
    assert!(
        io.len() > 100,
        "{agent_name}: only {} exchanges recorded",
        io.len()
    );
    assert_eq!(
        io.len() as u32,
        session.time() + 1,
        "one exchange per cycle, Time 0 included"
    );
    let mut fresh = agents::by_name(agent_name).unwrap_or_else(|e| panic!("{e}"));
    fresh.start(&params);
    for (k, rec) in io.iter().enumerate() {
        let actions = fresh.step(&rec.measures);
        assert_eq!(
            actions, rec.actions,
            "{agent_name} seed {seed}: actions differ at exchange {k} (t = {})",
            rec.measures.time
        );
    }
}

#[test]
fn paper_agent_replays_identically() {
    replay("paper", 7);
}

#[test]
fn reactive_agent_replays_identically() {
    replay("reactive", 7);
}
