//! `.ratorun` replay files: one JSON object that re-simulates a run bit for bit — the maze
//! embedded (Lab, Grid and Parameters XML as `rato_sim::format`'s writers give them, noise
//! applied), the seed, the agent profile and its full configuration (JSON), the noise preset's name,
//! the cycle cap, the final statistics and the state digest at every keyframe (cycle 0, every
//! `keyframe_interval` cycles, and the last cycle).
//!
//! [`RunFile::parse`] names what is wrong with a file (not JSON, truncated, another format, a
//! newer version, a missing or ill-typed field, digests out of order); [`RunFile::verify`]
//! re-simulates it and reports the first keyframe whose digest differs.

use rato_sim::format::{load_maze, write_grid, write_lab, write_params, Maze};
use serde::{Deserialize, Serialize};

use crate::agents;
use crate::session::{Session, SessionError, SessionOptions};
use crate::stats::RunStats;

/// The `format` field of every replay file.
pub const FORMAT: &str = "ratorun";
/// The format version this build writes (and the newest it reads).
pub const VERSION: u32 = 2;
/// The oldest format version this build reads. Version 1 recorded the agent's configuration
/// as its `Debug` text (a JSON string); version 2 as a JSON object.
pub const OLDEST_VERSION: u32 = 1;
/// The default keyframe interval, cycles (the CLI's and the browser's).
pub const DEFAULT_KEYFRAME_INTERVAL: u32 = 200;
/// Largest replay file read, bytes (a run of 10 million cycles has ~50 000 digests, ~2 MB).
pub const MAX_FILE_BYTES: usize = 16 * 1024 * 1024;

/// One replay file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunFile {
    /// Always [`FORMAT`].
    pub format: String,
    /// The format version ([`OLDEST_VERSION`] to [`VERSION`]; this build writes [`VERSION`]).
    pub version: u32,
    /// The RatoLab version that wrote the file.
    pub ratolab: String,
    /// The maze, embedded.
    pub maze: EmbeddedMaze,
    /// The simulator seed.
    pub seed: u64,
    /// The agent of robot 1.
    pub agent: AgentRecord,
    /// The noise preset the run used (informational: the parameters hold the noise itself):
    /// `maze`, `default`, `none`, or `×K` for the browser's noise scale K.
    pub noise: String,
    /// The cycle cap the run had (`None`: SimTime, or 100 000 when untimed).
    pub max_cycles: Option<u32>,
    /// Cycles the recorded run lasted.
    pub cycles: u32,
    /// Cycles between keyframes.
    pub keyframe_interval: u32,
    /// The state digest ([`Session::digest`]) at cycle 0, every `keyframe_interval` cycles and
    /// the last cycle, ascending.
    pub keyframes: Vec<KeyDigest>,
    /// The statistics at the last cycle (`wall_ms` 0), one per robot.
    pub stats: Vec<RunStats>,
}

/// The maze of a replay file, as text.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EmbeddedMaze {
    /// The lab's name.
    pub name: String,
    /// Lab XML.
    pub lab_xml: String,
    /// Grid XML.
    pub grid_xml: String,
    /// Parameters XML (the run's noise applied).
    pub params_xml: String,
}

/// The agent of a replay file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AgentRecord {
    /// Registry name ([`agents::by_name`]), or [`USER_PROFILE`] for the web app's own agent.
    pub profile: String,
    /// Its full configuration as the recording build had it: a JSON object, every group and
    /// constant by name ([`agents::config_json`]); in a version 1 file, a string (its `Debug`
    /// text, [`agents::config_debug_text`]). `{}` for a user agent.
    pub config: serde_json::Value,
    /// A user agent's code ([`USER_PROFILE`] only): the web app re-runs it to replay the run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub user: Option<UserCode>,
}

/// The profile name of a run driven by the web app's own agent (JavaScript or Python).
pub const USER_PROFILE: &str = "user";

/// A user agent's code, as the web app ran it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UserCode {
    /// `javascript` or `python`.
    pub language: String,
    /// The module (JavaScript) or the `mainRob.py` program (Python).
    pub code: String,
}

