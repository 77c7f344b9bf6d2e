//! Parameters XML (spec §5): `<Parameters …/>`, attributes only, applied on top of the
//! effective defaults (static C++ defaults overlaid by the built-in `SIMPARAM` string, which is
//! what [`SimParams::default`] holds). Missing attributes keep their previous value.
//!
//! Official spellings and quirks: `collisionLatency` is read with a lower-case c (the
//! `CollisionLatency` the official writer emits is ignored, and so is the `RequestsPerCycle`
//! typo); On/Off flags are On only for exactly `On`. `ScoringMode` is a RatoLab extension
//! (the official loader ignores it) so a file can select the scoring mode.

use rato_types::SimParams;
use roxmltree::{Attribute, Node};

use super::diagnostic::{Diags, FormatError, Parsed};
use super::xml::{node_pos, parse_document, value_pos, XmlDoc};

/// Attributes seen in sample files that the official parser ignores, with the reason.
const IGNORED: &[(&str, &str)] = &[
    ("ShowActions", ""),
    ("NBeacons", ""),
    ("SyncMode", ""),
    ("Sync", ""),
    ("RunningTimeout", ""),
    ("GPSRequestable", ""),
    ("GPSLatency", ""),
    ("LineSensorTrueProb", ""),
    ("Lowercolor", ""),
    ("CollisionLatency", "the official parser only reads the lower-case collisionLatency, so this value is ignored"),
    ("RequestsPerCycle", "a typo in official samples: the parser reads NRequestsPerCycle, so this value is ignored and the request limit stays as it was"),
];

/// Layer 2 of §5: the built-in `SIMPARAM` settings the official simulator applies at start-up
/// over its static C++ defaults (only the attributes whose value differs are listed).
pub const BUILTIN_SIMPARAM_XML: &str =
    "<Parameters SimTime=\"1800\" KeyTime=\"1350\" NRequestsPerCycle=\"0\"/>";

/// Layer 1 of §5: the static C++ defaults (SimTime 2000, KeyTime 1500, 4 requests per cycle;
/// the rest as in [`SimParams::default`]). Layer 1 overlaid with [`BUILTIN_SIMPARAM_XML`] is
/// [`SimParams::default`], the base [`parse_params`] applies a file to (layer 3).
pub fn static_defaults() -> SimParams {
    SimParams {
        sim_time: 2000,
        key_time: 1500,
        n_requests_per_cycle: 4,
        ..SimParams::default()
    }
}

/// Parses a Parameters document on top of [`SimParams::default`].
pub fn parse_params(file: &str, text: &str) -> Result<Parsed<SimParams>, FormatError> {
    parse_params_onto(file, text, SimParams::default())
}

/// Parses a Parameters document on top of `base` (the third layer of §5).
pub fn parse_params_onto(
    file: &str,
    text: &str,
    base: SimParams,
) -> Result<Parsed<SimParams>, FormatError> {
    let mut d = Diags::new(file);
    let doc = parse_document(&d, text)?;
    let root = doc.root();
    let mut p = base;
    if !root.has_tag_name("Parameters") {
        d.error(
            node_pos(&doc, root),
            format!(
                "expected a <Parameters> root element, found <{}>",
                root.tag_name().name()
            ),
        );
        return Err(d.fail());
    }
    let nodes: Vec<Node> = root
        .descendants()
        .filter(|n| n.has_tag_name("Parameters"))
        .collect();
    for node in nodes {
        for attr in node.attributes() {
            apply(&mut d, &doc, &attr, &mut p);
        }
    }
    d.finish(p)
}

