//! `rato-wasm`: the wasm-bindgen facade of RatoLab for the browser.
//!
//! Two opaque handles: [`sim::Sim`] (a `rato-session` run created from lab / grid / parameters
//! text, a seed, an agent profile and a noise scale; `step(n)`, `reset`, a serde summary, small
//! copied typed arrays, the parity digest) and [`renderer::Renderer`] (a `rato-render` view on a
//! canvas, WebGPU or WebGL2), plus the course challenges' offline scorers ([`course`]). Fallible exports return `Result<_, JsError>` with the located
//! message; a panic is recorded and reported by [`has_panicked`]. No logic beyond conversion:
//! everything else lives in session and render.
//!
//! Compiled for `wasm32` only, so that native `cargo test --workspace` skips it.
#![cfg(target_arch = "wasm32")]
#![warn(missing_docs)]

pub mod course;
mod editor;
pub mod renderer;
pub mod sim;
pub mod user_io;

use std::sync::atomic::{AtomicBool, Ordering};

use wasm_bindgen::prelude::*;

static PANICKED: AtomicBool = AtomicBool::new(false);

/// The allocator, counting live bytes (the timeline's keyframe budget reads it).
#[global_allocator]
static ALLOC: cap::Cap<std::alloc::System> = cap::Cap::new(std::alloc::System, usize::MAX);

/// Live heap bytes of this module instance.
pub(crate) fn live_bytes() -> usize {
    ALLOC.allocated()
}

#[wasm_bindgen]
extern "C" {
    /// `performance.now()` (windows and workers alike).
    #[wasm_bindgen(js_namespace = performance, js_name = now)]
    fn performance_now() -> f64;
}

/// Milliseconds of the page's clock: the timeline times each new cycle with it to space its
/// keyframes by re-simulation cost (never read by the simulation or the agent).
pub(crate) fn now_ms() -> f64 {
    performance_now()
}

/// Installs the panic hook (logs to the console and records the panic). Runs on module start.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        PANICKED.store(true, Ordering::SeqCst);
        console_error_panic_hook::hook(info);
    }));
}

/// Whether Rust code has panicked in this module instance (the UI then stops and reports it).
#[wasm_bindgen(js_name = hasPanicked)]
pub fn has_panicked() -> bool {
    PANICKED.load(Ordering::SeqCst)
}

/// This module instance's `WebAssembly.Memory` (the page views [`sim::Sim::user_io`] in it).
#[wasm_bindgen(js_name = wasmMemory)]
pub fn wasm_memory() -> JsValue {
    wasm_bindgen::memory()
}

/// The agent profiles the session registry knows, the recommended one first.
#[wasm_bindgen(js_name = agentNames)]
pub fn agent_names() -> Vec<String> {
    rato_session::names()
        .into_iter()
        .map(String::from)
        .collect()
}

/// The one-line summary of each of [`agent_names`], in the same order (the picker's tooltips).
#[wasm_bindgen(js_name = agentSummaries)]
pub fn agent_summaries() -> Vec<String> {
    rato_session::names()
        .into_iter()
        .map(|n| {
            rato_session::agents::summary(n)
                .unwrap_or_default()
                .to_string()
        })
        .collect()
}

/// The layer names and bits of the renderer, as `[name, bit, name, bit, …]` strings.
#[wasm_bindgen(js_name = layerNames)]
pub fn layer_names() -> Vec<String> {
    rato_render::Layers::NAMES
        .iter()
        .map(|(n, _)| (*n).to_string())
        .collect()
}

/// The bit of each layer, in the order of [`layer_names`].
#[wasm_bindgen(js_name = layerBits)]
pub fn layer_bits() -> Vec<u32> {
    rato_render::Layers::NAMES.iter().map(|(_, b)| *b).collect()
}

/// The legend: `[name, css colour, …]` pairs, every colour the view draws
/// (`rato_render::palette::LEGEND`).
#[wasm_bindgen]
pub fn legend() -> Vec<String> {
    rato_render::palette::LEGEND
        .iter()
        .flat_map(|(n, c)| [(*n).to_string(), c.css()])
        .collect()
}

/// Palette colours as `[r, g, b, a]` sRGB bytes: `floor`, `wall`, `background`,
/// `robot`, `map_unknown`, `target_rim` (tests sample them; the editor draws
/// with them).
#[wasm_bindgen(js_name = paletteColor)]
pub fn palette_color(name: &str) -> Result<Vec<u8>, JsError> {
    use rato_render::palette as p;
    let c = match name {
        "floor" => p::FLOOR,
        "wall" => p::WALL,
        "background" => p::BACKGROUND,
        "target_rim" => p::TARGET_RIM,
        "robot" => p::ROBOT,
        "map_unknown" => p::MAP_UNKNOWN,
        "course_reference_free" => p::COURSE_REFERENCE_FREE,
        _ => return Err(JsError::new(&format!("unknown palette colour '{name}'"))),
    };
    Ok(c.0.to_vec())
}