/// The digest of one keyframe.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct KeyDigest {
    /// The cycle.
    pub cycle: u32,
    /// [`Session::digest`] as 16 hex digits.
    pub digest: String,
}

/// What is wrong with a replay file (or its run); `Display` starts with the file name.
#[derive(Debug, Clone, PartialEq)]
pub struct RunFileError {
    /// The file name, as given.
    pub file: String,
    /// `line:col` in the file, when the problem has a place.
    pub at: Option<(usize, usize)>,
    /// What is wrong.
    pub message: String,
}

impl std::fmt::Display for RunFileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.at {
            Some((l, c)) => write!(f, "{}:{l}:{c}: error: {}", self.file, self.message),
            None => write!(f, "{}: error: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for RunFileError {}

fn error(file: &str, message: impl Into<String>) -> RunFileError {
    RunFileError {
        file: file.to_string(),
        at: None,
        message: message.into(),
    }
}

/// Formats a digest as a replay file stores it.
pub fn digest_hex(digest: u64) -> String {
    format!("{digest:016x}")
}

/// Collects the keyframe digests of a run as it goes: create it on the fresh session, call
/// [`Recorder::observe`] after every step, [`Recorder::finish`] at the end.
#[derive(Debug, Clone)]
pub struct Recorder {
    interval: u32,
    keyframes: Vec<KeyDigest>,
}

impl Recorder {
    /// A recorder for `session` at cycle 0, a keyframe every `interval` cycles (at least 1).
    pub fn new(session: &Session, interval: u32) -> Self {
        let mut r = Self {
            interval: interval.max(1),
            keyframes: Vec::new(),
        };
        r.push(session);
        r
    }

    /// Records a keyframe when the session's cycle is one (call after every step).
    pub fn observe(&mut self, session: &Session) {
        let t = session.time();
        if t.is_multiple_of(self.interval) && self.keyframes.last().is_none_or(|k| k.cycle < t) {
            self.push(session);
        }
    }

    /// The keyframes recorded so far.
    pub fn keyframes(&self) -> &[KeyDigest] {
        &self.keyframes
    }

    fn push(&mut self, session: &Session) {
        self.keyframes.push(KeyDigest {
            cycle: session.time(),
            digest: digest_hex(session.digest()),
        });
    }

    /// The replay file of `session` as it stands (its last cycle gets a keyframe).
    /// `noise` names the preset; `max_cycles` is the cap the session was built with.
    pub fn finish(mut self, session: &Session, noise: &str, max_cycles: Option<u32>) -> RunFile {
        if self
            .keyframes
            .last()
            .is_none_or(|k| k.cycle < session.time())
        {
            self.push(session);
        }
        let maze = session.maze();
        let profile = session
            .run_stats()
            .first()
            .map(|s| s.agent.clone())
            .unwrap_or_default();
        RunFile {
            format: FORMAT.to_string(),
            version: VERSION,
            ratolab: env!("CARGO_PKG_VERSION").to_string(),
            maze: EmbeddedMaze {
                name: maze.lab.name.clone(),
                lab_xml: write_lab(&maze.lab),
                grid_xml: write_grid(&maze.grid),
                params_xml: write_params(&maze.params),
            },
            seed: session.seed(),
            agent: AgentRecord {
                config: agents::config_json(&profile)
                    .unwrap_or_else(|| serde_json::Value::Object(Default::default())),
                profile,
                user: None,
            },
            noise: noise.to_string(),
            max_cycles,
            cycles: session.time(),
            keyframe_interval: self.interval,
            keyframes: self.keyframes,
            stats: session.run_stats(),
        }
    }
}

/// The first keyframe at which a re-simulation differs from the file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Divergence {
    /// The keyframe's cycle.
    pub cycle: u32,
    /// The digest in the file.
    pub expected: String,
    /// The digest of this build's run (`None`: the run ended before this cycle).
    pub actual: Option<String>,
}

/// The outcome of [`RunFile::verify`].
#[derive(Debug, Clone, PartialEq)]
pub struct Verification {
    /// Keyframes compared (all of them when nothing diverged).
    pub keyframes_checked: usize,
    /// The first diverging keyframe, if any.
    pub divergence: Option<Divergence>,
    /// Cycles this build's run lasted.
    pub cycles: u32,
    /// The statistics differ from the file's (besides `wall_ms`).
    pub stats_differ: bool,
    /// Where this build's agent configuration differs from the file's, if it does: the
    /// changed constants by path (`mapping.wall_margin: file 0.3, this build 0.15`, at most
    /// three, then how many more); for a version 1 file, the first differing line of the
    /// `Debug` texts (`line N: file «…», this build «…»`).
    pub config_difference: Option<String>,
}

impl Verification {
    /// This build reproduces the file: every digest, the length and the statistics.
    pub fn reproduced(&self) -> bool {
        self.divergence.is_none() && !self.stats_differ
    }
}

impl RunFile {
    /// Parses and checks a replay file; `file` names it in errors.
    pub fn parse(file: &str, text: &str) -> Result<RunFile, RunFileError> {
        if text.len() > MAX_FILE_BYTES {
            return Err(error(
                file,
                format!("the file is larger than the {MAX_FILE_BYTES}-byte limit for replay files"),
            ));
        }
        let located = |e: serde_json::Error, what: &str| RunFileError {
            file: file.to_string(),
            at: Some((e.line(), e.column())),
            message: match e.classify() {
                serde_json::error::Category::Eof => {
                    format!("the file ends early: it is truncated ({what})")
                }
                _ => format!("{what}: {e}"),
            },
        };
        let value: serde_json::Value =
            serde_json::from_str(text).map_err(|e| located(e, "not a JSON replay file"))?;
        let obj = value
            .as_object()
            .ok_or_else(|| error(file, "not a replay file: the JSON is not an object"))?;
        match obj.get("format").and_then(|f| f.as_str()) {
            Some(FORMAT) => {}
            Some(other) => {
                return Err(error(
                    file,
                    format!("not a replay file: format is \"{other}\", not \"{FORMAT}\""),
                ))
            }
            None => {
                return Err(error(
                    file,
                    format!("not a replay file: no \"format\": \"{FORMAT}\" field"),
                ))
            }
        }
        let version = obj.get("version").and_then(|v| v.as_u64());
        match version {
            Some(v) if (u64::from(OLDEST_VERSION)..=u64::from(VERSION)).contains(&v) => {}
            Some(v) if v > u64::from(VERSION) => {
                let by = obj.get("ratolab").and_then(|v| v.as_str()).unwrap_or("?");
                return Err(error(
                    file,
                    format!(
                        "format version {v} (written by RatoLab {by}) is newer than this build \
                         reads (version {VERSION}, RatoLab {}): update RatoLab",
                        env!("CARGO_PKG_VERSION")
                    ),
                ));
            }
            Some(v) => {
                return Err(error(
                    file,
                    format!(
                        "format version {v} is not one this build reads (versions \
                         {OLDEST_VERSION} to {VERSION})"
                    ),
                ))
            }
            None => {
                return Err(error(
                    file,
                    format!(
                        "no format version (a \"version\" number; this build reads versions \
                         {OLDEST_VERSION} to {VERSION})"
                    ),
                ))
            }
        }
        let run: RunFile =
            serde_json::from_str(text).map_err(|e| located(e, "malformed replay file"))?;
        run.check(file)?;
        Ok(run)
    }

