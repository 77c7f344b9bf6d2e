//! A compact, exact text encoding of an [`EditMaze`] for share links (the URL fragment).
//!
//! Layout (then base64url without padding): version byte 1; name (varint length + UTF-8);
//! width, height; the lattice's interior segments as bits (horizontal then vertical, in
//! [`Lattice::edges`] order, LSB first); targets (x, y, radius), beacons (x, y, height), starts
//! (x, y, heading), extra walls (height, corners) — each list with a varint count. Numbers are
//! zig-zag varints of value × 1000 when that is exact, else a marker and the 8 bytes of the
//! `f64`, so decoding gives back the identical maze. A 16 × 16 maze takes about 140 characters.

use rato_types::{Beacon, GridPosition, Point, Target, Wall, MAZE_CELL_SIZE};

use super::lattice::Lattice;
use super::maze::EditMaze;

const VERSION: u8 = 1;
const B64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";

/// Why a share code could not be read: where and what.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("share link, byte {at}: {what}")]
pub struct ShareError {
    /// Byte offset in the decoded data (or character offset for bad base64).
    pub at: usize,
    /// What is wrong.
    pub what: String,
}

/// Encodes a maze as a base64url share code.
pub fn encode(m: &EditMaze) -> String {
    let mut w = Vec::with_capacity(128);
    w.push(VERSION);
    varint(&mut w, m.name.len() as u64);
    w.extend_from_slice(m.name.as_bytes());
    num(&mut w, m.width);
    num(&mut w, m.height);
    let mut bits = 0u8;
    let mut n = 0;
    for e in m.lattice.edges() {
        bits |= (m.lattice.wall(e) as u8) << (n % 8);
        n += 1;
        if n % 8 == 0 {
            w.push(bits);
            bits = 0;
        }
    }
    if n % 8 != 0 {
        w.push(bits);
    }
    list(&mut w, &m.targets, |w, t| {
        [t.center.x, t.center.y, t.radius]
            .iter()
            .for_each(|&v| num(w, v))
    });
    list(&mut w, &m.beacons, |w, b| {
        [b.position.x, b.position.y, b.height]
            .iter()
            .for_each(|&v| num(w, v))
    });
    list(&mut w, &m.starts, |w, s| {
        [s.position.x, s.position.y, s.heading_deg]
            .iter()
            .for_each(|&v| num(w, v))
    });
    list(&mut w, &m.extra_walls, |w, wall| {
        num(w, wall.height);
        list(w, &wall.corners, |w, c| {
            num(w, c.x);
            num(w, c.y)
        });
    });
    base64(&w)
}

/// Decodes a share code made by [`encode`].
pub fn decode(code: &str) -> Result<EditMaze, ShareError> {
    let bytes = unbase64(code.trim())?;
    let mut r = Reader {
        bytes: &bytes,
        at: 0,
    };
    let v = r.byte()?;
    if v != VERSION {
        return Err(r.err(format!(
            "unknown version {v} (this RatoLab reads version {VERSION})"
        )));
    }
    let len = r.count(1)?;
    let name = String::from_utf8(r.take(len)?.to_vec())
        .map_err(|_| r.err("the name is not UTF-8".into()))?;
    let (width, height) = (r.num()?, r.num()?);
    if !(width.is_finite() && height.is_finite() && width > 0.0 && height > 0.0) {
        return Err(r.err(format!("bad lab size {width} × {height}")));
    }
    let cells = |v: f64| (v / MAZE_CELL_SIZE + 1e-9).floor() as usize;
    let mut lattice = Lattice::new(cells(width), cells(height));
    let edges: Vec<_> = lattice.edges().collect();
    let packed = r.take(edges.len().div_ceil(8))?.to_vec();
    for (k, e) in edges.into_iter().enumerate() {
        lattice.set(e, packed[k / 8] >> (k % 8) & 1 == 1);
    }
    let targets = r.list(3, |r| {
        Ok(Target {
            center: Point::new(r.num()?, r.num()?),
            radius: r.num()?,
        })
    })?;
    let beacons = r.list(3, |r| {
        Ok(Beacon {
            position: Point::new(r.num()?, r.num()?),
            height: r.num()?,
        })
    })?;
    let starts = r.list(3, |r| {
        Ok(GridPosition {
            position: Point::new(r.num()?, r.num()?),
            heading_deg: r.num()?,
        })
    })?;
    let extra_walls = r.list(2, |r| {
        let height = r.num()?;
        let corners = r.list(2, |r| Ok(Point::new(r.num()?, r.num()?)))?;
        Ok(Wall { height, corners })
    })?;
    if r.at != bytes.len() {
        return Err(r.err(format!("{} unexpected trailing bytes", bytes.len() - r.at)));
    }
    Ok(EditMaze {
        name,
        width,
        height,
        lattice,
        extra_walls,
        targets,
        beacons,
        starts,
    })
}

