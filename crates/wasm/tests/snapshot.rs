//! The render snapshot the simulation worker posts (`Sim.frameBytes`) decodes to exactly the
//! session's frame in the renderer (`Renderer.draw`): postcard keeps every f64 bit.

use rato_session::Session;
use rato_sim::format::load_maze;
use rato_types::Frame;

fn session() -> Session {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../mazes/");
    let lab = std::fs::read_to_string(format!("{root}default-lab.xml")).expect("default lab");
    let grid = std::fs::read_to_string(format!("{root}default-grid.xml")).expect("default grid");
    let maze = load_maze(
        "default-lab.xml",
        &lab,
        Some(("default-grid.xml", &grid)),
        None,
    )
    .expect("default maze parses")
    .value;
    let agent = rato_session::by_name("paper").expect("paper agent");
    Session::new(maze, 1, vec![agent]).expect("session")
}

#[test]
fn frame_snapshot_round_trips_bit_for_bit() {
    let mut s = session();
    for cycles in [0, 1, 300] {
        s.step_n(cycles);
        let frame = s.frame();
        let bytes = postcard::to_allocvec(&frame).expect("serialise");
        let back: Frame = postcard::from_bytes(&bytes).expect("deserialise");
        assert_eq!(back, frame, "after {} cycles", s.time());
    }
    let last = s.frame();
    assert!(last.occupancy.is_some(), "the snapshot carries the map");
    assert!(!last.robots[0].trail.is_empty(), "and the trail");
}
