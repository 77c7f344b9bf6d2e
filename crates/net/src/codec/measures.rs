//! `<Measures>` (simulator → robot, every cycle; spec §8.4): writer in the official layout and
//! a parser for RatoLab's own client.

use std::fmt::Write as _;

use rato_types::{BeaconReading, Measures, Message, Point, ScoreReading, NUM_IR_SENSORS};

use super::{attr_f64, cdata, clip, parse_doc, CodecError};
use crate::gfmt::g;

fn on(b: bool) -> &'static str {
    if b {
        "On"
    } else {
        "Off"
    }
}

/// Writes a Measures message exactly as `cbRobot::sendSensors` prints it: `Time`, then
/// `Sensors` with the attributes Collision, Compass, Ground (each only when sent), children
/// IRSensor*, BeaconSensor*, GPS, Message*, Score, then `Leds` and `Buttons`; numbers in `%g`.
pub fn write_measures(m: &Measures) -> String {
    let mut s = String::with_capacity(512);
    let _ = writeln!(s, "<Measures Time=\"{}\">", m.time);
    s.push_str("\t<Sensors");
    if let Some(c) = m.collision {
        let _ = write!(s, " Collision=\"{}\"", if c { "Yes" } else { "No" });
    }
    if let Some(c) = m.compass {
        let _ = write!(s, " Compass=\"{}\"", g(c));
    }
    if let Some(gr) = m.ground {
        let _ = write!(s, " Ground=\"{gr}\"");
    }
    s.push_str(">\n");
    for (i, v) in m.ir.iter().enumerate() {
        if let Some(v) = v {
            let _ = writeln!(s, "\t\t<IRSensor Id=\"{i}\" Value=\"{}\"/>", g(*v));
        }
    }
    for b in &m.beacons {
        match b.value {
            Some(v) => {
                let _ = writeln!(s, "\t\t<BeaconSensor Id=\"{}\" Value=\"{}\"/>", b.id, g(v));
            }
            None => {
                let _ = writeln!(
                    s,
                    "\t\t<BeaconSensor Id=\"{}\" Value=\"NotVisible\"/>",
                    b.id
                );
            }
        }
    }
    if let Some(p) = m.gps {
        let _ = writeln!(s, "\t\t<GPS X=\"{}\" Y=\"{}\" />", g(p.x), g(p.y));
    }
    for msg in &m.messages {
        let _ = writeln!(
            s,
            "\t\t<Message From=\"{}\">{}</Message>",
            msg.from,
            cdata(&msg.text)
        );
    }
    if let Some(sc) = &m.score {
        let _ = writeln!(
            s,
            "\t\t<Score Score=\"{}\" ArrivalTime=\"{}\" ReturningTime=\"{}\" Collisions=\"{}\" \
             Collision=\"{}\" VisitedMask=\"{}\" />",
            sc.score,
            sc.arrival_time,
            sc.returning_time,
            sc.collisions,
            if sc.collision { "True" } else { "False" },
            sc.visited_mask
        );
    }
    s.push_str("\t</Sensors>\n");
    let _ = writeln!(
        s,
        "\t<Leds EndLed=\"{}\" ReturningLed=\"{}\" VisitingLed=\"{}\"/>",
        on(m.leds.end),
        on(m.leds.returning),
        on(m.leds.visiting)
    );
    let _ = writeln!(
        s,
        "\t<Buttons Start=\"{}\" Stop=\"{}\"/>",
        on(m.buttons.start),
        on(m.buttons.stop)
    );
    s.push_str("</Measures>\n");
    s
}

fn attr_u32(node: roxmltree::Node<'_, '_>, name: &'static str) -> Result<u32, CodecError> {
    let s = node.attribute(name).ok_or(CodecError::Missing(name))?;
    s.trim().parse().map_err(|_| CodecError::BadAttribute {
        attr: name,
        value: clip(s),
    })
}

/// Parses a Measures message (as sent by the official simulator or by RatoLab).
pub fn parse_measures(text: &str) -> Result<Measures, CodecError> {
    let doc = parse_doc(text)?;
    let root = doc.root_element();
    if root.tag_name().name() != "Measures" {
        return Err(CodecError::UnexpectedRoot {
            found: root.tag_name().name().to_string(),
            expected: "Measures",
        });
    }
    let mut m = Measures {
        time: attr_u32(root, "Time")?,
        ..Measures::default()
    };
    for child in root.children().filter(|n| n.is_element()) {
        match child.tag_name().name() {
            "Sensors" => parse_sensors(child, &mut m)?,
            "Leds" => {
                m.leds.end = child.attribute("EndLed") == Some("On");
                m.leds.returning = child.attribute("ReturningLed") == Some("On");
                m.leds.visiting = child.attribute("VisitingLed") == Some("On");
            }
            "Buttons" => {
                m.buttons.start = child.attribute("Start") == Some("On");
                m.buttons.stop = child.attribute("Stop") == Some("On");
            }
            _ => {}
        }
    }
    Ok(m)
}

