//! The course challenge layers (scoring modes 2 and 3, [`CourseView`]): the reference map as a
//! faint layer — reachable characters as a tint, walls as bars, the start and the targets as
//! rings — and the agent's own map laid on it at the scorer's best shift, drawn thinner in
//! ink, every character that differs from the reference drawn in the mismatch colour inside a
//! square; or the agent's path file (mode 3) as a line through its points.

use rato_types::{CourseChar, CourseView, Point};

use crate::layers::Layers;
use crate::mesh::Mesh;
use crate::palette::{self, Rgba};

/// A wall character spans its maze cell's side: 2 units (the corner posts are not characters).
const WALL_LENGTH: f64 = 2.0;

/// Draws the course layers `layers` shows; `px` is one CSS pixel in lab units.
pub fn draw(m: &mut Mesh, view: &CourseView, layers: Layers, px: f64) {
    if layers.has(Layers::COURSE_REFERENCE) {
        for c in &view.reference {
            reference_char(m, c);
        }
    }
    if layers.has(Layers::COURSE_AGENT) {
        for c in &view.agent {
            agent_char(m, c, px);
        }
        if view.path.len() > 1 {
            m.polyline(&view.path, 2.5 * px, palette::COURSE_AGENT);
        }
        for p in &view.path {
            m.disc(*p, 0.15, palette::COURSE_AGENT);
        }
    }
}

fn reference_char(m: &mut Mesh, c: &CourseChar) {
    let p = c.at;
    match c.ch {
        b'X' => square(m, p, 0.5, palette::COURSE_REFERENCE_FREE),
        b'|' => bar(m, p, true, 0.3, WALL_LENGTH, palette::COURSE_REFERENCE),
        b'-' => bar(m, p, false, 0.3, WALL_LENGTH, palette::COURSE_REFERENCE),
        // The start `I` and the target digits.
        _ => {
            square(m, p, 0.5, palette::COURSE_REFERENCE_FREE);
            m.ring(p, 0.7, 0.15, palette::COURSE_REFERENCE);
        }
    }
}

fn agent_char(m: &mut Mesh, c: &CourseChar, px: f64) {
    let (p, color) = if c.mismatch {
        (c.at, palette::COURSE_MISMATCH)
    } else {
        (c.at, palette::COURSE_AGENT)
    };
    match c.ch {
        b'X' => square(m, p, 0.12, color),
        b'|' => bar(m, p, true, 0.12, WALL_LENGTH * 0.8, color),
        b'-' => bar(m, p, false, 0.12, WALL_LENGTH * 0.8, color),
        _ => m.ring(p, 0.45, 2.0 * px, color),
    }
    if c.mismatch {
        outline(m, p, 0.5, 2.0 * px, palette::COURSE_MISMATCH);
    }
}

/// A square of half side `half` around `p`.
fn square(m: &mut Mesh, p: Point, half: f64, color: Rgba) {
    m.rect(
        Point::new(p.x - half, p.y - half),
        Point::new(p.x + half, p.y + half),
        color,
    );
}

/// A wall bar through `p`: vertical (`|`) or horizontal (`-`), `width` across, `length` along.
fn bar(m: &mut Mesh, p: Point, vertical: bool, width: f64, length: f64, color: Rgba) {
    let (hx, hy) = if vertical {
        (width / 2.0, length / 2.0)
    } else {
        (length / 2.0, width / 2.0)
    };
    m.rect(
        Point::new(p.x - hx, p.y - hy),
        Point::new(p.x + hx, p.y + hy),
        color,
    );
}

/// The outline of the square of half side `half` around `p`, `width` thick.
fn outline(m: &mut Mesh, p: Point, half: f64, width: f64, color: Rgba) {
    let c = [
        Point::new(p.x - half, p.y - half),
        Point::new(p.x + half, p.y - half),
        Point::new(p.x + half, p.y + half),
        Point::new(p.x - half, p.y + half),
    ];
    for i in 0..4 {
        m.segment(c[i], c[(i + 1) % 4], width, color);
    }
}
