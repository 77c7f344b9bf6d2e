//! The agent's own `mapping.out` (C2, spec §9.4), read off its occupancy grid — never the
//! simulator's: a maze cell (i, j) (centre at (i, j) · square in the agent frame, the start
//! cell at (0, 0)) goes to column `w/2 + 2i`, row `h/2 + 2j` (row 0 at the bottom); the
//! boundary between two cells is open, a wall or unknown from the grid cells of its slot;
//! from the start, every cell reached over open boundaries is `X` with its open gaps, the
//! walls round a reached cell are `|` / `-`, unknown stays a space, corner posts are spaces
//! and the start is `I` — the rules of the official reference writer.

use rato_types::{CellState, Point};

use crate::occupancy::OccupancyGrid;

/// What the grid says about the boundary between two neighbouring maze cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// Seen free across.
    Open,
    /// A wall.
    Wall,
    /// Not seen well enough.
    Unknown,
}

/// A character map in the `mapping.out` layout, row 0 at the bottom.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct AgentMap {
    /// Columns.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// `width × height` characters, row-major from the bottom row.
    pub chars: Vec<u8>,
}

impl AgentMap {
    fn blank(width: usize, height: usize) -> Self {
        Self {
            width,
            height,
            chars: vec![b' '; width * height],
        }
    }

    /// The character at column `lx`, row `ly` (0 = bottom), `None` outside.
    pub fn get(&self, lx: i64, ly: i64) -> Option<u8> {
        let (x, y) = (usize::try_from(lx).ok()?, usize::try_from(ly).ok()?);
        (x < self.width && y < self.height).then(|| self.chars[y * self.width + x])
    }

    fn set(&mut self, lx: i64, ly: i64, c: u8) {
        if let (Ok(x), Ok(y)) = (usize::try_from(lx), usize::try_from(ly)) {
            if x < self.width && y < self.height {
                self.chars[y * self.width + x] = c;
            }
        }
    }

    /// The centre column and row (the start cell).
    pub fn centre(&self) -> (i64, i64) {
        (self.width as i64 / 2, self.height as i64 / 2)
    }

    /// Column and row of maze cell (`i`, `j`) relative to the start.
    pub fn cell_char(&self, i: i64, j: i64) -> (i64, i64) {
        let (cx, cy) = self.centre();
        (cx + 2 * i, cy + 2 * j)
    }

    /// The file text: top row first, one `\n`-terminated line a row.
    pub fn text(&self) -> String {
        let mut s = String::with_capacity((self.width + 1) * self.height);
        for ly in (0..self.height).rev() {
            let row = &self.chars[ly * self.width..(ly + 1) * self.width];
            s.extend(row.iter().map(|&c| char::from(c)));
            s.push('\n');
        }
        s
    }
}

/// The boundary between cell (`i`, `j`) and its neighbour (`i + di`, `j + dj`) (one of the
/// four axis steps), from the 8 grid cells astride the boundary line within half a unit of
/// the line joining the centres (the posts' wall arcs at the ends of a gap stay mostly out):
/// no WALL and at least three GROUND cells among the middle four make it open (a post's arc
/// may still reach the ends); else three WALL cells make a wall (a wall face seen from one
/// side is a row of four); anything else is unknown.
pub fn side(grid: &OccupancyGrid, square: f64, i: i64, j: i64, di: i64, dj: i64) -> Side {
    let mid = Point::new(
        (i as f64 + di as f64 / 2.0) * square,
        (j as f64 + dj as f64 / 2.0) * square,
    );
    let (mut walls, mut middle_walls, mut middle_ground) = (0, 0, 0);
    for along in [-0.375, -0.125, 0.125, 0.375] {
        for across in [-0.125, 0.125] {
            let q = if di != 0 {
                Point::new(mid.x + across, mid.y + along)
            } else {
                Point::new(mid.x + along, mid.y + across)
            };
            let state = grid.index_of(q).map(|k| grid.state(k));
            let middle = f64::abs(along) < 0.25;
            match state {
                Some(CellState::Wall) => {
                    walls += 1;
                    middle_walls += u32::from(middle);
                }
                Some(CellState::Ground) => middle_ground += u32::from(middle),
                _ => {}
            }
        }
    }
    if middle_walls == 0 && middle_ground >= 3 {
        Side::Open
    } else if walls >= 3 {
        Side::Wall
    } else {
        Side::Unknown
    }
}

