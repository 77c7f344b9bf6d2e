//! Scene building: a [`Frame`] becomes a [`Mesh`] (CPU only, unit-tested). Drawing order, bottom
//! to top: floor (the clear colour, or the map's most common cell colour) and the margin around
//! the lab, occupancy map, targets, starts, walls, border, course maps, trail, paths, user drawing, beacons, robots
//! (IR cones, ghost of the estimate, body, heading, collision flash).

use rato_types::{
    CellState, DrawShape, Frame, OccupancyView, PathKind, Point, Pose, RobotView, Wall,
    ROBOT_RADIUS,
};

use crate::layers::Layers;
use crate::mesh::Mesh;
use crate::palette::{self, Rgba};
use crate::simplify::simplify;
use crate::view::{LabView, Viewport};

/// Longest IR cone drawn, in lab units (a reading of 0 means "nothing in range").
pub const IR_MAX_RANGE: f64 = 2.5;
/// IR sensor half aperture, radians (CiberRato's IR sensors see ±30°).
pub const IR_HALF_APERTURE: f64 = std::f64::consts::PI / 6.0;
/// The ghost is drawn when the estimate is off by more than this (lab units).
pub const GHOST_MIN_OFFSET: f64 = 0.02;
/// … or its heading by more than this (radians).
pub const GHOST_MIN_HEADING: f64 = 0.01;

/// Builds the mesh of `frame` for `viewport` with `layers` shown. Never changes the frame.
///
/// It is the [`Parts`] of the frame appended bottom to top; a renderer that keeps the static
/// parts between frames ([`crate::cache::StaticCache`]) draws exactly the same triangles.
pub fn build(frame: &Frame, layers: Layers, viewport: Viewport) -> Mesh {
    let fixed = StaticParts::build(frame, layers, viewport);
    compose(&fixed, LiveParts::build(frame, layers, viewport))
}

/// The static and live parts appended bottom to top, in the renderer's drawing order.
pub(crate) fn compose(fixed: &StaticParts, live: LiveParts) -> Mesh {
    let mut m = live.under;
    m.append(&fixed.lab);
    m.append(&live.plans);
    m.append(&fixed.beacons);
    m.append(&live.robots);
    m
}

/// The parts of a frame that stay the same for a whole run (the lab and its starts), for one
/// viewport and walls setting: what a renderer may build and upload once.
#[derive(Debug, Clone)]
pub struct StaticParts {
    /// Targets, start markers, walls (when shown) and the border: over the map, under the paths.
    pub lab: Mesh,
    /// The beacons: over the paths and the user drawing, under the robots.
    pub beacons: Mesh,
}

impl StaticParts {
    /// The static parts of `frame` (only its `lab` and `starts` are read).
    pub fn build(frame: &Frame, layers: Layers, viewport: Viewport) -> Self {
        let view = LabView::fit(viewport, frame.lab.width, frame.lab.height);
        let (w, h) = (frame.lab.width.max(0.0), frame.lab.height.max(0.0));
        let px = |css: f64| view.units_for_css_px(css);
        let mut m = Mesh::new(view, palette::FLOOR);
        for t in &frame.lab.targets {
            m.disc(t.center, t.radius, palette::TARGET);
            m.ring(t.center, t.radius, px(1.5), palette::TARGET_RIM);
        }
        for s in &frame.starts {
            start_marker(&mut m, *s, px(1.5));
        }
        if layers.has(Layers::WALLS) {
            for wall in &frame.lab.walls {
                wall_shape(&mut m, wall);
            }
        }
        let corners = [
            Point::new(0.0, 0.0),
            Point::new(w, 0.0),
            Point::new(w, h),
            Point::new(0.0, h),
        ];
        for i in 0..4 {
            m.segment(corners[i], corners[(i + 1) % 4], px(2.0), palette::BORDER);
        }
        let mut beacons = Mesh::new(view, palette::FLOOR);
        for b in &frame.lab.beacons {
            beacons.disc(b.position, 0.25, palette::BEACON);
            beacons.ring(b.position, 0.4, px(1.5), palette::BEACON);
        }
        Self { lab: m, beacons }
    }
}

