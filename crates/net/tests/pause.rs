//! `connect` against a real-time `serve` started, paused and resumed by a viewer: the agent is
//! called for the first Measures and then once per new cycle (or skips it, counted, when its
//! Measures went stale), never while waiting for Start or while paused, and the run ends with
//! the agent's EndLed echoed.

mod common;

use std::time::Duration;

use common::{attr, Raw, Running};
use rato_net::client::{connect, ConnectConfig};
use rato_net::server::ServeConfig;
use rato_session::agents;
use rato_sim::format::default_maze;

/// Next status message's Time (any robot).
fn status_time(viewer: &Raw) -> u32 {
    let (s, _) = viewer
        .recv_starting("<Robot ", Duration::from_secs(3))
        .expect("status");
    attr(&s, "Time").and_then(|t| t.parse().ok()).expect("Time")
}

#[test]
fn viewer_start_stop_start_with_the_agent_connected() {
    let mut maze = default_maze();
    maze.params.cycle_time_ms = 10; // 5 ms left a debug-build agent behind on a loaded machine
    let server = Running::start(&maze, 5, ServeConfig::default());
    let viewer = Raw::new();
    viewer.send(server.addr, "<View/>");
    let (_, vport) = viewer
        .recv_starting("<Reply", Duration::from_secs(2))
        .expect("viewer");
    let addr = server.addr;
    let client = std::thread::spawn(move || {
        let mut agent = agents::by_name(agents::DEFAULT_AGENT).expect("agent");
        connect(
            agent.as_mut(),
            &ConnectConfig {
                server: addr,
                ..ConnectConfig::default()
            },
        )
    });
    // Let the robot sit through ~20 stopped cycles, then run to cycle 100, pause for ~20 cycles.
    let mut stopped_cycles = 0;
    while stopped_cycles < 20 {
        if status_time(&viewer) == 0 {
            stopped_cycles += 1;
        }
    }
    viewer.send(vport, "<Start/>");
    while status_time(&viewer) < 100 {}
    viewer.send(vport, "<Stop/>");
    // Paused: the same Time in 20 status messages in a row (bounded read; the viewer may
    // first have to catch up with statuses queued before the Stop took effect).
    let (mut same, mut prev, mut reads) = (0, u32::MAX, 0);
    while same < 20 {
        let t = status_time(&viewer);
        same = if t == prev { same + 1 } else { 0 };
        prev = t;
        reads += 1;
        assert!(reads < 5000, "the run never paused");
    }
    viewer.send(vport, "<Start/>");
    let viewer_rx = Raw {
        sock: viewer.sock.try_clone().expect("clone"),
    };
    let drain =
        std::thread::spawn(move || while viewer_rx.recv(Duration::from_secs(2)).is_some() {});
    let report = client.join().expect("client thread").expect("connect");
    let served = server.join(Duration::from_secs(10));
    drain.join().expect("drain");
    assert!(!report.timed_out, "told the run is over: {report:?}");
    // Normally the agent's EndLed is echoed; on a loaded machine the agent may miss cycles and
    // turn ReturningLed on beside the target, which finishes the robot too (spec §9).
    assert!(
        report.finished || served.stats[0].run.final_state == "Finished",
        "finished: {report:?}"
    );
    // Time 0 once, then each cycle once until the EndLed echo, except the cycles whose
    // Measures went stale while the agent was thinking (a loaded machine).
    assert_eq!(
        report.agent_steps + report.cycles_skipped,
        u64::from(report.last_time),
        "every cycle given to the agent or counted as skipped: {report:?}"
    );
    assert!(
        report.measures >= report.agent_steps + 40,
        "stopped and paused Measures were skipped"
    );
    assert_eq!(served.stats.len(), 1);
    if report.finished {
        assert_eq!(served.stats[0].run.finish_cycle, Some(report.last_time));
    }
    eprintln!("paused run: {:?}", served.stats[0]);
}
