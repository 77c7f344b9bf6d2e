//! `serve` in scoring mode 3 writes the reference `planning.out` when the run starts, as the
//! official simulator writes it to its working directory (here a temporary folder).

mod common;

use std::path::PathBuf;
use std::time::Duration;

use common::Running;
use rato_net::client::{connect, ConnectConfig};
use rato_net::server::ServeConfig;
use rato_session::agents;
use rato_sim::course::CourseReference;
use rato_sim::format::load_maze;

#[test]
fn serve_writes_planning_out_at_the_start() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../mazes/course/rmi-2425");
    let read = |f: &str| std::fs::read_to_string(dir.join(f)).expect("course file");
    let (lab, grid) = (read("C3-lab.xml"), read("C3-grid.xml"));
    let mut maze = load_maze("C3-lab.xml", &lab, Some(("C3-grid.xml", &grid)), None)
        .expect("lab")
        .value;
    maze.params.scoring_mode = 3;
    let out = std::env::temp_dir().join(format!("ratolab-serve-ref-{}", std::process::id()));
    std::fs::create_dir_all(&out).unwrap();
    let config = ServeConfig {
        lockstep: true,
        autostart: Some(1),
        max_cycles: Some(5),
        reference_dir: Some(out.clone()),
        ..ServeConfig::default()
    };
    let server = Running::start(&maze, 1, config);
    let mut agent = agents::by_name(agents::DEFAULT_AGENT).expect("agent");
    let client = ConnectConfig {
        server: server.addr,
        ..ConnectConfig::default()
    };
    connect(agent.as_mut(), &client).expect("connect");
    server.join(Duration::from_secs(10));
    let written = std::fs::read_to_string(out.join("planning.out")).expect("planning.out written");
    let want = CourseReference::for_mode(3, &maze.lab, maze.grid.positions[0].position).unwrap();
    assert_eq!(written, want.text());
    assert_eq!(
        written.lines().count(),
        27 + 2,
        "the map, the order and the length"
    );
    assert!(!out.join("mapping.out").exists());
    std::fs::remove_dir_all(&out).ok();
}
