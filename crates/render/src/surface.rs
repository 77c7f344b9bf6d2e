//! Drawing to a presentable surface (a browser canvas, or a window natively): configure, resize,
//! draw a mesh, present.

use crate::gpu::{Gpu, Painter, Part};
use crate::mesh::Mesh;
use crate::palette::{self, Rgba};
use crate::view::{LabView, Viewport};
use rato_types::Point;

/// A configured surface with its painter.
pub struct SurfaceTarget {
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    painter: Painter,
}

impl SurfaceTarget {
    /// Configures `surface` at `width` × `height` device pixels for `gpu`.
    pub fn new(
        gpu: &Gpu,
        surface: wgpu::Surface<'static>,
        width: u32,
        height: u32,
    ) -> Result<Self, String> {
        let mut config = surface
            .get_default_config(&gpu.adapter, width.max(1), height.max(1))
            .ok_or("the surface is not supported by this adapter")?;
        let formats = surface.get_capabilities(&gpu.adapter).formats;
        config.format = encoded_format(config.format, &formats);
        surface.configure(&gpu.device, &config);
        let painter = Painter::new(&gpu.device, config.format);
        Ok(Self {
            surface,
            config,
            painter,
        })
    }

    /// The surface's texture format.
    pub fn format(&self) -> wgpu::TextureFormat {
        self.config.format
    }

    /// Current size in device pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.config.width, self.config.height)
    }

    /// Reconfigures for a new size (no-op when unchanged).
    pub fn resize(&mut self, gpu: &Gpu, width: u32, height: u32) {
        let (w, h) = (width.max(1), height.max(1));
        if (w, h) != (self.config.width, self.config.height) {
            self.config.width = w;
            self.config.height = h;
            self.surface.configure(&gpu.device, &self.config);
        }
    }

    /// Draws `mesh` (over its clear colour) and presents it. A skipped frame (timeout, occluded, outdated)
    /// is not an error: the surface is reconfigured and the next call draws.
    pub fn draw(&mut self, gpu: &Gpu, mesh: &Mesh) -> Result<bool, String> {
        self.draw_parts(gpu, mesh.clear_color(), &[Part::Fresh(mesh)])
    }

    /// Draws and presents one frame of the background colour with a single triangle in it, so
    /// the browser compiles the pipeline's shaders now (it compiles them at their first use)
    /// rather than in the first real frame: a renderer made while the run is being built in
    /// parallel takes that cost off the first frame's path.
    pub fn warm_up(&mut self, gpu: &Gpu) -> Result<bool, String> {
        let (w, h) = self.size();
        let view = LabView::fit(Viewport::new(w, h, 1.0), 1.0, 1.0);
        let mut m = Mesh::new(view, palette::BACKGROUND);
        m.triangle(
            Point::new(0.25, 0.25),
            Point::new(0.75, 0.25),
            Point::new(0.5, 0.75),
            palette::BACKGROUND,
        );
        self.draw(gpu, &m)
    }

    /// Draws `parts` bottom to top over `clear` ([`Painter::draw_parts`]) and presents them; a
    /// skipped frame as in [`SurfaceTarget::draw`].
    pub fn draw_parts(
        &mut self,
        gpu: &Gpu,
        clear: Rgba,
        parts: &[Part<'_>],
    ) -> Result<bool, String> {
        let tex = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t) => t,
            wgpu::CurrentSurfaceTexture::Suboptimal(t) => {
                self.surface.configure(&gpu.device, &self.config);
                t
            }
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                return Ok(false)
            }
            wgpu::CurrentSurfaceTexture::Outdated => {
                self.surface.configure(&gpu.device, &self.config);
                return Ok(false);
            }
            wgpu::CurrentSurfaceTexture::Lost => return Err("the drawing surface was lost".into()),
            wgpu::CurrentSurfaceTexture::Validation => {
                return Err("surface validation error".into())
            }
        };
        let view = tex.texture.create_view(&Default::default());
        self.painter.draw_parts(gpu, &view, clear, parts);
        gpu.queue.present(tex);
        Ok(true)
    }
}

/// The surface format to draw in: a non-sRGB one when the surface offers it, so colours are
/// written and blended as the sRGB-encoded values they are, as browsers composite pages. (On
/// WebGL2 wgpu's default is `Rgba8UnormSrgb`, which costs a linear-light fragment shader, sRGB
/// blending and a full-screen conversion pass on present: with a software rasterizer it was
/// most of a frame's cost.)
fn encoded_format(
    default: wgpu::TextureFormat,
    offered: &[wgpu::TextureFormat],
) -> wgpu::TextureFormat {
    if !default.is_srgb() {
        return default;
    }
    let plain = default.remove_srgb_suffix();
    if offered.contains(&plain) {
        return plain;
    }
    offered
        .iter()
        .copied()
        .find(|f| !f.is_srgb())
        .unwrap_or(default)
}

#[cfg(test)]
mod tests {
    use super::encoded_format;
    use wgpu::TextureFormat as F;

    #[test]
    fn prefers_the_non_srgb_twin_of_the_default() {
        let offered = [F::Rgba8UnormSrgb, F::Rgba8Unorm];
        assert_eq!(encoded_format(F::Rgba8UnormSrgb, &offered), F::Rgba8Unorm);
        assert_eq!(encoded_format(F::Bgra8Unorm, &offered), F::Bgra8Unorm);
    }

    #[test]
    fn falls_back_to_any_non_srgb_format_then_to_the_default() {
        let offered = [F::Bgra8UnormSrgb, F::Rgba16Float];
        assert_eq!(encoded_format(F::Bgra8UnormSrgb, &offered), F::Rgba16Float);
        assert_eq!(
            encoded_format(F::Bgra8UnormSrgb, &[F::Bgra8UnormSrgb]),
            F::Bgra8UnormSrgb
        );
    }
}
