//! The one cycle loop shared by the browser, the CLI and the tests.
//!
//! Each [`Session::step`] is one CiberRato cycle in the order of spec §2.4: the simulator
//! applies the actions queued after the previous Measures, moves every robot, detects
//! collisions, updates sensors and scores and the robot states; then every agent reads its new
//! Measures and queues its actions for the next cycle; then the session records events.
//! Nothing here reads a clock or a global RNG: one `(maze, seed, agents)` is one run.

use rato_sim::format::Maze;
use rato_sim::world::{RobotState, SimState, Simulator};
use rato_types::{Agent, AgentDebug, AgentStatus, Point};
use std::sync::OnceLock;

use crate::agents;
use crate::event::Event;
use crate::external::{External, Participant, Placeholder};
use crate::slot::{HistorySample, IoRecord, Slot};

/// Cycle cap of a session whose SimTime is 0 (untimed).
pub const UNTIMED_MAX_CYCLES: u32 = 100_000;

/// Options of a session. `Default` is what the CLI and the browser use.
#[derive(Debug, Clone, PartialEq)]
pub struct SessionOptions {
    /// Trail length per robot in positions (one per cycle). Default 3000.
    pub trail_len: usize,
    /// Per-cycle sensor and pose-error samples kept per robot, for live plots
    /// ([`Session::history`]). Default 400.
    pub history_len: usize,
    /// Record every agent exchange (Measures in, Actions out) for replay tests. Default off.
    pub record_io: bool,
    /// Stop after this many cycles even if SimTime is later (or 0). Default: SimTime, or
    /// [`UNTIMED_MAX_CYCLES`] when SimTime is 0.
    pub max_cycles: Option<u32>,
    /// Keep the event trace ([`Session::events`]). Default on; off, the memory of a run does
    /// not grow with its length (the CLI keeps it only for `run --events`, and then drains it
    /// to the file every cycle with [`Session::take_events`]).
    pub record_events: bool,
    /// Most bytes of each external robot's answer log (default
    /// [`crate::external::MAX_LOG_BYTES`]); an answer past it is refused
    /// ([`crate::ExternalError::LogFull`]).
    pub answer_log_bytes: usize,
}

impl Default for SessionOptions {
    fn default() -> Self {
        Self {
            trail_len: 3000,
            history_len: 400,
            record_io: false,
            max_cycles: None,
            record_events: true,
            answer_log_bytes: crate::external::MAX_LOG_BYTES,
        }
    }
}

/// Why a session could not start.
#[derive(Debug, Clone, PartialEq)]
pub enum SessionError {
    /// No agent was given.
    NoAgents,
    /// The simulator refused a robot (e.g. more robots than grid positions).
    Register {
        /// 1-based index of the agent that was refused.
        robot: usize,
        /// The simulator's reason.
        reason: String,
    },
    /// An agent name is not in the registry.
    UnknownAgent(agents::UnknownAgent),
}