    /// Consistency of the fields (an edited file that still parses).
    fn check(&self, file: &str) -> Result<(), RunFileError> {
        let bad = |m: String| Err(error(file, m));
        if self.keyframe_interval == 0 {
            return bad("keyframe_interval is 0".into());
        }
        if self.keyframes.first().map(|k| k.cycle) != Some(0) {
            return bad("the first keyframe must be cycle 0".into());
        }
        for (i, k) in self.keyframes.iter().enumerate() {
            if k.digest.len() != 16 || !k.digest.bytes().all(|b| b.is_ascii_hexdigit()) {
                return bad(format!(
                    "keyframe {i} (cycle {}): digest \"{}\" is not 16 hex digits",
                    k.cycle, k.digest
                ));
            }
            let last = i + 1 == self.keyframes.len();
            if let Some(prev) = i.checked_sub(1).map(|p| &self.keyframes[p]) {
                if k.cycle <= prev.cycle {
                    return bad(format!(
                        "keyframe {i}: cycle {} does not follow cycle {}",
                        k.cycle, prev.cycle
                    ));
                }
            }
            if !last && k.cycle % self.keyframe_interval != 0 {
                return bad(format!(
                    "keyframe {i}: cycle {} is not a multiple of keyframe_interval {}",
                    k.cycle, self.keyframe_interval
                ));
            }
        }
        if self.keyframes.last().map(|k| k.cycle) != Some(self.cycles) {
            return bad(format!(
                "the last keyframe is not the last cycle ({}): the keyframes are incomplete",
                self.cycles
            ));
        }
        if self.stats.is_empty() {
            return bad("no statistics".into());
        }
        if self.agent.profile == USER_PROFILE {
            return match &self.agent.user {
                None => bad(
                    "a run of a user agent without its code (agent.user): it cannot be replayed"
                        .into(),
                ),
                Some(u) if u.language != "javascript" && u.language != "python" => bad(format!(
                    "agent.user.language must be \"javascript\" or \"python\", not {:?}",
                    u.language
                )),
                Some(_) => Ok(()),
            };
        }
        if self.agent.user.is_some() {
            return bad(format!(
                "agent.user (a user agent's code) in a run of the built-in agent '{}'",
                self.agent.profile
            ));
        }
        if agents::summary(&self.agent.profile).is_none() {
            return bad(format!(
                "agent profile '{}' is not known to this build (known: {})",
                self.agent.profile,
                agents::names().join(", ")
            ));
        }
        match (self.version, &self.agent.config) {
            (1, serde_json::Value::String(_)) => {}
            (1, _) => {
                return bad(
                    "agent.config must be a string (the configuration's text) in format \
                     version 1"
                        .into(),
                )
            }
            (_, serde_json::Value::Object(_)) => {}
            (v, _) => {
                return bad(format!(
                    "agent.config must be a JSON object (the agent's configuration) in format \
                     version {v}"
                ))
            }
        }
        Ok(())
    }

