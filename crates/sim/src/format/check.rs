//! What `ratolab check` and `ratolab convert` need: file-kind detection, whole-file
//! validation with every diagnostic, and conversions (micromouse → Lab + Grid XML, XML →
//! normalised XML, lattice labs → micromouse text).

use rato_types::{Grid, Lab};

use super::bundle::{default_maze, LoadOptions, Maze};
use super::diagnostic::{Diagnostic, Diags, FormatError};
use super::grid_xml::parse_grid;
use super::lab_xml::parse_lab;
use super::micromouse::{looks_like_micromouse, parse_micromouse, MicromouseOptions};
use super::micromouse_writer::write_micromouse;
use super::params_xml::parse_params;
use super::placement::{placement_warnings, Sources};
use super::writer::{write_grid, write_lab, write_params};
use super::xml::{decode_text, node_pos, parse_document};

/// The kind of an input file, detected from its content.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// `<Lab>` XML.
    Lab,
    /// `<Grid>` XML.
    Grid,
    /// `<Parameters>` XML.
    Params,
    /// Micromouse text maze.
    Micromouse,
    /// Something else (another XML root, or not XML at all).
    Unknown,
}

/// The outcome of checking one file.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckReport {
    /// The file name as given.
    pub file: String,
    /// What the file was taken to be.
    pub kind: FileKind,
    /// Every error and warning, in file order.
    pub diagnostics: Vec<Diagnostic>,
    /// One line on what a valid file holds (`lab 'Default LAB' 28x14, 54 walls, …`); empty
    /// for an invalid file.
    pub summary: String,
}

impl CheckReport {
    /// True when no diagnostic is an error.
    pub fn is_valid(&self) -> bool {
        !self.diagnostics.iter().any(|d| d.is_error())
    }
}

/// Detects the kind of `text` from its first element (or its micromouse posts).
pub fn detect_kind(text: &str) -> FileKind {
    if looks_like_micromouse(text) {
        return FileKind::Micromouse;
    }
    let mut rest = text;
    // Skip the XML declaration, comments, processing instructions and DOCTYPE.
    loop {
        rest = rest.trim_start();
        if rest.starts_with("<?") || rest.starts_with("<!") {
            let end = if rest.starts_with("<!--") {
                rest.find("-->").map(|i| i + 3)
            } else {
                rest.find('>').map(|i| i + 1)
            };
            match end {
                Some(e) => rest = &rest[e..],
                None => return FileKind::Unknown,
            }
        } else {
            break;
        }
    }
    let Some(tag) = rest.strip_prefix('<') else {
        return FileKind::Unknown;
    };
    let name: String = tag
        .chars()
        .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
        .collect();
    match name.as_str() {
        "Lab" => FileKind::Lab,
        "Grid" => FileKind::Grid,
        "Parameters" => FileKind::Params,
        _ => FileKind::Unknown,
    }
}

/// Checks one file's bytes: decoding, kind detection and a full parse. Never panics.
pub fn check_file(file: &str, bytes: &[u8]) -> CheckReport {
    match decode_text(file, bytes) {
        Ok(text) => check_text(file, &text),
        Err(e) => CheckReport {
            file: file.to_string(),
            kind: FileKind::Unknown,
            diagnostics: e.diagnostics,
            summary: String::new(),
        },
    }
}

/// Checks one file's text (see [`check_file`]) with the default options.
pub fn check_text(file: &str, text: &str) -> CheckReport {
    check_text_with(file, text, None, &LoadOptions::default())
}

