use super::*;
use crate::sample;
use std::f64::consts::PI;

fn vp() -> Viewport {
    Viewport::new(700, 350, 1.0)
}

#[test]
fn walls_floor_and_map_where_expected() {
    let f = sample::frame();
    let m = build(&f, Layers::default(), vp());
    assert_eq!(
        m.color_at(Point::new(5.0, 3.5)),
        palette::WALL,
        "square wall"
    );
    assert_eq!(
        m.color_at(Point::new(9.5, 2.5)),
        palette::WALL,
        "concave L wall"
    );
    assert_eq!(
        m.color_at(Point::new(11.0, 3.0)),
        cell_color(CellState::Unknown),
        "the L's notch"
    );
    assert_eq!(
        m.color_at(Point::new(8.5, 3.0)),
        cell_color(CellState::Wall),
        "map wall, no true wall"
    );
    assert_eq!(
        m.color_at(Point::new(1.0, 6.0)),
        cell_color(CellState::Ground)
    );
    assert_eq!(
        m.color_at(Point::new(13.0, 3.0)),
        cell_color(CellState::Unknown)
    );
    assert_eq!(
        m.color_at(Point::new(-0.05, 3.0)),
        palette::BACKGROUND,
        "outside the lab is background"
    );
}

#[test]
fn layers_switch_parts_off() {
    let f = sample::frame();
    let only_floor = build(&f, Layers(0), vp());
    assert_eq!(only_floor.color_at(Point::new(1.0, 6.0)), palette::FLOOR);
    assert_eq!(only_floor.color_at(Point::new(5.0, 3.5)), palette::FLOOR);
    let walls = build(&f, Layers(Layers::WALLS), vp());
    assert_eq!(walls.color_at(Point::new(5.0, 3.5)), palette::WALL);
    assert_eq!(walls.color_at(Point::new(11.0, 3.0)), palette::FLOOR);
    assert_eq!(walls.color_at(Point::new(8.5, 3.0)), palette::FLOOR);
    assert!(build(&f, Layers::default(), vp()).triangle_count() > walls.triangle_count());
}

#[test]
fn paths_have_the_paper_colours() {
    let f = sample::frame();
    let m = build(&f, Layers::default(), vp());
    assert_eq!(m.color_at(Point::new(2.0, 4.0)), palette::PATH_EXPLORATION);
    assert_eq!(m.color_at(Point::new(5.0, 6.5)), palette::PATH_KNOWN);
    assert_eq!(m.color_at(Point::new(5.0, 6.0)), palette::PATH_UNKNOWN);
    assert_eq!(m.color_at(Point::new(5.0, 5.5)), palette::PATH_RETURN);
    let none = build(&f, Layers(Layers::ALL & !Layers::KNOWN_PATH), vp());
    assert_ne!(none.color_at(Point::new(5.0, 6.5)), palette::PATH_KNOWN);
}

#[test]
fn robot_heading_collision_and_ir() {
    let f = sample::frame();
    let m = build(&f, Layers::default(), vp());
    assert_eq!(m.color_at(Point::new(2.0, 0.75)), palette::ROBOT, "body");
    assert_eq!(
        m.color_at(Point::new(2.3, 1.0)),
        palette::HEADING,
        "heading mark east"
    );
    // Flash ring just outside the body (3 css px at 50 px/unit ≈ 0.06 units).
    let s = m.view().scale;
    assert_eq!(
        m.color_at(Point::new(2.0, 1.0 - 0.5 - 3.0 / s)),
        palette::COLLISION
    );
    // Front IR reads 0.5 → cone 2 units long; a point 1.5 units ahead of the rim is in it.
    assert_eq!(m.color_at(Point::new(4.0, 1.0)), palette::IR_CONE);
    let no_ir = build(&f, Layers(Layers::ALL & !Layers::IR_CONES), vp());
    assert_ne!(
        no_ir.topmost_at(Point::new(4.0, 1.0)),
        Some(palette::IR_CONE)
    );
}