fn apply<'i>(d: &mut Diags, doc: &XmlDoc<'i>, a: &Attribute<'_, 'i>, p: &mut SimParams) {
    let name = a.name();
    let r = Reader { doc, a };
    match name {
        "SimTime" => set(&mut p.sim_time, r.sim_time(d)),
        "CycleTime" => set(&mut p.cycle_time_ms, r.uint(d)),
        "KeyTime" => set(&mut p.key_time, r.uint(d)),
        "CompassNoise" => set(&mut p.compass_noise_deg, r.noise(d, Noise::Angle)),
        "BeaconNoise" => set(&mut p.beacon_noise_deg, r.noise(d, Noise::Angle)),
        "ObstacleNoise" => set(&mut p.obstacle_noise, r.noise(d, Noise::Ir)),
        "MotorsNoise" => set(&mut p.motors_noise_percent, r.noise(d, Noise::Motor)),
        "GPS" => p.gps = r.flag(d),
        "GPSLinNoise" => set(&mut p.gps_lin_noise, r.noise(d, Noise::Length)),
        "GPSDirNoise" => set(&mut p.gps_dir_noise_deg, r.noise(d, Noise::Angle)),
        "BeaconSensor" => p.beacon_sensor = r.flag(d),
        "CompassSensor" => p.compass_sensor = r.flag(d),
        "ScoreSensor" => p.score_sensor = r.flag(d),
        "NRequestsPerCycle" => set(&mut p.n_requests_per_cycle, r.uint(d)),
        "ObstacleRequestable" => p.obstacle_requestable = r.flag(d),
        "BeaconRequestable" => p.beacon_requestable = r.flag(d),
        "CompassRequestable" => p.compass_requestable = r.flag(d),
        "GroundRequestable" => p.ground_requestable = r.flag(d),
        "CollisionRequestable" => p.collision_requestable = r.flag(d),
        "ObstacleLatency" => set(&mut p.obstacle_latency, r.uint(d)),
        "BeaconLatency" => set(&mut p.beacon_latency, r.uint(d)),
        "CompassLatency" => set(&mut p.compass_latency, r.uint(d)),
        "GroundLatency" => set(&mut p.ground_latency, r.uint(d)),
        "collisionLatency" => set(&mut p.collision_latency, r.uint(d)),
        "BeaconAperture" => set(&mut p.beacon_aperture_rad, r.real(d)),
        "ReturnTimePenalty" => set(&mut p.return_time_penalty, r.int(d)),
        "ArrivalTimePenalty" => set(&mut p.arrival_time_penalty, r.int(d)),
        "CollisionWallPenalty" => set(&mut p.collision_wall_penalty, r.int(d)),
        "CollisionRobotPenalty" => set(&mut p.collision_robot_penalty, r.int(d)),
        "TargetReward" => set(&mut p.target_reward, r.int(d)),
        "HomeReward" => set(&mut p.home_reward, r.int(d)),
        "ScoringMode" => set(&mut p.scoring_mode, r.uint(d)),
        "Lab" => p.lab_file = Some(a.value().to_string()),
        "Grid" => p.grid_file = Some(a.value().to_string()),
        _ => ignored(d, doc, a),
    }
}

fn ignored(d: &mut Diags, doc: &XmlDoc, a: &Attribute) {
    let pos = value_pos(doc, a);
    match IGNORED.iter().find(|(n, _)| *n == a.name()) {
        Some((_, "")) => {}
        Some((n, why)) => {
            if a.value().trim() != "0" {
                d.warn(pos, format!("{n}=\"{}\": {why}", a.value()));
            }
        }
        None => d.warn(
            pos,
            format!("unknown parameter {}=\"{}\" ignored", a.name(), a.value()),
        ),
    }
}

/// Longest accepted `SimTime`, in cycles: 10 million (about 5.8 days of 50 ms cycles; a
/// 256 × 256 micromouse maze gets 3 072 000). 0 still means untimed.
pub const MAX_SIM_TIME: u32 = 10_000_000;
/// Largest accepted `MotorsNoise` (σ of the motor gain, percent): beyond 100 the gain is
/// negative a sixth of the time and its products overflow within tens of cycles.
pub const MAX_MOTORS_NOISE: f64 = 100.0;

/// What a noise attribute's σ measures, for its sanity limits.
#[derive(Debug, Clone, Copy)]
enum Noise {
    /// Degrees: above a full turn the reading carries no information (warning).
    Angle,
    /// IR units (readings are 0..100): above 100 likewise (warning).
    Ir,
    /// Percent of the motor gain: above [`MAX_MOTORS_NOISE`] an error.
    Motor,
    /// Lab units (GPS): no upper limit.
    Length,
}

fn set<T>(slot: &mut T, v: Option<T>) {
    if let Some(v) = v {
        *slot = v;
    }
}

struct Reader<'a, 'd, 'i> {
    doc: &'a XmlDoc<'i>,
    a: &'a Attribute<'d, 'i>,
}