/// The parts of a frame that change from cycle to cycle.
#[derive(Debug, Clone)]
pub struct LiveParts {
    /// The margin around the lab, the occupancy map and the frontier heat; its clear colour is
    /// the frame's (the floor, or the map's most common cell colour).
    pub under: Mesh,
    /// The course maps (reference, the agent's), trails, paths, the goal marker and the user
    /// drawing.
    pub plans: Mesh,
    /// The robots (IR cones, estimate, body, heading, collision flash).
    pub robots: Mesh,
}

impl LiveParts {
    /// The changing parts of `frame`.
    pub fn build(frame: &Frame, layers: Layers, viewport: Viewport) -> Self {
        let view = LabView::fit(viewport, frame.lab.width, frame.lab.height);
        let (w, h) = (frame.lab.width.max(0.0), frame.lab.height.max(0.0));
        let px = |css: f64| view.units_for_css_px(css);
        // The lab's most common under-colour is the clear colour, and the margin around the lab is
        // drawn instead: every full-canvas layer costs a software rasterizer a few ms a frame.
        let map = frame
            .occupancy
            .as_ref()
            .filter(|occ| layers.has(Layers::OCCUPANCY) && covers_lab(occ, w, h))
            .map(|occ| (occ, dominant_state(occ)));
        let under = map.map_or(palette::FLOOR, |(_, state)| cell_color(state));
        let mut m = Mesh::new(view, under);
        margins(&mut m, w, h, palette::BACKGROUND);
        match map {
            Some((occ, state)) => occupancy(&mut m, occ, w, h, Some(state)),
            // A map that leaves part of the lab uncovered is drawn cell by cell on the floor.
            None => match &frame.occupancy {
                Some(occ) if layers.has(Layers::OCCUPANCY) => occupancy(&mut m, occ, w, h, None),
                _ => {}
            },
        }
        if layers.has(Layers::FRONTIER) {
            frontier_heat(&mut m, frame, w, h);
        }
        let mut p = Mesh::new(view, under);
        if let Some(course) = &frame.course {
            crate::course::draw(&mut p, course, layers, px(1.0));
        }
        if layers.has(Layers::TRAIL) {
            for r in &frame.robots {
                let trail = decimate(&r.trail, px(TRAIL_STEP_CSS_PX));
                p.polyline(
                    &simplify(&trail, px(SIMPLIFY_CSS_PX)),
                    px(2.0),
                    palette::TRAIL,
                );
            }
        }
        // Bottom to top, widest first, so paths that overlap show as nested bands; the shortest
        // path is dashed on top of them all.
        for kind in [
            PathKind::Unknown,
            PathKind::Known,
            PathKind::Return,
            PathKind::Exploration,
            PathKind::Shortest,
        ] {
            let style = path_style(kind);
            if !layers.has(style.bit) {
                continue;
            }
            for path in frame.paths.iter().filter(|path| path.kind == kind) {
                let pts = simplify(&path.points, px(SIMPLIFY_CSS_PX));
                match style.dash_css_px {
                    Some(d) => p.dashed(
                        &pts,
                        px(style.width_css_px),
                        px(d),
                        px(d * 0.8),
                        style.color,
                    ),
                    None => p.polyline(&pts, px(style.width_css_px), style.color),
                }
            }
        }
        if let Some(g) = frame.goal.filter(|_| layers.has(Layers::GOAL)) {
            goal_marker(&mut p, g, px(1.0));
        }
        if layers.has(Layers::DRAWING) {
            drawing(&mut p, &frame.drawing, px(2.5));
        }
        let mut robots = Mesh::new(view, under);
        for (i, r) in frame.robots.iter().enumerate() {
            robot(&mut robots, r, i == 0, layers, px(1.0));
        }
        Self {
            under: m,
            plans: p,
            robots,
        }
    }
}

/// Trail points closer than this (CSS pixels) to the last kept one are not drawn.
pub const TRAIL_STEP_CSS_PX: f64 = 2.0;
/// Trails and paths are simplified to within this many CSS pixels of their points before
/// drawing ([`simplify`]): a grid path of 1000 cells is drawn as its few dozen turns.
pub const SIMPLIFY_CSS_PX: f64 = 0.5;

