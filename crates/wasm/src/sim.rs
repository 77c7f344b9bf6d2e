//! The simulation handle: a `rato-session` run plus what is needed to restart it.

use js_sys::Float64Array;
use rato_session::timeline::TimelineOptions;
use rato_session::{AnswerLog, Participant, RunFile, Session, SessionOptions, Timeline};
use rato_sim::format::{load_maze, Maze};
use rato_types::{Actions, DrawCommand, DrawShape, RobotSpec};
use wasm_bindgen::prelude::*;

/// The agent name of a robot driven by the page (a JavaScript or Python user agent).
pub const USER_AGENT: &str = "user";

/// Length of [`Sim::user_measures`]' array.
pub const MEASURES_LEN: usize = 15;

/// An opaque simulation: one maze, one seed, one agent profile or [`USER_AGENT`] (robot 1
/// only), on a timeline (keyframes in this module: any cycle of the run so far can be shown
/// again). A user agent answers each cycle's [`Sim::user_measures`] with [`Sim::answer`]; its
/// answers are logged, so going back in time re-simulates them.
#[wasm_bindgen]
pub struct Sim {
    timeline: Timeline,
    maze: Maze,
    seed: u64,
    agent: String,
    max_cycles: Option<u32>,
    warnings: Vec<String>,
}