#[test]
fn ghost_only_when_the_estimate_differs() {
    let p = Pose::new(1.0, 1.0, 0.5);
    assert!(!ghost_visible(p, p));
    assert!(ghost_visible(p, Pose::new(1.1, 1.0, 0.5)));
    assert!(ghost_visible(p, Pose::new(1.0, 1.0, 0.6)));
    // Headings either side of ±π are close.
    assert!(!ghost_visible(
        Pose::new(0.0, 0.0, PI - 0.001),
        Pose::new(0.0, 0.0, 0.001 - PI)
    ));
    let mut f = sample::frame();
    let with = build(&f, Layers::default(), vp()).triangle_count();
    f.robots[0].estimated = Some(f.robots[0].pose);
    assert!(build(&f, Layers::default(), vp()).triangle_count() < with);
}

#[test]
fn map_cells_merge_and_clip_to_the_lab() {
    let mut f = sample::frame();
    f.lab.walls.clear();
    f.lab.targets.clear();
    f.lab.beacons.clear();
    f.robots.clear();
    f.paths.clear();
    f.starts.clear();
    let base = build(&f, Layers(0), vp()).triangle_count();
    let m = build(&f, Layers(Layers::OCCUPANCY), vp());
    // Most cells are ground: the clear colour shows them; 28 rows × 2 runs × 2 triangles.
    assert_eq!(m.clear_color(), cell_color(CellState::Ground));
    assert_eq!(m.triangle_count() - base, 28 * 2 * 2);
    assert_eq!(
        m.color_at(Point::new(1.0, 3.0)),
        cell_color(CellState::Ground)
    );
    assert_eq!(
        m.color_at(Point::new(9.0, 3.0)),
        cell_color(CellState::Wall)
    );
    assert_eq!(
        m.color_at(Point::new(13.0, 3.0)),
        cell_color(CellState::Unknown)
    );
    // Without the map the floor is the clear colour.
    assert_eq!(build(&f, Layers(0), vp()).clear_color(), palette::FLOOR);
    // A map larger than the lab does not spill outside.
    if let Some(o) = f.occupancy.as_mut() {
        o.origin = Point::new(-2.0, -2.0);
    }
    let m = build(&f, Layers(Layers::OCCUPANCY), vp());
    assert_eq!(m.color_at(Point::new(-0.05, 3.0)), palette::BACKGROUND);
    // A map that leaves part of the lab uncovered: floor there, every run drawn.
    if let Some(o) = f.occupancy.as_mut() {
        o.origin = Point::new(0.5, 0.0);
    }
    let m = build(&f, Layers(Layers::OCCUPANCY), vp());
    assert_eq!(m.clear_color(), palette::FLOOR);
    assert_eq!(m.color_at(Point::new(0.25, 3.0)), palette::FLOOR);
    assert_eq!(
        m.color_at(Point::new(1.0, 3.0)),
        cell_color(CellState::Ground)
    );
    assert_eq!(m.triangle_count() - base, 28 * 3 * 2);
    if let Some(o) = f.occupancy.as_mut() {
        o.origin = Point::new(0.0, 0.0);
    }
    // A malformed map (too few cells) is ignored, not a panic.
    if let Some(o) = f.occupancy.as_mut() {
        o.cells.truncate(3);
    }
    assert_eq!(
        build(&f, Layers(Layers::OCCUPANCY), vp()).triangle_count(),
        base
    );
}

#[test]
fn building_does_not_change_the_frame() {
    let f = sample::frame();
    let copy = f.clone();
    let _ = build(&f, Layers::default(), vp());
    assert_eq!(f, copy);
}

#[test]
fn trail_decimation_keeps_ends_and_spacing() {
    let pts: Vec<Point> = (0..=100)
        .map(|i| Point::new(i as f64 * 0.01, 0.0))
        .collect();
    let d = decimate(&pts, 0.1);
    assert_eq!(d.first(), pts.first());
    assert_eq!(d.last(), pts.last());
    assert!(d.len() <= 12, "{}", d.len());
    assert!(d
        .windows(2)
        .take(d.len() - 2)
        .all(|w| w[0].distance(w[1]) >= 0.1 - 1e-12));
    assert!(decimate(&[], 1.0).is_empty());
    assert_eq!(decimate(&pts[..1], 1.0).len(), 1);
}

