//! The `<Parameters>` element of the registration Reply (spec §5 writer order, §8.2), written
//! in the layout of `cbParameters::toXml` (2021 edition, with CompassSensor) and parsed back
//! by RatoLab's client.

use std::fmt::Write as _;

use rato_types::SimParams;

use super::{clip, escape_attr, CodecError};
use crate::gfmt::g;

fn on(b: bool) -> &'static str {
    if b {
        "On"
    } else {
        "Off"
    }
}

/// Writes the Parameters element (with its trailing newline). `n_beacons` is the lab's beacon
/// count (`NBeacons`); `show_actions` is printed as "True"/"False" (the official headless
/// simulator reports "True"). BeaconAperture uses C `%f` (6 decimals); the other decimals `%g`.
pub fn write_parameters(p: &SimParams, n_beacons: usize, show_actions: bool) -> String {
    let mut s = String::with_capacity(1024);
    let _ = write!(
        s,
        "<Parameters SimTime=\"{}\" CycleTime=\"{}\"\n\
         \t\tCompassNoise=\"{}\" BeaconNoise=\"{}\" ObstacleNoise=\"{}\"\n\
         \t\tMotorsNoise=\"{}\" KeyTime=\"{}\"\n\
         \t\tGPS=\"{}\" GPSLinNoise=\"{}\" GPSDirNoise=\"{}\" \n\
         \t\tBeaconSensor=\"{}\" \n\
         \t\tCompassSensor=\"{}\" \n\
         \t\tScoreSensor=\"{}\" ShowActions=\"{}\" NBeacons=\"{}\" \n",
        p.sim_time,
        p.cycle_time_ms,
        g(p.compass_noise_deg),
        g(p.beacon_noise_deg),
        g(p.obstacle_noise),
        g(p.motors_noise_percent),
        p.key_time,
        on(p.gps),
        g(p.gps_lin_noise),
        g(p.gps_dir_noise_deg),
        on(p.beacon_sensor),
        on(p.compass_sensor),
        on(p.score_sensor),
        if show_actions { "True" } else { "False" },
        n_beacons
    );
    let _ = write!(
        s,
        "\t\tNRequestsPerCycle=\"{}\" \n\
         \t\tObstacleRequestable=\"{}\" BeaconRequestable=\"{}\" \n\
         \t\tGroundRequestable=\"{}\" CompassRequestable=\"{}\"\n\
         \t\tCollisionRequestable=\"{}\"\n",
        p.n_requests_per_cycle,
        on(p.obstacle_requestable),
        on(p.beacon_requestable),
        on(p.ground_requestable),
        on(p.compass_requestable),
        on(p.collision_requestable)
    );
    let _ = write!(
        s,
        "\t\tObstacleLatency=\"{}\" BeaconLatency=\"{}\" \n\
         \t\tGroundLatency=\"{}\" CompassLatency=\"{}\"\n\
         \t\tCollisionLatency=\"{}\"\n",
        p.obstacle_latency,
        p.beacon_latency,
        p.ground_latency,
        p.compass_latency,
        p.collision_latency
    );
    let _ = writeln!(s, "\t\tBeaconAperture=\"{:.6}\"", p.beacon_aperture_rad);
    let _ = write!(
        s,
        "\t\tReturnTimePenalty=\"{}\" ArrivalTimePenalty=\"{}\" \n\
         \t\tCollisionWallPenalty=\"{}\" CollisionRobotPenalty=\"{}\" \n\
         \t\tTargetReward=\"{}\" HomeReward=\"{}\"\n",
        p.return_time_penalty,
        p.arrival_time_penalty,
        p.collision_wall_penalty,
        p.collision_robot_penalty,
        p.target_reward,
        p.home_reward
    );
    if let Some(lab) = &p.lab_file {
        let _ = writeln!(s, "\t\tLab=\"{}\"", escape_attr(lab));
    }
    if let Some(grid) = &p.grid_file {
        let _ = writeln!(s, "\t\tGrid=\"{}\"", escape_attr(grid));
    }
    s.push_str("/>\n");
    s
}

