//! The simulation handle: a `rato-session` run plus what is needed to restart it.

use js_sys::Float64Array;
use rato_session::runfile::{KeyDigest, UserCode};
use rato_session::timeline::TimelineOptions;
use rato_session::{AnswerLog, Participant, RunFile, Session, SessionOptions, Timeline};
use rato_sim::format::{load_maze, Maze};
use rato_types::{Actions, DrawCommand, DrawShape, RobotSpec};
use wasm_bindgen::prelude::*;

/// The agent name of a robot driven by the page (a JavaScript or Python user agent).
pub const USER_AGENT: &str = "user";

pub use crate::user_io::MEASURES_LEN;
use crate::user_io::{status, IO_LEN};

/// An opaque simulation: one maze, one seed, one agent profile or [`USER_AGENT`], on a
/// timeline (keyframes in this module: any cycle of the run so far can be shown again). A user
/// agent answers each cycle's [`Sim::user_measures`] with [`Sim::answer`]; its answers are
/// logged, so going back in time re-simulates them.
///
/// A race ([`Sim::create_race`]) holds up to four agents (at most one of them the user's):
/// robots 1..N of one lab, or — ghosts — the first agent on the main timeline and every other
/// one alone on its own timeline from the same start, all stepped and shown at the same cycle.
#[wasm_bindgen]
pub struct Sim {
    timeline: Timeline,
    /// A ghost race's other runs (agents 2..N, each alone on the maze); empty otherwise.
    ghosts: Vec<Timeline>,
    maze: Maze,
    seed: u64,
    /// Every agent of the run (one unless it is a race).
    agents: Vec<String>,
    /// A race of independent runs (ghosts) rather than robots of one lab.
    ghost_race: bool,
    max_cycles: Option<u32>,
    warnings: Vec<String>,
    /// A user agent's run opened from a replay file: its code and the keyframes the page
    /// checks while it re-runs the code (the file's agent cannot run in here).
    replay: Option<(UserCode, Vec<KeyDigest>)>,
    /// The user agent's exchange buffer (layout: [`crate::user_io`]); boxed, so its address
    /// stays while the handle lives.
    io: Box<[f64; IO_LEN]>,
}

fn js(e: impl std::fmt::Display) -> JsError {
    JsError::new(&e.to_string())
}

/// The run's timeline: the session (robots 1..N driven by `agents`, each a profile name or
/// [`USER_AGENT`]) rebuilt from the maze, seed and agent names when needed.
fn timeline(
    maze: &Maze,
    seed: u64,
    agents: &[String],
    max_cycles: Option<u32>,
) -> Result<Timeline, JsError> {
    for agent in agents.iter().filter(|a| *a != USER_AGENT) {
        rato_session::by_name(agent).map_err(js)?;
    }
    let (maze, agents) = (maze.clone(), agents.to_vec());
    // A user agent's answers, shared by every session the timeline rebuilds for this run.
    let log = AnswerLog::default();
    let build = move || {
        let options = SessionOptions {
            max_cycles,
            ..SessionOptions::default()
        };
        let mut robots = Vec::with_capacity(agents.len());
        for name in &agents {
            robots.push(if name == USER_AGENT {
                Participant::External {
                    name: USER_AGENT.into(),
                    spec: RobotSpec::default(),
                    log: log.clone(),
                }
            } else {
                Participant::Agent {
                    name: name.clone(),
                    agent: rato_session::by_name(name)
                        .map_err(rato_session::SessionError::UnknownAgent)?,
                }
            });
        }
        Session::with_participants(maze.clone(), seed, robots, options)
    };
    let mut timeline = Timeline::new(
        Box::new(build),
        TimelineOptions::default(),
        Some(crate::live_bytes),
    )
    .map_err(js)?;
    timeline.set_clock(crate::now_ms);
    Ok(timeline)
}

/// The text files of a maze as the page sends them: `(file name, text)`, grid and
/// parameters optional.
struct MazeFiles<'a> {
    lab: (&'a str, &'a str),
    grid: (Option<String>, Option<String>),
    params: (Option<String>, Option<String>),
}