/// The agent's map of `width` × `height` characters (55 × 27 for the course labs) from its
/// grid, maze cells of side `square` centred on the start.
pub fn agent_map(grid: &OccupancyGrid, square: f64, width: usize, height: usize) -> AgentMap {
    let mut map = AgentMap::blank(width, height);
    let (cx, cy) = map.centre();
    // Cells that fit: the centre ±(half − 1)/2.
    let (ri, rj) = ((cx - 1) / 2, (cy - 1) / 2);
    let fits = |i: i64, j: i64| i.abs() <= ri && j.abs() <= rj;
    let n = ((2 * ri + 1) * (2 * rj + 1)) as usize;
    let slot = |i: i64, j: i64| ((j + rj) * (2 * ri + 1) + (i + ri)) as usize;
    let mut reached = vec![false; n];
    let mut queue = std::collections::VecDeque::new();
    reached[slot(0, 0)] = true;
    queue.push_back((0i64, 0i64));
    while let Some((i, j)) = queue.pop_front() {
        let (lx, ly) = map.cell_char(i, j);
        map.set(lx, ly, b'X');
        for (di, dj) in [(1, 0), (-1, 0), (0, -1), (0, 1)] {
            let (gx, gy) = (lx + di, ly + dj);
            match side(grid, square, i, j, di, dj) {
                Side::Wall => {
                    let c = if di != 0 { b'|' } else { b'-' };
                    if map.get(gx, gy) != Some(b'X') {
                        map.set(gx, gy, c);
                    }
                }
                Side::Open => {
                    map.set(gx, gy, b'X');
                    let (ni, nj) = (i + di, j + dj);
                    if fits(ni, nj) && !reached[slot(ni, nj)] {
                        reached[slot(ni, nj)] = true;
                        queue.push_back((ni, nj));
                    }
                }
                Side::Unknown => {}
            }
        }
    }
    map.set(cx, cy, b'I');
    map
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A grid of 0.25-unit cells from an ASCII picture of maze cells, each character one grid
    /// cell: `#` WALL, `.` GROUND, `?` UNKNOWN.
    fn grid(rows: &[&str], origin: Point) -> OccupancyGrid {
        let (w, h) = (rows[0].len(), rows.len());
        let mut g = OccupancyGrid::new(w, h, 0.25, origin, 0.15);
        for (r, row) in rows.iter().enumerate() {
            for (x, c) in row.bytes().enumerate() {
                let s = match c {
                    b'#' => CellState::Wall,
                    b'.' => CellState::Ground,
                    _ => CellState::Unknown,
                };
                g.set_state((h - 1 - r) * w + x, s);
            }
        }
        g
    }

    #[test]
    fn a_two_cell_corridor_maps_to_x_gaps_and_walls() {
        // Two maze cells side by side (16 × 8 grid cells of 0.25), walls all round, start in
        // the left one at (0, 0): the picture spans x −1..3, y −1..1.
        let mut rows = vec!["################"];
        rows.extend(std::iter::repeat_n("#..............#", 6));
        rows.push("################");
        let g = grid(&rows, Point::new(-1.0, -1.0));
        let m = agent_map(&g, 2.0, 11, 7);
        let text = m.text();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 7);
        assert_eq!(lines[2], "     - -   ");
        assert_eq!(lines[3], "    |IXX|  ");
        assert_eq!(lines[4], "     - -   ");
        assert!(lines.iter().all(|l| l.len() == 11));
    }

    #[test]
    fn an_unseen_neighbour_stays_blank() {
        let mut rows = vec!["????????????????"];
        rows.extend(std::iter::repeat_n("#.......????????", 6));
        rows.push("????????????????");
        let g = grid(&rows, Point::new(-1.0, -1.0));
        let m = agent_map(&g, 2.0, 11, 7);
        let lines: Vec<String> = m.text().lines().map(str::to_string).collect();
        assert_eq!(lines[3], "    |I     ");
    }
}
