//! A coloured triangle list in clip space, plus the primitive shapes the scene is made of
//! (polygons, discs, rings, wedges, thick polylines), all specified in lab units.

use rato_types::Point;

use crate::palette::Rgba;
use crate::triangulate::triangulate;
use crate::view::LabView;

/// One vertex as the GPU reads it: clip-space position and sRGB colour (straight alpha).
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C)]
pub struct Vertex {
    /// Clip-space x, y.
    pub pos: [f32; 2],
    /// sRGB colour, straight alpha, 0..=1.
    pub color: [f32; 4],
}

impl Vertex {
    /// Size of one vertex in bytes.
    pub const SIZE: usize = 24;

    fn write(&self, out: &mut Vec<u8>) {
        for f in self.pos.iter().chain(self.color.iter()) {
            out.extend_from_slice(&f.to_le_bytes());
        }
    }
}

/// A triangle list being built for one [`LabView`]. Later triangles paint over earlier ones.
#[derive(Debug, Clone)]
pub struct Mesh {
    view: LabView,
    /// Vertex data as the GPU reads it: 6 little-endian f32 per vertex, 3 vertices a triangle.
    bytes: Vec<u8>,
    /// Clip-space corners of each triangle.
    clip: Vec<[[f32; 2]; 3]>,
    /// Colour of each triangle (kept for inspection and tests).
    colors: Vec<Rgba>,
    /// What the target is cleared to before the triangles are drawn.
    clear: Rgba,
}

/// Most segments used for a full circle (large discs such as the robot body).
pub const CIRCLE_SEGMENTS: usize = 32;
/// Fewest segments used for a full circle (line joints a few pixels wide).
pub const MIN_CIRCLE_SEGMENTS: usize = 8;
/// Longest chord of a tessellated circle, in device pixels: smaller circles get fewer segments
/// (a 3-px joint disc of a path needs 8, not 32), which keeps long polylines cheap to draw.
pub const MAX_CHORD_PX: f64 = 3.0;

impl Mesh {
    /// An empty mesh for `view`, drawn over a target cleared to `clear`.
    pub fn new(view: LabView, clear: Rgba) -> Self {
        Self {
            view,
            bytes: Vec::new(),
            clip: Vec::new(),
            colors: Vec::new(),
            clear,
        }
    }

    /// Appends `other`'s triangles (built for the same view) over this mesh's; the clear colour
    /// stays this mesh's.
    pub fn append(&mut self, other: &Mesh) {
        self.bytes.extend_from_slice(&other.bytes);
        self.clip.extend_from_slice(&other.clip);
        self.colors.extend_from_slice(&other.colors);
    }

    /// The colour the target is cleared to before the triangles are drawn.
    pub fn clear_color(&self) -> Rgba {
        self.clear
    }

    /// The transform this mesh was built for.
    pub fn view(&self) -> &LabView {
        &self.view
    }

    /// The vertices, three per triangle.
    pub fn vertices(&self) -> Vec<Vertex> {
        self.clip
            .iter()
            .zip(&self.colors)
            .flat_map(|(t, c)| {
                t.map(|pos| Vertex {
                    pos,
                    color: c.to_f32(),
                })
            })
            .collect()
    }

    /// Number of vertices (three per triangle).
    pub fn vertex_count(&self) -> usize {
        3 * self.clip.len()
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.clip.len()
    }

    /// The vertices as little-endian bytes, ready for a vertex buffer.
    pub fn bytes(&self) -> &[u8] {
        &self.bytes
    }

    /// The colour of the topmost triangle covering lab point `p` (no blending), if any: what a
    /// test expects to see there when that triangle is opaque.
    pub fn topmost_at(&self, p: Point) -> Option<Rgba> {
        let q = self.view.to_clip(p);
        self.clip
            .iter()
            .zip(&self.colors)
            .rev()
            .find(|(t, _)| covers(t, q))
            .map(|(_, c)| *c)
    }

    /// What is seen at lab point `p` when the topmost triangle there is opaque: its colour, or
    /// the clear colour where no triangle covers `p`.
    pub fn color_at(&self, p: Point) -> Rgba {
        self.topmost_at(p).unwrap_or(self.clear)
    }

    /// One triangle.
    pub fn triangle(&mut self, a: Point, b: Point, c: Point, color: Rgba) {
        if color.0[3] == 0 {
            return;
        }
        let col = color.to_f32();
        let tri = [
            self.view.to_clip(a),
            self.view.to_clip(b),
            self.view.to_clip(c),
        ];
        for pos in tri {
            Vertex { pos, color: col }.write(&mut self.bytes);
        }
        self.clip.push(tri);
        self.colors.push(color);
    }

