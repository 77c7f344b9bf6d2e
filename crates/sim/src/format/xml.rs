//! XML plumbing shared by the Lab, Grid and Parameters parsers: size limit, text decoding,
//! `roxmltree` document parsing with located errors, and typed attribute readers.
//!
//! Number rules (stricter than Qt's `toDouble`, which silently turns garbage into 0): leading and
//! trailing whitespace is ignored, the value must parse as a finite number, and coordinates must
//! lie within ±[`MAX_COORD`]. Violations are located errors.

use roxmltree::{Attribute, Document, Node, ParsingOptions};

use super::diagnostic::{Diags, FormatError};

/// Largest accepted input, in bytes (4 MiB; the largest official lab is 6.7 kB).
pub const MAX_TEXT_BYTES: usize = 4 << 20;
/// Largest accepted absolute coordinate or length in a lab or grid file, in lab units.
pub const MAX_COORD: f64 = 1.0e6;

/// Checks the size limit and decodes `bytes` as UTF-8 (a leading BOM is dropped). A file whose
/// XML declaration names ISO-8859-1 / Latin-1 is decoded as Latin-1, as Qt's reader does.
/// Anything else that is not UTF-8 gives an error located at the first bad byte.
pub fn decode_text(file: &str, bytes: &[u8]) -> Result<String, FormatError> {
    if bytes.len() > MAX_TEXT_BYTES {
        return Err(too_big(file, bytes.len()));
    }
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    match std::str::from_utf8(bytes) {
        Ok(s) => Ok(s.to_string()),
        Err(e) => {
            if declares_latin1(bytes) {
                return Ok(bytes.iter().map(|&b| b as char).collect());
            }
            let good = &bytes[..e.valid_up_to()];
            // `good` is valid UTF-8 by construction.
            let prefix = std::str::from_utf8(good).unwrap_or("");
            let (line, col) = end_position(prefix);
            Err(FormatError::single(
                file,
                line,
                col,
                format!(
                    "the file is not valid UTF-8 (byte 0x{:02X} at offset {}); save it as UTF-8",
                    bytes[e.valid_up_to()],
                    e.valid_up_to()
                ),
            ))
        }
    }
}

fn declares_latin1(bytes: &[u8]) -> bool {
    let head: String = bytes.iter().take(120).map(|&b| b as char).collect();
    let head = head.to_ascii_lowercase();
    head.starts_with("<?xml")
        && ["iso-8859-1", "latin1", "latin-1", "iso8859-1"]
            .iter()
            .any(|e| head.contains(e))
}

pub(crate) fn too_big(file: &str, len: usize) -> FormatError {
    FormatError::single(
        file,
        0,
        0,
        format!("the file is {len} bytes, more than the {MAX_TEXT_BYTES}-byte limit for labs, grids and parameters"),
    )
}

/// 1-based (line, column in chars) of the position just after `prefix`.
pub(crate) fn end_position(prefix: &str) -> (u32, u32) {
    let line = prefix.matches('\n').count() + 1;
    let last = prefix.rsplit('\n').next().unwrap_or("");
    (clamp_u32(line), clamp_u32(last.chars().count() + 1))
}

fn clamp_u32(v: usize) -> u32 {
    u32::try_from(v).unwrap_or(u32::MAX)
}

/// Parses `text` as XML, or fails with one located error.
pub(crate) fn parse_document<'a>(
    diags: &Diags,
    text: &'a str,
) -> Result<Document<'a>, FormatError> {
    if text.len() > MAX_TEXT_BYTES {
        return Err(too_big(&diags.file, text.len()));
    }
    if text.trim().is_empty() {
        return Err(FormatError::single(&diags.file, 1, 1, "the file is empty"));
    }
    let opts = ParsingOptions {
        allow_dtd: true,
        nodes_limit: 1_000_000,
        ..ParsingOptions::default()
    };
    Document::parse_with_options(text, opts).map_err(|e| {
        let p = e.pos();
        FormatError::single(&diags.file, p.row, p.col, format!("malformed XML: {e}"))
    })
}

/// (line, column) of a byte offset in the document.
pub(crate) fn pos_at(doc: &Document, offset: usize) -> (u32, u32) {
    let p = doc.text_pos_at(offset);
    (p.row, p.col)
}

/// (line, column) of an element's start tag.
pub(crate) fn node_pos(doc: &Document, node: Node) -> (u32, u32) {
    pos_at(doc, node.range().start)
}

/// (line, column) of the first character of an attribute's value.
pub(crate) fn value_pos(doc: &Document, attr: &Attribute) -> (u32, u32) {
    pos_at(doc, attr.range_value().start)
}

pub(crate) fn find_attr<'a, 'i>(node: Node<'a, 'i>, name: &str) -> Option<Attribute<'a, 'i>> {
    node.attributes()
        .find(|a| a.name() == name && a.namespace().is_none())
}

/// Reads a finite number attribute; `None` when absent or invalid (invalid is reported).
pub(crate) fn num_attr(
    diags: &mut Diags,
    doc: &Document,
    node: Node,
    name: &str,
    max_abs: f64,
) -> Option<f64> {
    let attr = find_attr(node, name)?;
    let raw = attr.value().trim();
    match raw.parse::<f64>() {
        Ok(v) if !v.is_finite() => {
            diags.error(
                value_pos(doc, &attr),
                format!("{name}=\"{raw}\": the value must be a finite number"),
            );
            None
        }
        Ok(v) if v.abs() > max_abs => {
            diags.error(
                value_pos(doc, &attr),
                format!("{name}=\"{raw}\": the value is out of range (at most ±{max_abs:e})"),
            );
            None
        }
        Ok(v) => Some(v),
        Err(_) => {
            diags.error(
                value_pos(doc, &attr),
                format!("{name}=\"{raw}\": expected a number"),
            );
            None
        }
    }
}

/// Reads an integer attribute (`i64` range checked against `lo..=hi`).
pub(crate) fn int_attr(
    diags: &mut Diags,
    doc: &Document,
    node: Node,
    name: &str,
    lo: i64,
    hi: i64,
) -> Option<i64> {
    let attr = find_attr(node, name)?;
    let raw = attr.value().trim();
    match raw.parse::<i64>() {
        Ok(v) if (lo..=hi).contains(&v) => Some(v),
        Ok(_) => {
            diags.error(
                value_pos(doc, &attr),
                format!("{name}=\"{raw}\": the value must be between {lo} and {hi}"),
            );
            None
        }
        Err(_) => {
            diags.error(
                value_pos(doc, &attr),
                format!("{name}=\"{raw}\": expected a whole number"),
            );
            None
        }
    }
}

/// Escapes text for an attribute value in double quotes.
pub(crate) fn escape_attr(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            '\t' => out.push_str("&#9;"),
            c => out.push(c),
        }
    }
    out
}

/// Formats a number so that it parses back to the same `f64` (shortest form; `12` not `12.0`),
/// which matches the official `%g` output for the short decimals labs use.
pub(crate) fn fmt_num(v: f64) -> String {
    if v == 0.0 {
        // Avoid "-0" for a negative zero: both parse to a value equal to 0.
        return "0".to_string();
    }
    format!("{v}")
}
