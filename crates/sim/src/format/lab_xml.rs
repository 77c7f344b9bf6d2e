//! Lab XML parsing (spec §6): `<Lab Name Width Height>` with `<Beacon>`, `<Target>`, polygon
//! `<Wall Height>`/`<Corner X Y>` and `<Row Pos Pattern [Height]>`.
//!
//! Faithful to `cbLabHandler`: elements are handled wherever they appear under the root, in
//! document order (row walls are appended when their Row is met, polygon walls when their Wall
//! is complete); walls are re-ordered counter-clockwise and the ones the official loader drops
//! (fewer than 3 corners, not a simple polygon) are dropped with a located warning. Unknown
//! elements and stray text are tolerated (unknown elements get a warning). Unlike Qt's
//! `toDouble`, bad numbers are located errors instead of silent zeros.

use rato_types::{Beacon, Lab, Point, Target, Wall};
use roxmltree::Node;

use super::diagnostic::{Diags, FormatError, Parsed};
use super::row_pattern::{expand_row, RowGrammar, RowSpec};
use super::winding::{order_counter_clockwise, Winding};
use super::xml::{
    find_attr, int_attr, node_pos, num_attr, parse_document, value_pos, XmlDoc, MAX_COORD,
};

/// Official default lab name when `Name` is absent.
pub const DEFAULT_LAB_NAME: &str = "NO NAMED LAB";
/// Official default lab side when `Width`/`Height` is absent, in lab units.
pub const DEFAULT_LAB_SIDE: f64 = 16.0;
/// Default `<Wall>` height.
pub const DEFAULT_WALL_HEIGHT: f64 = 4.0;
/// Default `<Target>` radius.
pub const DEFAULT_TARGET_RADIUS: f64 = 2.0;
/// Default `<Beacon>` height.
pub const DEFAULT_BEACON_HEIGHT: f64 = 0.0;
/// Most walls accepted in one lab (polygons plus expanded row walls); the official labs have
/// at most a few hundred.
pub const MAX_WALLS: usize = 100_000;
/// Longest accepted `Pattern`, in characters (a 28-wide lab needs 41).
pub const MAX_PATTERN_CHARS: usize = 4096;

/// Options for [`parse_lab_with`].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct LabOptions {
    /// Row grammar (default: detect).
    pub grammar: RowGrammar,
}

/// Parses a Lab XML document with the default options (row grammar detected).
pub fn parse_lab(file: &str, text: &str) -> Result<Parsed<Lab>, FormatError> {
    parse_lab_with(file, text, &LabOptions::default())
}

/// Parses a Lab XML document.
pub fn parse_lab_with(
    file: &str,
    text: &str,
    opts: &LabOptions,
) -> Result<Parsed<Lab>, FormatError> {
    let mut d = Diags::new(file);
    let doc = parse_document(&d, text)?;
    let root = doc.root();
    if root.tag_name().name() != "Lab" {
        d.error(
            node_pos(&doc, root),
            format!(
                "expected a <Lab> root element, found <{}>",
                root.tag_name().name()
            ),
        );
        return Err(d.fail());
    }
    let mut lab = lab_header(&mut d, &doc, root);
    let grammar = match opts.grammar {
        RowGrammar::Auto if uses_iris_rows(root) => RowGrammar::Iris,
        RowGrammar::Auto => RowGrammar::Classic,
        g => g,
    };
    let cells = (lab.width / 2.0).round().max(0.0) as usize;
    for node in root.descendants().skip(1).filter(|n| n.is_element()) {
        match node.tag_name().name() {
            "Beacon" => lab.beacons.push(beacon(&mut d, &doc, node)),
            "Target" => lab.targets.push(target(&mut d, &doc, node)),
            "Wall" => {
                if let Some(w) = wall(&mut d, &doc, node) {
                    lab.walls.push(w);
                }
            }
            "Row" => row(&mut d, &doc, node, grammar, cells, &mut lab.walls),
            "Corner" => {
                if !node.ancestors().any(|a| a.tag_name().name() == "Wall") {
                    d.warn(node_pos(&doc, node), "<Corner> outside a <Wall> is ignored");
                }
            }
            "Lab" => d.warn(node_pos(&doc, node), "nested <Lab> element ignored"),
            other => d.warn(
                node_pos(&doc, node),
                format!("unknown element <{other}> ignored (the official loader ignores it too)"),
            ),
        }
        if lab.walls.len() > MAX_WALLS {
            d.error(
                node_pos(&doc, node),
                format!("more than {MAX_WALLS} walls: the lab is too large to simulate"),
            );
            return Err(d.fail());
        }
    }
    check_placement(&mut d, &doc, root, &lab);
    d.finish(lab)
}

