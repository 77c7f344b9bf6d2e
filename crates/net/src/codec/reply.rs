//! The registration `Reply` (spec §8.2): Ok with the full Parameters element, or Refused.

use rato_types::SimParams;

use super::params::{parse_parameters, write_parameters};
use super::{parse_doc, CodecError};

/// Writes the Ok reply exactly as `cbClient::Reply`: `<Reply Status="Ok">`, a newline and a
/// tab, the Parameters element, `</Reply>`.
pub fn write_reply_ok(p: &SimParams, n_beacons: usize) -> String {
    format!(
        "<Reply Status=\"Ok\">\n\t{}</Reply>\n",
        write_parameters(p, n_beacons, true)
    )
}

/// The refusal reply.
pub const REPLY_REFUSED: &str = "<Reply Status=\"Refused\"></Reply>\n";

/// A parsed Reply.
#[derive(Debug, Clone, PartialEq)]
pub enum Reply {
    /// Accepted, with the simulator's parameters and the lab's beacon count.
    Ok(Box<SimParams>, usize),
    /// Refused.
    Refused,
}

/// Parses a Reply datagram.
pub fn parse_reply(text: &str) -> Result<Reply, CodecError> {
    let doc = parse_doc(text)?;
    let root = doc.root_element();
    if root.tag_name().name() != "Reply" {
        return Err(CodecError::UnexpectedRoot {
            found: root.tag_name().name().to_string(),
            expected: "Reply",
        });
    }
    match root.attribute("Status") {
        Some("Ok") => {
            let params = root
                .children()
                .find(|n| n.is_element() && n.tag_name().name() == "Parameters")
                .ok_or(CodecError::Missing("Parameters"))?;
            let (p, nb) = parse_parameters(params)?;
            Ok(Reply::Ok(Box::new(p), nb))
        }
        _ => Ok(Reply::Refused),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ok_and_refused() {
        let p = SimParams::default();
        let text = write_reply_ok(&p, 1);
        assert!(text.starts_with("<Reply Status=\"Ok\">\n\t<Parameters SimTime=\"1800\""));
        assert!(text.ends_with("/>\n</Reply>\n"));
        match parse_reply(&text).unwrap() {
            Reply::Ok(q, nb) => {
                assert_eq!(nb, 1);
                assert_eq!(q.sim_time, 1800);
                assert_eq!(q.motors_noise_percent, 1.5);
            }
            Reply::Refused => panic!("refused"),
        }
        assert_eq!(parse_reply(REPLY_REFUSED).unwrap(), Reply::Refused);
        assert!(parse_reply("<Reply Status=\"Ok\"></Reply>").is_err());
        assert!(parse_reply("<Measures/>").is_err());
    }
}
