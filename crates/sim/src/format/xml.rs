//! XML plumbing shared by the Lab, Grid and Parameters parsers: size limit, text decoding,
//! `roxmltree` document parsing with located errors, and typed attribute readers.
//!
//! Number rules (stricter than Qt's `toDouble`, which silently turns garbage into 0): leading and
//! trailing whitespace is ignored, the value must parse as a finite number, and coordinates must
//! lie within ±[`MAX_COORD`]. Violations are located errors.

use std::cell::OnceCell;

use roxmltree::{Attribute, Document, Node, ParsingOptions};

use super::diagnostic::{Diags, FormatError};
use super::line_index::LineIndex;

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
        1,
        1,
        format!("the file is {len} bytes, more than the {MAX_TEXT_BYTES}-byte limit for labs, grids and parameters"),
    )
}

/// 1-based (line, column in chars) of the position just after `prefix`.
pub(crate) fn end_position(prefix: &str) -> (u32, u32) {
    LineIndex::new(prefix).end()
}

/// Most XML nodes (elements, text, comments) accepted in one file: ten times the nodes of
/// a 4 MiB lab of polygon walls, while bounding the parsed tree to a few tens of MB.
pub const MAX_XML_NODES: u32 = 500_000;
/// Deepest element nesting accepted (official files nest 3 deep). Bounds every walk up
/// the tree (`ancestors`) so that no input makes the parsers quadratic.
pub const MAX_XML_DEPTH: usize = 32;

/// A parsed XML document with a lazily built [`LineIndex`] for its diagnostics.
pub(crate) struct XmlDoc<'a> {
    doc: Document<'a>,
    lines: OnceCell<LineIndex<'a>>,
}

impl<'a> XmlDoc<'a> {
    /// The root element.
    pub fn root(&self) -> Node<'_, 'a> {
        self.doc.root_element()
    }

    /// (line, column) of a byte offset in the document.
    pub fn pos(&self, offset: usize) -> (u32, u32) {
        self.lines
            .get_or_init(|| LineIndex::new(self.doc.input_text()))
            .position(offset)
    }
}

/// Parses `text` as XML, or fails with one located error. DTDs are refused (no CiberRato
/// file has one, and entity expansion would let a small file grow to gigabytes before any
/// limit applies); node count and nesting depth are bounded.
pub(crate) fn parse_document<'a>(diags: &Diags, text: &'a str) -> Result<XmlDoc<'a>, FormatError> {
    let file = &diags.file;
    if text.len() > MAX_TEXT_BYTES {
        return Err(too_big(file, text.len()));
    }
    if text.trim().is_empty() {
        return Err(FormatError::single(file, 1, 1, "the file is empty"));
    }
    let opts = ParsingOptions {
        allow_dtd: false,
        nodes_limit: MAX_XML_NODES,
        ..ParsingOptions::default()
    };
    let doc = Document::parse_with_options(text, opts).map_err(|e| xml_error(file, text, &e))?;
    let doc = XmlDoc {
        doc,
        lines: OnceCell::new(),
    };
    check_depth(file, &doc)?;
    Ok(doc)
}

/// A located error for a roxmltree failure (its position-less errors get a real one).
fn xml_error(file: &str, text: &str, e: &roxmltree::Error) -> FormatError {
    use roxmltree::Error as E;
    let (pos, message) = match e {
        E::DtdDetected => {
            let at = text.find("<!DOCTYPE").unwrap_or(0);
            (
                LineIndex::new(text).position(at),
                "a <!DOCTYPE> is not accepted: CiberRato files have none, and its entities could \
                 expand a small file to gigabytes; remove the declaration"
                    .to_string(),
            )
        }
        E::UnexpectedEndOfStream | E::UnclosedRootNode => (
            LineIndex::new(text).end(),
            format!("malformed XML: the file ends before the document is complete ({e})"),
        ),
        E::NodesLimitReached => (
            (1, 1),
            format!("more than {MAX_XML_NODES} XML nodes (or elements nested too deep): the file is too large to be a lab, grid or parameters file"),
        ),
        _ => {
            let p = e.pos();
            ((p.row, p.col), format!("malformed XML: {e}"))
        }
    };
    FormatError::single(file, pos.0, pos.1, message)
}

/// Fails at the first element nested deeper than [`MAX_XML_DEPTH`] (one linear walk: each
/// node's depth is its parent's plus one, in document order).
fn check_depth(file: &str, doc: &XmlDoc) -> Result<(), FormatError> {
    let mut depth = vec![0u8; doc.doc.descendants().len()];
    for n in doc.doc.descendants().filter(|n| n.is_element()) {
        let parent = n.parent().map_or(0, |p| depth[p.id().get_usize()]);
        if usize::from(parent) >= MAX_XML_DEPTH {
            let (line, col) = node_pos(doc, n);
            return Err(FormatError::single(
                file,
                line,
                col,
                format!("elements are nested more than {MAX_XML_DEPTH} deep; lab, grid and parameters files nest at most 3"),
            ));
        }
        depth[n.id().get_usize()] = parent + 1;
    }
    Ok(())
}

/// (line, column) of an element's start tag.
pub(crate) fn node_pos(doc: &XmlDoc, node: Node) -> (u32, u32) {
    doc.pos(node.range().start)
}

/// (line, column) of the first character of an attribute's value.
pub(crate) fn value_pos(doc: &XmlDoc, attr: &Attribute) -> (u32, u32) {
    doc.pos(attr.range_value().start)
}

pub(crate) fn find_attr<'a, 'i>(node: Node<'a, 'i>, name: &str) -> Option<Attribute<'a, 'i>> {
    node.attributes()
        .find(|a| a.name() == name && a.namespace().is_none())
}

/// Reads a finite number attribute; `None` when absent or invalid (invalid is reported).
pub(crate) fn num_attr(
    diags: &mut Diags,
    doc: &XmlDoc,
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
    doc: &XmlDoc,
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

/// (line, column) of every `<tag>` element of `text`, in document order, for diagnostics
/// about values already parsed from it (a second parse, done only when there is something
/// to say; empty if the text does not parse).
pub(crate) fn element_positions(text: &str, tag: &str) -> Vec<(u32, u32)> {
    let Ok(doc) = parse_document(&Diags::new(""), text) else {
        return Vec::new();
    };
    doc.root()
        .descendants()
        .filter(|d| d.has_tag_name(tag))
        .map(|n| node_pos(&doc, n))
        .collect()
}