    /// The embedded maze, parsed (errors located inside the embedded text, e.g.
    /// `run.ratorun#lab_xml:3:5: error: …`).
    pub fn maze(&self, file: &str) -> Result<Maze, RunFileError> {
        let (lab, grid, params) = (
            format!("{file}#lab_xml"),
            format!("{file}#grid_xml"),
            format!("{file}#params_xml"),
        );
        load_maze(
            &lab,
            &self.maze.lab_xml,
            Some((&grid, &self.maze.grid_xml)),
            Some((&params, &self.maze.params_xml)),
        )
        .map(|p| p.value)
        .map_err(|e| error(file, format!("the embedded maze does not load:\n{e}")))
    }

    /// A fresh session of the recorded run (cycle 0), with `options` (its cycle cap replaced
    /// by the file's).
    pub fn session(&self, file: &str, options: SessionOptions) -> Result<Session, RunFileError> {
        if let Some(user) = &self.agent.user {
            return Err(error(
                file,
                format!(
                    "this run was made by a user agent in the web app: its {} code is in the \
                     file (agent.user) and only the web app runs it; open the file there (Open… \
                     or drop it on the page) to replay it",
                    if user.language == "python" {
                        "Python"
                    } else {
                        "JavaScript"
                    }
                ),
            ));
        }
        let maze = self.maze(file)?;
        let options = SessionOptions {
            max_cycles: self.max_cycles,
            ..options
        };
        Session::from_names(maze, self.seed, &[self.agent.profile.as_str()], options)
            .map_err(|e: SessionError| error(file, e.to_string()))
    }

    /// The digest the file holds at `cycle`, if that cycle is a keyframe.
    pub fn digest_at(&self, cycle: u32) -> Option<&str> {
        self.keyframes
            .iter()
            .find(|k| k.cycle == cycle)
            .map(|k| k.digest.as_str())
    }

