//! Conformance against the official CiberRato simulator (2.2.7.rmi): every trace recorded from
//! it (`tests/data/conformance/*.jsonl`, copied from `shared/conformance/official-traces/`) is
//! replayed cycle by cycle with the trace's own parameters (its header's Parameters XML, grid
//! and IR angles) on the built-in default lab.
//!
//! Checked on every row: collision, ground and compass identical; raw GPS identical; IR equal
//! (a difference of one rounding step, 0.1, tolerated on at most 1 % of readings, and every such
//! difference printed); true pose within 1e-4 (heading within the trace's print precision of
//! 6 significant digits, never looser than 1e-4°... the printed value's half unit).

use rato_sim::format::{default_maze, parse_lab, parse_params};
use rato_sim::Simulator;
use rato_types::{Actions, Grid, GridPosition, Point, RobotSpec};
use serde_json::Value;

const TRACES: [&str; 6] = ["arc", "irsweep", "spin", "step", "straight", "zigzag"];

fn data(name: &str) -> String {
    let path = format!(
        "{}/tests/data/conformance/{name}",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// Half a unit of the 6th significant digit of `v` (the `%g` print precision of the trace).
fn print_precision(v: f64) -> f64 {
    if v == 0.0 {
        return 5e-6;
    }
    let exp = v.abs().log10().floor();
    0.5 * 10f64.powf(exp - 5.0)
}

fn angle_diff_deg(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

struct Outcome {
    rows: usize,
    ir_values: usize,
    ir_off_by_one_step: Vec<String>,
}

fn replay(scenario: &str, lab: rato_types::Lab) -> Outcome {
    let text = data(&format!("default-{scenario}.jsonl"));
    let mut lines = text.lines();
    let header: Value = serde_json::from_str(lines.next().expect("header")).expect("header json");
    assert_eq!(header["type"], "header");
    let params = parse_params(
        "params",
        header["params_file"].as_str().expect("params_file"),
    )
    .expect("params")
    .value;
    let grid = Grid {
        positions: header["grid_positions"]
            .as_array()
            .expect("grid")
            .iter()
            .map(|p| GridPosition {
                position: Point::new(num(&p[0]), num(&p[1])),
                heading_deg: num(&p[2]),
            })
            .collect(),
    };
    let angles = header["ir_sensor_angles_deg"].as_array().expect("angles");
    let spec = RobotSpec {
        name: "ref".into(),
        ir_angles_deg: std::array::from_fn(|i| num(&angles[i])),
    };
    let robot_id = header["robot_id"].as_u64().expect("robot_id") as u32;
    let mut sim = Simulator::from_parts(lab, grid, params, 1);
    let id = sim.register_at(&spec, robot_id).expect("register");
    let mut out = Outcome {
        rows: 0,
        ir_values: 0,
        ir_off_by_one_step: Vec::new(),
    };
    for (n, line) in lines.enumerate() {
        let row: Value = serde_json::from_str(line).expect("row json");
        let t = row["t"].as_u64().expect("t") as u32;
        if n == 0 {
            assert_eq!(t, 0, "first row is the Time=0 measure");
            sim.start();
        } else {
            sim.queue_actions(id, Actions::drive(num(&row["L"]), num(&row["R"])));
            sim.step();
        }
        let m = sim.measures(id);
        let truth = sim.robot(id);
        let at = format!("{scenario} t={t}");
        assert_eq!(m.time, t, "{at}: time");
        assert_eq!(
            m.collision,
            Some(row["collision"].as_bool().expect("collision")),
            "{at}: collision"
        );
        assert_eq!(m.compass, Some(num(&row["compass"])), "{at}: compass");
        assert_eq!(
            m.ground,
            Some(row["ground"].as_i64().expect("ground") as i32),
            "{at}: ground"
        );
        let raw = &row["gps_raw"];
        let gps = m.gps.expect("GPS is on in the traces");
        assert_eq!(
            (gps.x, gps.y),
            (num(&raw[0]), num(&raw[1])),
            "{at}: raw GPS"
        );
        for (s, expected) in row["ir"].as_array().expect("ir").iter().enumerate() {
            let (got, want) = (m.ir[s].expect("IR sent"), num(expected));
            out.ir_values += 1;
            if got != want {
                assert!(
                    (got - want).abs() < 0.1 + 1e-9,
                    "{at}: IR{s} {got} vs official {want}"
                );
                out.ir_off_by_one_step.push(format!(
                    "{at}: IR{s} {got} vs {want} (d = {})",
                    truth.ir_distances[s]
                ));
            }
        }
        let tr = &row["true"];
        let (tx, ty, td) = (num(&tr[0]), num(&tr[1]), num(&tr[2]));
        assert!(
            (truth.pose.x - tx).abs() <= 1e-4,
            "{at}: x {} vs {tx}",
            truth.pose.x
        );
        assert!(
            (truth.pose.y - ty).abs() <= 1e-4,
            "{at}: y {} vs {ty}",
            truth.pose.y
        );
        let deg = truth.pose.heading.to_degrees();
        let tol = print_precision(td).max(1e-4);
        assert!(
            angle_diff_deg(deg, td) <= tol,
            "{at}: heading {deg}° vs {td}°"
        );
        out.rows += 1;
    }
    out
}

#[test]
fn every_official_trace_is_reproduced() {
    let (mut values, mut diffs) = (0, Vec::new());
    for scenario in TRACES {
        let o = replay(scenario, default_maze().lab);
        assert!(o.rows > 10, "{scenario}: too few rows");
        values += o.ir_values;
        diffs.extend(o.ir_off_by_one_step);
    }
    eprintln!(
        "{} IR readings compared, {} differ by one step",
        values,
        diffs.len()
    );
    assert!(
        values > 3000,
        "expected the 3396 official IR readings, got {values}"
    );
    for d in &diffs {
        eprintln!("IR one-step difference: {d}");
    }
    assert!(
        diffs.len() * 100 <= values,
        "{} of {values} IR readings differ by one step",
        diffs.len()
    );
}

#[test]
fn trace_lab_matches_the_official_labreq_answer() {
    // The walls the official simulator reported (LabReq, row walls expanded to polygons) must
    // reproduce the traces just as our own parse of the built-in row maze does.
    let lab = parse_lab("default-labreq.xml", &data("default-labreq.xml"))
        .expect("labreq")
        .value;
    assert_eq!(lab.walls.len(), default_maze().lab.walls.len());
    for scenario in TRACES {
        let o = replay(scenario, lab.clone());
        assert!(
            o.ir_off_by_one_step.len() * 100 <= o.ir_values,
            "{scenario} on the LabReq lab"
        );
    }
}
