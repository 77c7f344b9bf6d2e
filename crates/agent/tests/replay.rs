//! The replay test, agent side: the Measures recorded from a real run of the `paper` agent on
//! CiberRato's default lab (seed 1, default noise, by the session), fed to fresh agents with no
//! simulator, give identical Actions every cycle — and the same outcome (FINISHED at home), so
//! the agent depends on its sensors only. If the `paper` profile's behaviour changes, re-record
//! the fixture from a session run of the default lab (seed 1) with `record_io`.

use rato_agent::{AgentConfig, AgentState, PathfinderAgent};
use rato_types::{Actions, Agent, Measures, SimParams};

const DEFAULT_LAB: &str = include_str!("../benches/data/default-lab-seed1.json");

fn replay(measures: &[Measures]) -> (Vec<Actions>, AgentState) {
    let mut a = PathfinderAgent::new(AgentConfig::paper());
    a.start(&SimParams::default());
    let actions = measures.iter().map(|m| a.step(m)).collect();
    (actions, a.state())
}

#[test]
fn recorded_measures_replay_to_identical_actions_and_outcome() {
    let measures: Vec<Measures> = serde_json::from_str(DEFAULT_LAB).expect("fixture parses");
    assert!(measures.len() > 300);
    let (a1, s1) = replay(&measures);
    let (a2, s2) = replay(&measures);
    assert_eq!(a1, a2);
    assert_eq!(
        s1,
        AgentState::Finished,
        "the recorded run finished at home"
    );
    assert_eq!(s2, s1);
    assert!(a1.iter().any(|a| a.visiting_led == Some(true)));
    assert!(a1.iter().any(|a| a.returning_led == Some(true)));
    assert_eq!(a1.last().and_then(|a| a.end_led), Some(true));
}

/// A snapshot taken at any cycle answers the rest of the recorded Measures exactly as the agent
/// it was copied from (every profile), so checkpoints can stand in for the agent.
#[test]
fn a_snapshot_steps_like_the_original() {
    let measures: Vec<Measures> = serde_json::from_str(DEFAULT_LAB).expect("fixture parses");
    for profile in rato_agent::PROFILES {
        let mut a = PathfinderAgent::new((profile.build)());
        a.start(&SimParams::default());
        let mut copies: Vec<(usize, Box<dyn Agent>)> = Vec::new();
        let mut expected: Vec<Actions> = Vec::new();
        for (i, m) in measures.iter().enumerate() {
            if i % 151 == 13 {
                copies.push((i, a.snapshot().expect("the pathfinder can be copied")));
            }
            expected.push(a.step(m));
        }
        for (at, mut copy) in copies {
            for (i, m) in measures.iter().enumerate().skip(at) {
                assert_eq!(
                    copy.step(m),
                    expected[i],
                    "{} from {at}, cycle {i}",
                    profile.name
                );
            }
        }
    }
}

/// `swift`'s growing grid decides exactly as the fixed 1 056 × 1 056 one on the recorded run
/// (it grows on the way and stays a fraction of the fixed size).
#[test]
fn a_growing_grid_decides_as_the_fixed_one() {
    let measures: Vec<Measures> = serde_json::from_str(DEFAULT_LAB).expect("fixture parses");
    let grown = AgentConfig::swift();
    let mut fixed = grown.clone();
    fixed.mapping.grow_margin_cells = None;
    let (mut a, mut b) = (PathfinderAgent::new(grown), PathfinderAgent::new(fixed));
    a.start(&SimParams::default());
    b.start(&SimParams::default());
    let initial = a.grid().width() * a.grid().height();
    for (i, m) in measures.iter().enumerate() {
        assert_eq!(a.step(m), b.step(m), "cycle {i}");
    }
    let (na, nb) = (
        a.grid().width() * a.grid().height(),
        b.grid().width() * b.grid().height(),
    );
    assert!(na > initial, "the grid grew ({initial} → {na} cells)");
    assert!(na * 20 < nb, "{na} cells against the fixed {nb}");
    assert_eq!(a.debug().unwrap().occupancy, b.debug().unwrap().occupancy);
}