/// The iris grammar is chosen when any Row uses something only iris reads: a `Height`, a
/// diagonal, a `|` in an odd row or a `-` run mark in an even row.
fn uses_iris_rows(root: Node) -> bool {
    root.descendants()
        .filter(|n| n.has_tag_name("Row"))
        .any(|n| {
            let pattern = n.attribute("Pattern").unwrap_or("");
            let odd = n
                .attribute("Pos")
                .and_then(|p| p.trim().parse::<i64>().ok())
                .unwrap_or(0)
                .rem_euclid(2)
                == 1;
            let marks = pattern
                .chars()
                .enumerate()
                .any(|(c, ch)| (odd && ch == '|') || (!odd && ch == '-' && c % 3 == 0));
            n.attribute("Height").is_some()
                || pattern.contains('/')
                || pattern.contains('\\')
                || marks
        })
}

fn lab_header(d: &mut Diags, doc: &XmlDoc, root: Node) -> Lab {
    let pos = node_pos(doc, root);
    let name = root
        .attribute("Name")
        .unwrap_or(DEFAULT_LAB_NAME)
        .to_string();
    let side = |attr: &str, d: &mut Diags| match num_attr(d, doc, root, attr, MAX_COORD) {
        Some(v) if v > 0.0 => v,
        Some(v) => {
            let p = find_attr(root, attr)
                .map(|a| value_pos(doc, &a))
                .unwrap_or(pos);
            d.error(
                p,
                format!(
                    "{attr}=\"{v}\": the lab {} must be positive",
                    attr.to_lowercase()
                ),
            );
            DEFAULT_LAB_SIDE
        }
        None => {
            if find_attr(root, attr).is_none() {
                d.warn(
                    pos,
                    format!("<Lab> has no {attr}; the official default {DEFAULT_LAB_SIDE} is used"),
                );
            }
            DEFAULT_LAB_SIDE
        }
    };
    let width = side("Width", d);
    let height = side("Height", d);
    Lab {
        name,
        width,
        height,
        walls: Vec::new(),
        targets: Vec::new(),
        beacons: Vec::new(),
    }
}

fn point(d: &mut Diags, doc: &XmlDoc, node: Node) -> Point {
    let coord = |name: &str, d: &mut Diags| {
        if find_attr(node, name).is_none() {
            d.warn(
                node_pos(doc, node),
                format!("<{}> has no {name}; 0 is used", node.tag_name().name()),
            );
        }
        num_attr(d, doc, node, name, MAX_COORD).unwrap_or(0.0)
    };
    let x = coord("X", d);
    let y = coord("Y", d);
    Point::new(x, y)
}

fn beacon(d: &mut Diags, doc: &XmlDoc, node: Node) -> Beacon {
    let position = point(d, doc, node);
    let height = num_attr(d, doc, node, "Height", MAX_COORD).unwrap_or(DEFAULT_BEACON_HEIGHT);
    Beacon { position, height }
}

fn target(d: &mut Diags, doc: &XmlDoc, node: Node) -> Target {
    let center = point(d, doc, node);
    let radius = num_attr(d, doc, node, "Radius", MAX_COORD).unwrap_or(DEFAULT_TARGET_RADIUS);
    if radius < 0.0 {
        d.error(
            node_pos(doc, node),
            format!("Radius=\"{radius}\": a target radius cannot be negative"),
        );
    } else if radius < 0.5 {
        d.warn(node_pos(doc, node), format!("target radius {radius} is below the robot radius 0.5: the ground sensor can never report it"));
    }
    Target { center, radius }
}