impl std::fmt::Display for SessionError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SessionError::NoAgents => write!(f, "a session needs at least one agent"),
            SessionError::Register { robot, reason } => {
                write!(f, "cannot register robot {robot}: {reason}")
            }
            SessionError::UnknownAgent(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for SessionError {}

/// A running simulation: one simulator, one agent per robot, statistics and an event trace.
pub struct Session {
    pub(crate) sim: Simulator,
    pub(crate) maze: Maze,
    pub(crate) slots: Vec<Slot>,
    pub(crate) events: Vec<Event>,
    pub(crate) seed: u64,
    pub(crate) options: SessionOptions,
    max_cycles: u32,
    /// The ground-truth shortest disc path from start 1 to the first target (computed on the
    /// first frame that needs it; empty when there is none).
    pub(crate) shortest: OnceLock<Vec<Point>>,
}

impl Session {
    /// A session with default options; agent names are their [`rato_types::RobotSpec`] names.
    /// Registers robot k at grid position k, gives every agent its Time-0 Measures and starts
    /// the simulator.
    pub fn new(
        maze: Maze,
        seed: u64,
        agents: Vec<Box<dyn Agent>>,
    ) -> Result<Session, SessionError> {
        let named = agents.into_iter().map(|a| (a.spec().name, a)).collect();
        Self::with_options(maze, seed, named, SessionOptions::default())
    }

    /// A session whose agents come from the registry ([`agents::by_name`]).
    pub fn from_names(
        maze: Maze,
        seed: u64,
        names: &[&str],
        options: SessionOptions,
    ) -> Result<Session, SessionError> {
        let mut named = Vec::with_capacity(names.len());
        for name in names {
            let agent = agents::by_name(name).map_err(SessionError::UnknownAgent)?;
            named.push(((*name).to_string(), agent));
        }
        Self::with_options(maze, seed, named, options)
    }

    /// The general constructor: `(registry name, agent)` pairs, robot 1 first.
    pub fn with_options(
        maze: Maze,
        seed: u64,
        agents: Vec<(String, Box<dyn Agent>)>,
        options: SessionOptions,
    ) -> Result<Session, SessionError> {
        let participants = agents
            .into_iter()
            .map(|(name, agent)| Participant::Agent { name, agent })
            .collect();
        Self::with_participants(maze, seed, participants, options)
    }

    /// A session of in-process and external robots ([`Participant`]), robot 1 first. External
    /// robots answer through [`Session::answer`]; their Time-0 Measures is pending at once.
    pub fn with_participants(
        maze: Maze,
        seed: u64,
        participants: Vec<Participant>,
        options: SessionOptions,
    ) -> Result<Session, SessionError> {
        if participants.is_empty() {
            return Err(SessionError::NoAgents);
        }
        let n_targets = maze.lab.targets.len();
        let sim_time = maze.params.sim_time;
        let mut sim = Simulator::from_parts(
            maze.lab.clone(),
            maze.grid.clone(),
            maze.params.clone(),
            seed,
        );
        let mut slots = Vec::with_capacity(participants.len());
        for (k, p) in participants.into_iter().enumerate() {
            let (name, mut agent, external): (String, Box<dyn Agent>, _) = match p {
                Participant::Agent { name, agent } => (name, agent, None),
                Participant::External { name, spec, log } => (
                    name,
                    Box::new(Placeholder(spec)),
                    Some(External {
                        log,
                        answered: false,
                    }),
                ),
            };
            let spec = agent.spec();
            let id = sim.register(&spec).map_err(|e| SessionError::Register {
                robot: k + 1,
                reason: e.to_string(),
            })?;
            agent.start(sim.params());
            let mut slot = Slot::new(id, agent, name, n_targets);
            slot.external = external;
            // Display only: the agent's map, pose and paths are drawn in the lab frame.
            slot.origin = sim.robot(id).start.position();
            slot.states = slot.agent.debug().map(|d| d.states).unwrap_or_default();
            slots.push(slot);
        }
        let default_cap = if sim_time == 0 {
            UNTIMED_MAX_CYCLES
        } else {
            sim_time
        };
        let max_cycles = options.max_cycles.unwrap_or(default_cap);
        let mut session = Session {
            sim,
            maze,
            slots,
            events: Vec::new(),
            seed,
            options,
            max_cycles,
            shortest: OnceLock::new(),
        };
        // Measures Time = 0, before the first running cycle: the agents' answers are consumed
        // by cycle 1 (§2.4: an action that arrives between step N and N+1 moves the robot in
        // cycle N+1).
        session.agents_think();
        session.sim.start();
        Ok(session)
    }

    /// Run one cycle (no-op once the session is over).
    pub fn step(&mut self) {
        if self.is_over() {
            return;
        }
        // A session restored from a checkpoint answers a logged cycle of an external robot
        // only now (the checkpoint was taken before the answer).
        let (time, record) = (self.sim.time(), self.options.record_io);
        for slot in &mut self.slots {
            slot.replay_if_logged(&mut self.sim, time, record, &mut self.events);
        }
        self.sim.step();
        self.agents_think();
    }

    /// Run up to `n` cycles; returns how many ran.
    pub fn step_n(&mut self, n: u32) -> u32 {
        let mut ran = 0;
        while ran < n && !self.is_over() {
            self.step();
            ran += 1;
        }
        ran
    }

    /// Run until [`Session::is_over`].
    pub fn run_to_end(&mut self) {
        while !self.is_over() {
            self.step();
        }
    }

    /// The simulator finished (SimTime reached), every robot finished, or the cycle cap was hit.
    pub fn is_over(&self) -> bool {
        self.sim.state() == SimState::Finished
            || self.slots.iter().all(|s| s.finished)
            || self.sim.time() >= self.max_cycles
    }

    /// The current cycle (`Measures.time` of the last Measures).
    pub fn time(&self) -> u32 {
        self.sim.time()
    }

    /// The seed of this session.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The maze being simulated.
    pub fn maze(&self) -> &Maze {
        &self.maze
    }

    /// The simulator (read-only: ground truth for tests and tools).
    pub fn simulator(&self) -> &Simulator {
        &self.sim
    }

    /// Number of robots.
    pub fn robot_count(&self) -> usize {
        self.slots.len()
    }

    /// The agent driving robot `index` (0-based), read-only (its own-frame views, for tests).
    pub fn agent(&self, index: usize) -> Option<&dyn Agent> {
        self.slots.get(index).map(|s| s.agent.as_ref())
    }

    /// The debug view of robot `index`'s agent, moved into the lab frame.
    pub fn agent_debug(&self, index: usize) -> Option<AgentDebug> {
        self.slots.get(index).and_then(|s| s.debug())
    }

    /// The status of robot `index`'s agent now, in the lab frame.
    pub fn agent_status(&self, index: usize) -> Option<AgentStatus> {
        self.slots.get(index).and_then(|s| s.status_now())
    }

    /// The event trace so far (empty unless [`SessionOptions::record_events`]; without what
    /// [`Session::take_events`] took).
    pub fn events(&self) -> &[Event] {
        &self.events
    }

    /// Takes the events recorded since the last call (all of them the first time), leaving
    /// the trace empty: a long run streams its events instead of keeping them.
    pub fn take_events(&mut self) -> Vec<Event> {
        std::mem::take(&mut self.events)
    }

    /// The last [`SessionOptions::history_len`] cycles of robot `index` (0-based), oldest
    /// first: what a live plot of its IR readings and pose error needs at any speed.
    pub fn history(&self, index: usize) -> impl ExactSizeIterator<Item = &HistorySample> + '_ {
        self.slots
            .get(index)
            .map(|s| s.history.iter())
            .unwrap_or_default()
    }

    /// The recorded exchanges of robot `index` (0-based); empty unless
    /// [`SessionOptions::record_io`].
    pub fn io(&self, index: usize) -> &[IoRecord] {
        self.slots
            .get(index)
            .map(|s| s.io.as_slice())
            .unwrap_or(&[])
    }

    /// Every agent reads the Measures of the cycle just run and queues its Actions; then the
    /// changes are logged.
    fn agents_think(&mut self) {
        let record = self.options.record_io;
        let cycle = self.sim.time();
        for slot in &mut self.slots {
            let m = self.sim.measures(slot.id);
            if let Some(ext) = slot.external.as_mut() {
                // Answered from outside (`Session::answer`) before the next step, or from the
                // log of a run already computed.
                ext.answered = false;
                slot.measures = m;
                slot.replay_if_logged(&mut self.sim, cycle, record, &mut self.events);
            } else {
                let actions = slot.think(m, record);
                self.sim.queue_actions(slot.id, actions);
            }
            slot.observe_agent(cycle, &mut self.events);
            let truth = self.sim.robot(slot.id);
            let finished = matches!(truth.state, RobotState::Finished | RobotState::Removed);
            slot.observe_world(cycle, truth.collisions, finished, &mut self.events);
            slot.push_trail(truth.pose.position(), self.options.trail_len);
            let sample = HistorySample {
                cycle,
                ir: slot.measures.ir,
                pose_error: slot.pose_error(truth.pose),
            };
            slot.push_history(sample, self.options.history_len);
        }
        if !self.options.record_events {
            self.events.clear();
        }
    }
}