    /// Re-simulates the run with this build and compares every keyframe digest, the run's
    /// length and its statistics.
    pub fn verify(&self, file: &str) -> Result<Verification, RunFileError> {
        let options = SessionOptions {
            record_events: false,
            trail_len: 0,
            history_len: 0,
            ..SessionOptions::default()
        };
        let mut session = self.session(file, options)?;
        let mut checked = 0;
        let mut divergence = None;
        for k in &self.keyframes {
            session.step_n(k.cycle - session.time().min(k.cycle));
            let actual = (session.time() == k.cycle).then(|| digest_hex(session.digest()));
            if actual.as_deref() != Some(k.digest.as_str()) {
                divergence = Some(Divergence {
                    cycle: k.cycle,
                    expected: k.digest.clone(),
                    actual,
                });
                break;
            }
            checked += 1;
        }
        if divergence.is_none() {
            session.run_to_end();
        }
        let strip = |s: &[RunStats]| -> Vec<RunStats> {
            s.iter()
                .map(|r| RunStats {
                    wall_ms: 0.0,
                    ..r.clone()
                })
                .collect()
        };
        let config_difference = self.config_difference();
        Ok(Verification {
            keyframes_checked: checked,
            cycles: session.time(),
            stats_differ: divergence.is_none()
                && (strip(&session.run_stats()) != strip(&self.stats)
                    || session.time() != self.cycles),
            divergence,
            config_difference,
        })
    }

    /// Where this build's configuration of the file's agent differs from the file's (see
    /// [`Verification::config_difference`]).
    pub fn config_difference(&self) -> Option<String> {
        let profile = &self.agent.profile;
        match &self.agent.config {
            serde_json::Value::String(text) => {
                agents::config_debug_text(profile).and_then(|now| first_difference(text, &now))
            }
            file => {
                // Through text, as the file's numbers were: the same parse of the same digits.
                let now = agents::config_json(profile)?;
                let now = serde_json::from_str(&now.to_string()).unwrap_or(now);
                let mut found = Vec::new();
                json_differences("", file, &now, &mut found);
                let more = found.len().saturating_sub(3);
                found.truncate(3);
                (!found.is_empty()).then(|| {
                    let mut s = found.join("; ");
                    if more > 0 {
                        s.push_str(&format!(" (and {more} more)"));
                    }
                    s
                })
            }
        }
    }

    /// The file as pretty JSON (what Save run and `--record` write).
    pub fn to_json(&self) -> String {
        // A struct of strings, numbers and vectors always serialises.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }
}

/// Appends `path: file …, this build …` for every leaf where `file` and `now` differ (objects
/// by key, arrays of equal length by index; a key on one side only is named as such).
fn json_differences(
    path: &str,
    file: &serde_json::Value,
    now: &serde_json::Value,
    out: &mut Vec<String>,
) {
    use serde_json::Value;
    let at = |key: &str| {
        if path.is_empty() {
            key.to_string()
        } else {
            format!("{path}.{key}")
        }
    };
    match (file, now) {
        (Value::Object(a), Value::Object(b)) => {
            for (k, va) in a {
                match b.get(k) {
                    Some(vb) => json_differences(&at(k), va, vb, out),
                    None => out.push(format!("{}: file {va}, not in this build", at(k))),
                }
            }
            for (k, vb) in b {
                if !a.contains_key(k) {
                    out.push(format!("{}: not in the file, this build {vb}", at(k)));
                }
            }
        }
        (Value::Array(a), Value::Array(b)) if a.len() == b.len() => {
            for (i, (va, vb)) in a.iter().zip(b).enumerate() {
                json_differences(&format!("{path}[{i}]"), va, vb, out);
            }
        }
        (a, b) if a != b => out.push(format!("{path}: file {a}, this build {b}")),
        _ => {}
    }
}

/// `line N: file «a», this build «b»` for the first differing line, or `None`.
fn first_difference(file: &str, now: &str) -> Option<String> {
    let (mut a, mut b) = (file.lines(), now.lines());
    let mut n = 0;
    loop {
        n += 1;
        match (a.next(), b.next()) {
            (None, None) => return None,
            (x, y) if x == y => continue,
            (x, y) => {
                return Some(format!(
                    "line {n}: file «{}», this build «{}»",
                    x.unwrap_or("").trim(),
                    y.unwrap_or("").trim()
                ))
            }
        }
    }
}
