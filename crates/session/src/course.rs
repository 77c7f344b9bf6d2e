//! Robot 1's course challenge as the view draws it ([`CourseView`]): the reference map the
//! simulator built at Time 0 and the agent's own file laid on it — its map (mode 2) at the
//! mapping scorer's best shift, each character that differs from the reference marked, or its
//! path (mode 3). Built from the session's read-only state; never changes it.

use rato_sim::course::{score_mapping, CourseReference, ReferenceKind};
use rato_types::{CourseChar, CourseView, Point};

use crate::session::Session;

impl Session {
    /// Robot 1's agent's own course file so far ([`rato_types::Agent::course_output`]): its
    /// `mapping.out` in scoring mode 2, its path file in mode 3; `None` in other modes or when
    /// the agent takes no part.
    pub fn agent_course_output(&self) -> Option<String> {
        let reference = self.simulator().course_reference(1)?;
        let out = self.agent(0)?.course_output()?;
        match reference.kind {
            ReferenceKind::Mapping => out.map,
            ReferenceKind::Planning => out.path,
        }
    }

    /// Robot 1's course challenge for the view (`None` outside scoring modes 2 and 3).
    pub fn course_view(&self) -> Option<CourseView> {
        let reference = self.simulator().course_reference(1)?;
        Some(course_view(
            reference,
            self.agent_course_output().as_deref(),
        ))
    }
}

/// The view of `reference` with the agent's file `agent` (mapping.out or path file) on it. An
/// agent file the scorer refuses is left out (the page's panel shows why).
pub fn course_view(reference: &CourseReference, agent: Option<&str>) -> CourseView {
    let place = Placement::of(reference);
    let text = reference.text();
    let rows: Vec<&[u8]> = text.lines().map(str::as_bytes).collect();
    let height = reference.map.height();
    let chars = |rows: &[&[u8]], shift: (i64, i64), against: Option<&[&[u8]]>| {
        let mut out = Vec::new();
        for (r, row) in rows.iter().take(height).enumerate() {
            for (c, &ch) in row.iter().enumerate() {
                if ch == b' ' {
                    continue;
                }
                // Agent row r, column c is compared with reference row r + di, column c − dj.
                let (rr, rc) = (r as i64 + shift.0, c as i64 - shift.1);
                let mismatch = against.is_some_and(|refs| {
                    let want = usize::try_from(rr)
                        .ok()
                        .and_then(|rr| refs.get(rr))
                        .and_then(|l| usize::try_from(rc).ok().and_then(|rc| l.get(rc)));
                    want != Some(&ch)
                });
                out.push(CourseChar {
                    at: place.char_centre(rr, rc),
                    ch,
                    mismatch,
                });
            }
        }
        out
    };
    let mut view = CourseView {
        reference: chars(&rows, (0, 0), None),
        ..CourseView::default()
    };
    let Some(agent) = agent else {
        return view;
    };
    match reference.kind {
        ReferenceKind::Mapping => {
            if let Ok(s) = score_mapping(&text, "agent-map.out", agent) {
                let agent_rows: Vec<&[u8]> = agent.lines().map(str::as_bytes).collect();
                view.agent = chars(&agent_rows, s.shift, Some(&rows));
            }
        }
        ReferenceKind::Planning => view.path = path_points(&place, agent),
    }
    view
}

/// The points of a path file (`x y` per line, relative to the start cell's centre); an empty
/// list when a line is not two numbers.
fn path_points(place: &Placement, text: &str) -> Vec<Point> {
    let mut out = Vec::new();
    for line in text.lines().filter(|l| !l.trim().is_empty()) {
        let mut it = line.split_whitespace().map(str::parse::<f64>);
        match (it.next(), it.next()) {
            (Some(Ok(x)), Some(Ok(y))) if x.is_finite() && y.is_finite() => {
                out.push(Point::new(place.centre.x + x, place.centre.y + y));
            }
            _ => return Vec::new(),
        }
    }
    out
}

/// Where a reference map lies in the lab: its middle character is the start cell's centre, one
/// character per lab unit.
struct Placement {
    centre: Point,
    width: i64,
    height: i64,
}