/// The points of `pts` at least `min_step` apart (the first and last always kept): a trail of
/// thousands of cycles costs a few hundred segments at screen resolution.
pub fn decimate(pts: &[Point], min_step: f64) -> Vec<Point> {
    let mut out: Vec<Point> = Vec::with_capacity(pts.len().min(1024));
    for (i, p) in pts.iter().enumerate() {
        let keep = match out.last() {
            None => true,
            Some(q) => q.distance(*p) >= min_step || i + 1 == pts.len(),
        };
        if keep {
            out.push(*p);
        }
    }
    out
}

/// How a path kind is drawn: its layer bit, colour, line width and dash length (CSS px).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathStyle {
    /// The layer bit that shows it.
    pub bit: u32,
    /// Its colour.
    pub color: Rgba,
    /// Line width, CSS px.
    pub width_css_px: f64,
    /// Dash length, CSS px (the gap is 0.8 of it); `None` for a solid line.
    pub dash_css_px: Option<f64>,
}

/// The style of a path kind.
pub fn path_style(kind: PathKind) -> PathStyle {
    let (bit, color, width_css_px, dash_css_px) = match kind {
        PathKind::Exploration => (
            Layers::EXPLORATION_PATH,
            palette::PATH_EXPLORATION,
            2.5,
            None,
        ),
        PathKind::Known => (Layers::KNOWN_PATH, palette::PATH_KNOWN, 5.0, None),
        PathKind::Unknown => (Layers::UNKNOWN_PATH, palette::PATH_UNKNOWN, 8.0, None),
        PathKind::Return => (Layers::RETURN_PATH, palette::PATH_RETURN, 4.0, Some(9.0)),
        PathKind::Shortest => (
            Layers::SHORTEST_PATH,
            palette::PATH_SHORTEST,
            1.5,
            Some(5.0),
        ),
    };
    PathStyle {
        bit,
        color,
        width_css_px,
        dash_css_px,
    }
}

/// The agent's current goal: a ring with a cross, sized to a maze cell's core.
fn goal_marker(m: &mut Mesh, g: Point, px: f64) {
    let r = 0.45;
    m.ring(g, r, 2.5 * px, palette::GOAL);
    let arm = r + 6.0 * px;
    for (dx, dy) in [(1.0, 0.0), (0.0, 1.0)] {
        m.segment(
            Point::new(g.x - arm * dx, g.y - arm * dy),
            Point::new(g.x - (r - 0.15) * dx, g.y - (r - 0.15) * dy),
            2.0 * px,
            palette::GOAL,
        );
        m.segment(
            Point::new(g.x + (r - 0.15) * dx, g.y + (r - 0.15) * dy),
            Point::new(g.x + arm * dx, g.y + arm * dy),
            2.0 * px,
            palette::GOAL,
        );
    }
}

/// The colour an occupancy cell is drawn with: its translucent palette colour already
/// composited over the floor (the map lies on the floor only), so the map is drawn opaque and
/// the GPU does not blend the lab's largest layer.
pub fn cell_color(s: CellState) -> Rgba {
    let c = match s {
        CellState::Unknown => palette::MAP_UNKNOWN,
        CellState::Ground => palette::MAP_GROUND,
        CellState::Wall => palette::MAP_WALL,
    };
    c.over(palette::FLOOR)
}

/// Whether `occ` is well formed and its cells cover the whole `lab_w` × `lab_h` lab.
fn covers_lab(occ: &OccupancyView, lab_w: f64, lab_h: f64) -> bool {
    let cs = occ.cell_size;
    cs > 0.0
        && occ.cells.len() >= occ.width * occ.height
        && occ.origin.x <= 0.0
        && occ.origin.y <= 0.0
        && occ.origin.x + occ.width as f64 * cs >= lab_w
        && occ.origin.y + occ.height as f64 * cs >= lab_h
}

/// The state most cells of `occ` are in (ties: unknown, then ground, then wall).
pub fn dominant_state(occ: &OccupancyView) -> CellState {
    let mut n = [0usize; 3];
    for c in &occ.cells[..(occ.width * occ.height).min(occ.cells.len())] {
        n[match c {
            CellState::Unknown => 0,
            CellState::Ground => 1,
            CellState::Wall => 2,
        }] += 1;
    }
    if n[0] >= n[1] && n[0] >= n[2] {
        CellState::Unknown
    } else if n[1] >= n[2] {
        CellState::Ground
    } else {
        CellState::Wall
    }
}

