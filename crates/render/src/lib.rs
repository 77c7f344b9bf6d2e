//! `rato-render`: the wgpu view of a RatoLab [`Frame`](rato_types::Frame).
//!
//! Scene building ([`scene::build`]: a frame → a coloured triangle [`Mesh`] in clip space) is
//! plain CPU code with unit tests; the GPU part ([`gpu`], [`surface`]) only uploads and draws
//! the mesh; the parts that stay the same for a run (the lab, the starts) are built and uploaded
//! once ([`cache::StaticCache`], [`gpu::KeptMesh`]). The lab is fitted into the canvas with its aspect ratio kept ([`view::LabView`]),
//! line widths are in CSS pixels times the device-pixel ratio, so drawings stay crisp on
//! high-DPI screens. Rendering reads a snapshot and never changes the session.
//!
//! Depends on `rato-types` and `wgpu` only; must not depend on sim, agent or session.
#![warn(missing_docs)]

pub mod cache;
pub mod course;
pub mod frontier;
pub mod gpu;
pub mod layers;
pub mod mesh;
pub mod palette;
pub mod sample;
pub mod scene;
pub mod simplify;
pub mod surface;
pub mod triangulate;
pub mod view;

pub use cache::StaticCache;
pub use gpu::{init, Gpu, KeptMesh, Painter, Part};
pub use layers::Layers;
pub use mesh::{Mesh, Vertex};
pub use palette::Rgba;
pub use surface::SurfaceTarget;
pub use view::{LabView, Viewport};
pub use wgpu;