impl Placement {
    fn of(reference: &CourseReference) -> Self {
        let (cx, cy) = reference.start_cell;
        Self {
            centre: Point::new(cx as f64 * 2.0 + 1.0, cy as f64 * 2.0 + 1.0),
            width: reference.map.width() as i64,
            height: reference.map.height() as i64,
        }
    }

    /// The lab position of the character in text row `row` (0 = top), column `col`.
    fn char_centre(&self, row: i64, col: i64) -> Point {
        let ly = self.height - 1 - row;
        Point::new(
            self.centre.x + (col - self.width / 2) as f64,
            self.centre.y + (ly - self.height / 2) as f64,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rato_types::{Lab, Wall};

    /// A 3 × 1 cell lab (6 × 2 units) with a wall between cells 1 and 2.
    fn lab() -> Lab {
        let mut lab = Lab {
            width: 6.0,
            height: 2.0,
            ..Lab::default()
        };
        lab.walls.push(Wall {
            height: 0.5,
            corners: vec![
                Point::new(3.9, 0.0),
                Point::new(4.1, 0.0),
                Point::new(4.1, 2.0),
                Point::new(3.9, 2.0),
            ],
        });
        lab
    }

    fn reference() -> CourseReference {
        CourseReference::for_mode(2, &lab(), Point::new(1.0, 1.0)).unwrap()
    }

    #[test]
    fn reference_characters_sit_on_their_lab_squares() {
        let r = reference();
        let v = course_view(&r, None);
        // The start cell's centre (1, 1) holds the I; the wall east of cell 1 is at x = 4.
        let at = |ch: u8| {
            v.reference
                .iter()
                .filter(|c| c.ch == ch)
                .map(|c| (c.at.x, c.at.y))
                .collect::<Vec<_>>()
        };
        assert_eq!(at(b'I'), vec![(1.0, 1.0)]);
        assert!(at(b'|').contains(&(4.0, 1.0)), "{:?}", at(b'|'));
        assert!(at(b'X').contains(&(3.0, 1.0)));
        assert!(!at(b'X').contains(&(5.0, 1.0)), "cell 2 is walled off");
        assert!(v.agent.is_empty() && v.path.is_empty());
    }

    #[test]
    fn the_agents_map_is_aligned_at_the_best_shift_and_its_errors_marked() {
        let r = reference();
        let text = r.text();
        // The reference shifted one column right, and one wrong wall character.
        let mut agent: Vec<Vec<u8>> = text
            .lines()
            .map(|l| {
                let mut row = vec![b' '];
                row.extend_from_slice(&l.as_bytes()[..l.len() - 1]);
                row
            })
            .collect();
        let mid = agent.len() / 2;
        let at = agent[mid].iter().position(|&c| c == b'I').unwrap();
        agent[mid][at - 2] = b'|';
        let agent: String = agent
            .into_iter()
            .map(|r| String::from_utf8(r).unwrap() + "\n")
            .collect();
        let v = course_view(&r, Some(&agent));
        let wrong: Vec<_> = v.agent.iter().filter(|c| c.mismatch).collect();
        assert_eq!(wrong.len(), 1, "{wrong:?}");
        assert_eq!((wrong[0].at.x, wrong[0].at.y), (-1.0, 1.0));
        let start = v.agent.iter().find(|c| c.ch == b'I').unwrap();
        assert_eq!(
            (start.at.x, start.at.y),
            (1.0, 1.0),
            "laid on the reference"
        );
    }

    #[test]
    fn a_path_file_is_placed_from_the_start_cell_and_a_bad_one_dropped() {
        let r = CourseReference::for_mode(3, &lab(), Point::new(1.2, 0.9)).unwrap();
        let v = course_view(&r, Some("0 0\n2 0\n0 0\n"));
        assert_eq!(
            v.path,
            vec![
                Point::new(1.0, 1.0),
                Point::new(3.0, 1.0),
                Point::new(1.0, 1.0)
            ]
        );
        assert!(course_view(&r, Some("0 0\nx\n")).path.is_empty());
        assert!(course_view(&reference(), Some("not a map"))
            .agent
            .is_empty());
    }
}