fn js(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

fn flag(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

/// The run's timeline: the session rebuilt from the maze, seed and agent name when needed.
fn timeline(
    maze: &Maze,
    seed: u64,
    agent: &str,
    max_cycles: Option<u32>,
) -> Result<Timeline, JsError> {
    if agent != USER_AGENT {
        rato_session::by_name(agent).map_err(js)?;
    }
    let (maze, agent) = (maze.clone(), agent.to_string());
    // A user agent's answers, shared by every session the timeline rebuilds for this run.
    let log = AnswerLog::default();
    let build = move || {
        let options = SessionOptions {
            max_cycles,
            ..SessionOptions::default()
        };
        if agent == USER_AGENT {
            let user = Participant::External {
                name: USER_AGENT.into(),
                spec: RobotSpec::default(),
                log: log.clone(),
            };
            return Session::with_participants(maze.clone(), seed, vec![user], options);
        }
        Session::from_names(maze.clone(), seed, &[agent.as_str()], options)
    };
    Timeline::new(
        Box::new(build),
        TimelineOptions::default(),
        Some(crate::live_bytes),
    )
    .map_err(js)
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
        Ok(Sim {
            timeline: timeline(&maze, seed, agent, None)?,
            maze,
            seed,
            agent: agent.to_string(),
            max_cycles: None,
            warnings,
        })
    }

    /// Opens a `.ratorun` replay file: parses it (errors name the file and what is wrong),
    /// re-simulates the whole run and checks every keyframe digest; the run is then shown at
    /// its last cycle with the whole timeline available.
    #[wasm_bindgen(js_name = fromRunFile)]
    pub fn from_run_file(file: &str, text: &str) -> Result<Sim, JsError> {
        let run = RunFile::parse(file, text).map_err(js)?;
        let maze = run.maze(file).map_err(js)?;
        let mut sim = Sim {
            timeline: timeline(&maze, run.seed, &run.agent.profile, run.max_cycles)?,
            maze,
            seed: run.seed,
            agent: run.agent.profile.clone(),
            max_cycles: run.max_cycles,
            warnings: Vec::new(),
        };
        for k in &run.keyframes {
            let t = &mut sim.timeline;
            t.step_n(k.cycle.saturating_sub(t.session().time()));
            let actual = rato_session::runfile::digest_hex(t.session().digest());
            if t.session().time() != k.cycle || actual != k.digest {
                return Err(JsError::new(&format!(
                    "{file}: error: this build does not reproduce the run: at keyframe cycle {} \
                     the file has digest {}, this build {} at cycle {} (the agent or the \
                     simulator changed since RatoLab {} wrote it, or the file was edited)",
                    k.cycle,
                    k.digest,
                    actual,
                    t.session().time(),
                    run.ratolab
                )));
            }
        }
        Ok(sim)
    }

    /// The replay file of the run so far (up to the furthest cycle computed), pretty JSON;
    /// `noise` names the noise setting. The shown cycle stays.
    #[wasm_bindgen(js_name = runFile)]
    pub fn run_file(&mut self, noise: &str) -> Result<String, JsError> {
        let shown = self.timeline.session().time();
        let horizon = self.timeline.horizon();
        self.timeline.seek(horizon).map_err(js)?;
        let run = self.timeline.recorder().clone().finish(
            self.timeline.session(),
            noise,
            self.max_cycles,
        );
        self.timeline.seek(shown).map_err(js)?;
        Ok(run.to_json())
    }

    /// The embedded maze as `[name, lab XML, grid XML, parameters XML]` (what a replay file
    /// holds: the app shows it as the current maze).
    #[wasm_bindgen(js_name = mazeXml)]
    pub fn maze_xml(&self) -> Vec<String> {
        use rato_sim::format::{write_grid, write_lab, write_params};
        vec![
            self.maze.lab.name.clone(),
            write_lab(&self.maze.lab),
            write_grid(&self.maze.grid),
            write_params(&self.maze.params),
        ]
    }

    /// Runs up to `n` cycles from the shown one (fewer once the run is over); returns how many
    /// ran. From an earlier cycle this recomputes the (same) future.
    pub fn step(&mut self, n: u32) -> u32 {
        self.timeline.step_n(n)
    }

    /// Shows cycle `cycle` of the run so far (clamped to the furthest cycle computed):
    /// restores the last keyframe before it and re-simulates the rest. Returns the cycle.
    pub fn seek(&mut self, cycle: u32) -> Result<u32, JsError> {
        self.timeline.seek(cycle).map_err(js)
    }

    /// Sets the keyframe budget in bytes (default 64 MB); 0 keeps none (the worker's
    /// throwaway warm-up run).
    #[wasm_bindgen(js_name = setKeyframeBudget)]
    pub fn set_keyframe_budget(&mut self, bytes: f64) {
        let bytes = if bytes.is_finite() && bytes > 0.0 {
            bytes as usize
        } else {
            0
        };
        self.timeline.set_budget(bytes);
    }

    /// Robot 1 as a ghost overlay draws it, flattened: `[x, y, heading, n, x0, y0, …]` (the
    /// true pose, then the trail's n points), then `m` and per planned path `[kind, k, x0, y0,
    /// …]` (kind: 0 exploration, 1 known, 2 unknown, 3 return, 4 shortest); lab units.
    pub fn ghost(&self) -> Float64Array {
        use rato_types::PathKind;
        let f = self.timeline.session().frame();
        let mut v = Vec::new();
        if let Some(r) = f.robots.first() {
            v.extend([r.pose.x, r.pose.y, r.pose.heading, r.trail.len() as f64]);
            r.trail.iter().for_each(|p| v.extend([p.x, p.y]));
        } else {
            v.extend([f64::NAN, f64::NAN, f64::NAN, 0.0]);
        }
        v.push(f.paths.len() as f64);
        for p in &f.paths {
            let kind = match p.kind {
                PathKind::Exploration => 0.0,
                PathKind::Known => 1.0,
                PathKind::Unknown => 2.0,
                PathKind::Return => 3.0,
                PathKind::Shortest => 4.0,
            };
            v.extend([kind, p.points.len() as f64]);
            p.points.iter().for_each(|q| v.extend([q.x, q.y]));
        }
        Float64Array::from(&v[..])
    }

    /// The statistics of robot 1 at the furthest cycle computed, as `ratolab run --json` gives
    /// them (a plain object); the shown cycle stays.
    #[wasm_bindgen(js_name = finalStats)]
    pub fn final_stats(&mut self) -> Result<JsValue, JsError> {
        let shown = self.timeline.session().time();
        let horizon = self.timeline.horizon();
        self.timeline.seek(horizon).map_err(js)?;
        let stats = self.timeline.session().run_stats();
        self.timeline.seek(shown).map_err(js)?;
        use serde::Serialize;
        stats
            .first()
            .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
            .map_err(js)
    }

    /// The furthest cycle computed.
    pub fn horizon(&self) -> u32 {
        self.timeline.horizon()
    }

    /// Number of events of the run so far.
    #[wasm_bindgen(js_name = eventCount)]
    pub fn event_count(&self) -> usize {
        self.timeline.events().len()
    }

    /// The run's events from index `start` on, as plain objects (`{cycle, robot, event, …}`).
    #[wasm_bindgen(js_name = eventsFrom)]
    pub fn events_from(&self, start: usize) -> Result<JsValue, JsError> {
        let events = self.timeline.events();
        let tail = events.get(start.min(events.len())..).unwrap_or_default();
        // Plain objects (an event's kind is flattened into it, which serde-wasm-bindgen would
        // otherwise give as an ES Map).
        use serde::Serialize;
        tail.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
            .map_err(js)
    }

    /// `[interval, keyframes, keyframe bytes, copies (1: keyframes; 0: jumps back re-simulate
    /// from cycle 0), live heap bytes]`.
    #[wasm_bindgen(js_name = timelineInfo)]
    pub fn timeline_info(&self) -> Vec<f64> {
        let t = &self.timeline;
        vec![
            f64::from(t.interval()),
            t.keyframe_count() as f64,
            t.keyframe_bytes() as f64,
            f64::from(u8::from(t.keyframes_available())),
            crate::live_bytes() as f64,
        ]
    }

    /// Restarts the same maze, seed and agent from cycle 0 (a new timeline).
    pub fn reset(&mut self) -> Result<(), JsError> {
        self.timeline = timeline(&self.maze, self.seed, &self.agent, self.max_cycles)?;
        Ok(())
    }

    /// Sets the scoring mode (0 competitive, 1 C1 control, 2 C2 mapping, 3 C3/C4 planning) and
    /// restarts the run from cycle 0 with it. Modes 4–7 (the iris line editions) are refused.
    pub fn set_scoring(&mut self, mode: u32) -> Result<(), JsError> {
        if mode > rato_sim::course::MAX_SCORING_MODE {
            return Err(JsError::new(&format!(
                "scoring mode {mode} is not implemented (0 to 3; the line modes 4–7 are missing)"
            )));
        }
        self.maze.params.scoring_mode = mode;
        self.reset()
    }

    /// The scoring mode in effect.
    pub fn scoring(&self) -> u32 {
        self.maze.params.scoring_mode
    }

    /// Robot 1's reference `mapping.out` (mode 2) or `planning.out` (mode 3), built when the
    /// run started (Time 0, when the session is built), byte for byte as the official
    /// simulator writes it; `undefined` in other modes.
    pub fn course_reference(&self) -> Option<String> {
        self.timeline
            .session()
            .simulator()
            .course_reference(1)
            .map(|r| r.text())
    }

    /// The current cycle.
    pub fn cycle(&self) -> u32 {
        self.timeline.session().time()
    }

    /// Whether the run is over (SimTime reached or the robot finished).
    #[wasm_bindgen(js_name = isOver)]
    pub fn is_over(&self) -> bool {
        self.timeline.session().is_over()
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
        serde_wasm_bindgen::to_value(&self.timeline.session().summary())
            .map_err(|e| JsError::new(&e.to_string()))
    }

    /// The state digest (FNV-1a, 16 hex digits) for native/WASM parity checks.
    pub fn digest(&self) -> String {
        format!("{:016x}", self.timeline.session().digest())
    }

    /// Robot 1's last cycles for the live plot, oldest first: six numbers per cycle (cycle, the
    /// four IR readings, the pose error), NaN where a value is missing.
    #[wasm_bindgen(js_name = plotHistory)]
    pub fn plot_history(&self) -> Vec<f32> {
        let nan = |v: Option<f64>| v.map_or(f32::NAN, |x| x as f32);
        self.timeline
            .session()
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
        postcard::to_allocvec(&self.timeline.session().frame())
            .map_err(|e| JsError::new(&e.to_string()))
    }

    /// The Measures robot 1's user agent must answer now (`None` for a built-in agent or a
    /// cycle replayed from its answers), flat: `[time, ir0, ir1, ir2, ir3, compass°, ground,
    /// collision, gps_x, gps_y, start, stop, visiting_led, returning_led, end_led]`; NaN where
    /// not sent, booleans as 0 / 1.
    #[wasm_bindgen(js_name = userMeasures)]
    pub fn user_measures(&self) -> Option<Float64Array> {
        let m = self.timeline.session().pending_measures(0)?;
        let opt = |v: Option<f64>| v.unwrap_or(f64::NAN);
        let mut v = [f64::NAN; MEASURES_LEN];
        v[0] = f64::from(m.time);
        for (i, r) in m.ir.iter().enumerate() {
            v[1 + i] = opt(*r);
        }
        v[5] = opt(m.compass);
        v[6] = opt(m.ground.map(f64::from));
        v[7] = opt(m.collision.map(flag));
        v[8] = opt(m.gps.map(|p| p.x));
        v[9] = opt(m.gps.map(|p| p.y));
        v[10] = flag(m.buttons.start);
        v[11] = flag(m.buttons.stop);
        v[12] = flag(m.leds.visiting);
        v[13] = flag(m.leds.returning);
        v[14] = flag(m.leds.end);
        Some(Float64Array::from(&v[..]))
    }

    /// Robot 1's user agent answers: motor powers and LEDs (`undefined`: unchanged), applied
    /// in the next cycle, and its drawing of this cycle: an array of `rato_types::DrawCommand`
    /// values (`{add: {cell: {x, y, color: [r, g, b, a]}}}`, `"clear"`, …) in its own frame. A
    /// malformed drawing refuses the whole answer with the reason.
    #[allow(clippy::too_many_arguments)]
    pub fn answer(
        &mut self,
        left: Option<f64>,
        right: Option<f64>,
        visiting: Option<bool>,
        returning: Option<bool>,
        end: Option<bool>,
        draw: JsValue,
    ) -> Result<(), JsError> {
        let actions = Actions {
            left_motor: left,
            right_motor: right,
            visiting_led: visiting,
            returning_led: returning,
            end_led: end,
            ..Actions::default()
        };
        let draw: Vec<DrawCommand> = if draw.is_undefined() || draw.is_null() {
            Vec::new()
        } else {
            serde_wasm_bindgen::from_value(draw).map_err(|e| js(format!("draw: {e}")))?
        };
        self.timeline.answer(0, actions, draw).map_err(js)
    }

    /// The labels user agents drew, lab frame: `[{text: {x, y, text, color}}, …]` (the page
    /// draws text; the renderer draws cells and lines).
    #[wasm_bindgen(js_name = drawnTexts)]
    pub fn drawn_texts(&self) -> Result<JsValue, JsError> {
        let texts: Vec<DrawShape> = self
            .timeline
            .session()
            .drawing()
            .into_iter()
            .filter(|d| matches!(d, DrawShape::Text { .. }))
            .collect();
        serde_wasm_bindgen::to_value(&texts).map_err(js)
    }
}