#[test]
fn the_margin_around_the_lab_is_background_and_the_lab_edge_is_not() {
    let f = sample::frame();
    // A tall viewport: wide bands above and below the 14 × 7 lab.
    let m = build(&f, Layers(0), Viewport::new(300, 600, 1.0));
    let v = *m.view();
    for (x, y) in [(1.0, 1.0), (150.0, 5.0), (150.0, 595.0), (299.0, 599.0)] {
        assert_eq!(
            m.color_at(v.from_pixels(x, y)),
            palette::BACKGROUND,
            "({x}, {y})"
        );
    }
    assert_eq!(m.color_at(Point::new(0.05, 0.05)), palette::FLOOR);
    assert_eq!(m.color_at(Point::new(13.95, 6.95)), palette::FLOOR);
}

#[test]
fn dominant_state_counts_cells_with_unknown_winning_ties() {
    let occ = |cells: Vec<CellState>| OccupancyView {
        origin: Point::new(0.0, 0.0),
        cell_size: 1.0,
        width: cells.len(),
        height: 1,
        cells,
    };
    use CellState::{Ground as G, Unknown as U, Wall as W};
    assert_eq!(dominant_state(&occ(vec![G, G, W, U])), G);
    assert_eq!(dominant_state(&occ(vec![G, W, W, U])), W);
    assert_eq!(dominant_state(&occ(vec![G, W, U])), U);
    assert_eq!(dominant_state(&occ(vec![])), U);
}

#[test]
fn goal_marker_is_drawn_and_toggled() {
    let f = sample::frame();
    let g = f.goal.expect("sample goal");
    let on = build(&f, Layers::default(), vp());
    // The ring passes 0.45 units east of the goal.
    assert_eq!(on.color_at(Point::new(g.x + 0.45, g.y)), palette::GOAL);
    let off = build(&f, Layers(Layers::ALL & !Layers::GOAL), vp());
    assert_ne!(off.color_at(Point::new(g.x + 0.45, g.y)), palette::GOAL);
}

#[test]
fn paths_differ_in_width_and_dash() {
    let styles: Vec<_> = [PathKind::Unknown, PathKind::Known, PathKind::Exploration]
        .map(path_style)
        .to_vec();
    assert!(styles
        .windows(2)
        .all(|w| w[0].width_css_px > w[1].width_css_px));
    assert!(path_style(PathKind::Return).dash_css_px.is_some());
    assert!(path_style(PathKind::Shortest).dash_css_px.is_some());
    // A dashed line has gaps along it.
    let mut f = sample::frame();
    f.paths = vec![rato_types::PathView {
        kind: PathKind::Shortest,
        points: vec![Point::new(1.0, 6.5), Point::new(13.0, 6.5)],
    }];
    let m = build(&f, Layers(Layers::SHORTEST_PATH), vp());
    let hits = (0..240)
        .filter(|i| {
            m.color_at(Point::new(1.0 + f64::from(*i) * 0.05, 6.5)) == palette::PATH_SHORTEST
        })
        .count();
    assert!(
        hits > 60 && hits < 200,
        "{hits} of 240 samples on the dashes"
    );
}

#[test]
fn dashed_never_loops_on_degenerate_input() {
    let mut m = Mesh::new(LabView::fit(vp(), 14.0, 7.0), palette::FLOOR);
    let pts = [
        Point::new(0.0, 0.0),
        Point::new(0.0, 0.0),
        Point::new(1e9, 0.0),
    ];
    m.dashed(&pts, 0.1, 1e-3, 1e-3, palette::PATH_SHORTEST);
    assert!(m.triangle_count() <= 2 * 20_001 + 2);
    m.dashed(&pts, 0.1, 0.0, 0.0, palette::PATH_SHORTEST);
}