    /// An axis-aligned rectangle from `min` to `max`.
    pub fn rect(&mut self, min: Point, max: Point, color: Rgba) {
        let (a, b) = (Point::new(max.x, min.y), Point::new(min.x, max.y));
        self.triangle(min, a, max, color);
        self.triangle(min, max, b, color);
    }

    /// A filled simple polygon (any orientation, convex or concave).
    pub fn polygon(&mut self, corners: &[Point], color: Rgba) {
        for [i, j, k] in triangulate(corners) {
            self.triangle(corners[i], corners[j], corners[k], color);
        }
    }

    /// A filled disc.
    pub fn disc(&mut self, c: Point, r: f64, color: Rgba) {
        self.wedge(c, r, 0.0, std::f64::consts::TAU, color);
    }

    /// Segments of a full circle of radius `r` (lab units) at this mesh's scale:
    /// [`MIN_CIRCLE_SEGMENTS`]..=[`CIRCLE_SEGMENTS`], chords at most [`MAX_CHORD_PX`] long.
    pub fn circle_segments(&self, r: f64) -> usize {
        let chords = std::f64::consts::TAU * r.abs() * self.view.scale / MAX_CHORD_PX;
        if chords.is_finite() {
            (chords.ceil() as usize).clamp(MIN_CIRCLE_SEGMENTS, CIRCLE_SEGMENTS)
        } else {
            CIRCLE_SEGMENTS
        }
    }

    /// A filled circular sector from angle `from` spanning `span` radians (CCW, lab frame).
    pub fn wedge(&mut self, c: Point, r: f64, from: f64, span: f64, color: Rgba) {
        let full = self.circle_segments(r) as f64;
        let n = ((full * span.abs() / std::f64::consts::TAU).ceil() as usize).max(2);
        let at = |i: usize| {
            let a = from + span * i as f64 / n as f64;
            Point::new(c.x + r * a.cos(), c.y + r * a.sin())
        };
        for i in 0..n {
            self.triangle(c, at(i), at(i + 1), color);
        }
    }

    /// A circle outline of radius `r` (centre of the stroke) and stroke `width`, in lab units.
    pub fn ring(&mut self, c: Point, r: f64, width: f64, color: Rgba) {
        let (ri, ro) = ((r - width / 2.0).max(0.0), r + width / 2.0);
        let n = self.circle_segments(ro);
        let at = |i: usize, rr: f64| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            Point::new(c.x + rr * a.cos(), c.y + rr * a.sin())
        };
        for i in 0..n {
            let (a, b, cc, d) = (at(i, ri), at(i, ro), at(i + 1, ro), at(i + 1, ri));
            self.triangle(a, b, cc, color);
            self.triangle(a, cc, d, color);
        }
    }

    /// A straight segment of `width` lab units with square ends.
    pub fn segment(&mut self, a: Point, b: Point, width: f64, color: Rgba) {
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        let len = (dx * dx + dy * dy).sqrt();
        if len < 1e-12 {
            return;
        }
        let (nx, ny) = (-dy / len * width / 2.0, dx / len * width / 2.0);
        let (ux, uy) = (dx / len * width / 2.0, dy / len * width / 2.0);
        let p = |q: Point, s: f64, e: f64| Point::new(q.x + s * nx + e * ux, q.y + s * ny + e * uy);
        let (p0, p1, p2, p3) = (
            p(a, 1.0, -1.0),
            p(a, -1.0, -1.0),
            p(b, -1.0, 1.0),
            p(b, 1.0, 1.0),
        );
        self.triangle(p0, p1, p2, color);
        self.triangle(p0, p2, p3, color);
    }

    /// A polyline of `width` lab units; joints are covered by small discs so turns look solid.
    pub fn polyline(&mut self, pts: &[Point], width: f64, color: Rgba) {
        for w in pts.windows(2) {
            self.segment(w[0], w[1], width, color);
        }
        if color.0[3] == 255 {
            for p in pts.iter().skip(1).take(pts.len().saturating_sub(2)) {
                self.disc(*p, width / 2.0, color);
            }
        }
    }

    /// A dashed polyline: dashes of `dash` lab units with gaps of `gap`, the pattern running on
    /// across the corners (at most `MAX_DASHES` dashes; beyond that the rest is solid).
    pub fn dashed(&mut self, pts: &[Point], width: f64, dash: f64, gap: f64, color: Rgba) {
        const MAX_DASHES: usize = 20_000;
        if !(dash > 1e-9 && gap > 1e-9) {
            return self.polyline(pts, width, color);
        }
        let mut on = true; // drawing a dash (else in a gap)
        let mut left = dash; // length left in the current dash or gap
        let mut dashes = 0;
        for w in pts.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len = a.distance(b);
            if len.is_nan() || len <= 1e-12 {
                continue;
            }
            let at = |d: f64| Point::new(a.x + (b.x - a.x) * d / len, a.y + (b.y - a.y) * d / len);
            let mut d = 0.0;
            while d < len {
                if dashes >= MAX_DASHES {
                    self.segment(at(d), b, width, color);
                    break;
                }
                let step = left.min(len - d);
                if on {
                    self.segment(at(d), at(d + step), width, color);
                }
                d += step;
                left -= step;
                if left <= 1e-12 {
                    on = !on;
                    left = if on { dash } else { gap };
                    dashes += usize::from(on);
                }
            }
        }
    }
}