impl Reader<'_, '_, '_> {
    fn raw(&self) -> &str {
        self.a.value().trim()
    }

    fn bad(&self, d: &mut Diags, what: &str) {
        d.error(
            value_pos(self.doc, self.a),
            format!("{}=\"{}\": expected {what}", self.a.name(), self.a.value()),
        );
    }

    fn uint(&self, d: &mut Diags) -> Option<u32> {
        let v = self.raw().parse::<u32>().ok();
        if v.is_none() {
            self.bad(d, "a whole number from 0 to 4294967295");
        }
        v
    }

    fn int(&self, d: &mut Diags) -> Option<i64> {
        let v = self.raw().parse::<i32>().ok().map(i64::from);
        if v.is_none() {
            self.bad(d, "a whole number");
        }
        v
    }

    fn real(&self, d: &mut Diags) -> Option<f64> {
        let v = self
            .raw()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite() && v.abs() <= 1e9);
        if v.is_none() {
            self.bad(d, "a finite number");
        }
        v
    }

    fn sim_time(&self, d: &mut Diags) -> Option<u32> {
        let v = self.uint(d)?;
        if v > MAX_SIM_TIME {
            d.error(
                value_pos(self.doc, self.a),
                format!(
                    "SimTime=\"{v}\": at most {MAX_SIM_TIME} cycles are accepted (0 means untimed)"
                ),
            );
            return None;
        }
        Some(v)
    }

    /// A noise σ: never negative; limits by what it measures (see [`Noise`]).
    fn noise(&self, d: &mut Diags, kind: Noise) -> Option<f64> {
        let v = self.real(d)?;
        let (name, raw) = (self.a.name(), self.a.value());
        let pos = value_pos(self.doc, self.a);
        if v < 0.0 {
            d.error(
                pos,
                format!("{name}=\"{raw}\": a noise level is a standard deviation and cannot be negative"),
            );
            return None;
        }
        match kind {
            Noise::Motor if v > MAX_MOTORS_NOISE => {
                d.error(pos, format!("{name}=\"{raw}\": at most {MAX_MOTORS_NOISE} (% of the motor gain; CiberRato's default is 1.5)"));
                return None;
            }
            Noise::Angle if v > 360.0 => d.warn(
                pos,
                format!("{name}=\"{raw}\": a σ of more than a full turn (360°) makes the reading meaningless"),
            ),
            Noise::Ir if v > 100.0 => d.warn(
                pos,
                format!("{name}=\"{raw}\": a σ above the IR range (0 to 100) makes the readings meaningless"),
            ),
            _ => {}
        }
        Some(v)
    }

    fn flag(&self, d: &mut Diags) -> bool {
        let v = self.a.value();
        if v != "On" && !v.eq_ignore_ascii_case("off") {
            d.warn(
                value_pos(self.doc, self.a),
                format!(
                    "{}=\"{v}\": only exactly \"On\" switches it on; read as Off",
                    self.a.name()
                ),
            );
        }
        v == "On"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layers_spellings_and_typos() {
        let text = "<Parameters SimTime=\"5000\" GPS=\"On\" collisionLatency=\"3\" CollisionLatency=\"7\" RequestsPerCycle=\"4\" ObstacleRequestable=\"on\" NBeacons=\"1\"/>";
        let p = parse_params("p.xml", text).expect("parses");
        let v = &p.value;
        assert_eq!(v.sim_time, 5000);
        assert!(v.gps);
        assert_eq!(v.collision_latency, 3);
        assert_eq!(v.n_requests_per_cycle, 0, "RequestsPerCycle is ignored");
        assert!(!v.obstacle_requestable, "only exactly On is on");
        assert_eq!(v.key_time, 1350, "missing attributes keep the default");
        assert_eq!(p.warnings.len(), 3, "{:?}", p.warnings);
    }

    #[test]
    fn three_layers() {
        let layer2 = parse_params_onto("SIMPARAM", BUILTIN_SIMPARAM_XML, static_defaults())
            .expect("built-in");
        assert_eq!(layer2.value, SimParams::default());
        let layer3 = parse_params("p.xml", "<Parameters KeyTime=\"7\"/>")
            .expect("parses")
            .value;
        assert_eq!((layer3.sim_time, layer3.key_time), (1800, 7));
    }

    #[test]
    fn wrong_types_are_located_errors() {
        let e = parse_params(
            "p.xml",
            "<Parameters\n  SimTime=\"-5\" MotorsNoise=\"inf\"/>",
        )
        .unwrap_err();
        let v: Vec<String> = e.errors().map(|d| d.to_string()).collect();
        assert_eq!(v.len(), 2);
        assert!(
            v[0].starts_with("p.xml:2:12: error: SimTime=\"-5\""),
            "{v:?}"
        );
    }
}