fn wall(d: &mut Diags, doc: &XmlDoc, node: Node) -> Option<Wall> {
    let pos = || node_pos(doc, node);
    let height = num_attr(d, doc, node, "Height", MAX_COORD).unwrap_or(DEFAULT_WALL_HEIGHT);
    let mut corners = Vec::new();
    for c in node.descendants().filter(|n| n.has_tag_name("Corner")) {
        let owner = c.ancestors().find(|a| a.has_tag_name("Wall"));
        if owner == Some(node) {
            corners.push(point(d, doc, c));
        }
    }
    match order_counter_clockwise(&mut corners) {
        Winding::CounterClockwise | Winding::Reversed => Some(Wall { height, corners }),
        Winding::TooFewCorners => {
            d.warn(pos(), format!("wall with {} corner(s) dropped: a wall needs at least 3 (the official loader drops it too)", corners.len()));
            None
        }
        Winding::NotSimple(sum) => {
            d.warn(pos(), format!("wall dropped: its corners do not form a simple polygon (turning angles sum to {sum:.4} rad, not ±2π); the official loader drops it with \"Verify lab file\""));
            None
        }
    }
}

fn row(
    d: &mut Diags,
    doc: &XmlDoc,
    node: Node,
    grammar: RowGrammar,
    cells: usize,
    walls: &mut Vec<Wall>,
) {
    let pos_at = || node_pos(doc, node);
    if find_attr(node, "Pos").is_none() {
        d.warn(
            pos_at(),
            "<Row> has no Pos; 0 is used as the official loader does",
        );
    }
    let pos = int_attr(d, doc, node, "Pos", -100_000, 100_000).unwrap_or(0);
    let height = num_attr(d, doc, node, "Height", MAX_COORD);
    let Some(pattern_attr) = find_attr(node, "Pattern") else {
        d.warn(pos_at(), "<Row> has no Pattern; it adds no walls");
        return;
    };
    let start = value_pos(doc, &pattern_attr);
    let len = pattern_attr.value().chars().count();
    if len > MAX_PATTERN_CHARS {
        d.error(
            start,
            format!("the pattern has {len} characters; at most {MAX_PATTERN_CHARS} are accepted"),
        );
        return;
    }
    let spec = RowSpec {
        pos,
        pattern: pattern_attr.value(),
        height,
    };
    for note in expand_row(&spec, grammar, cells, walls) {
        let col = start
            .1
            .saturating_add(u32::try_from(note.column).unwrap_or(u32::MAX));
        d.warn((start.0, col), format!("Row Pos={pos}: {}", note.message));
    }
}

