//! End-to-end tests of `ratolab serve` and `ratolab connect` as processes on free loopback
//! ports: a raw UDP client written here drives `serve`; `connect` against `serve --lockstep`
//! gives the statistics of `ratolab run` for the same seed.

use std::io::{BufRead, BufReader};
use std::net::{SocketAddr, UdpSocket};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ratolab-net-{}", std::process::id()));
    std::fs::create_dir_all(&dir).ok();
    dir.join(name)
}

/// Start `ratolab serve --port 0 ARGS` and read the port from its first stdout line.
fn serve(args: &[&str]) -> (Child, SocketAddr) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_ratolab"))
        .args(["serve", "--port", "0", "--quiet"])
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("start ratolab serve");
    let mut line = String::new();
    let out = child.stdout.take().expect("stdout");
    BufReader::new(out)
        .read_line(&mut line)
        .expect("first line");
    let addr = line.trim().rsplit(' ').next().and_then(|a| a.parse().ok());
    let addr = addr.unwrap_or_else(|| panic!("no address in {line:?}"));
    (child, addr)
}

/// Wait (bounded) for a child to exit; kill it if it does not.
fn wait(mut child: Child, limit: Duration) -> bool {
    let t0 = Instant::now();
    while t0.elapsed() < limit {
        if let Ok(Some(status)) = child.try_wait() {
            return status.success();
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let _ = child.kill();
    let _ = child.wait();
    false
}

fn recv(sock: &UdpSocket, limit: Duration) -> Option<(String, SocketAddr)> {
    let mut buf = [0u8; 16384];
    let t0 = Instant::now();
    while t0.elapsed() < limit {
        if let Ok((n, from)) = sock.recv_from(&mut buf) {
            assert_eq!(buf[n - 1], 0, "trailing NUL");
            return Some((String::from_utf8_lossy(&buf[..n - 1]).into_owned(), from));
        }
    }
    None
}

#[test]
fn serve_process_runs_a_raw_client_to_simtime() {
    let params = tmp("fast-params.xml");
    std::fs::write(&params, "<Parameters SimTime=\"200\" CycleTime=\"10\"/>\n").expect("params");
    let (child, addr) = serve(&[
        "--autostart",
        "1",
        "--params",
        params.to_str().expect("path"),
    ]);
    let sock = UdpSocket::bind("127.0.0.1:0").expect("bind");
    sock.set_read_timeout(Some(Duration::from_millis(20)))
        .expect("timeout");
    sock.send_to(b"<Robot Name=\"raw\" Id=\"1\"/>", addr)
        .expect("register");
    let (reply, port) = recv(&sock, Duration::from_secs(3)).expect("reply");
    assert!(reply
        .starts_with("<Reply Status=\"Ok\">\n\t<Parameters SimTime=\"200\" CycleTime=\"10\"\n"));
    assert_ne!(port, addr);
    let mut times = Vec::new();
    while let Some((m, from)) = recv(&sock, Duration::from_secs(2)) {
        assert_eq!(from, port);
        assert!(
            m.starts_with("<Measures Time=\"") && m.ends_with("</Measures>\n"),
            "{m}"
        );
        assert!(
            m.contains("\t<Sensors Collision=\"") && m.contains("\t\t<IRSensor Id=\"3\" Value=\"")
        );
        let t: u32 = m[16..]
            .split('"')
            .next()
            .and_then(|t| t.parse().ok())
            .expect("Time");
        times.push(t);
        sock.send_to(
            b"<Actions LeftMotor=\"0.05\" RightMotor=\"-0.05\"/>\0",
            port,
        )
        .expect("act");
        if t == 200 && m.contains("<Buttons Start=\"Off\" Stop=\"Off\"/>") {
            break;
        }
    }
    let running: Vec<u32> = times.iter().copied().filter(|&t| t > 0).collect();
    assert_eq!(running, (1..=200).collect::<Vec<_>>(), "every cycle once");
    assert!(
        wait(child, Duration::from_secs(5)),
        "serve exits by itself at SimTime"
    );
}

#[test]
fn connect_against_serve_lockstep_matches_run() {
    let json = tmp("served.jsonl");
    let _ = std::fs::remove_file(&json);
    let (child, addr) = serve(&[
        "--lockstep",
        "--autostart",
        "1",
        "--seed",
        "3",
        "--json",
        json.to_str().expect("path"),
    ]);
    let out = Command::new(env!("CARGO_BIN_EXE_ratolab"))
        .args([
            "connect",
            "--quiet",
            "--json",
            "--port",
            &addr.port().to_string(),
        ])
        .output()
        .expect("run connect");
    assert!(out.status.success());
    let client: Value = serde_json::from_slice(&out.stdout).expect("connect json");
    assert_eq!(client["finished"], Value::Bool(true));
    assert_eq!(client["stale_dropped"], Value::from(0));
    assert_eq!(client["cycles_skipped"], Value::from(0));
    assert!(
        wait(child, Duration::from_secs(10)),
        "serve exits when the robot finished"
    );
    let served: Value =
        serde_json::from_str(std::fs::read_to_string(&json).expect("stats").trim()).expect("json");
    let run = Command::new(env!("CARGO_BIN_EXE_ratolab"))
        .args(["run", "--json", "--seed", "3"])
        .output()
        .expect("run");
    let local: Value = serde_json::from_slice(&run.stdout).expect("run json");
    // The same fields as `run --json`, plus the robot's name.
    let (Some(served_keys), Some(local_keys)) = (served.as_object(), local.as_object()) else {
        panic!("objects: {served} {local}");
    };
    let mut want: Vec<&str> = local_keys.keys().map(String::as_str).collect();
    want.push("robot_name");
    let mut got: Vec<&str> = served_keys.keys().map(String::as_str).collect();
    want.sort();
    got.sort();
    assert_eq!(got, want);
    assert_eq!(served["robot_name"], Value::from("pathfinder"));
    assert_eq!(served["final_state"], Value::from("Finished"));
    assert_eq!(
        client["agent_state"], local["final_state"],
        "the agent's own final state"
    );
    for key in [
        "lab",
        "seed",
        "visited",
        "returned",
        "success",
        "collisions",
        "arrival_cycle",
        "return_start_cycle",
        "finish_cycle",
        "return_cycles",
        "return_distance_lower_bound",
        "return_cycles_lower_bound",
        "score",
        "cycles_simulated",
    ] {
        assert_eq!(served[key], local[key], "{key}");
    }
    assert_eq!(served["success"], Value::Bool(true));
}

#[test]
fn serve_rejects_bad_network_options_with_status_2() {
    for args in [
        &["serve", "--port", "0", "--lockstep-timeout", "100"][..],
        &["serve", "--port", "0", "--viewer-control", "everyone"][..],
        &["serve", "--port", "0", "--robot-timeout", "-1"][..],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_ratolab"))
            .args(args)
            .output()
            .expect("run serve");
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(!out.stderr.is_empty(), "{args:?} says why");
    }
}