/// The canvas around the lab (the viewport minus the lab rectangle) in `color`.
fn margins(m: &mut Mesh, lab_w: f64, lab_h: f64, color: Rgba) {
    let v = *m.view();
    let a = v.from_pixels(0.0, f64::from(v.viewport.height));
    let b = v.from_pixels(f64::from(v.viewport.width), 0.0);
    let (x0, y0, x1, y1) = (a.x.min(0.0), a.y.min(0.0), b.x.max(lab_w), b.y.max(lab_h));
    m.rect(Point::new(x0, y0), Point::new(0.0, y1), color);
    m.rect(Point::new(lab_w, y0), Point::new(x1, y1), color);
    m.rect(Point::new(0.0, y0), Point::new(lab_w, 0.0), color);
    m.rect(Point::new(0.0, lab_h), Point::new(lab_w, y1), color);
}

/// Occupancy cells clipped to the lab, one rectangle per run of equal cells in a row; cells in
/// state `skip` are left out (the clear colour already shows them).
fn occupancy(m: &mut Mesh, occ: &OccupancyView, lab_w: f64, lab_h: f64, skip: Option<CellState>) {
    if occ.cell_size <= 0.0 || occ.cells.len() < occ.width * occ.height {
        return;
    }
    let cs = occ.cell_size;
    for y in 0..occ.height {
        let row = &occ.cells[y * occ.width..(y + 1) * occ.width];
        let y0 = (occ.origin.y + y as f64 * cs).max(0.0);
        let y1 = (occ.origin.y + (y + 1) as f64 * cs).min(lab_h);
        if y1 <= y0 {
            continue;
        }
        let mut x = 0;
        while x < row.len() {
            let run = row[x..].iter().take_while(|&&c| c == row[x]).count();
            let x0 = (occ.origin.x + x as f64 * cs).max(0.0);
            let x1 = (occ.origin.x + (x + run) as f64 * cs).min(lab_w);
            if x1 > x0 && skip != Some(row[x]) {
                m.rect(Point::new(x0, y0), Point::new(x1, y1), cell_color(row[x]));
            }
            x += run;
        }
    }
}

/// Steps of the frontier's colour ramp (near to far).
const FRONTIER_STEPS: u32 = 6;

/// The frontier cells of robot 1's map ([`crate::frontier`]), from its estimated position (its
/// true one if it reports none), coloured from near (hot) to far (cold) in a few steps.
fn frontier_heat(m: &mut Mesh, frame: &Frame, lab_w: f64, lab_h: f64) {
    let (Some(occ), Some(r)) = (&frame.occupancy, frame.robots.first()) else {
        return;
    };
    let from = r.estimated.unwrap_or(r.pose).position();
    let cells = crate::frontier::frontier(occ, from);
    let Some(far) = cells.last().map(|c| c.distance.max(1)) else {
        return;
    };
    let cs = occ.cell_size;
    for c in &cells {
        let step = (u64::from(c.distance) * u64::from(FRONTIER_STEPS - 1) / u64::from(far)) as u32;
        let color = mix(
            palette::FRONTIER_NEAR,
            palette::FRONTIER_FAR,
            f64::from(step) / f64::from(FRONTIER_STEPS - 1),
        );
        let x0 = (occ.origin.x + c.x as f64 * cs).max(0.0);
        let y0 = (occ.origin.y + c.y as f64 * cs).max(0.0);
        let x1 = (occ.origin.x + (c.x + 1) as f64 * cs).min(lab_w);
        let y1 = (occ.origin.y + (c.y + 1) as f64 * cs).min(lab_h);
        if x1 > x0 && y1 > y0 {
            m.rect(Point::new(x0, y0), Point::new(x1, y1), color);
        }
    }
}