fn varint(w: &mut Vec<u8>, mut v: u64) {
    while v >= 0x80 {
        w.push((v as u8) | 0x80);
        v >>= 7;
    }
    w.push(v as u8);
}

fn num(w: &mut Vec<u8>, v: f64) {
    let milli = (v * 1000.0).round();
    if milli.abs() < 2f64.powi(52) && milli / 1000.0 == v && !(v == 0.0 && v.is_sign_negative()) {
        let n = milli as i64;
        varint(w, ((n << 1) ^ (n >> 63)) as u64 * 2);
    } else {
        w.push(1);
        w.extend_from_slice(&v.to_bits().to_le_bytes());
    }
}

fn list<T>(w: &mut Vec<u8>, items: &[T], mut each: impl FnMut(&mut Vec<u8>, &T)) {
    varint(w, items.len() as u64);
    for it in items {
        each(w, it);
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn err(&self, what: String) -> ShareError {
        ShareError { at: self.at, what }
    }
    fn byte(&mut self) -> Result<u8, ShareError> {
        let b = *self
            .bytes
            .get(self.at)
            .ok_or_else(|| self.err("the code is cut short".into()))?;
        self.at += 1;
        Ok(b)
    }
    fn take(&mut self, n: usize) -> Result<&[u8], ShareError> {
        if self.bytes.len() - self.at < n {
            return Err(self.err("the code is cut short".into()));
        }
        self.at += n;
        Ok(&self.bytes[self.at - n..self.at])
    }
    fn varint(&mut self) -> Result<u64, ShareError> {
        let mut v = 0u64;
        for shift in (0..64).step_by(7) {
            let b = self.byte()?;
            v |= u64::from(b & 0x7f) << shift;
            if b & 0x80 == 0 {
                return Ok(v);
            }
        }
        Err(self.err("a number is too long".into()))
    }
    /// A count whose items take at least `min_bytes` each (bounds the allocation).
    fn count(&mut self, min_bytes: usize) -> Result<usize, ShareError> {
        let n = self.varint()?;
        if n.saturating_mul(min_bytes as u64) > (self.bytes.len() - self.at) as u64 {
            return Err(self.err(format!("a count of {n} is more than the code holds")));
        }
        Ok(n as usize)
    }
    fn num(&mut self) -> Result<f64, ShareError> {
        if self.bytes.get(self.at) == Some(&1) {
            self.at += 1;
            let raw: [u8; 8] = self
                .take(8)?
                .try_into()
                .map_err(|_| self.err("cut short".into()))?;
            return Ok(f64::from_bits(u64::from_le_bytes(raw)));
        }
        let z = self.varint()? / 2;
        let n = ((z >> 1) as i64) ^ -((z & 1) as i64);
        Ok(n as f64 / 1000.0)
    }
    fn list<T>(
        &mut self,
        min_bytes: usize,
        mut each: impl FnMut(&mut Self) -> Result<T, ShareError>,
    ) -> Result<Vec<T>, ShareError> {
        let n = self.count(min_bytes)?;
        (0..n).map(|_| each(self)).collect()
    }
}

fn base64(bytes: &[u8]) -> String {
    let mut s = String::with_capacity(bytes.len() * 4 / 3 + 3);
    for chunk in bytes.chunks(3) {
        let v = chunk
            .iter()
            .enumerate()
            .fold(0u32, |a, (k, &b)| a | u32::from(b) << (16 - 8 * k));
        for k in 0..=chunk.len() {
            s.push(B64[(v >> (18 - 6 * k) & 63) as usize] as char);
        }
    }
    s
}

fn unbase64(s: &str) -> Result<Vec<u8>, ShareError> {
    let mut out = Vec::with_capacity(s.len() * 3 / 4);
    let (mut acc, mut n) = (0u32, 0);
    for (at, c) in s.bytes().enumerate() {
        let v = B64.iter().position(|&b| b == c).ok_or_else(|| ShareError {
            at,
            what: format!("character {:?} is not base64url", c as char),
        })?;
        acc = acc << 6 | v as u32;
        n += 6;
        if n >= 8 {
            n -= 8;
            out.push((acc >> n) as u8);
        }
    }
    Ok(out)
}