fn covers(t: &[[f32; 2]; 3], p: [f32; 2]) -> bool {
    let cr =
        |o: [f32; 2], a: [f32; 2]| (a[0] - o[0]) * (p[1] - o[1]) - (a[1] - o[1]) * (p[0] - o[0]);
    let (d0, d1, d2) = (cr(t[0], t[1]), cr(t[1], t[2]), cr(t[2], t[0]));
    let neg = d0 < 0.0 || d1 < 0.0 || d2 < 0.0;
    let pos = d0 > 0.0 || d1 > 0.0 || d2 > 0.0;
    !(neg && pos)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::view::Viewport;

    fn mesh() -> Mesh {
        Mesh::new(
            LabView::fit(Viewport::new(100, 100, 1.0), 10.0, 10.0),
            Rgba::rgb(0, 0, 0),
        )
    }

    #[test]
    fn later_shapes_paint_over_earlier_ones() {
        let mut m = mesh();
        let (red, blue) = (Rgba::rgb(255, 0, 0), Rgba::rgb(0, 0, 255));
        m.rect(Point::new(0.0, 0.0), Point::new(10.0, 10.0), red);
        m.disc(Point::new(5.0, 5.0), 1.0, blue);
        assert_eq!(m.topmost_at(Point::new(5.0, 5.0)), Some(blue));
        assert_eq!(m.topmost_at(Point::new(1.0, 1.0)), Some(red));
        assert_eq!(m.topmost_at(Point::new(-1.0, 1.0)), None);
        assert_eq!(m.vertices().len(), 3 * m.triangle_count());
        assert_eq!(m.bytes().len(), m.vertex_count() * Vertex::SIZE);
    }

    #[test]
    fn ring_and_segment_cover_only_their_stroke() {
        let mut m = mesh();
        let c = Rgba::rgb(1, 2, 3);
        m.ring(Point::new(5.0, 5.0), 2.0, 0.2, c);
        assert_eq!(m.topmost_at(Point::new(7.0, 5.0)), Some(c));
        assert_eq!(m.topmost_at(Point::new(5.0, 5.0)), None);
        let mut m = mesh();
        m.segment(Point::new(1.0, 1.0), Point::new(9.0, 1.0), 0.5, c);
        assert_eq!(m.topmost_at(Point::new(5.0, 1.2)), Some(c));
        assert_eq!(m.topmost_at(Point::new(5.0, 1.3)), None);
    }

    #[test]
    fn small_circles_get_fewer_segments() {
        // 100 px for 10 units: 10 device px per unit.
        let m = mesh();
        assert_eq!(m.circle_segments(0.1), MIN_CIRCLE_SEGMENTS, "a 1-px joint");
        assert_eq!(m.circle_segments(100.0), CIRCLE_SEGMENTS, "a huge disc");
        let mid = m.circle_segments(1.0);
        assert!(
            (MIN_CIRCLE_SEGMENTS..CIRCLE_SEGMENTS).contains(&mid),
            "{mid}"
        );
        let mut d = mesh();
        d.disc(Point::new(5.0, 5.0), 0.1, Rgba::rgb(1, 1, 1));
        assert_eq!(d.triangle_count(), MIN_CIRCLE_SEGMENTS);
    }

    #[test]
    fn transparent_shapes_are_skipped() {
        let mut m = mesh();
        m.disc(Point::new(1.0, 1.0), 1.0, Rgba::rgb(1, 1, 1).with_alpha(0));
        assert_eq!(m.triangle_count(), 0);
    }
}