/// Checks one file's text with the same parsers, detection and options as
/// [`load_maze_with`](super::load_maze_with) (so a file `ratolab run` refuses is refused here,
/// with the same message). With [`LoadOptions::validate`], a micromouse maze and a lab also get
/// the placement warnings (starts and targets inside walls, unreachable targets); a lab's
/// starts are those of `grid` (the grid it is run with, `(name, text)`), or none.
pub fn check_text_with(
    file: &str,
    text: &str,
    grid: Option<(&str, &str)>,
    opts: &LoadOptions,
) -> CheckReport {
    let kind = detect_kind(text);
    let placement = |lab: &Lab, starts: &Grid, grid, micromouse| {
        if !opts.validate {
            return Vec::new();
        }
        let src = Sources {
            lab: (file, text),
            micromouse,
            grid,
            starts: micromouse || grid.is_some(),
        };
        placement_warnings(lab, starts, &src)
    };
    let result = match kind {
        FileKind::Lab => parse_lab(file, text).map(|mut p| {
            let starts = grid.and_then(|(n, t)| parse_grid(n, t).ok().map(|g| g.value));
            let grid = grid.filter(|_| starts.is_some());
            let extra = placement(&p.value, &starts.unwrap_or_default(), grid, false);
            p.warnings.extend(extra);
            let lab = &p.value;
            let summary = format!(
                "lab '{}' {}x{}, {} walls, {} targets, {} beacons",
                lab.name,
                lab.width,
                lab.height,
                lab.walls.len(),
                lab.targets.len(),
                lab.beacons.len()
            );
            (summary, p.warnings)
        }),
        FileKind::Grid => parse_grid(file, text).map(|p| {
            let n = p.value.positions.len();
            (format!("grid, {n} start positions"), p.warnings)
        }),
        FileKind::Params => parse_params(file, text).map(|p| {
            (
                format!("parameters, SimTime {}", p.value.sim_time),
                p.warnings,
            )
        }),
        FileKind::Micromouse => parse_micromouse(file, text, &opts.micromouse).map(|mut p| {
            let extra = placement(&p.value.lab, &p.value.grid, None, true);
            p.warnings.extend(extra);
            let lab = &p.value.lab;
            let summary = format!("micromouse maze {}x{} units", lab.width, lab.height);
            (summary, p.warnings)
        }),
        FileKind::Unknown => Err(unknown(file, text)),
    };
    let (summary, diagnostics) = result.unwrap_or_else(|e| (String::new(), e.diagnostics));
    CheckReport {
        file: file.to_string(),
        kind,
        diagnostics,
        summary,
    }
}

/// Why a file of no known kind is refused: its XML error if it is broken XML (a DOCTYPE
/// included), else its root element, else why it is not a micromouse maze either.
pub(crate) fn unknown(file: &str, text: &str) -> FormatError {
    if !text.trim_start().starts_with('<') {
        return FormatError::single(file, 1, 1, unknown_reason(text));
    }
    match parse_document(&Diags::new(file), text) {
        Err(e) => e,
        Ok(doc) => {
            let (line, col) = node_pos(&doc, doc.root());
            let name = doc.root().tag_name().name().to_string();
            FormatError::single(
                file,
                line,
                col,
                format!("not a lab, grid or parameters file: the root element is <{name}> (expected <Lab>, <Grid> or <Parameters>)"),
            )
        }
    }
}

fn unknown_reason(text: &str) -> String {
    let t = text.trim_start();
    if t.is_empty() {
        "the file is empty".into()
    } else if let Some(rest) = t.strip_prefix('<') {
        let name: String = rest.chars().take_while(|c| c.is_alphanumeric()).collect();
        format!("not a lab, grid or parameters file: the root element is <{name}> (expected <Lab>, <Grid> or <Parameters>)")
    } else {
        "not a CiberRato XML file (no '<' at the start) nor a micromouse maze (no 'o' post at the start)".into()
    }
}

/// Output format of [`convert`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputFormat {
    /// CiberRato XML: a normalised lab (rows expanded), plus Grid and Parameters XML for a
    /// micromouse input; a grid or parameters input is written back normalised.
    Xml,
    /// Micromouse text (inputs must be on the 2-unit lattice; an XML lab uses the default grid
    /// for its `S` cell).
    Micromouse,
}

/// The files [`convert`] produces.
#[derive(Debug, Clone, PartialEq)]
pub struct Conversion {
    /// The main output (lab XML, grid XML, parameters XML or micromouse text).
    pub main: String,
    /// Grid XML to write beside the lab (micromouse → XML only).
    pub grid: Option<String>,
    /// Parameters XML to write beside the lab (micromouse → XML only; SimTime scaled).
    pub params: Option<String>,
    /// Warnings met while reading the input.
    pub warnings: Vec<Diagnostic>,
}

