//! The viewer protocol (spec §8.5): commands from a viewer, the lab and grid answers to
//! `LabReq` / `GridReq` (every wall as a `Wall`/`Corner` polygon, border omitted), and the
//! per-cycle `<Robot>` status message.

use std::fmt::Write as _;

use rato_types::{Grid, Lab};

use super::{escape_attr, parse_doc, CodecError};
use crate::gfmt::g;

/// A command a registered viewer sends to its dedicated port.
#[derive(Debug, Clone, PartialEq)]
pub enum ViewerCommand {
    /// `<Start/>`: run (takes effect at the end of the cycle).
    Start,
    /// `<Stop/>`: pause.
    Stop,
    /// `<LabReq/>`: send the lab.
    LabReq,
    /// `<GridReq/>`: send the grid.
    GridReq,
    /// `<Robot Id="k" Removed="Yes"/>`: remove robot k.
    RemoveRobot(u32),
    /// `<Reset/>` (iris): accepted and ignored by RatoLab.
    Reset,
}

/// Parses a viewer command.
pub fn parse_viewer_command(text: &str) -> Result<ViewerCommand, CodecError> {
    let doc = parse_doc(text)?;
    let root = doc.root_element();
    match root.tag_name().name() {
        "Start" => Ok(ViewerCommand::Start),
        "Stop" => Ok(ViewerCommand::Stop),
        "LabReq" => Ok(ViewerCommand::LabReq),
        "GridReq" => Ok(ViewerCommand::GridReq),
        "Reset" => Ok(ViewerCommand::Reset),
        "Robot" if root.attribute("Removed") == Some("Yes") => {
            let id = root
                .attribute("Id")
                .and_then(|s| s.trim().parse().ok())
                .ok_or(CodecError::Missing("Robot Id"))?;
            Ok(ViewerCommand::RemoveRobot(id))
        }
        other => Err(CodecError::UnexpectedRoot {
            found: other.chars().take(40).collect(),
            expected: "a viewer command",
        }),
    }
}

/// Writes the lab as `cbLab::toXml` does: beacons, targets, then every wall polygon with its
/// corners (the border is not written). Numbers in `%g`.
pub fn write_lab(lab: &Lab) -> String {
    let mut s = String::with_capacity(256 + lab.walls.len() * 200);
    let _ = writeln!(
        s,
        "<Lab Name=\"{}\" Height=\"{}\" Width=\"{}\">",
        escape_attr(&lab.name),
        g(lab.height),
        g(lab.width)
    );
    for b in &lab.beacons {
        let _ = writeln!(
            s,
            "\t<Beacon X=\"{}\" Y=\"{}\" Height=\"{}\"/>",
            g(b.position.x),
            g(b.position.y),
            g(b.height)
        );
    }
    for t in &lab.targets {
        let _ = writeln!(
            s,
            "\t<Target X=\"{}\" Y=\"{}\" Radius=\"{}\"/>",
            g(t.center.x),
            g(t.center.y),
            g(t.radius)
        );
    }
    for w in &lab.walls {
        let _ = writeln!(s, "\t<Wall Height=\"{}\">", g(w.height));
        for c in &w.corners {
            let _ = writeln!(s, "\t\t<Corner X=\"{}\" Y=\"{}\"/>", g(c.x), g(c.y));
        }
        s.push_str("\t</Wall>\n");
    }
    s.push_str("</Lab>\n");
    s
}

/// Writes the grid as `cbGrid::toXml` does.
pub fn write_grid(grid: &Grid) -> String {
    let mut s = String::from("<Grid>\n");
    for p in &grid.positions {
        let _ = writeln!(
            s,
            "\t<Position X=\"{}\" Y=\"{}\" Dir=\"{}\"/>",
            g(p.position.x),
            g(p.position.y),
            g(p.heading_deg)
        );
    }
    s.push_str("</Grid>\n");
    s
}

/// One robot's status, as the viewer receives it every cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotStatus {
    /// Robot name.
    pub name: String,
    /// Robot id (grid position, 1-based).
    pub id: u32,
    /// Simulation time in cycles.
    pub time: u32,
    /// Current score.
    pub score: i64,
    /// Arrival time in cycles.
    pub arrival_time: u32,
    /// Returning time in cycles.
    pub returning_time: u32,
    /// Collision count.
    pub collisions: u32,
    /// In collision this cycle.
    pub collision: bool,
    /// Visited-target mask, one '0'/'1' per target.
    pub visited_mask: String,
    /// State name: Stopped, Running, Waiting, Returning, Finished or Removed.
    pub state: &'static str,
    /// True x in lab units.
    pub x: f64,
    /// True y in lab units.
    pub y: f64,
    /// True heading in degrees.
    pub dir_deg: f64,
}

