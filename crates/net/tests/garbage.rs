//! Robustness: random bytes, truncated XML, huge attributes, wrong element names and oversized
//! datagrams on every socket are logged and ignored; a well-formed client is served afterwards,
//! and a registration flood beyond the grid is refused without growing anything.

mod common;

use std::time::{Duration, Instant};

use common::{check_measures, time_of, Raw, Running};
use rato_net::server::ServeConfig;
use rato_sim::format::default_maze;

const T: Duration = Duration::from_secs(2);

/// A small deterministic generator (xorshift) for the random bytes.
fn junk(seed: &mut u64, len: usize) -> Vec<u8> {
    (0..len)
        .map(|_| {
            *seed ^= *seed << 13;
            *seed ^= *seed >> 7;
            *seed ^= *seed << 17;
            (*seed >> 24) as u8
        })
        .collect()
}

fn hostile_datagrams() -> Vec<Vec<u8>> {
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    let mut out: Vec<Vec<u8>> = (0..200)
        .map(|i| junk(&mut seed, 1 + (i * 7) % 1500))
        .collect();
    let texts = [
        "",
        "\0",
        "<",
        "<Robot",
        "<Robot Name=\"a\" Id=\"1\"",
        "<Robot Name=\"a\" Id=\"1\"><IRSensor",
        "<Actions LeftMotor=\"0.1\"",
        "<Actions LeftMotor=\"fast\" RightMotor=\"0.1\"/>",
        "<Actions LeftMotor=\"1e999\"/>",
        "<Actions LeftMotor=\"NaN\"/>",
        "<Robott Name=\"a\"/>",
        "<Viewer/>",
        "<Measures Time=\"1\"/>",
        "<Reply Status=\"Ok\"/>",
        "<Robot Id=\"1\"><Robot Id=\"2\"/></Robot>",
        "<!DOCTYPE x [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;\">]><Robot Name=\"&b;\"/>",
        "<?xml version=\"1.0\"?>",
        "<Start",
        "<Robot Id=\"99\" Removed=\"No\"/>", // beyond the 5-position grid: refused
        "\u{feff}<<<>>>",
        "<Actions><Say><![CDATA[unterminated</Say></Actions>",
    ];
    out.extend(texts.iter().map(|t| t.as_bytes().to_vec()));
    // Huge attributes: one within 1023 bytes, one beyond (oversized), one far beyond.
    for len in [900usize, 5000, 60000] {
        out.push(format!("<Robot Name=\"{}\" Id=\"1\"/>", "N".repeat(len)).into_bytes());
        out.push(format!("<Actions LeftMotor=\"0.{}\"/>", "1".repeat(len)).into_bytes());
        out.push(format!("<LabReq{}/>", " a=\"b\"".repeat(len / 6)).into_bytes());
    }
    out
}

#[test]
fn garbage_is_ignored_and_service_continues() {
    let mut maze = default_maze();
    maze.params.cycle_time_ms = 10;
    maze.params.sim_time = 100;
    let server = Running::start(&maze, 3, ServeConfig::default());
    let reception = server.addr;

    // A registered robot and viewer, so garbage can also hit the dedicated ports.
    let robot = Raw::new();
    robot.send(reception, "<Robot Name=\"good\" Id=\"1\"/>");
    let (reply, rport) = robot.recv_starting("<Reply", T).expect("reply");
    assert!(reply.starts_with("<Reply Status=\"Ok\">"));
    let viewer = Raw::new();
    viewer.send(reception, "<View/>");
    let (_, vport) = viewer.recv_starting("<Reply", T).expect("viewer reply");

    let attacker = Raw::new();
    let hostile = hostile_datagrams();
    for d in &hostile {
        attacker.send_bytes(reception, d);
        attacker.send_bytes(rport, d);
        attacker.send_bytes(vport, d);
    }
    // Nothing the attacker sent registered anything (the 900-byte name is a valid
    // registration for position 1, which is taken: refused).
    // Bounded: a server that kept talking to the attacker fails the assertion below instead
    // of keeping this loop alive.
    let mut replies = Vec::new();
    let deadline = Instant::now() + Duration::from_secs(10);
    while Instant::now() < deadline {
        match attacker.recv(Duration::from_millis(300)) {
            Some((t, _)) => replies.push(t),
            None => break,
        }
    }
    assert!(
        replies
            .iter()
            .all(|r| r == "<Reply Status=\"Refused\"></Reply>\n"),
        "only refusals: {replies:?}"
    );

    // The server still answers a well-formed client and still serves the first one.
    let late = Raw::new();
    late.send(reception, "<Robot Name=\"late\" Id=\"2\"/>");
    let (reply, lport) = late.recv_starting("<Reply", T).expect("still answering");
    assert!(reply.starts_with("<Reply Status=\"Ok\">"));
    viewer.send(vport, "<Start/>");
    let mut last = 0;
    while let Some((m, from)) = late.recv_starting("<Measures", T) {
        assert_eq!(from, lport);
        check_measures(&m);
        last = time_of(&m);
        late.send(lport, "<Actions LeftMotor=\"0.1\" RightMotor=\"0.1\"/>");
        if last >= 100 {
            break;
        }
    }
    assert_eq!(last, 100, "the run went on to SimTime");
    let report = server.join(Duration::from_secs(5));
    // What went to the reception was ignored or refused; what went to the robot's and the
    // viewer's sockets never reached the server (they are connected to their peers).
    eprintln!("{} ignored, {} foreign", report.ignored, report.foreign);
    assert!(
        report.ignored >= hostile.len() as u64 / 2,
        "{} ignored",
        report.ignored
    );
    assert_eq!(
        report.foreign, 0,
        "the kernel dropped the attacker's datagrams"
    );
    assert_eq!(report.stats.len(), 2);
}

#[test]
fn registration_flood_beyond_the_grid_is_refused() {
    let mut maze = default_maze();
    maze.params.cycle_time_ms = 20;
    let server = Running::start(&maze, 1, ServeConfig::default());
    let flood = Raw::new();
    let (mut ok, mut refused) = (0, 0);
    for batch in 0..15 {
        for i in 0..20 {
            flood.send(
                server.addr,
                &format!("<Robot Name=\"f{batch}-{i}\" Id=\"0\"/>"),
            );
        }
        let mut answered = 0;
        let t0 = std::time::Instant::now();
        while answered < 20 && t0.elapsed() < Duration::from_secs(2) {
            let Some((r, _)) = flood.recv(Duration::from_millis(50)) else {
                continue;
            };
            if r.starts_with("<Reply Status=\"Ok\"") {
                ok += 1;
                answered += 1;
            } else if r.starts_with("<Reply Status=\"Refused\"") {
                refused += 1;
                answered += 1;
            }
        }
    }
    assert_eq!(ok, 5, "one robot per grid position");
    assert_eq!(refused, 295, "every other registration is refused");
    server.stop();
}
