//! Registrations on the receptionist port (spec §8.2): `Robot`, `RobotBeacon` and `View`.

use std::fmt::Write as _;

use rato_types::{RobotSpec, NUM_IR_SENSORS};

use super::{attr_f64, escape_attr, parse_doc, CodecError};

/// Longest robot name kept, in characters (longer names are cut, so memory stays bounded).
pub const MAX_NAME_CHARS: usize = 64;

/// A parsed registration datagram.
#[derive(Debug, Clone, PartialEq)]
pub enum Registration {
    /// A robot: its name, the requested grid position (`0` = first free) and any IR sensor
    /// angles it set, in degrees.
    Robot {
        /// `Name` (empty if absent).
        name: String,
        /// `Id`: grid position 1..=N, or 0 for the first free one.
        id: u32,
        /// `IRSensor Id Angle` overrides, in degrees relative to the heading.
        ir_angles_deg: [Option<f64>; NUM_IR_SENSORS],
    },
    /// A robot that is also a moving beacon (`RobotBeacon`), with its beacon height.
    RobotBeacon {
        /// `Name`.
        name: String,
        /// `Id`.
        id: u32,
        /// `Height` of the beacon it carries.
        height: f64,
    },
    /// A viewer (`View`).
    View,
}

impl Registration {
    /// The robot spec a `Robot` registration asks for (default angles where none were given).
    pub fn robot_spec(&self) -> Option<RobotSpec> {
        match self {
            Registration::Robot {
                name,
                ir_angles_deg,
                ..
            } => {
                let mut spec = RobotSpec {
                    name: name.clone(),
                    ..RobotSpec::default()
                };
                for (slot, a) in spec.ir_angles_deg.iter_mut().zip(ir_angles_deg) {
                    if let Some(a) = a {
                        *slot = *a;
                    }
                }
                Some(spec)
            }
            _ => None,
        }
    }
}

/// Like Qt's `QString::toUInt`: a bad or missing Id reads as 0 (first free position).
fn id_of(node: roxmltree::Node<'_, '_>) -> u32 {
    node.attribute("Id")
        .and_then(|s| s.trim().parse().ok())
        .unwrap_or(0)
}

fn name_of(node: roxmltree::Node<'_, '_>) -> String {
    node.attribute("Name")
        .unwrap_or("")
        .chars()
        .take(MAX_NAME_CHARS)
        .collect()
}

/// Parses a registration datagram.
pub fn parse_registration(text: &str) -> Result<Registration, CodecError> {
    let doc = parse_doc(text)?;
    let root = doc.root_element();
    match root.tag_name().name() {
        "View" => Ok(Registration::View),
        "Robot" => {
            let mut ir_angles_deg = [None; NUM_IR_SENSORS];
            for c in root.children().filter(|n| n.is_element()) {
                if c.tag_name().name() != "IRSensor" {
                    return Err(CodecError::UnexpectedRoot {
                        found: c.tag_name().name().to_string(),
                        expected: "IRSensor inside Robot",
                    });
                }
                let id = c
                    .attribute("Id")
                    .and_then(|s| s.trim().parse::<usize>().ok());
                let angle = attr_f64(c, "Angle")?.filter(|a| a.is_finite());
                if let (Some(id), Some(angle)) = (id, angle) {
                    if id < NUM_IR_SENSORS {
                        ir_angles_deg[id] = Some(angle);
                    }
                }
            }
            Ok(Registration::Robot {
                name: name_of(root),
                id: id_of(root),
                ir_angles_deg,
            })
        }
        "RobotBeacon" => Ok(Registration::RobotBeacon {
            name: name_of(root),
            id: id_of(root),
            height: attr_f64(root, "Height")?.unwrap_or(0.0),
        }),
        other => Err(CodecError::UnexpectedRoot {
            found: other.chars().take(40).collect(),
            expected: "Robot, RobotBeacon or View",
        }),
    }
}

/// Writes a robot registration with its four IR sensor angles, as the reference clients do.
/// Angles use Rust's shortest round-trip decimal so the simulator gets the exact values.
pub fn write_robot_registration(spec: &RobotSpec, id: u32) -> String {
    let mut s = format!("<Robot Id=\"{id}\" Name=\"{}\">\n", escape_attr(&spec.name));
    for (i, a) in spec.ir_angles_deg.iter().enumerate() {
        let _ = writeln!(s, "\t<IRSensor Id=\"{i}\" Angle=\"{a}\"/>");
    }
    s.push_str("</Robot>\n");
    s
}

/// The viewer registration.
pub const VIEW_REGISTRATION: &str = "<View/>";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_reference_registrations() {
        let r = parse_registration("<Robot Name=\"R1\" Id=\"1\"/>").unwrap();
        assert_eq!(
            r,
            Registration::Robot {
                name: "R1".into(),
                id: 1,
                ir_angles_deg: [None; 4]
            }
        );
        assert_eq!(
            r.robot_spec().unwrap().ir_angles_deg,
            [0.0, 60.0, -60.0, 180.0]
        );
        let r = parse_registration(
            "<Robot Id=\"2\" Name=\"x\"><IRSensor Id=\"0\" Angle=\"0\"/><IRSensor Id=\"1\" \
             Angle=\"90\"/><IRSensor Id=\"9\" Angle=\"5\"/></Robot>\0",
        )
        .unwrap();
        assert_eq!(
            r.robot_spec().unwrap().ir_angles_deg,
            [0.0, 90.0, -60.0, 180.0]
        );
        assert_eq!(parse_registration("<View/>").unwrap(), Registration::View);
        assert_eq!(
            parse_registration("<Robot Name=\"a\" Id=\"zz\"/>").unwrap(),
            Registration::Robot {
                name: "a".into(),
                id: 0,
                ir_angles_deg: [None; 4]
            }
        );
    }

    #[test]
    fn round_trip_and_rejects() {
        let spec = RobotSpec {
            name: "rato \"1\"".into(),
            ir_angles_deg: [0.0, 45.5, -45.5, 180.0],
        };
        let r = parse_registration(&write_robot_registration(&spec, 3)).unwrap();
        assert_eq!(r.robot_spec().unwrap(), spec);
        assert!(parse_registration("<Robt/>").is_err());
        assert!(parse_registration("<Robot><Foo/></Robot>").is_err());
        assert!(parse_registration("garbage").is_err());
    }
}