/// `a` to `b` at `t` in 0..=1, channel by channel (sRGB bytes).
fn mix(a: Rgba, b: Rgba, t: f64) -> Rgba {
    let t = t.clamp(0.0, 1.0);
    let ch = |i: usize| (f64::from(a.0[i]) * (1.0 - t) + f64::from(b.0[i]) * t).round() as u8;
    Rgba([ch(0), ch(1), ch(2), ch(3)])
}

/// A user agent's cells (2 × 2 units, inset a little so neighbours stay apart) and lines; its
/// labels are text, which the page draws over the canvas.
fn drawing(m: &mut Mesh, shapes: &[DrawShape], line_width: f64) {
    const HALF: f64 = rato_types::MAZE_CELL_SIZE / 2.0 - 0.05;
    for s in shapes {
        match s {
            DrawShape::Cell { x, y, color } => m.rect(
                Point::new(x - HALF, y - HALF),
                Point::new(x + HALF, y + HALF),
                Rgba(*color),
            ),
            DrawShape::Line { points, color } => m.polyline(points, line_width, Rgba(*color)),
            DrawShape::Text { .. } => {}
        }
    }
}

fn wall_shape(m: &mut Mesh, wall: &Wall) {
    let color = if wall.height > 0.0 {
        palette::WALL
    } else {
        palette::FLOOR_LINE
    };
    match wall.corners.len() {
        0 | 1 => {}
        2 => m.segment(wall.corners[0], wall.corners[1], 0.1, color),
        _ => m.polygon(&wall.corners, color),
    }
}

fn start_marker(m: &mut Mesh, s: Pose, stroke: f64) {
    m.ring(s.position(), ROBOT_RADIUS, stroke, palette::START);
    let tip = along(s.position(), s.heading, ROBOT_RADIUS);
    let l = along(s.position(), s.heading + 2.5, ROBOT_RADIUS * 0.6);
    let r = along(s.position(), s.heading - 2.5, ROBOT_RADIUS * 0.6);
    m.triangle(r, tip, l, palette::START);
}

fn robot(m: &mut Mesh, r: &RobotView, first: bool, layers: Layers, px: f64) {
    let c = r.pose.position();
    if layers.has(Layers::IR_CONES) {
        for (i, a) in r.ir_angles.iter().enumerate() {
            let dir = r.pose.heading + a;
            let apex = along(c, dir, ROBOT_RADIUS);
            let range = match r.ir_values.get(i) {
                Some(&v) if v > 0.0 => (1.0 / v).min(IR_MAX_RANGE),
                _ => IR_MAX_RANGE,
            };
            m.wedge(
                apex,
                range,
                dir - IR_HALF_APERTURE,
                2.0 * IR_HALF_APERTURE,
                palette::IR_CONE,
            );
        }
    }
    if layers.has(Layers::ESTIMATE) && first {
        if let Some(e) = r.estimated.filter(|e| ghost_visible(r.pose, *e)) {
            m.ring(e.position(), ROBOT_RADIUS, 2.0 * px, palette::GHOST);
            m.segment(
                e.position(),
                along(e.position(), e.heading, ROBOT_RADIUS),
                2.0 * px,
                palette::GHOST,
            );
        }
    }
    m.disc(
        c,
        ROBOT_RADIUS,
        if first {
            palette::ROBOT
        } else {
            palette::ROBOT_OTHER
        },
    );
    m.segment(
        c,
        along(c, r.pose.heading, ROBOT_RADIUS * 0.95),
        0.12,
        palette::HEADING,
    );
    if r.collided {
        m.ring(c, ROBOT_RADIUS + 3.0 * px, 3.0 * px, palette::COLLISION);
    }
}

/// Whether the estimated pose differs enough from the true one to be drawn.
pub fn ghost_visible(truth: Pose, estimate: Pose) -> bool {
    let dh = (truth.heading - estimate.heading + std::f64::consts::PI)
        .rem_euclid(std::f64::consts::TAU)
        - std::f64::consts::PI;
    truth.position().distance(estimate.position()) > GHOST_MIN_OFFSET
        || dh.abs() > GHOST_MIN_HEADING
}

fn along(p: Point, angle: f64, d: f64) -> Point {
    Point::new(p.x + d * angle.cos(), p.y + d * angle.sin())
}

#[cfg(test)]
#[path = "scene_tests.rs"]
mod tests;
