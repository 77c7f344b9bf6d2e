//! The thin GPU part: adapter and device, one pipeline that draws a [`Mesh`]'s coloured
//! triangles with alpha blending, and (natively) an offscreen render with read-back for tests.

use crate::mesh::{Mesh, Vertex};
use crate::palette::Rgba;

const SHADER: &str = r#"
struct VOut {
    @builtin(position) pos: vec4<f32>,
    @location(0) color: vec4<f32>,
};

@vertex
fn vs_main(@location(0) pos: vec2<f32>, @location(1) color: vec4<f32>) -> VOut {
    var out: VOut;
    out.pos = vec4<f32>(pos, 0.0, 1.0);
    out.color = color;
    return out;
}

// Non-sRGB target: the sRGB-encoded colour is written as is.
@fragment
fn fs_encoded(in: VOut) -> @location(0) vec4<f32> {
    return in.color;
}

fn to_linear(c: f32) -> f32 {
    if (c <= 0.04045) {
        return c / 12.92;
    }
    return pow((c + 0.055) / 1.055, 2.4);
}

// sRGB target: the hardware encodes on write, so hand it linear light.
@fragment
fn fs_linear(in: VOut) -> @location(0) vec4<f32> {
    return vec4<f32>(to_linear(in.color.r), to_linear(in.color.g), to_linear(in.color.b), in.color.a);
}
"#;

/// An adapter with its device and queue.
pub struct Gpu {
    /// The adapter.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// The queue.
    pub queue: wgpu::Queue,
    /// What the adapter is (backend, name, driver).
    pub info: wgpu::AdapterInfo,
}

/// Requests an adapter (compatible with `surface` if given) and a device with WebGL2-level limits.
pub async fn init(
    instance: &wgpu::Instance,
    surface: Option<&wgpu::Surface<'_>>,
) -> Result<Gpu, String> {
    let adapter = instance
        .request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::default(),
            force_fallback_adapter: false,
            compatible_surface: surface,
            ..Default::default()
        })
        .await
        .map_err(|e| format!("no graphics adapter: {e}"))?;
    let info = adapter.get_info();
    let (device, queue) = adapter
        .request_device(&wgpu::DeviceDescriptor {
            label: Some("rato-render"),
            required_features: wgpu::Features::empty(),
            required_limits: wgpu::Limits::downlevel_webgl2_defaults()
                .using_resolution(adapter.limits()),
            ..Default::default()
        })
        .await
        .map_err(|e| format!("no graphics device: {e}"))?;
    Ok(Gpu {
        adapter,
        device,
        queue,
        info,
    })
}

/// Draws meshes into texture views of one format.
pub struct Painter {
    pipeline: wgpu::RenderPipeline,
    buffer: wgpu::Buffer,
    /// The fresh parts' vertices of a frame, gathered for one upload.
    upload: Vec<u8>,
    srgb_target: bool,
}

const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 2] =
    wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x4];

impl Painter {
    /// A painter for views of `format` (sRGB or not: colours come out the same either way).
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Self {
        let srgb_target = format.is_srgb();
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("rato-render shader"),
            source: wgpu::ShaderSource::Wgsl(SHADER.into()),
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("rato-render triangles"),
            layout: None,
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: Vertex::SIZE as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &VERTEX_ATTRIBUTES,
                })],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some(if srgb_target {
                    "fs_linear"
                } else {
                    "fs_encoded"
                }),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format,
                    blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let buffer = vertex_buffer(device, 64 * 1024);
        Self {
            pipeline,
            buffer,
            upload: Vec::new(),
            srgb_target,
        }
    }

    /// Clears `view` to the mesh's clear colour and draws `mesh` on it.
    pub fn draw(&mut self, gpu: &Gpu, view: &wgpu::TextureView, mesh: &Mesh) {
        self.draw_parts(gpu, view, mesh.clear_color(), &[Part::Fresh(mesh)]);
    }

    /// Clears `view` to `clear` and draws `parts` in order, bottom to top: the fresh meshes'
    /// vertices are uploaded together (one write), the kept ones are drawn from their own
    /// buffers as uploaded earlier.
    pub fn draw_parts(
        &mut self,
        gpu: &Gpu,
        view: &wgpu::TextureView,
        clear: Rgba,
        parts: &[Part<'_>],
    ) {
        let fresh: usize = parts
            .iter()
            .map(|p| match p {
                Part::Fresh(m) => m.bytes().len(),
                Part::Kept(_) => 0,
            })
            .sum();
        if fresh as u64 > self.buffer.size() {
            self.buffer = vertex_buffer(&gpu.device, (fresh as u64).next_power_of_two());
        }
        self.upload.clear();
        for p in parts {
            if let Part::Fresh(m) = p {
                self.upload.extend_from_slice(m.bytes());
            }
        }
        if !self.upload.is_empty() {
            gpu.queue.write_buffer(&self.buffer, 0, &self.upload);
        }
        let [r, g, b, a] = if self.srgb_target {
            clear.to_linear_f64()
        } else {
            clear.0.map(|c| f64::from(c) / 255.0)
        };
        let mut enc = gpu.device.create_command_encoder(&Default::default());
        {
            let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("rato-render pass"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.pipeline);
            let mut offset = 0u64;
            for p in parts {
                match p {
                    Part::Fresh(m) => {
                        let len = m.bytes().len() as u64;
                        if len > 0 {
                            pass.set_vertex_buffer(0, self.buffer.slice(offset..offset + len));
                            pass.draw(0..m.vertex_count() as u32, 0..1);
                        }
                        offset += len;
                    }
                    Part::Kept(k) => {
                        if let Some(buf) = &k.buffer {
                            pass.set_vertex_buffer(0, buf.slice(..));
                            pass.draw(0..k.vertices, 0..1);
                        }
                    }
                }
            }
        }
        gpu.queue.submit([enc.finish()]);
    }
}

