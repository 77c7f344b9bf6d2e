//! Conformance over UDP: the official simulator's recorded traces
//! (`shared/conformance/official-traces/default-*.jsonl`, noise off; the copies committed under
//! `crates/sim/tests/data/conformance/`) replayed through
//! `serve --lockstep` with a raw client: every Measures (collision, compass, ground, IR, raw GPS,
//! the Say echo) and the viewer's true pose match the official rows cycle by cycle, and the
//! command sent after Measures t is the one consumed by step t + 1.

mod common;

use std::path::PathBuf;
use std::time::Duration;

use common::{attr, time_of, Raw, Running};
use rato_net::server::ServeConfig;
use rato_sim::format::default_maze;
use rato_types::SimParams;
use serde_json::Value;

const T: Duration = Duration::from_secs(3);

/// The official traces as committed in the repository (rato-sim's copy of
/// `shared/conformance/official-traces/`).
fn trace_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../sim/tests/data/conformance")
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

fn num(s: Option<&str>) -> f64 {
    s.and_then(|v| v.parse().ok()).unwrap_or(f64::NAN)
}

/// Replay one trace; returns the number of rows checked.
fn replay(name: &str) -> usize {
    let path = trace_dir().join(format!("default-{name}.jsonl"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let rows: Vec<Value> = text
        .lines()
        .skip(1)
        .filter_map(|l| serde_json::from_str(l).ok())
        .collect();
    let mut maze = default_maze();
    maze.params = SimParams {
        sim_time: 100_000,
        key_time: 99_999,
        cycle_time_ms: 25,
        gps: true,
        ..SimParams::noiseless()
    };
    let config = ServeConfig {
        lockstep: true,
        autostart: Some(1),
        viewer_pace: Some(Duration::ZERO),
        ..ServeConfig::default()
    };
    let server = Running::start(&maze, 1, config);

    let viewer = Raw::new();
    viewer.send(server.addr, "<View/>");
    let (_, vport) = viewer.recv_starting("<Reply", T).expect("viewer reply");
    // As the official Viewer does (a viewer that never speaks is dropped after 10 s).
    viewer.send(vport, "<LabReq/>");
    let hv = std::thread::spawn(move || {
        let mut poses = std::collections::BTreeMap::new();
        while let Some((s, _)) = viewer.recv_starting("<Robot ", Duration::from_millis(500)) {
            let pos = &s[s.find("<Position").unwrap_or(0)..];
            let p = [
                num(attr(pos, "X")),
                num(attr(pos, "Y")),
                num(attr(pos, "Dir")),
            ];
            poses.insert(num(attr(&s, "Time")) as u32, p);
        }
        poses
    });

    let robot = Raw::new();
    robot.send(
        server.addr,
        "<Robot Id=\"1\" Name=\"ref\"><IRSensor Id=\"0\" Angle=\"0\"/><IRSensor Id=\"1\" Angle=\"60\"/>\
         <IRSensor Id=\"2\" Angle=\"-60\"/><IRSensor Id=\"3\" Angle=\"180\"/></Robot>",
    );
    let (_, port) = robot.recv_starting("<Reply", T).expect("reply");
    let mut last: Option<u32> = None;
    let mut checked = 0;
    while let Some((m, _)) = robot.recv_starting("<Measures", T) {
        let t = time_of(&m);
        if last == Some(t) {
            continue; // the Time-0 Measures repeated while stopped / at Start
        }
        last = Some(t);
        let row = &rows[t as usize];
        assert_eq!(row["t"].as_u64(), Some(u64::from(t)));
        let sensors = m.lines().nth(1).unwrap_or("");
        let ctx = format!("{name} t={t}: {m}");
        assert_eq!(
            attr(sensors, "Collision") == Some("Yes"),
            row["collision"].as_bool() == Some(true),
            "{ctx}"
        );
        assert_eq!(num(attr(sensors, "Compass")), f(&row["compass"]), "{ctx}");
        assert_eq!(num(attr(sensors, "Ground")), f(&row["ground"]), "{ctx}");
        let irs: Vec<f64> = m
            .lines()
            .filter(|l| l.contains("<IRSensor"))
            .map(|l| num(attr(l, "Value")))
            .collect();
        let want: Vec<f64> = row["ir"]
            .as_array()
            .map(|a| a.iter().map(f).collect())
            .unwrap_or_default();
        assert_eq!(irs, want, "{ctx}");
        let gps = m.lines().find(|l| l.contains("<GPS")).unwrap_or("");
        assert_eq!(
            [num(attr(gps, "X")), num(attr(gps, "Y"))],
            [f(&row["gps_raw"][0]), f(&row["gps_raw"][1])],
            "{ctx}"
        );
        if t > 0 {
            let echo = row["echo"].as_str().unwrap_or("");
            assert!(
                m.contains(&format!("<Message From=\"1\"><![CDATA[{echo}]]></Message>")),
                "{ctx}"
            );
        }
        checked += 1;
        let Some(next) = rows.get(t as usize + 1) else {
            break;
        };
        robot.send(
            port,
            &format!(
                "<Actions LeftMotor=\"{}\" RightMotor=\"{}\"><Say><![CDATA[c{}]]></Say></Actions>",
                f(&next["L"]),
                f(&next["R"]),
                t + 1
            ),
        );
    }
    drop(server);
    let poses = hv.join().expect("viewer thread");
    for row in rows.iter().skip(1) {
        let t = row["t"].as_u64().unwrap_or(0) as u32;
        let got = poses
            .get(&t)
            .unwrap_or_else(|| panic!("{name}: no viewer pose at {t}"));
        for k in 0..3 {
            let want = f(&row["true"][k]);
            assert!(
                (got[k] - want).abs() < 1e-3,
                "{name} t={t} pose[{k}]: {} vs {want}",
                got[k]
            );
        }
    }
    checked
}

#[test]
fn official_traces_replay_over_udp() {
    let mut total = 0;
    for name in ["straight", "spin", "arc", "step", "zigzag", "irsweep"] {
        let n = replay(name);
        eprintln!("{name}: {n} cycles match");
        total += n;
    }
    assert!(total > 800, "{total} rows");
}