fn parse_sensors(node: roxmltree::Node<'_, '_>, m: &mut Measures) -> Result<(), CodecError> {
    m.collision = node.attribute("Collision").map(|v| v == "Yes");
    m.compass = attr_f64(node, "Compass")?;
    m.ground = attr_f64(node, "Ground")?.map(|v| v as i32);
    for c in node.children().filter(|n| n.is_element()) {
        match c.tag_name().name() {
            "IRSensor" => {
                let id = attr_u32(c, "Id")? as usize;
                if id < NUM_IR_SENSORS {
                    m.ir[id] = attr_f64(c, "Value")?;
                }
            }
            "BeaconSensor" => {
                let id = attr_u32(c, "Id")? as usize;
                let value = match c.attribute("Value") {
                    Some("NotVisible") | None => None,
                    Some(_) => attr_f64(c, "Value")?,
                };
                m.beacons.push(BeaconReading { id, value });
            }
            "GPS" => {
                let x = attr_f64(c, "X")?.ok_or(CodecError::Missing("GPS X"))?;
                let y = attr_f64(c, "Y")?.ok_or(CodecError::Missing("GPS Y"))?;
                m.gps = Some(Point::new(x, y));
            }
            "Message" => {
                let from = attr_u32(c, "From")?;
                let text: String = c.children().filter_map(|t| t.text()).collect();
                m.messages.push(Message { from, text });
            }
            "Score" => {
                m.score = Some(ScoreReading {
                    score: attr_f64(c, "Score")?.unwrap_or(0.0) as i64,
                    arrival_time: attr_f64(c, "ArrivalTime")?.unwrap_or(0.0) as u32,
                    returning_time: attr_f64(c, "ReturningTime")?.unwrap_or(0.0) as u32,
                    collisions: attr_f64(c, "Collisions")?.unwrap_or(0.0) as u32,
                    collision: c.attribute("Collision") == Some("True"),
                    visited_mask: c.attribute("VisitedMask").unwrap_or("").to_string(),
                });
            }
            _ => {}
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use rato_types::{Buttons, Leds};

    /// The worked example of spec §8.4.
    fn worked_example() -> Measures {
        Measures {
            time: 57,
            collision: Some(false),
            compass: Some(-89.0),
            ground: Some(-1),
            ir: [Some(0.6), Some(2.4), Some(1.1), Some(0.3)],
            leds: Leds::default(),
            buttons: Buttons {
                start: true,
                stop: false,
            },
            ..Measures::default()
        }
    }

    #[test]
    fn worked_example_is_byte_exact() {
        let want = "<Measures Time=\"57\">\n\
                    \t<Sensors Collision=\"No\" Compass=\"-89\" Ground=\"-1\">\n\
                    \t\t<IRSensor Id=\"0\" Value=\"0.6\"/>\n\
                    \t\t<IRSensor Id=\"1\" Value=\"2.4\"/>\n\
                    \t\t<IRSensor Id=\"2\" Value=\"1.1\"/>\n\
                    \t\t<IRSensor Id=\"3\" Value=\"0.3\"/>\n\
                    \t</Sensors>\n\
                    \t<Leds EndLed=\"Off\" ReturningLed=\"Off\" VisitingLed=\"Off\"/>\n\
                    \t<Buttons Start=\"On\" Stop=\"Off\"/>\n\
                    </Measures>\n";
        assert_eq!(write_measures(&worked_example()), want);
    }

    #[test]
    fn optional_parts_in_order() {
        let mut m = worked_example();
        m.gps = Some(Point::new(843.2, 405.4));
        m.beacons = vec![
            BeaconReading {
                id: 0,
                value: Some(37.0),
            },
            BeaconReading { id: 1, value: None },
        ];
        m.messages = vec![Message {
            from: 2,
            text: "hi <there>".into(),
        }];
        m.compass = None;
        let s = write_measures(&m);
        let lines: Vec<&str> = s.lines().collect();
        assert_eq!(lines[1], "\t<Sensors Collision=\"No\" Ground=\"-1\">");
        assert_eq!(lines[6], "\t\t<BeaconSensor Id=\"0\" Value=\"37\"/>");
        assert_eq!(
            lines[7],
            "\t\t<BeaconSensor Id=\"1\" Value=\"NotVisible\"/>"
        );
        assert_eq!(lines[8], "\t\t<GPS X=\"843.2\" Y=\"405.4\" />");
        assert_eq!(
            lines[9],
            "\t\t<Message From=\"2\"><![CDATA[hi <there>]]></Message>"
        );
        assert_eq!(parse_measures(&s).unwrap(), m);
    }

    #[test]
    fn round_trip_with_score_and_buttons() {
        let mut m = worked_example();
        m.ir = [Some(100.0), None, Some(-0.1), Some(12.5)];
        m.score = Some(ScoreReading {
            score: 195,
            arrival_time: 3,
            returning_time: 0,
            collisions: 2,
            collision: true,
            visited_mask: "01".into(),
        });
        m.leds = Leds {
            end: true,
            returning: false,
            visiting: true,
        };
        m.buttons = Buttons {
            start: false,
            stop: true,
        };
        assert_eq!(parse_measures(&write_measures(&m)).unwrap(), m);
    }

    #[test]
    fn parse_rejects_garbage() {
        assert!(parse_measures("<Measures>").is_err());
        assert!(parse_measures("<Reply/>").is_err());
        assert!(parse_measures("<Measures Time=\"x\"/>").is_err());
        assert!(parse_measures("\u{0}\u{1}").is_err());
    }
}
