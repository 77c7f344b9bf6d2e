//! Grid XML (spec §7): `<Grid>` with `<Position X Y Dir/>` (Dir in degrees, any value such as
//! 360, 225 or −180 kept as written). Robot k (1-based) starts at position k−1.
//!
//! As in `cbGridHandler`, positions are taken wherever they appear under the root and stray
//! text is ignored; missing attributes default to 0 (with a warning).

use rato_types::{Grid, GridPosition, Point};

use super::diagnostic::{Diags, FormatError, Parsed};
use super::xml::{find_attr, node_pos, num_attr, parse_document, MAX_COORD};

/// Parses a Grid XML document.
pub fn parse_grid(file: &str, text: &str) -> Result<Parsed<Grid>, FormatError> {
    let mut d = Diags::new(file);
    let doc = parse_document(&d, text)?;
    let root = doc.root();
    if root.tag_name().name() != "Grid" {
        d.error(
            node_pos(&doc, root),
            format!(
                "expected a <Grid> root element, found <{}>",
                root.tag_name().name()
            ),
        );
        return Err(d.fail());
    }
    let mut grid = Grid::default();
    for node in root.descendants().skip(1).filter(|n| n.is_element()) {
        // Located only when there is something to say (positions cost a lookup each).
        let pos = || node_pos(&doc, node);
        if !node.has_tag_name("Position") {
            d.warn(
                pos(),
                format!("unknown element <{}> ignored", node.tag_name().name()),
            );
            continue;
        }
        let get = |name: &str, d: &mut Diags| {
            if find_attr(node, name).is_none() {
                d.warn(pos(), format!("<Position> has no {name}; 0 is used"));
            }
            num_attr(d, &doc, node, name, MAX_COORD).unwrap_or(0.0)
        };
        let x = get("X", &mut d);
        let y = get("Y", &mut d);
        let heading_deg = get("Dir", &mut d);
        grid.positions.push(GridPosition {
            position: Point::new(x, y),
            heading_deg,
        });
    }
    if grid.positions.is_empty() {
        d.error(
            node_pos(&doc, root),
            "the grid has no <Position>: no robot could start",
        );
    }
    d.finish(grid)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stray_text_and_odd_headings() {
        let text = "<Grid>\\n\"\n<Position X=\"1.5\" Y=\"2\" Dir=\"360\"/>\n<Position X=\"3\" Y=\"4\" Dir=\"-180\"/></Grid>";
        let g = parse_grid("g.xml", text).expect("parses").value;
        assert_eq!(g.positions.len(), 2);
        assert_eq!(g.positions[0].heading_deg, 360.0);
        assert_eq!(g.positions[1].position, Point::new(3.0, 4.0));
    }

    #[test]
    fn empty_grid_is_an_error() {
        let e = parse_grid("g.xml", "<Grid></Grid>").unwrap_err();
        assert!(
            e.to_string()
                .starts_with("g.xml:1:1: error: the grid has no <Position>"),
            "{e}"
        );
    }
}