/// Warnings for things the official simulator accepts but that cannot work as intended.
fn check_placement(d: &mut Diags, doc: &XmlDoc, root: Node, lab: &Lab) {
    let inside = |p: Point| p.x >= 0.0 && p.y >= 0.0 && p.x <= lab.width && p.y <= lab.height;
    let pos = node_pos(doc, root);
    let targets: Vec<Node> = root
        .descendants()
        .filter(|n| n.has_tag_name("Target"))
        .collect();
    for (i, t) in lab.targets.iter().enumerate() {
        if !inside(t.center) {
            let at = targets.get(i).map(|n| node_pos(doc, *n)).unwrap_or(pos);
            d.warn(
                at,
                format!(
                    "target {i} at ({}, {}) is outside the {}×{} lab: no robot can reach it",
                    t.center.x, t.center.y, lab.width, lab.height
                ),
            );
        }
    }
    let beacons: Vec<Node> = root
        .descendants()
        .filter(|n| n.has_tag_name("Beacon"))
        .collect();
    for (i, b) in lab.beacons.iter().enumerate() {
        if !inside(b.position) {
            let at = beacons.get(i).map(|n| node_pos(doc, *n)).unwrap_or(pos);
            d.warn(
                at,
                format!(
                    "beacon {i} at ({}, {}) is outside the lab",
                    b.position.x, b.position.y
                ),
            );
        }
    }
    if lab.targets.is_empty() {
        d.warn(pos, "the lab has no <Target>: the ground sensor always reads -1 and a visit-and-return run cannot succeed");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polygon_walls_are_reordered_and_bad_ones_dropped_with_location() {
        let text = "<Lab Name=\"t\" Width=\"10\" Height=\"5\">\n<Target X=\"5\" Y=\"2\" Radius=\"1\"/>\n\
<Wall Height=\"2\"><Corner X=\"1\" Y=\"1\"/><Corner X=\"1\" Y=\"2\"/><Corner X=\"2\" Y=\"2\"/><Corner X=\"2\" Y=\"1\"/></Wall>\n\
<Wall><Corner X=\"1\" Y=\"1\"/><Corner X=\"3\" Y=\"1\"/></Wall>\n<Foo/>\n</Lab>";
        let p = parse_lab("t.xml", text).expect("parses");
        assert_eq!(p.value.walls.len(), 1);
        assert_eq!(p.value.walls[0].corners[0], Point::new(2.0, 1.0));
        assert_eq!(p.value.walls[0].height, 2.0);
        let w: Vec<String> = p.warnings.iter().map(|w| w.to_string()).collect();
        assert!(
            w.iter()
                .any(|w| w.starts_with("t.xml:4:1: warning: wall with 2 corner(s)")),
            "{w:?}"
        );
        assert!(
            w.iter()
                .any(|w| w.starts_with("t.xml:5:1: warning: unknown element <Foo>")),
            "{w:?}"
        );
    }

    #[test]
    fn bad_numbers_are_located_errors() {
        let text = "<Lab Width=\"28\" Height=\"14\">\n  <Target X=\"abc\" Y=\"NaN\"/>\n</Lab>";
        let e = parse_lab("x.xml", text).unwrap_err();
        let msgs: Vec<String> = e.errors().map(|d| d.to_string()).collect();
        assert_eq!(msgs.len(), 2, "{msgs:?}");
        assert!(
            msgs[0].starts_with("x.xml:2:14: error: X=\"abc\""),
            "{msgs:?}"
        );
        assert!(msgs[1].contains("finite"), "{msgs:?}");
    }

    #[test]
    fn row_quirk_warning_points_at_the_column() {
        let text = "<Lab Width=\"6\" Height=\"4\"><Target X=\"1\" Y=\"1\"/>\n<Row Pos=\"1\" Pattern=\"      --\"/></Lab>";
        let p = parse_lab("r.xml", text).expect("parses");
        assert!(p.value.walls.is_empty());
        let w = &p.warnings[0];
        // Pattern value starts at column 23 of line 2; the run starts at pattern column 6.
        assert_eq!((w.line, w.column), (2, 29), "{w}");
    }

    #[test]
    fn columns_count_characters_not_bytes() {
        // Two 2-byte '·' before the run: the warning column counts them as one each.
        let text = "<Lab Width=\"6\" Height=\"4\"><Target X=\"1\" Y=\"1\"/>\n<Row Pos=\"1\" Pattern=\"  ·  ·--\"/></Lab>";
        let p = parse_lab("c.xml", text).expect("parses");
        assert_eq!(
            (p.warnings[0].line, p.warnings[0].column),
            (2, 29),
            "{}",
            p.warnings[0]
        );
    }

    #[test]
    fn wrong_root_and_malformed_xml() {
        let e = parse_lab("g.xml", "<Grid/>").unwrap_err();
        assert!(e.to_string().contains("expected a <Lab> root"));
        let e = parse_lab("m.xml", "<Lab>\n<Wall>\n</Lab>").unwrap_err();
        assert_eq!(e.diagnostics[0].line, 3, "{e}");
    }
}
