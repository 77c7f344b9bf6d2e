//! The canvas handle: a `rato-render` surface on an HTML canvas, WebGPU or WebGL2.

use rato_render::scene::LiveParts;
use rato_render::{
    wgpu, Gpu, KeptMesh, LabView, Layers, Part, StaticCache, SurfaceTarget, Viewport,
};
use wasm_bindgen::prelude::*;

/// An opaque renderer bound to one canvas.
#[wasm_bindgen]
pub struct Renderer {
    // Field order = drop order: the surface before the device, the instance last.
    target: SurfaceTarget,
    gpu: Gpu,
    _instance: wgpu::Instance,
    backend: String,
    pixel_ratio: f64,
    /// Zoom factor and the lab point at the centre (NaN: the lab's centre).
    zoom: (f64, f64, f64),
    view: Option<LabView>,
    /// The lab's static parts (walls, targets, starts, border; beacons), uploaded once per run,
    /// viewport and walls setting.
    statics: StaticCache<[KeptMesh; 2]>,
}

#[wasm_bindgen]
impl Renderer {
    /// Binds `canvas` with `backend` (`"webgpu"` or `"webgl"`). The canvas' `width`/`height`
    /// (device pixels) give the initial size. Fails with a message when no adapter is found; a
    /// canvas that failed with one backend cannot be reused for the other (make a new one).
    pub async fn create(
        canvas: web_sys::HtmlCanvasElement,
        backend: String,
    ) -> Result<Renderer, JsError> {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = match backend.as_str() {
            "webgpu" => wgpu::Backends::BROWSER_WEBGPU,
            "webgl" => wgpu::Backends::GL,
            other => {
                return Err(JsError::new(&format!(
                    "unknown backend '{other}' (webgpu or webgl)"
                )))
            }
        };
        let (w, h) = (canvas.width(), canvas.height());
        let instance = wgpu::Instance::new(desc);
        let surface = instance
            .create_surface(wgpu::SurfaceTarget::Canvas(canvas))
            .map_err(|e| JsError::new(&format!("{backend}: cannot use the canvas: {e}")))?;
        let gpu = rato_render::init(&instance, Some(&surface))
            .await
            .map_err(|e| JsError::new(&format!("{backend}: {e}")))?;
        gpu.device
            .on_uncaptured_error(std::sync::Arc::new(|e: wgpu::Error| {
                web_sys::console::error_1(&format!("wgpu: {e}").into());
            }));
        let mut target = SurfaceTarget::new(&gpu, surface, w, h)
            .map_err(|e| JsError::new(&format!("{backend}: {e}")))?;
        // Shaders are compiled at their first use: now, while the run is built in the worker.
        target
            .warm_up(&gpu)
            .map_err(|e| JsError::new(&format!("{backend}: {e}")))?;
        let name = match gpu.info.backend {
            wgpu::Backend::BrowserWebGpu => "WebGPU",
            wgpu::Backend::Gl => "WebGL2",
            _ => "other",
        };
        Ok(Renderer {
            target,
            gpu,
            _instance: instance,
            backend: name.into(),
            pixel_ratio: 1.0,
            zoom: (1.0, f64::NAN, f64::NAN),
            view: None,
            statics: StaticCache::new(),
        })
    }

    /// The backend in use: `"WebGPU"` or `"WebGL2"`.
    pub fn backend(&self) -> String {
        self.backend.clone()
    }

    /// The adapter's name and driver.
    pub fn adapter(&self) -> String {
        format!("{} ({})", self.gpu.info.name, self.gpu.info.driver)
    }

    /// Follows a new canvas size in device pixels and the device-pixel ratio.
    pub fn resize(&mut self, width: u32, height: u32, pixel_ratio: f64) {
        self.pixel_ratio = pixel_ratio;
        self.target.resize(&self.gpu, width, height);
    }

    /// Magnifies the view `zoom` times (1 = the whole lab, at most 16) around lab point
    /// (`x`, `y`) (NaN: the lab's centre), from the next draw on.
    #[wasm_bindgen(js_name = setZoom)]
    pub fn set_zoom(&mut self, zoom: f64, x: f64, y: f64) {
        self.zoom = (zoom, x, y);
    }

    /// The zoom in effect in the last drawn frame: `[zoom, scale in device px per unit]`.
    #[wasm_bindgen(js_name = viewScale)]
    pub fn view_scale(&self) -> Vec<f64> {
        self.view
            .map(|v| vec![v.viewport.zoom, v.scale])
            .unwrap_or_default()
    }

    /// Draws a frame snapshot (the bytes of `Sim.frameBytes()`) with the layers in `layers`
    /// (bits of `layerBits()`). Returns false when the browser skipped the frame.
    pub fn draw(&mut self, frame: &[u8], layers: u32) -> Result<bool, JsError> {
        let (w, h) = self.target.size();
        let frame: rato_types::Frame = postcard::from_bytes(frame)
            .map_err(|e| JsError::new(&format!("bad frame snapshot: {e}")))?;
        let viewport =
            Viewport::new(w, h, self.pixel_ratio).zoomed(self.zoom.0, (self.zoom.1, self.zoom.2));
        let layers = Layers(layers);
        let gpu = &self.gpu;
        let [lab, beacons] = self.statics.get(&frame, layers, viewport, |s| {
            [
                KeptMesh::upload(gpu, &s.lab),
                KeptMesh::upload(gpu, &s.beacons),
            ]
        });
        let live = LiveParts::build(&frame, layers, viewport);
        self.view = Some(*live.under.view());
        // Bottom to top as `scene::build` appends them.
        let parts = [
            Part::Fresh(&live.under),
            Part::Kept(lab),
            Part::Fresh(&live.plans),
            Part::Kept(beacons),
            Part::Fresh(&live.robots),
        ];
        self.target
            .draw_parts(&self.gpu, live.under.clear_color(), &parts)
            .map_err(|e| JsError::new(&e))
    }

    /// How many times the lab's static parts were built and uploaded (once per run, viewport
    /// and walls setting; for tests).
    #[wasm_bindgen(js_name = staticBuilds)]
    pub fn static_builds(&self) -> f64 {
        self.statics.builds() as f64
    }

    /// CSS-pixel position `[x, y]` (from the canvas' top-left) of lab point (`x`, `y`) in the
    /// last drawn frame; empty before the first draw.
    #[wasm_bindgen(js_name = labToCss)]
    pub fn lab_to_css(&self, x: f64, y: f64) -> Vec<f64> {
        self.view
            .map(|v| v.to_css(rato_types::Point::new(x, y)))
            .map(|(a, b)| vec![a, b])
            .unwrap_or_default()
    }

    /// The lab point `[x, y]` under CSS-pixel position (`x`, `y`) of the last drawn frame (for
    /// editors); empty before the first draw.
    #[wasm_bindgen(js_name = cssToLab)]
    pub fn css_to_lab(&self, x: f64, y: f64) -> Vec<f64> {
        self.view
            .map(|v| v.from_css(x, y))
            .map(|p| vec![p.x, p.y])
            .unwrap_or_default()
    }
}