#[test]
fn user_drawing_is_its_own_layer() {
    let mut f = sample::frame();
    let magenta = [255, 0, 255, 255];
    f.drawing = vec![
        DrawShape::Cell {
            x: 13.0,
            y: 1.0,
            color: magenta,
        },
        DrawShape::Line {
            points: vec![Point::new(12.0, 6.0), Point::new(13.5, 6.0)],
            color: [0, 255, 255, 255],
        },
        DrawShape::Text {
            x: 1.0,
            y: 1.0,
            text: "hi".into(),
            color: magenta,
        },
    ];
    let m = build(&f, Layers::default(), vp());
    assert_eq!(
        m.color_at(Point::new(13.5, 1.5)),
        Rgba(magenta),
        "inside the cell"
    );
    assert_eq!(
        m.color_at(Point::new(13.0, 6.0)),
        Rgba([0, 255, 255, 255]),
        "on the line"
    );
    let off = build(&f, Layers(Layers::ALL & !Layers::DRAWING), vp());
    assert_ne!(off.color_at(Point::new(13.5, 1.5)), Rgba(magenta));
}

#[test]
fn frontier_heat_marks_free_cells_next_to_unknown_ones() {
    let mut f = sample::frame();
    // Open the map's wall band: the free cells of column 39 now touch the unknown column 40.
    if let Some(occ) = f.occupancy.as_mut() {
        for c in occ.cells.iter_mut().filter(|c| **c == CellState::Wall) {
            *c = CellState::Ground;
        }
    }
    let at = Point::new(39.5 * 0.25, 27.5 * 0.25); // the top cell of column 39: the farthest
    let on = build(&f, Layers::default(), vp());
    assert_eq!(on.color_at(at), palette::FRONTIER_FAR);
    let off = build(&f, Layers(Layers::ALL & !Layers::FRONTIER), vp());
    assert_eq!(off.color_at(at), cell_color(CellState::Ground));
    // One column of frontier cells: 28 more rectangles (2 triangles each).
    assert_eq!(on.triangle_count(), off.triangle_count() + 2 * 28);
}

#[test]
fn course_layers_draw_the_reference_and_mark_the_agents_mismatches() {
    use rato_types::{CourseChar, CourseView};
    let mut f = sample::frame();
    let ch = |x: f64, y: f64, ch: u8, mismatch: bool| CourseChar {
        at: Point::new(x, y),
        ch,
        mismatch,
    };
    f.course = Some(CourseView {
        reference: vec![ch(13.0, 5.0, b'|', false), ch(12.0, 5.0, b'X', false)],
        agent: vec![ch(13.0, 5.0, b'|', false), ch(12.0, 1.0, b'-', true)],
        path: Vec::new(),
    });
    let all = build(&f, Layers::default(), vp());
    assert_eq!(
        all.topmost_at(Point::new(13.0, 5.0)),
        Some(palette::COURSE_AGENT),
        "the agent's wall on the reference's"
    );
    assert_eq!(
        all.topmost_at(Point::new(12.0, 1.0)),
        Some(palette::COURSE_MISMATCH)
    );
    assert_eq!(
        all.topmost_at(Point::new(12.0 + 0.5, 1.0 + 0.3)),
        Some(palette::COURSE_MISMATCH),
        "the mismatch's box"
    );
    let reference_only = build(&f, Layers(Layers::ALL & !Layers::COURSE_AGENT), vp());
    assert_eq!(
        reference_only.topmost_at(Point::new(13.0, 5.8)),
        Some(palette::COURSE_REFERENCE)
    );
    assert_eq!(
        reference_only.topmost_at(Point::new(12.2, 5.2)),
        Some(palette::COURSE_REFERENCE_FREE)
    );
    assert_ne!(
        reference_only.topmost_at(Point::new(12.0, 1.0)),
        Some(palette::COURSE_MISMATCH)
    );
    let none = build(
        &f,
        Layers(Layers::ALL & !Layers::COURSE_AGENT & !Layers::COURSE_REFERENCE),
        vp(),
    );
    f.course = None;
    assert_eq!(
        none.triangle_count(),
        build(&f, Layers::default(), vp()).triangle_count()
    );
}
