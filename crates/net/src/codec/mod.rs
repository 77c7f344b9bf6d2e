//! The CiberRato wire format (spec §8): one XML document per UDP datagram.
//!
//! Every message is parsed with `roxmltree` and written by hand in the exact layout of the
//! official simulator (tabs, newlines, attribute order, C `%g` numbers). Parsing never panics:
//! anything malformed is a [`CodecError`].

pub mod actions;
pub mod measures;
pub mod params;
pub mod register;
pub mod reply;
pub mod viewer;

use thiserror::Error;

/// The official simulator reads at most this many bytes of a robot datagram (registrations and
/// Actions); longer ones are truncated and then fail to parse (spec §8.1).
pub const MAX_ROBOT_DATAGRAM: usize = 1023;
/// The official simulator reads at most this many bytes of a viewer command (spec §8.1).
pub const MAX_VIEWER_DATAGRAM: usize = 63;
/// Receive buffer size used by RatoLab: anything longer is detected as oversized.
pub const RECV_BUFFER: usize = 16 * 1024;

/// Why a datagram could not be decoded.
#[derive(Debug, Error, PartialEq)]
pub enum CodecError {
    /// The datagram is longer than the protocol allows.
    #[error("datagram of {len} bytes exceeds the {max}-byte limit")]
    Oversized {
        /// Received length in bytes.
        len: usize,
        /// Allowed maximum.
        max: usize,
    },
    /// The bytes are not a well-formed XML document.
    #[error("malformed XML: {0}")]
    Xml(String),
    /// The root element is not the one expected here.
    #[error("unexpected root element <{found}> (expected {expected})")]
    UnexpectedRoot {
        /// The element name found.
        found: String,
        /// What was expected.
        expected: &'static str,
    },
    /// An attribute has a value that cannot be used.
    #[error("bad value {value:?} for attribute {attr}")]
    BadAttribute {
        /// Attribute name.
        attr: &'static str,
        /// Its text (truncated to 40 characters).
        value: String,
    },
    /// A required attribute or element is missing.
    #[error("missing {0}")]
    Missing(&'static str),
}

/// Appends the trailing NUL the official simulator puts on everything it sends (spec §8.1).
pub fn frame(xml: &str) -> Vec<u8> {
    let mut out = Vec::with_capacity(xml.len() + 1);
    out.extend_from_slice(xml.as_bytes());
    out.push(0);
    out
}

/// Decodes a received datagram into text: checks the size limit, cuts at the first NUL (the
/// official parser reads a C string, so a trailing NUL is optional and anything after a NUL is
/// ignored), and maps invalid UTF-8 (e.g. Latin-1 names) to replacement characters.
pub fn unframe(bytes: &[u8], max: usize) -> Result<String, CodecError> {
    if bytes.len() > max {
        return Err(CodecError::Oversized {
            len: bytes.len(),
            max,
        });
    }
    let end = bytes.iter().position(|&b| b == 0).unwrap_or(bytes.len());
    Ok(String::from_utf8_lossy(&bytes[..end]).into_owned())
}

/// Parses a document (up to the first NUL, like the official C-string parser), mapping
/// roxmltree's error.
pub(crate) fn parse_doc(text: &str) -> Result<roxmltree::Document<'_>, CodecError> {
    let text = text.split('\0').next().unwrap_or("");
    roxmltree::Document::parse(text).map_err(|e| CodecError::Xml(e.to_string()))
}

/// Shortens an attribute value for an error message.
pub(crate) fn clip(value: &str) -> String {
    value.chars().take(40).collect()
}

/// Parses a decimal attribute (C `atof`-like leniency is not needed: clients print plain
/// decimals); `None` when absent.
pub(crate) fn attr_f64(
    node: roxmltree::Node<'_, '_>,
    name: &'static str,
) -> Result<Option<f64>, CodecError> {
    match node.attribute(name) {
        None => Ok(None),
        Some(s) => s
            .trim()
            .parse::<f64>()
            .map(Some)
            .map_err(|_| CodecError::BadAttribute {
                attr: name,
                value: clip(s),
            }),
    }
}

/// "On" is on, anything else is off (spec §8.3).
pub(crate) fn on_off(value: &str) -> bool {
    value == "On"
}

/// Escapes text for an XML attribute value.
pub(crate) fn escape_attr(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c if (c as u32) < 0x20 && c != '\t' => {}
            c => out.push(c),
        }
    }
    out
}

/// Wraps text in CDATA sections (splitting any `]]>` it contains).
pub(crate) fn cdata(s: &str) -> String {
    format!("<![CDATA[{}]]>", s.replace("]]>", "]]]]><![CDATA[>"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unframe_strips_nul_and_checks_size() {
        assert_eq!(unframe(b"<View/>\0", 63).unwrap(), "<View/>");
        assert_eq!(unframe(b"<View/>", 63).unwrap(), "<View/>");
        assert_eq!(unframe(b"<View/>\0junk", 63).unwrap(), "<View/>");
        assert!(matches!(
            unframe(&[b'a'; 64], 63),
            Err(CodecError::Oversized { len: 64, max: 63 })
        ));
        assert_eq!(frame("<A/>"), b"<A/>\0".to_vec());
    }

    #[test]
    fn cdata_splits_terminator() {
        let doc_text = format!("<S>{}</S>", cdata("a]]>b"));
        let doc = roxmltree::Document::parse(&doc_text).unwrap();
        let text: String = doc
            .root_element()
            .children()
            .filter_map(|n| n.text())
            .collect::<Vec<_>>()
            .concat();
        assert_eq!(text, "a]]>b");
    }
}