/// Converts one input file (see [`OutputFormat`]).
pub fn convert(
    file: &str,
    text: &str,
    to: OutputFormat,
    opts: &MicromouseOptions,
) -> Result<Conversion, FormatError> {
    let kind = detect_kind(text);
    let done = |main: String, warnings| Conversion {
        main,
        grid: None,
        params: None,
        warnings,
    };
    match (kind, to) {
        (FileKind::Micromouse, OutputFormat::Xml) => {
            let p = parse_micromouse(file, text, opts)?;
            Ok(Conversion {
                main: write_lab(&p.value.lab),
                grid: Some(write_grid(&p.value.grid)),
                params: Some(write_params(&p.value.params)),
                warnings: p.warnings,
            })
        }
        (FileKind::Micromouse, OutputFormat::Micromouse) => {
            let p = parse_micromouse(file, text, opts)?;
            Ok(done(write_micromouse(&p.value)?, p.warnings))
        }
        (FileKind::Lab, OutputFormat::Xml) => {
            let p = parse_lab(file, text)?;
            Ok(done(write_lab(&p.value), p.warnings))
        }
        (FileKind::Lab, OutputFormat::Micromouse) => {
            let p = parse_lab(file, text)?;
            let maze = Maze {
                lab: p.value,
                grid: default_maze().grid,
                params: default_maze().params,
            };
            Ok(done(write_micromouse(&maze)?, p.warnings))
        }
        (FileKind::Grid, OutputFormat::Xml) => {
            parse_grid(file, text).map(|p| done(write_grid(&p.value), p.warnings))
        }
        (FileKind::Params, OutputFormat::Xml) => {
            parse_params(file, text).map(|p| done(write_params(&p.value), p.warnings))
        }
        (FileKind::Grid | FileKind::Params, OutputFormat::Micromouse) => Err(FormatError::single(
            file,
            1,
            1,
            "only a lab or a micromouse maze can be written as micromouse text",
        )),
        (FileKind::Unknown, _) => Err(unknown(file, text)),
    }
}

/// The path of a companion file: `foo-lab.xml` → `foo-grid.xml`, `foo.xml` → `foo-grid.xml`
/// (with `role` = "grid" or "params").
pub fn companion_path(lab_path: &str, role: &str) -> String {
    let stem = lab_path.strip_suffix(".xml").unwrap_or(lab_path);
    let stem = stem
        .strip_suffix("-lab")
        .or_else(|| stem.strip_suffix("_lab"))
        .unwrap_or(stem);
    format!("{stem}-{role}.xml")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinds() {
        assert_eq!(
            detect_kind("<?xml version=\"1.0\"?>\n<!-- c -->\n<Lab/>"),
            FileKind::Lab
        );
        assert_eq!(detect_kind("<Grid>\\n\"</Grid>"), FileKind::Grid);
        assert_eq!(detect_kind(" <Parameters/>"), FileKind::Params);
        assert_eq!(detect_kind("o---o\n|   |\no---o\n"), FileKind::Micromouse);
        assert_eq!(detect_kind("<Viewer/>"), FileKind::Unknown);
    }

    #[test]
    fn check_reports_unknown_and_non_utf8() {
        let r = check_file("v.xml", b"<Viewer Host=\"x\"/>");
        assert!(!r.is_valid());
        assert!(r.diagnostics[0].message.contains("<Viewer>"));
        let r = check_file("b.xml", b"<Lab Name=\"\xff\"/>");
        assert!(!r.is_valid());
        assert_eq!((r.diagnostics[0].line, r.diagnostics[0].column), (1, 12));
        let big = vec![b' '; 10 << 20];
        assert!(!check_file("big.xml", &big).is_valid());
    }

    #[test]
    fn companion_paths() {
        assert_eq!(
            companion_path("mazes/koh-lab.xml", "grid"),
            "mazes/koh-grid.xml"
        );
        assert_eq!(companion_path("out.xml", "params"), "out-params.xml");
    }
}