/// One part of a drawing: a mesh built for this frame, or one uploaded earlier and kept.
#[derive(Clone, Copy)]
pub enum Part<'a> {
    /// Uploaded with this frame.
    Fresh(&'a Mesh),
    /// Drawn from its own vertex buffer.
    Kept(&'a KeptMesh),
}

/// A mesh uploaded once to a vertex buffer of its own, to be drawn in many frames.
pub struct KeptMesh {
    buffer: Option<wgpu::Buffer>,
    vertices: u32,
}

impl KeptMesh {
    /// Uploads `mesh`'s vertices (an empty mesh gets no buffer).
    pub fn upload(gpu: &Gpu, mesh: &Mesh) -> Self {
        let bytes = mesh.bytes();
        let buffer = (!bytes.is_empty()).then(|| {
            let b = vertex_buffer(&gpu.device, bytes.len() as u64);
            gpu.queue.write_buffer(&b, 0, bytes);
            b
        });
        Self {
            buffer,
            vertices: mesh.vertex_count() as u32,
        }
    }

    /// The number of vertices (three per triangle).
    pub fn vertex_count(&self) -> u32 {
        self.vertices
    }
}

fn vertex_buffer(device: &wgpu::Device, size: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("rato-render vertices"),
        size,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// Renders `mesh` into a `w` × `h` RGBA8 texture and reads it back (rows top to bottom, 4 bytes
/// a pixel). Native only: for tests and headless tools.
#[cfg(not(target_arch = "wasm32"))]
pub fn render_offscreen(gpu: &Gpu, mesh: &Mesh, w: u32, h: u32) -> Result<Vec<u8>, String> {
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let size = wgpu::Extent3d {
        width: w,
        height: h,
        depth_or_array_layers: 1,
    };
    let tex = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("rato-render offscreen"),
        size,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let mut painter = Painter::new(&gpu.device, format);
    painter.draw(gpu, &tex.create_view(&Default::default()), mesh);
    let bpr = (w * 4).div_ceil(256) * 256;
    let buf = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("rato-render readback"),
        size: u64::from(bpr * h),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut enc = gpu.device.create_command_encoder(&Default::default());
    enc.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture: &tex,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buf,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(bpr),
                rows_per_image: Some(h),
            },
        },
        size,
    );
    gpu.queue.submit([enc.finish()]);
    let (tx, rx) = std::sync::mpsc::channel();
    buf.slice(..).map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    gpu.device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| format!("poll: {e}"))?;
    rx.recv()
        .map_err(|e| e.to_string())?
        .map_err(|e| format!("map: {e}"))?;
    let data = buf
        .slice(..)
        .get_mapped_range()
        .map_err(|e| format!("mapped range: {e:?}"))?;
    let mut out = Vec::with_capacity((w * h * 4) as usize);
    for row in 0..h {
        let s = (row * bpr) as usize;
        out.extend_from_slice(&data[s..s + (w * 4) as usize]);
    }
    Ok(out)
}
