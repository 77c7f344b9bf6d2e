//! `connect` in adverse conditions (issue 12 item 14, issue 11 §5): it waits for a simulator
//! that starts late and gives up after its connect timeout; `serve --max-cycles` ends it as
//! SimTime does (not by its idle timeout); in real time a client that is slow for some cycles
//! acts on the newest Measures, counts the stale ones it dropped and still finishes.

mod common;

use std::net::UdpSocket;
use std::time::{Duration, Instant};

use common::Running;
use rato_net::client::{connect, ConnectConfig, ConnectError};
use rato_net::server::ServeConfig;
use rato_session::agents;
use rato_sim::format::default_maze;
use rato_types::{Actions, Agent, Measures, RobotSpec, SimParams};

#[test]
fn connect_waits_for_a_simulator_that_starts_late() {
    let port = UdpSocket::bind("127.0.0.1:0")
        .and_then(|s| s.local_addr())
        .expect("a free port")
        .port();
    let addr = ([127, 0, 0, 1], port).into();
    let client = std::thread::spawn(move || {
        let mut agent = agents::by_name(agents::REACTIVE).expect("agent");
        let config = ConnectConfig {
            server: addr,
            connect_timeout: Duration::from_secs(10),
            ..ConnectConfig::default()
        };
        connect(agent.as_mut(), &config)
    });
    std::thread::sleep(Duration::from_millis(1500));
    let mut maze = default_maze();
    maze.params.cycle_time_ms = 10;
    maze.params.sim_time = 30;
    let config = ServeConfig {
        autostart: Some(1),
        ..ServeConfig::default()
    };
    let server = Running::start_on(port, &maze, 1, config);
    let report = client.join().expect("client").expect("registered late");
    assert_eq!(report.last_time, 30, "ran to SimTime");
    assert!(!report.timed_out);
    let served = server.join(Duration::from_secs(5));
    assert_eq!(
        served.stats.len(),
        1,
        "the re-sent registrations made one robot"
    );
}

#[test]
fn connect_gives_up_after_its_connect_timeout() {
    let silent = UdpSocket::bind("127.0.0.1:0").expect("bind");
    silent
        .set_read_timeout(Some(Duration::from_millis(50)))
        .expect("timeout");
    let config = ConnectConfig {
        server: silent.local_addr().expect("addr"),
        connect_timeout: Duration::from_millis(1200),
        reply_timeout: Duration::from_millis(200),
        ..ConnectConfig::default()
    };
    let t0 = Instant::now();
    let mut agent = agents::by_name(agents::REACTIVE).expect("agent");
    let err = connect(agent.as_mut(), &config).expect_err("nobody answers");
    let waited = t0.elapsed();
    assert!(matches!(err, ConnectError::NoReply(..)), "{err}");
    assert!(
        (Duration::from_millis(1100)..Duration::from_secs(4)).contains(&waited),
        "{waited:?}"
    );
    let mut buf = [0u8; 2048];
    let mut sent = 0;
    while silent.recv_from(&mut buf).is_ok() {
        sent += 1;
    }
    // 0 s, 0.2 s, 0.6 s (then 1.4 s is past the timeout).
    assert!((2..=4).contains(&sent), "{sent} registrations sent");
}

#[test]
fn max_cycles_ends_the_client_as_simtime_does() {
    let mut maze = default_maze();
    maze.params.cycle_time_ms = 10;
    let config = ServeConfig {
        autostart: Some(1),
        max_cycles: Some(30),
        ..ServeConfig::default()
    };
    let server = Running::start(&maze, 1, config);
    let mut agent = agents::by_name(agents::REACTIVE).expect("agent");
    let config = ConnectConfig {
        server: server.addr,
        idle_timeout: Duration::from_secs(10),
        ..ConnectConfig::default()
    };
    let t0 = Instant::now();
    let report = connect(agent.as_mut(), &config).expect("connect");
    assert!(!report.timed_out, "told the run is over: {report:?}");
    assert!(t0.elapsed() < Duration::from_secs(5), "{:?}", t0.elapsed());
    assert_eq!(report.last_time, 30);
    let served = server.join(Duration::from_secs(5));
    assert!(served.capped);
    assert_eq!(served.cycles, 30);
}

/// An agent that thinks for `pause` every `every`-th cycle.
struct Slow {
    inner: Box<dyn Agent>,
    calls: u64,
    every: u64,
    pause: Duration,
}

impl Agent for Slow {
    fn spec(&self) -> RobotSpec {
        self.inner.spec()
    }

    fn start(&mut self, params: &SimParams) {
        self.inner.start(params);
    }

    fn step(&mut self, m: &Measures) -> Actions {
        self.calls += 1;
        if self.calls.is_multiple_of(self.every) {
            std::thread::sleep(self.pause);
        }
        self.inner.step(m)
    }
}

#[test]
fn a_slow_client_in_real_time_drops_stale_measures_and_still_finishes() {
    let mut maze = default_maze();
    // 20 ms: a debug-build agent on a loaded machine keeps up by itself; the misses are ours.
    maze.params.cycle_time_ms = 20;
    let server = Running::start(
        &maze,
        3,
        ServeConfig {
            autostart: Some(1),
            ..ServeConfig::default()
        },
    );
    // `paper`: the `swift` default, with these misses, sometimes turns ReturningLed on beside
    // the target (the simulator then finishes it without a visit); reported to the agent's
    // owner. Switch to agents::DEFAULT_AGENT once it copes.
    let mut agent = Slow {
        inner: agents::by_name("paper").expect("agent"),
        calls: 0,
        every: 40,
        pause: Duration::from_millis(70), // 3 cycles go stale
    };
    let config = ConnectConfig {
        server: server.addr,
        ..ConnectConfig::default()
    };
    let report = connect(&mut agent, &config).expect("connect");
    let served = server.join(Duration::from_secs(10));
    eprintln!(
        "slow client: {} agent steps, {} stale Measures dropped, {} cycles not seen, {:?}",
        report.agent_steps, report.stale_dropped, report.cycles_skipped, served.stats[0].run
    );
    assert!(report.stale_dropped >= 10, "{report:?}");
    assert!(report.cycles_skipped >= report.stale_dropped);
    assert_eq!(
        report.agent_steps + report.cycles_skipped,
        u64::from(report.last_time),
        "every cycle seen once or counted as skipped"
    );
    assert!(report.finished, "EndLed echoed: {report:?}");
    assert!(served.stats[0].run.success, "{:?}", served.stats[0].run);
}

#[test]
fn a_run_that_ends_before_simtime_tells_the_robots() {
    let mut maze = default_maze();
    maze.params.cycle_time_ms = 10;
    let config = ServeConfig {
        autostart: Some(1),
        ..ServeConfig::default()
    };
    let server = Running::start(&maze, 1, config);
    let (r, port) = common::robot(server.addr, "ender", 1);
    let mut echoed = false;
    let mut told = false;
    while let Some((m, _)) = r.recv_starting("<Measures", Duration::from_secs(2)) {
        if m.contains("<Buttons Start=\"Off\" Stop=\"Off\"/>") {
            told = true;
            break;
        }
        echoed |= m.contains("EndLed=\"On\"");
        if common::time_of(&m) >= 5 {
            r.send(
                port,
                "<Actions LeftMotor=\"0\" RightMotor=\"0\" EndLed=\"On\"/>",
            );
        }
    }
    assert!(echoed, "EndLed echoed first");
    assert!(told, "then a last Measures with both buttons off");
    let served = server.join(Duration::from_secs(5));
    assert!(served.cycles < 100, "ended early at {}", served.cycles);
}