impl Sim {
    fn build(
        files: MazeFiles<'_>,
        seed: u64,
        agents: Vec<String>,
        ghost_race: bool,
        noise_scale: f64,
    ) -> Result<Sim, JsError> {
        let grid = files
            .grid
            .1
            .as_deref()
            .map(|t| (files.grid.0.as_deref().unwrap_or("grid.xml"), t));
        let params = files
            .params
            .1
            .as_deref()
            .map(|t| (files.params.0.as_deref().unwrap_or("params.xml"), t));
        let parsed = load_maze(files.lab.0, files.lab.1, grid, params)
            .map_err(|e| JsError::new(&e.to_string()))?;
        let mut maze = parsed.value;
        maze.params = maze.params.with_noise_scale(noise_scale);
        let warnings = parsed.warnings.iter().map(|w| w.to_string()).collect();
        let starts = maze.grid.positions.len();
        if agents.len() > 1 && !ghost_race && starts < agents.len() {
            return Err(js(format!(
                "{}: error: this maze's start grid has {starts} position{}: a race of {} robots \
                 in one lab needs {} (race them as ghosts instead)",
                files.grid.0.as_deref().unwrap_or(files.lab.0),
                if starts == 1 { "" } else { "s" },
                agents.len(),
                agents.len()
            )));
        }
        let mut sim = Sim {
            timeline: timeline(&maze, seed, &agents[..1], None)?,
            ghosts: Vec::new(),
            maze,
            seed,
            agents,
            ghost_race,
            max_cycles: None,
            warnings,
            replay: None,
            io: Box::new([f64::NAN; IO_LEN]),
        };
        sim.rebuild()?;
        Ok(sim)
    }

    /// New timelines from cycle 0 for the maze, seed and agents.
    fn rebuild(&mut self) -> Result<(), JsError> {
        let (maze, seed, max) = (&self.maze, self.seed, self.max_cycles);
        if self.ghost_race {
            self.timeline = timeline(maze, seed, &self.agents[..1], max)?;
            self.ghosts = self.agents[1..]
                .iter()
                .map(|a| timeline(maze, seed, std::slice::from_ref(a), max))
                .collect::<Result<_, _>>()?;
        } else {
            self.timeline = timeline(maze, seed, &self.agents, max)?;
            self.ghosts.clear();
        }
        Ok(())
    }

    /// Every timeline of the run: the main one, then a ghost race's others.
    fn runs(&self) -> impl Iterator<Item = &Timeline> {
        std::iter::once(&self.timeline).chain(self.ghosts.iter())
    }

