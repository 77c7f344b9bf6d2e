//! `<Actions>` (robot → its dedicated port; spec §8.3): parser for the server and writer for
//! RatoLab's client.

use std::fmt::Write as _;

use rato_types::Actions;

use super::{attr_f64, cdata, escape_attr, on_off, parse_doc, CodecError};

/// The longest Say message the simulator accepts, in characters (longer ones are ignored).
pub const MAX_SAY_CHARS: usize = 100;

/// Parses one Actions datagram. Only the attributes present are set; LED values other than
/// "On" mean Off; `SensorRequests` attributes equal to "Yes" become requests; a `Say` longer
/// than [`MAX_SAY_CHARS`] is dropped (the rest of the message still applies).
pub fn parse_actions(text: &str) -> Result<Actions, CodecError> {
    let doc = parse_doc(text)?;
    let root = doc.root_element();
    if root.tag_name().name() != "Actions" {
        return Err(CodecError::UnexpectedRoot {
            found: root.tag_name().name().to_string(),
            expected: "Actions",
        });
    }
    let mut a = Actions {
        left_motor: attr_f64(root, "LeftMotor")?,
        right_motor: attr_f64(root, "RightMotor")?,
        end_led: root.attribute("EndLed").map(on_off),
        returning_led: root.attribute("ReturningLed").map(on_off),
        visiting_led: root.attribute("VisitingLed").map(on_off),
        ..Actions::default()
    };
    for m in [a.left_motor, a.right_motor].into_iter().flatten() {
        if !m.is_finite() {
            return Err(CodecError::BadAttribute {
                attr: "LeftMotor/RightMotor",
                value: m.to_string(),
            });
        }
    }
    for child in root.children().filter(|n| n.is_element()) {
        match child.tag_name().name() {
            "SensorRequests" => {
                for at in child.attributes() {
                    if at.value() == "Yes" {
                        a.sensor_requests.push(at.name().to_string());
                    }
                }
            }
            "Say" => {
                let text: String = child.children().filter_map(|t| t.text()).collect();
                if text.chars().count() <= MAX_SAY_CHARS {
                    a.say = Some(text);
                }
            }
            _ => {}
        }
    }
    Ok(a)
}

fn on(b: bool) -> &'static str {
    if b {
        "On"
    } else {
        "Off"
    }
}

/// Writes an Actions message. Motor powers use Rust's shortest round-trip decimal, so the
/// server reads back the exact `f64` the agent chose (an in-process run and a networked run of
/// the same agent then move identically); the official simulator parses these as well.
pub fn write_actions(a: &Actions) -> String {
    let mut s = String::from("<Actions");
    if let Some(l) = a.left_motor {
        let _ = write!(s, " LeftMotor=\"{l}\"");
    }
    if let Some(r) = a.right_motor {
        let _ = write!(s, " RightMotor=\"{r}\"");
    }
    if let Some(b) = a.end_led {
        let _ = write!(s, " EndLed=\"{}\"", on(b));
    }
    if let Some(b) = a.returning_led {
        let _ = write!(s, " ReturningLed=\"{}\"", on(b));
    }
    if let Some(b) = a.visiting_led {
        let _ = write!(s, " VisitingLed=\"{}\"", on(b));
    }
    if a.sensor_requests.is_empty() && a.say.is_none() {
        s.push_str("/>\n");
        return s;
    }
    s.push('>');
    if !a.sensor_requests.is_empty() {
        s.push_str("<SensorRequests");
        for name in &a.sensor_requests {
            // Only XML-name-like sensor names can be attributes; skip anything else.
            if !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                let _ = write!(s, " {}=\"Yes\"", escape_attr(name));
            }
        }
        s.push_str("/>");
    }
    if let Some(say) = &a.say {
        let _ = write!(s, "<Say>{}</Say>", cdata(say));
    }
    s.push_str("</Actions>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_reference_client_messages() {
        let a = parse_actions("<Actions LeftMotor=\"0.1\" RightMotor=\"0.12\"/>").unwrap();
        assert_eq!(a, Actions::drive(0.1, 0.12));
        let a = parse_actions("<Actions LeftMotor=\"0\" RightMotor=\"0\" VisitingLed=\"On\"/>\0")
            .unwrap();
        assert_eq!(a.visiting_led, Some(true));
        let a = parse_actions("<Actions EndLed=\"yes\"/>").unwrap();
        assert_eq!(a.end_led, Some(false), "anything but On is Off");
        let a = parse_actions(
            "<Actions><SensorRequests IRSensor0=\"Yes\" Ground=\"Yes\" Compass=\"No\"/></Actions>",
        )
        .unwrap();
        assert_eq!(
            a.sensor_requests,
            vec!["IRSensor0".to_string(), "Ground".to_string()]
        );
        let a = parse_actions("<Actions><Say><![CDATA[Hello World!]]></Say></Actions>").unwrap();
        assert_eq!(a.say.as_deref(), Some("Hello World!"));
    }

    #[test]
    fn long_say_is_dropped_but_rest_applies() {
        let text = format!(
            "<Actions LeftMotor=\"0.05\"><Say><![CDATA[{}]]></Say></Actions>",
            "x".repeat(101)
        );
        let a = parse_actions(&text).unwrap();
        assert_eq!(a.say, None);
        assert_eq!(a.left_motor, Some(0.05));
    }

    #[test]
    fn round_trip_is_exact() {
        let a = Actions {
            left_motor: Some(0.1234567890123),
            right_motor: Some(-0.15),
            end_led: Some(true),
            returning_led: Some(false),
            visiting_led: None,
            sensor_requests: vec!["IRSensor2".into(), "Beacon0".into()],
            say: Some("c12 ]]> ok".into()),
        };
        assert_eq!(parse_actions(&write_actions(&a)).unwrap(), a);
        let plain = Actions::drive(0.15, 0.15);
        assert_eq!(
            write_actions(&plain),
            "<Actions LeftMotor=\"0.15\" RightMotor=\"0.15\"/>\n"
        );
        assert_eq!(parse_actions(&write_actions(&plain)).unwrap(), plain);
    }

    #[test]
    fn rejects_malformed() {
        assert!(parse_actions("<Actions LeftMotor=\"fast\"/>").is_err());
        assert!(parse_actions("<Actions LeftMotor=\"NaN\"/>").is_err());
        assert!(parse_actions("<Action/>").is_err());
        assert!(parse_actions("<Actions").is_err());
        assert!(parse_actions("").is_err());
    }
}
