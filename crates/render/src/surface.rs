//! Drawing to a presentable surface (a browser canvas, or a window natively): configure, resize,
//! draw a mesh, present.

use crate::gpu::{Gpu, Painter};
use crate::mesh::Mesh;
use crate::palette::Rgba;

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
        let config = surface
            .get_default_config(&gpu.adapter, width.max(1), height.max(1))
            .ok_or("the surface is not supported by this adapter")?;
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

    /// Draws `mesh` over `clear` and presents it. A skipped frame (timeout, occluded, outdated)
    /// is not an error: the surface is reconfigured and the next call draws.
    pub fn draw(&mut self, gpu: &Gpu, mesh: &Mesh, clear: Rgba) -> Result<bool, String> {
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
        self.painter.draw(gpu, &view, mesh, clear);
        gpu.queue.present(tex);
        Ok(true)
    }
}
