//! Lock-step paces viewers (issue 12, item 13): with a viewer registered, a lock-step run goes
//! at most one cycle per viewer pace and the viewer gets every cycle's status; without a viewer
//! it runs as fast as the robot answers.

mod common;

use std::time::{Duration, Instant};

use common::{attr, robot, time_of, viewer, Running, STILL};
use rato_net::server::ServeConfig;
use rato_sim::format::default_maze;

const CYCLES: u32 = 40;

/// Run a lock-step server to SimTime with one prompt robot; returns the wall time of the
/// running part and the status Times the viewer (if any) received.
fn run(with_viewer: bool) -> (Duration, Vec<u32>) {
    let mut maze = default_maze();
    maze.params.sim_time = CYCLES;
    let config = ServeConfig {
        lockstep: true,
        autostart: Some(1),
        viewer_pace: Some(Duration::from_millis(20)),
        ..ServeConfig::default()
    };
    let server = Running::start(&maze, 1, config);
    let watcher = with_viewer.then(|| {
        let (v, vport) = viewer(server.addr);
        v.send(vport, "<LabReq/>");
        std::thread::spawn(move || {
            let mut times = Vec::new();
            while let Some((s, _)) = v.recv_starting("<Robot ", Duration::from_secs(1)) {
                times.push(attr(&s, "Time").and_then(|t| t.parse().ok()).unwrap_or(0));
            }
            times
        })
    });
    let (r, port) = robot(server.addr, "prompt", 1);
    let mut t0 = None;
    while let Some((m, _)) = r.recv_starting("<Measures", Duration::from_secs(2)) {
        let t = time_of(&m);
        if t == 1 {
            t0.get_or_insert_with(Instant::now);
        }
        if t >= CYCLES {
            break;
        }
        r.send(port, STILL);
    }
    let wall = t0.map(|t| t.elapsed()).unwrap_or_default();
    server.join(Duration::from_secs(5));
    let times = watcher
        .map(|h| h.join().expect("viewer"))
        .unwrap_or_default();
    (wall, times)
}

#[test]
fn lockstep_paces_cycles_for_a_registered_viewer() {
    let (wall, times) = run(true);
    let paced = Duration::from_millis(20) * (CYCLES - 1);
    assert!(wall >= paced, "{CYCLES} cycles in {wall:?}");
    for t in 1..=CYCLES {
        assert!(
            times.contains(&t),
            "the viewer missed the status of cycle {t}"
        );
    }
    let (fast, _) = run(false);
    assert!(fast < paced, "without a viewer no pacing: {fast:?}");
}
