//! Lock-step throughput with one robot: cycles per second through UDP on loopback (a figure
//! for the report; the floor asserted is deliberately low so slow CI machines pass).

mod common;

use std::time::{Duration, Instant};

use common::{time_of, Raw, Running};
use rato_net::server::ServeConfig;
use rato_sim::format::default_maze;

#[test]
fn lockstep_cycles_per_second_one_robot() {
    const CYCLES: u32 = 3000;
    let mut maze = default_maze();
    maze.params.sim_time = CYCLES;
    let config = ServeConfig {
        lockstep: true,
        autostart: Some(1),
        ..ServeConfig::default()
    };
    let server = Running::start(&maze, 1, config);
    let raw = Raw::new();
    raw.send(server.addr, "<Robot Name=\"fast\" Id=\"1\"/>");
    let (_, port) = raw
        .recv_starting("<Reply", Duration::from_secs(2))
        .expect("reply");
    let mut t0 = None;
    let mut last = 0;
    while let Some((m, _)) = raw.recv_starting("<Measures", Duration::from_secs(2)) {
        last = time_of(&m);
        if last >= CYCLES {
            break;
        }
        if m.contains("Start=\"On\"") {
            t0.get_or_insert_with(Instant::now);
            raw.send(port, "<Actions LeftMotor=\"-0.03\" RightMotor=\"0.03\"/>");
        }
    }
    let secs = t0
        .map(|t| t.elapsed().as_secs_f64())
        .unwrap_or(f64::INFINITY);
    let rate = f64::from(CYCLES) / secs;
    eprintln!(
        "lock-step throughput: {CYCLES} cycles in {secs:.2} s = {rate:.0} cycles/s (one robot)"
    );
    assert_eq!(last, CYCLES);
    let report = server.join(Duration::from_secs(5));
    assert_eq!(report.lockstep_timeouts, 0);
    assert!(rate > 200.0, "{rate:.0} cycles/s");
}
