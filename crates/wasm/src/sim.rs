//! The simulation handle: a `rato-session` run plus what is needed to restart it.

use js_sys::Float64Array;
use rato_session::Session;
use rato_sim::format::{load_maze, Maze};
use wasm_bindgen::prelude::*;

/// An opaque simulation: one maze, one seed, one agent profile (robot 1 only).
#[wasm_bindgen]
pub struct Sim {
    session: Session,
    maze: Maze,
    seed: u64,
    agent: String,
    warnings: Vec<String>,
}

fn session(maze: &Maze, seed: u64, agent: &str) -> Result<Session, JsError> {
    let a = rato_session::by_name(agent).map_err(|e| JsError::new(&e.to_string()))?;
    Session::new(maze.clone(), seed, vec![a]).map_err(|e| JsError::new(&e.to_string()))
}

#[wasm_bindgen]
impl Sim {
    /// Creates a run from a lab file (CiberRato XML or micromouse text) with optional grid and
    /// parameters files, a seed, an agent profile name and a noise scale (0 none, 1 the file's
    /// own noise, 2 double). Errors carry the located message (`file:line:col: error: …`).
    #[allow(clippy::too_many_arguments)]
    pub fn create(
        lab_file: &str,
        lab_text: &str,
        grid_file: Option<String>,
        grid_text: Option<String>,
        params_file: Option<String>,
        params_text: Option<String>,
        seed: u64,
        agent: &str,
        noise_scale: f64,
    ) -> Result<Sim, JsError> {
        let grid = grid_text
            .as_deref()
            .map(|t| (grid_file.as_deref().unwrap_or("grid.xml"), t));
        let params = params_text
            .as_deref()
            .map(|t| (params_file.as_deref().unwrap_or("params.xml"), t));
        let parsed = load_maze(lab_file, lab_text, grid, params)
            .map_err(|e| JsError::new(&e.to_string()))?;
        let mut maze = parsed.value;
        maze.params = maze.params.with_noise_scale(noise_scale);
        let warnings = parsed.warnings.iter().map(|w| w.to_string()).collect();
        let session = session(&maze, seed, agent)?;
        Ok(Sim {
            session,
            maze,
            seed,
            agent: agent.to_string(),
            warnings,
        })
    }

    /// Runs up to `n` cycles (fewer once the run is over); returns how many ran.
    pub fn step(&mut self, n: u32) -> u32 {
        self.session.step_n(n)
    }

    /// Restarts the same maze, seed and agent from cycle 0.
    pub fn reset(&mut self) -> Result<(), JsError> {
        self.session = session(&self.maze, self.seed, &self.agent)?;
        Ok(())
    }

    /// The current cycle.
    pub fn cycle(&self) -> u32 {
        self.session.time()
    }

    /// Whether the run is over (SimTime reached or the robot finished).
    #[wasm_bindgen(js_name = isOver)]
    pub fn is_over(&self) -> bool {
        self.session.is_over()
    }

    /// The seed (as a BigInt).
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The agent profile name.
    pub fn agent(&self) -> String {
        self.agent.clone()
    }

    /// The lab's name.
    #[wasm_bindgen(js_name = labName)]
    pub fn lab_name(&self) -> String {
        self.maze.lab.name.clone()
    }

    /// `[width, height]` of the lab in units.
    #[wasm_bindgen(js_name = labSize)]
    pub fn lab_size(&self) -> Float64Array {
        Float64Array::from(&[self.maze.lab.width, self.maze.lab.height][..])
    }

    /// The lab's walls, copied and flattened: for each wall `[height, n, x0, y0, …, x(n-1),
    /// y(n-1)]` (lab units, corners counter-clockwise).
    pub fn walls(&self) -> Float64Array {
        let mut v = Vec::new();
        for w in &self.maze.lab.walls {
            v.push(w.height);
            v.push(w.corners.len() as f64);
            w.corners.iter().for_each(|c| v.extend([c.x, c.y]));
        }
        Float64Array::from(&v[..])
    }

    /// Warnings met while loading, each `file:line:col: warning: …`.
    pub fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    /// The panel summary (cycle, SimTime, per robot: state, LEDs, score, collisions, sensors,
    /// estimated and true pose, errors, success) as a plain object.
    pub fn summary(&self) -> Result<JsValue, JsError> {
        serde_wasm_bindgen::to_value(&self.session.summary())
            .map_err(|e| JsError::new(&e.to_string()))
    }

    /// Robot 1's poses, copied: `[x, y, heading, est_x, est_y, est_heading]` (NaN when no
    /// estimate), lab units and radians.
    pub fn poses(&self) -> Float64Array {
        let f = self.session.frame();
        let mut v = [f64::NAN; 6];
        if let Some(r) = f.robots.first() {
            v[..3].copy_from_slice(&[r.pose.x, r.pose.y, r.pose.heading]);
            if let Some(e) = r.estimated {
                v[3..].copy_from_slice(&[e.x, e.y, e.heading]);
            }
        }
        Float64Array::from(&v[..])
    }

    /// Robot 1's last IR readings, copied (NaN where not sent).
    #[wasm_bindgen(js_name = irValues)]
    pub fn ir_values(&self) -> Float64Array {
        let s = self.session.summary();
        let v: Vec<f64> = s
            .robots
            .first()
            .map(|r| r.ir.iter().map(|x| x.unwrap_or(f64::NAN)).collect())
            .unwrap_or_default();
        Float64Array::from(&v[..])
    }

    /// The state digest (FNV-1a, 16 hex digits) for native/WASM parity checks.
    pub fn digest(&self) -> String {
        format!("{:016x}", self.session.digest())
    }

    /// Robot 1's last cycles for the live plot, oldest first: six numbers per cycle (cycle, the
    /// four IR readings, the pose error), NaN where a value is missing.
    #[wasm_bindgen(js_name = plotHistory)]
    pub fn plot_history(&self) -> Vec<f32> {
        let nan = |v: Option<f64>| v.map_or(f32::NAN, |x| x as f32);
        self.session
            .history(0)
            .flat_map(|h| {
                let [a, b, c, d] = h.ir.map(nan);
                [h.cycle as f32, a, b, c, d, nan(h.pose_error)]
            })
            .collect()
    }

    /// The current render frame, serialised (postcard) for [`crate::renderer::Renderer::draw`],
    /// which may live in another module instance (the simulation runs in a Web Worker).
    #[wasm_bindgen(js_name = frameBytes)]
    pub fn frame_bytes(&self) -> Result<Vec<u8>, JsError> {
        postcard::to_allocvec(&self.session.frame()).map_err(|e| JsError::new(&e.to_string()))
    }
}