/// Writes the status message as `cbRobot::toXml` does.
pub fn write_robot_status(r: &RobotStatus) -> String {
    format!(
        "<Robot Name=\"{}\" Id=\"{}\" Time=\"{}\" Score=\"{}\" ArrivalTime=\"{}\" \
         ReturningTime=\"{}\" Collisions=\"{}\" Collision=\"{}\" VisitedMask=\"{}\" \
         State=\"{}\">\n\t<Position X=\"{}\" Y=\"{}\" Dir=\"{}\"/>\n</Robot>\n",
        escape_attr(&r.name),
        r.id,
        r.time,
        r.score,
        r.arrival_time,
        r.returning_time,
        r.collisions,
        if r.collision { "True" } else { "False" },
        r.visited_mask,
        r.state,
        g(r.x),
        g(r.y),
        g(r.dir_deg)
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use rato_types::{Beacon, GridPosition, Point, Target, Wall};

    #[test]
    fn commands() {
        assert_eq!(
            parse_viewer_command("<Start/>\0").unwrap(),
            ViewerCommand::Start
        );
        assert_eq!(
            parse_viewer_command("<Stop/>").unwrap(),
            ViewerCommand::Stop
        );
        assert_eq!(
            parse_viewer_command("<LabReq/>").unwrap(),
            ViewerCommand::LabReq
        );
        assert_eq!(
            parse_viewer_command("<GridReq/>").unwrap(),
            ViewerCommand::GridReq
        );
        assert_eq!(
            parse_viewer_command("<Robot Id=\"3\" Removed=\"Yes\"/>").unwrap(),
            ViewerCommand::RemoveRobot(3)
        );
        assert!(parse_viewer_command("<Robot Id=\"3\"/>").is_err());
        assert!(parse_viewer_command("<Go/>").is_err());
    }

    #[test]
    fn lab_layout_matches_official_labreq_start() {
        let lab = Lab {
            name: "Default LAB".into(),
            width: 28.0,
            height: 14.0,
            walls: vec![Wall {
                height: 4.0,
                corners: vec![
                    Point::new(1.9, 12.0),
                    Point::new(2.1, 12.0),
                    Point::new(2.1, 14.0),
                    Point::new(1.9, 14.0),
                ],
            }],
            targets: vec![Target {
                center: Point::new(25.0, 7.0),
                radius: 1.0,
            }],
            beacons: vec![Beacon {
                position: Point::new(25.0, 7.0),
                height: 4.0,
            }],
        };
        let want = "<Lab Name=\"Default LAB\" Height=\"14\" Width=\"28\">\n\
                    \t<Beacon X=\"25\" Y=\"7\" Height=\"4\"/>\n\
                    \t<Target X=\"25\" Y=\"7\" Radius=\"1\"/>\n\
                    \t<Wall Height=\"4\">\n\
                    \t\t<Corner X=\"1.9\" Y=\"12\"/>\n\
                    \t\t<Corner X=\"2.1\" Y=\"12\"/>\n\
                    \t\t<Corner X=\"2.1\" Y=\"14\"/>\n\
                    \t\t<Corner X=\"1.9\" Y=\"14\"/>\n\
                    \t</Wall>\n\
                    </Lab>\n";
        assert_eq!(write_lab(&lab), want);
    }

    #[test]
    fn grid_and_status() {
        let grid = Grid {
            positions: vec![
                GridPosition {
                    position: Point::new(5.0, 7.0),
                    heading_deg: 0.0,
                },
                GridPosition {
                    position: Point::new(9.5, 11.0),
                    heading_deg: -90.0,
                },
            ],
        };
        assert_eq!(
            write_grid(&grid),
            "<Grid>\n\t<Position X=\"5\" Y=\"7\" Dir=\"0\"/>\n\t<Position X=\"9.5\" Y=\"11\" \
             Dir=\"-90\"/>\n</Grid>\n"
        );
        let st = RobotStatus {
            name: "R1".into(),
            id: 1,
            time: 12,
            score: 200,
            arrival_time: 12,
            returning_time: 0,
            collisions: 0,
            collision: false,
            visited_mask: "0".into(),
            state: "Running",
            x: 5.075,
            y: 7.0,
            dir_deg: 0.0,
        };
        assert_eq!(
            write_robot_status(&st),
            "<Robot Name=\"R1\" Id=\"1\" Time=\"12\" Score=\"200\" ArrivalTime=\"12\" \
             ReturningTime=\"0\" Collisions=\"0\" Collision=\"False\" VisitedMask=\"0\" \
             State=\"Running\">\n\t<Position X=\"5.075\" Y=\"7\" Dir=\"0\"/>\n</Robot>\n"
        );
    }
}

#[cfg(test)]
mod official {
    use super::*;

    /// The official simulator's `<LabReq/>` answer for the built-in default lab, recorded in
    /// `shared/conformance/official-traces/default-labreq.xml` (committed as rato-sim test
    /// data): RatoLab answers byte for byte.
    #[test]
    fn default_lab_answer_is_byte_identical_to_the_official_one() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../sim/tests/data/conformance/default-labreq.xml"
        );
        let official = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let ours = write_lab(&rato_sim::format::default_maze().lab);
        if ours != official {
            let line = ours.lines().zip(official.lines()).position(|(a, b)| a != b);
            panic!(
                "first differing line: {line:?}\nours:\n{}",
                &ours[..ours.len().min(600)]
            );
        }
    }
}