    /// The timeline and robot index of the user agent, if the run has one.
    fn user_run(&mut self) -> Option<(&mut Timeline, usize)> {
        let i = self.agents.iter().position(|a| a == USER_AGENT)?;
        match (self.ghost_race, i) {
            (false, _) => Some((&mut self.timeline, i)),
            (true, 0) => Some((&mut self.timeline, 0)),
            (true, _) => self.ghosts.get_mut(i - 1).map(|t| (t, 0)),
        }
    }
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
        let files = MazeFiles {
            lab: (lab_file, lab_text),
            grid: (grid_file, grid_text),
            params: (params_file, params_text),
        };
        Sim::build(files, seed, vec![agent.to_string()], false, noise_scale)
    }

    /// Creates a race of `agents` (2 to 4 profile names, at most one [`USER_AGENT`]) on one
    /// maze and seed: robots 1..N of one lab (the maze's grid needs N start positions), or
    /// with `ghosts` independent runs from start 1 shown together (agent 1 drawn as the run,
    /// the others by [`Sim::race_ghost`]). Otherwise as [`Sim::create`].
    #[allow(clippy::too_many_arguments)]
    #[wasm_bindgen(js_name = createRace)]
    pub fn create_race(
        lab_file: &str,
        lab_text: &str,
        grid_file: Option<String>,
        grid_text: Option<String>,
        params_file: Option<String>,
        params_text: Option<String>,
        seed: u64,
        agents: Vec<String>,
        ghosts: bool,
        noise_scale: f64,
    ) -> Result<Sim, JsError> {
        if agents.len() < 2 || agents.len() > rato_session::MAX_RACERS {
            return Err(js(format!(
                "a race needs 2 to {} agents (got {})",
                rato_session::MAX_RACERS,
                agents.len()
            )));
        }
        if agents.iter().filter(|a| *a == USER_AGENT).count() > 1 {
            return Err(js(
                "a race can hold your own agent once (the page runs one user agent)",
            ));
        }
        let files = MazeFiles {
            lab: (lab_file, lab_text),
            grid: (grid_file, grid_text),
            params: (params_file, params_text),
        };
        Sim::build(files, seed, agents, ghosts, noise_scale)
    }

    /// Opens a `.ratorun` replay file: parses it (errors name the file and what is wrong),
    /// re-simulates the whole run and checks every keyframe digest; the run is then shown at
    /// its last cycle with the whole timeline available. A user agent's run is left at cycle 0
    /// with its code ([`Sim::replay_code`]): the page re-runs the code, checking
    /// [`Sim::replay_keyframes`].
    #[wasm_bindgen(js_name = fromRunFile)]
    pub fn from_run_file(file: &str, text: &str) -> Result<Sim, JsError> {
        let run = RunFile::parse(file, text).map_err(js)?;
        let maze = run.maze(file).map_err(js)?;
        let agents = vec![run.agent.profile.clone()];
        let mut sim = Sim {
            timeline: timeline(&maze, run.seed, &agents, run.max_cycles)?,
            ghosts: Vec::new(),
            maze,
            seed: run.seed,
            agents,
            ghost_race: false,
            max_cycles: run.max_cycles,
            warnings: Vec::new(),
            replay: None,
            io: Box::new([f64::NAN; IO_LEN]),
        };
        if let Some(user) = run.agent.user {
            // Only the page runs the code: it steps the run and checks these keyframes.
            sim.replay = Some((user, run.keyframes));
            return Ok(sim);
        }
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
    /// `noise` names the noise setting; a user agent's run embeds its `language` and `code`
    /// (the page re-runs it to replay the file). The shown cycle stays.
    #[wasm_bindgen(js_name = runFile)]
    pub fn run_file(
        &mut self,
        noise: &str,
        language: Option<String>,
        code: Option<String>,
    ) -> Result<String, JsError> {
        if self.agents.len() > 1 {
            return Err(js(
                "a race is not saved as a .ratorun: the format holds one agent's run (save each \
                 agent's own run instead)",
            ));
        }
        let user = match (self.agents[0] == USER_AGENT, language, code) {
            (false, _, _) => None,
            (true, Some(language), Some(code)) => Some(UserCode { language, code }),
            (true, _, _) => return Err(js("a user agent's run file needs the agent's code")),
        };
        let shown = self.timeline.session().time();
        let horizon = self.timeline.horizon();
        self.timeline.seek(horizon).map_err(js)?;
        let mut run = self.timeline.recorder().clone().finish(
            self.timeline.session(),
            noise,
            self.max_cycles,
        );
        run.agent.user = user;
        self.timeline.seek(shown).map_err(js)?;
        Ok(run.to_json())
    }

    /// The code of a user agent's run opened from a file: `[language, code]`, else empty.
    #[wasm_bindgen(js_name = replayCode)]
    pub fn replay_code(&self) -> Vec<String> {
        self.replay
            .as_ref()
            .map(|(u, _)| vec![u.language.clone(), u.code.clone()])
            .unwrap_or_default()
    }

    /// The keyframes of a user agent's run opened from a file, `[{cycle, digest}, …]` (the
    /// page checks its re-run against them); empty otherwise.
    #[wasm_bindgen(js_name = replayKeyframes)]
    pub fn replay_keyframes(&self) -> Result<JsValue, JsError> {
        let none = Vec::new();
        let keys = self.replay.as_ref().map_or(&none, |(_, k)| k);
        use serde::Serialize;
        keys.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
            .map_err(js)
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
        if self.ghosts.is_empty() {
            return self.timeline.step_n(n);
        }
        // A ghost race: every run that is not over advances one cycle at a time, together.
        let mut ran = 0;
        while ran < n && !self.is_over() {
            std::iter::once(&mut self.timeline)
                .chain(self.ghosts.iter_mut())
                .for_each(|t| {
                    t.step_n(1);
                });
            ran += 1;
        }
        ran
    }

    /// Shows cycle `cycle` of the run so far (clamped to the furthest cycle computed):
    /// restores the last keyframe before it and re-simulates the rest. Returns the cycle.
    pub fn seek(&mut self, cycle: u32) -> Result<u32, JsError> {
        for g in &mut self.ghosts {
            g.seek(cycle).map_err(js)?;
        }
        self.timeline.seek(cycle).map_err(js)?;
        Ok(self.cycle())
    }

    /// Re-places the keyframes for about `slice_ms` while the page is idle
    /// (`rato_session::Timeline::refine`: the dearest gap a jump re-simulates shrinks towards
    /// the run's cost over the keyframes); true while there is more to do. Single runs only.
    pub fn refine(&mut self, slice_ms: f64) -> Result<bool, JsError> {
        if !self.ghosts.is_empty() || !slice_ms.is_finite() {
            return Ok(false);
        }
        self.timeline.refine(slice_ms.max(0.0)).map_err(js)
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
        // A ghost race shares the budget among its runs.
        let share = bytes / (1 + self.ghosts.len());
        self.timeline.set_budget(share);
        self.ghosts.iter_mut().for_each(|g| g.set_budget(share));
    }

    /// Robot 1 as a ghost overlay draws it, flattened: `[x, y, heading, n, x0, y0, …]` (the
    /// true pose, then the trail's n points), then `m` and per planned path `[kind, k, x0, y0,
    /// …]` (kind: 0 exploration, 1 known, 2 unknown, 3 return, 4 shortest); lab units.
    pub fn ghost(&self) -> Float64Array {
        ghost_of(self.timeline.session())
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

    /// The furthest cycle computed (of any run of a race).
    pub fn horizon(&self) -> u32 {
        self.runs().map(Timeline::horizon).max().unwrap_or(0)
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

    /// `[widest gap between keyframes (cycles), keyframes, keyframe bytes, copies (1:
    /// keyframes; 0: jumps back re-simulate from cycle 0), live heap bytes, dearest gap (ms of
    /// re-simulation), near keyframes, re-placed (1: the keyframes were re-placed for the
    /// furthest cycle, `refine`)]`.
    #[wasm_bindgen(js_name = timelineInfo)]
    pub fn timeline_info(&self) -> Vec<f64> {
        let t = &self.timeline;
        vec![
            f64::from(t.interval()),
            t.keyframe_count() as f64,
            t.keyframe_bytes() as f64,
            f64::from(u8::from(t.keyframes_available())),
            crate::live_bytes() as f64,
            t.max_gap_cost(),
            t.near_count() as f64,
            f64::from(u8::from(t.refined())),
        ]
    }

    /// Restarts the same maze, seed and agent from cycle 0 (a new timeline).
    pub fn reset(&mut self) -> Result<(), JsError> {
        self.rebuild()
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

    /// Robot 1's agent's own map (mode 2) or path file (mode 3) so far, read off its belief
    /// (`Session::agent_course_output`); `undefined` in other modes or for an agent that
    /// takes no part in the course challenges.
    #[wasm_bindgen(js_name = agentCourseOutput)]
    pub fn agent_course_output(&self) -> Option<String> {
        self.timeline.session().agent_course_output()
    }

    /// The current cycle (of a ghost race: the latest of its runs, which end at their own
    /// cycles).
    pub fn cycle(&self) -> u32 {
        self.runs().map(|t| t.session().time()).max().unwrap_or(0)
    }

    /// Whether the run is over (SimTime reached or every robot finished; a ghost race: every
    /// run).
    #[wasm_bindgen(js_name = isOver)]
    pub fn is_over(&self) -> bool {
        self.runs().all(|t| t.session().is_over())
    }

    /// The seed (as a BigInt).
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The agent profile name (a race's first agent).
    pub fn agent(&self) -> String {
        self.agents[0].clone()
    }

    /// The race's results table at the shown cycle: one row per agent (`lane`, the `ratolab
    /// run --json` fields, `return_ratio`, `winner` once the race is over), plain objects;
    /// `undefined` for a run that is not a race.
    #[wasm_bindgen(js_name = raceResults)]
    pub fn race_results(&self) -> Result<JsValue, JsError> {
        if self.agents.len() < 2 {
            return Ok(JsValue::UNDEFINED);
        }
        let stats: Vec<_> = self.runs().flat_map(|t| t.session().run_stats()).collect();
        let rows =
            rato_session::race::results(stats, self.maze.params.scoring_mode, self.is_over());
        use serde::Serialize;
        rows.serialize(&serde_wasm_bindgen::Serializer::json_compatible())
            .map_err(js)
    }

    /// How many ghost runs a ghost race shows besides the main one (0 otherwise).
    #[wasm_bindgen(js_name = raceGhostCount)]
    pub fn race_ghost_count(&self) -> usize {
        self.ghosts.len()
    }

    /// Ghost run `index` (0-based: agent 2 is ghost 0) at the shown cycle, flattened as
    /// [`Sim::ghost`] gives it; empty for no such ghost.
    #[wasm_bindgen(js_name = raceGhost)]
    pub fn race_ghost(&self, index: usize) -> Float64Array {
        self.ghosts.get(index).map_or_else(
            || Float64Array::new_with_length(0),
            |g| ghost_of(g.session()),
        )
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
    pub fn user_measures(&mut self) -> Option<Float64Array> {
        let (t, i) = self.user_run()?;
        let m = t.session().pending_measures(i)?;
        let mut v = [f64::NAN; MEASURES_LEN];
        crate::user_io::encode_measures(m, &mut v);
        Some(Float64Array::from(&v[..]))
    }

    /// Where the user agent's exchange buffer starts in the module's memory (a byte address;
    /// [`crate::user_io::IO_LEN`] `f64`s, layout in [`crate::user_io`]). The page views it as a
    /// `Float64Array` over `wasmMemory().buffer` (a new view when the memory has grown).
    #[wasm_bindgen(js_name = userIo)]
    pub fn user_io(&self) -> usize {
        self.io.as_ptr() as usize
    }

    /// Writes the Measures robot 1's user agent must answer now into the exchange buffer, if
    /// any; returns the [`crate::user_io::status`] bits (`PENDING`, `OVER`).
    #[wasm_bindgen(js_name = userPoll)]
    pub fn user_poll(&mut self) -> u32 {
        let mut bits = if self.is_over() { status::OVER } else { 0 };
        let mut v = [f64::NAN; MEASURES_LEN];
        let pending = self
            .user_run()
            .and_then(|(t, i)| t.session().pending_measures(i))
            .map(|m| crate::user_io::encode_measures(m, &mut v));
        if pending.is_some() {
            self.io[..MEASURES_LEN].copy_from_slice(&v);
            bits |= status::PENDING;
        }
        bits
    }

    /// One cycle of a run with a user agent: with `answer`, the answer in the exchange buffer
    /// first (as [`Sim::answer`] without drawing); then a step and [`Sim::user_poll`]. Returns
    /// the [`crate::user_io::status`] bits (`RAN` when a cycle ran).
    #[wasm_bindgen(js_name = userStep)]
    pub fn user_step(&mut self, answer: bool) -> Result<u32, JsError> {
        if answer {
            let actions = crate::user_io::decode_actions(&self.io[..]);
            let (t, i) = self
                .user_run()
                .ok_or_else(|| js("this run has no user agent"))?;
            t.answer(i, actions, Vec::new()).map_err(js)?;
        }
        let ran = if self.step(1) == 1 { status::RAN } else { 0 };
        Ok(ran | self.user_poll())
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
        let (t, i) = self
            .user_run()
            .ok_or_else(|| js("this run has no user agent"))?;
        t.answer(i, actions, draw).map_err(js)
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

/// Robot 1 of `session` flattened for the ghost overlay (see [`Sim::ghost`]).
fn ghost_of(session: &Session) -> Float64Array {
    use rato_types::PathKind;
    let f = session.frame();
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