/// Reads a `<Parameters>` element as the simulator echoes it. Attributes that are missing keep
/// the RatoLab defaults; the returned count is `NBeacons` (0 if absent).
pub fn parse_parameters(node: roxmltree::Node<'_, '_>) -> Result<(SimParams, usize), CodecError> {
    let mut p = SimParams::default();
    let mut n_beacons = 0usize;
    for at in node.attributes() {
        let v = at.value().trim();
        let bad = || CodecError::BadAttribute {
            attr: "Parameters",
            value: clip(at.name()),
        };
        let f = || v.parse::<f64>().map_err(|_| bad());
        let u = || {
            v.parse::<f64>()
                .map(|x| x.max(0.0) as u32)
                .map_err(|_| bad())
        };
        let i = || v.parse::<f64>().map(|x| x as i64).map_err(|_| bad());
        let b = v == "On";
        match at.name() {
            "SimTime" => p.sim_time = u()?,
            "CycleTime" => p.cycle_time_ms = u()?,
            "KeyTime" => p.key_time = u()?,
            "CompassNoise" => p.compass_noise_deg = f()?,
            "BeaconNoise" => p.beacon_noise_deg = f()?,
            "ObstacleNoise" => p.obstacle_noise = f()?,
            "MotorsNoise" => p.motors_noise_percent = f()?,
            "GPS" => p.gps = b,
            "GPSLinNoise" => p.gps_lin_noise = f()?,
            "GPSDirNoise" => p.gps_dir_noise_deg = f()?,
            "BeaconSensor" => p.beacon_sensor = b,
            "CompassSensor" => p.compass_sensor = b,
            "ScoreSensor" => p.score_sensor = b,
            "NBeacons" => n_beacons = u()? as usize,
            "NRequestsPerCycle" => p.n_requests_per_cycle = u()?,
            "ObstacleRequestable" => p.obstacle_requestable = b,
            "BeaconRequestable" => p.beacon_requestable = b,
            "GroundRequestable" => p.ground_requestable = b,
            "CompassRequestable" => p.compass_requestable = b,
            "CollisionRequestable" => p.collision_requestable = b,
            "ObstacleLatency" => p.obstacle_latency = u()?,
            "BeaconLatency" => p.beacon_latency = u()?,
            "GroundLatency" => p.ground_latency = u()?,
            "CompassLatency" => p.compass_latency = u()?,
            "CollisionLatency" | "collisionLatency" => p.collision_latency = u()?,
            "BeaconAperture" => p.beacon_aperture_rad = f()?,
            "ReturnTimePenalty" => p.return_time_penalty = i()?,
            "ArrivalTimePenalty" => p.arrival_time_penalty = i()?,
            "CollisionWallPenalty" => p.collision_wall_penalty = i()?,
            "CollisionRobotPenalty" => p.collision_robot_penalty = i()?,
            "TargetReward" => p.target_reward = i()?,
            "HomeReward" => p.home_reward = i()?,
            "Lab" => p.lab_file = Some(at.value().to_string()),
            "Grid" => p.grid_file = Some(at.value().to_string()),
            _ => {}
        }
    }
    Ok((p, n_beacons))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Reply the official simulator sent in the conformance traces (`params_reply` of
    /// `shared/conformance/official-traces/default-*.jsonl`), attribute by attribute.
    const OFFICIAL_REPLY: &[(&str, &str)] = &[
        ("SimTime", "100000"),
        ("CycleTime", "25"),
        ("CompassNoise", "0"),
        ("BeaconNoise", "0"),
        ("ObstacleNoise", "0"),
        ("MotorsNoise", "0"),
        ("KeyTime", "99999"),
        ("GPS", "On"),
        ("GPSLinNoise", "0"),
        ("GPSDirNoise", "0"),
        ("BeaconSensor", "Off"),
        ("CompassSensor", "On"),
        ("ScoreSensor", "Off"),
        ("ShowActions", "True"),
        ("NBeacons", "1"),
        ("NRequestsPerCycle", "0"),
        ("ObstacleRequestable", "Off"),
        ("BeaconRequestable", "Off"),
        ("GroundRequestable", "Off"),
        ("CompassRequestable", "Off"),
        ("CollisionRequestable", "Off"),
        ("ObstacleLatency", "0"),
        ("BeaconLatency", "0"),
        ("GroundLatency", "0"),
        ("CompassLatency", "0"),
        ("CollisionLatency", "0"),
        ("BeaconAperture", "3.141593"),
        ("ReturnTimePenalty", "25"),
        ("ArrivalTimePenalty", "100"),
        ("CollisionWallPenalty", "2"),
        ("CollisionRobotPenalty", "2"),
        ("TargetReward", "100"),
        ("HomeReward", "100"),
    ];

    fn trace_params() -> SimParams {
        SimParams {
            sim_time: 100000,
            cycle_time_ms: 25,
            key_time: 99999,
            gps: true,
            ..SimParams::noiseless()
        }
    }

    #[test]
    fn attributes_order_and_values_match_the_official_reply() {
        let xml = write_parameters(&trace_params(), 1, true);
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let got: Vec<(String, String)> = doc
            .root_element()
            .attributes()
            .map(|a| (a.name().to_string(), a.value().to_string()))
            .collect();
        let want: Vec<(String, String)> = OFFICIAL_REPLY
            .iter()
            .map(|(a, b)| (a.to_string(), b.to_string()))
            .collect();
        assert_eq!(got, want);
    }

    #[test]
    fn defaults_and_round_trip() {
        let p = SimParams {
            lab_file: Some("labs/a.xml".into()),
            grid_file: Some("labs/g.xml".into()),
            ..SimParams::default()
        };
        let xml = write_parameters(&p, 2, false);
        assert!(xml
            .starts_with("<Parameters SimTime=\"1800\" CycleTime=\"50\"\n\t\tCompassNoise=\"2\""));
        assert!(xml.contains("\t\tBeaconAperture=\"3.141593\"\n"));
        assert!(xml.ends_with("\t\tLab=\"labs/a.xml\"\n\t\tGrid=\"labs/g.xml\"\n/>\n"));
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let (back, nb) = parse_parameters(doc.root_element()).unwrap();
        assert_eq!(nb, 2);
        // BeaconAperture is printed with 6 decimals, so compare it with that tolerance.
        assert!((back.beacon_aperture_rad - p.beacon_aperture_rad).abs() < 1e-6);
        assert_eq!(
            SimParams {
                beacon_aperture_rad: p.beacon_aperture_rad,
                ..back
            },
            p
        );
    }
}
