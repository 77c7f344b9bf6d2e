//! Writers for Lab, Grid and Parameters XML.
//!
//! The lab is written the way the official simulator answers `<LabReq/>` (`cbLab::toXml`):
//! beacons, targets, then every wall as a polygon (row patterns expanded), the border left out,
//! tab-indented. Numbers use the shortest form that parses back to the same `f64`, which equals
//! the official `%g` output for the short decimals of real labs (so the default lab's output is
//! byte-identical to the official LabReq answer) and makes `parse(write(x)) == x` exact.
//! Text is XML-escaped (the official writer does not escape the name).

use std::fmt::Write as _;

use rato_types::{Grid, Lab, SimParams};

use super::xml::{escape_attr, fmt_num as n};

/// Writes a lab as Lab XML (walls as polygons, in order).
pub fn write_lab(lab: &Lab) -> String {
    let mut s = String::new();
    let name = clean_text(&lab.name);
    let _ = writeln!(
        s,
        "<Lab Name=\"{}\" Height=\"{}\" Width=\"{}\">",
        escape_attr(&name),
        n(lab.height),
        n(lab.width)
    );
    for b in &lab.beacons {
        let _ = writeln!(
            s,
            "\t<Beacon X=\"{}\" Y=\"{}\" Height=\"{}\"/>",
            n(b.position.x),
            n(b.position.y),
            n(b.height)
        );
    }
    for t in &lab.targets {
        let _ = writeln!(
            s,
            "\t<Target X=\"{}\" Y=\"{}\" Radius=\"{}\"/>",
            n(t.center.x),
            n(t.center.y),
            n(t.radius)
        );
    }
    for w in &lab.walls {
        let _ = writeln!(s, "\t<Wall Height=\"{}\">", n(w.height));
        for c in &w.corners {
            let _ = writeln!(s, "\t\t<Corner X=\"{}\" Y=\"{}\"/>", n(c.x), n(c.y));
        }
        s.push_str("\t</Wall>\n");
    }
    s.push_str("</Lab>\n");
    s
}

/// Characters XML 1.0 cannot carry at all are replaced by U+FFFD.
fn clean_text(s: &str) -> String {
    s.chars()
        .map(|c| {
            if (c as u32) < 0x20 && !matches!(c, '\t' | '\n' | '\r')
                || c == '\u{FFFE}'
                || c == '\u{FFFF}'
            {
                '\u{FFFD}'
            } else {
                c
            }
        })
        .collect()
}

/// Writes a grid as Grid XML (one `<Position>` per robot, Dir in degrees).
pub fn write_grid(grid: &Grid) -> String {
    let mut s = String::from("<Grid>\n");
    for p in &grid.positions {
        let _ = writeln!(
            s,
            "\t<Position X=\"{}\" Y=\"{}\" Dir=\"{}\"/>",
            n(p.position.x),
            n(p.position.y),
            n(p.heading_deg)
        );
    }
    s.push_str("</Grid>\n");
    s
}

/// Writes parameters as Parameters XML, in the official writer's attribute order. Deviations,
/// so that the file reads back identically: `collisionLatency` is written with the spelling the
/// parser reads; `ShowActions`/`NBeacons` are left out; `ScoringMode` is added when not 0.
pub fn write_params(p: &SimParams) -> String {
    let onoff = |b: bool| if b { "On" } else { "Off" };
    let mut a: Vec<(&str, String)> = vec![
        ("SimTime", p.sim_time.to_string()),
        ("CycleTime", p.cycle_time_ms.to_string()),
        ("CompassNoise", n(p.compass_noise_deg)),
        ("BeaconNoise", n(p.beacon_noise_deg)),
        ("ObstacleNoise", n(p.obstacle_noise)),
        ("MotorsNoise", n(p.motors_noise_percent)),
        ("KeyTime", p.key_time.to_string()),
        ("GPS", onoff(p.gps).into()),
        ("GPSLinNoise", n(p.gps_lin_noise)),
        ("GPSDirNoise", n(p.gps_dir_noise_deg)),
        ("BeaconSensor", onoff(p.beacon_sensor).into()),
        ("CompassSensor", onoff(p.compass_sensor).into()),
        ("ScoreSensor", onoff(p.score_sensor).into()),
        ("NRequestsPerCycle", p.n_requests_per_cycle.to_string()),
        ("ObstacleRequestable", onoff(p.obstacle_requestable).into()),
        ("BeaconRequestable", onoff(p.beacon_requestable).into()),
        ("GroundRequestable", onoff(p.ground_requestable).into()),
        ("CompassRequestable", onoff(p.compass_requestable).into()),
        (
            "CollisionRequestable",
            onoff(p.collision_requestable).into(),
        ),
        ("ObstacleLatency", p.obstacle_latency.to_string()),
        ("BeaconLatency", p.beacon_latency.to_string()),
        ("GroundLatency", p.ground_latency.to_string()),
        ("CompassLatency", p.compass_latency.to_string()),
        ("collisionLatency", p.collision_latency.to_string()),
        ("BeaconAperture", n(p.beacon_aperture_rad)),
        ("ReturnTimePenalty", p.return_time_penalty.to_string()),
        ("ArrivalTimePenalty", p.arrival_time_penalty.to_string()),
        ("CollisionWallPenalty", p.collision_wall_penalty.to_string()),
        (
            "CollisionRobotPenalty",
            p.collision_robot_penalty.to_string(),
        ),
        ("TargetReward", p.target_reward.to_string()),
        ("HomeReward", p.home_reward.to_string()),
    ];
    if p.scoring_mode != 0 {
        a.push(("ScoringMode", p.scoring_mode.to_string()));
    }
    if let Some(l) = &p.lab_file {
        a.push(("Lab", escape_attr(&clean_text(l))));
    }
    if let Some(g) = &p.grid_file {
        a.push(("Grid", escape_attr(&clean_text(g))));
    }
    let mut s = String::from("<Parameters");
    for (k, v) in a {
        let _ = write!(s, "\n\t{k}=\"{v}\"");
    }
    s.push_str("/>\n");
    s
}
