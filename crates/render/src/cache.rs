//! The static parts of a scene ([`StaticParts`]: targets, starts, walls, border, beacons) kept
//! between frames: a renderer builds and uploads them once per run, viewport and walls setting,
//! and draws them every frame from where it keeps them (GPU buffers in the browser). Only the
//! snapshot's lab and starts are read, never changed.

use rato_types::{Frame, Lab, Pose};

use crate::layers::Layers;
use crate::scene::StaticParts;
use crate::view::Viewport;

/// What the static parts were built from.
#[derive(Debug, Clone, PartialEq)]
struct Key {
    lab: Lab,
    starts: Vec<Pose>,
    viewport: Viewport,
    walls: bool,
}

impl Key {
    fn matches(&self, frame: &Frame, layers: Layers, viewport: Viewport) -> bool {
        self.walls == layers.has(Layers::WALLS)
            && self.viewport == viewport
            && self.starts == frame.starts
            && self.lab == frame.lab
    }
}

/// The static parts of the last frames, in whatever form `T` the renderer keeps them.
#[derive(Debug)]
pub struct StaticCache<T> {
    kept: Option<(Key, T)>,
    builds: u64,
}

impl<T> Default for StaticCache<T> {
    fn default() -> Self {
        Self {
            kept: None,
            builds: 0,
        }
    }
}

impl<T> StaticCache<T> {
    /// An empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    /// The kept static parts for `frame`: the ones built last when the frame's lab and starts,
    /// the viewport and the walls layer are the same as then, else `keep(StaticParts::build(…))`.
    pub fn get(
        &mut self,
        frame: &Frame,
        layers: Layers,
        viewport: Viewport,
        keep: impl FnOnce(StaticParts) -> T,
    ) -> &T {
        let fresh = match &self.kept {
            Some((key, _)) => !key.matches(frame, layers, viewport),
            None => true,
        };
        if fresh {
            self.builds += 1;
            let key = Key {
                lab: frame.lab.clone(),
                starts: frame.starts.clone(),
                viewport,
                walls: layers.has(Layers::WALLS),
            };
            self.kept = Some((key, keep(StaticParts::build(frame, layers, viewport))));
        }
        &self.kept.as_ref().expect("just kept").1
    }

    /// How many times the static parts were built.
    pub fn builds(&self) -> u64 {
        self.builds
    }

    /// Forgets the kept parts (the next frame builds them).
    pub fn clear(&mut self) {
        self.kept = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Mesh;
    use crate::sample;
    use crate::scene::{self, LiveParts};
    use rato_types::{CellState, Point, Wall};

    fn vp() -> Viewport {
        Viewport::new(700, 350, 1.0)
    }

    /// The frame drawn from kept static parts, appended in the renderer's order.
    fn composed(fixed: &StaticParts, frame: &Frame, layers: Layers, viewport: Viewport) -> Mesh {
        crate::scene::compose(fixed, LiveParts::build(frame, layers, viewport))
    }

    /// A later frame of the same run: the robot moved, the map and the paths changed.
    fn later(f: &Frame) -> Frame {
        let mut g = f.clone();
        g.cycle += 100;
        g.robots[0].pose.x += 1.5;
        g.robots[0].trail.push(Point::new(3.0, 1.0));
        if let Some(occ) = g.occupancy.as_mut() {
            for c in occ.cells.iter_mut().take(7) {
                *c = CellState::Ground;
            }
        }
        g.paths.truncate(1);
        g
    }

    #[test]
    fn static_parts_are_built_once_per_run_viewport_and_walls_setting() {
        let f = sample::frame();
        let layers = Layers::default();
        let mut cache = StaticCache::new();
        cache.get(&f, layers, vp(), |s| s);
        cache.get(&later(&f), layers, vp(), |s| s);
        cache.get(
            &later(&later(&f)),
            Layers(Layers::ALL & !Layers::TRAIL),
            vp(),
            |s| s,
        );
        assert_eq!(
            cache.builds(),
            1,
            "a run's frames and other live layers reuse them"
        );
        cache.get(&f, layers, Viewport::new(800, 400, 1.0), |s| s);
        assert_eq!(cache.builds(), 2, "a new canvas size");
        cache.get(
            &f,
            layers,
            Viewport::new(800, 400, 1.0).zoomed(2.0, (3.0, 3.0)),
            |s| s,
        );
        assert_eq!(cache.builds(), 3, "zoom");
        cache.get(
            &f,
            Layers(Layers::ALL & !Layers::WALLS),
            Viewport::new(800, 400, 1.0).zoomed(2.0, (3.0, 3.0)),
            |s| s,
        );
        assert_eq!(cache.builds(), 4, "walls switched off");
        let mut other = f.clone();
        other.lab.walls.push(Wall {
            height: 1.0,
            corners: vec![
                Point::new(1.0, 1.0),
                Point::new(2.0, 1.0),
                Point::new(2.0, 2.0),
            ],
        });
        let walls_off = Layers(Layers::ALL & !Layers::WALLS);
        let zoomed = Viewport::new(800, 400, 1.0).zoomed(2.0, (3.0, 3.0));
        cache.get(&other, walls_off, zoomed, |s| s);
        assert_eq!(cache.builds(), 5, "another lab");
        let mut moved = other.clone();
        moved.starts[0].x += 0.5;
        cache.get(&moved, walls_off, zoomed, |s| s);
        assert_eq!(cache.builds(), 6, "another start");
        cache.clear();
        cache.get(&moved, walls_off, zoomed, |s| s);
        assert_eq!(cache.builds(), 7, "cleared");
    }

    #[test]
    fn kept_parts_draw_exactly_what_a_fresh_build_draws() {
        let f = sample::frame();
        for layers in [
            Layers::default(),
            Layers(Layers::ALL),
            Layers(Layers::WALLS),
            Layers(0),
        ] {
            let mut cache = StaticCache::new();
            let first = cache.get(&f, layers, vp(), |s| s).clone();
            let g = later(&f);
            let kept = cache.get(&g, layers, vp(), |s| s);
            assert!(
                same_triangles(&first, kept),
                "a later frame keeps the first one's parts"
            );
            let m = composed(kept, &g, layers, vp());
            let fresh = scene::build(&g, layers, vp());
            assert_eq!(m.bytes(), fresh.bytes(), "layers {:#x}", layers.0);
            assert_eq!(m.clear_color(), fresh.clear_color());
            assert!(m.triangle_count() > 0 || layers.0 == 0);
        }
    }

    fn same_triangles(a: &StaticParts, b: &StaticParts) -> bool {
        a.lab.bytes() == b.lab.bytes() && a.beacons.bytes() == b.beacons.bytes()
    }
}
