//! Robots driven from outside the session: user agents (the browser's JavaScript and Python
//! agents) answer each cycle's Measures through [`Session::answer`] instead of an
//! [`rato_types::Agent`] inside the loop, with their Actions and debug drawing.
//!
//! The cycle order is CiberRato's: [`Session::step`] runs the simulator and hands every robot
//! its Measures; an external robot's answer is queued for the next cycle, exactly where an
//! in-process agent's Actions would be. A robot that does not answer keeps its last command, as
//! a slow real-time CiberRato client does.
//!
//! Every answer goes into the robot's [`AnswerLog`] (by cycle), shared by every session built
//! for the same run: a session rebuilt from cycle 0 or restored from a checkpoint answers the
//! cycles already in the log by itself, so time travel re-simulates a user agent's run exactly
//! and the live agent (whose state is at the furthest cycle) is asked again only past the log.

use std::cell::RefCell;
use std::rc::Rc;

use rato_types::{Actions, Agent, DrawCommand, Measures, RobotSpec, SimParams};

use crate::event::{Event, EventKind};
use crate::session::Session;
use crate::slot::Slot;

/// One robot of a session: an in-process agent or an external one.
pub enum Participant {
    /// An agent stepped by the session (`name` is its registry name).
    Agent {
        /// Registry name (`swift`, `paper`, …), shown in summaries.
        name: String,
        /// The agent.
        agent: Box<dyn Agent>,
    },
    /// A robot answered from outside through [`Session::answer`].
    External {
        /// Display name (`user`, …).
        name: String,
        /// What it registers with (name, IR sensor angles).
        spec: RobotSpec,
        /// Its answers so far (empty for a new run; shared with rebuilt sessions).
        log: AnswerLog,
    },
}

/// One external answer: the Actions for the next cycle and the drawing made with them.
#[derive(Debug, Clone, PartialEq)]
pub struct Answer {
    /// Queued for the next cycle.
    pub actions: Actions,
    /// Applied in order (agent frame).
    pub draw: Vec<DrawCommand>,
}

/// Most bytes an [`AnswerLog`] holds (estimated: [`Answer::bytes`]). An answer that would pass
/// it is refused with [`ExternalError::LogFull`]: the run stops there rather than growing
/// without bound (time travel needs every answer, so none can be dropped).
pub const MAX_LOG_BYTES: usize = 64 << 20;

impl Answer {
    /// The heap bytes this answer costs in a log (the struct, its drawing and its strings).
    pub fn bytes(&self) -> usize {
        use rato_types::DrawShape;
        let a = &self.actions;
        let strings: usize = a
            .sensor_requests
            .iter()
            .map(|r| r.len() + 24)
            .sum::<usize>()
            + a.say.as_ref().map_or(0, String::len);
        let drawing: usize = self
            .draw
            .iter()
            .map(|c| match c {
                DrawCommand::Add(DrawShape::Line { points, .. }) => {
                    points.len() * std::mem::size_of::<rato_types::Point>()
                }
                DrawCommand::Add(DrawShape::Text { text, .. }) => text.len(),
                _ => 0,
            })
            .sum();
        std::mem::size_of::<Answer>()
            + self.draw.len() * std::mem::size_of::<DrawCommand>()
            + strings
            + drawing
    }
}

#[derive(Debug, Default)]
struct LogInner {
    answers: Vec<Answer>,
    bytes: usize,
}

/// An external robot's answers by cycle (entry `t` answers the Measures of cycle `t`); cloning
/// shares it. It holds at most [`MAX_LOG_BYTES`].
#[derive(Debug, Clone, Default)]
pub struct AnswerLog(Rc<RefCell<LogInner>>);

impl AnswerLog {
    /// Cycles answered so far.
    pub fn len(&self) -> usize {
        self.0.borrow().answers.len()
    }

    /// Whether nothing was answered yet.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The estimated bytes held ([`Answer::bytes`] summed).
    pub fn bytes(&self) -> usize {
        self.0.borrow().bytes
    }

    fn get(&self, cycle: u32) -> Option<Answer> {
        self.0.borrow().answers.get(cycle as usize).cloned()
    }

    /// Appends `answer`, or refuses it when the log would pass `limit` bytes.
    fn push(&self, answer: Answer, limit: usize) -> Result<(), ExternalError> {
        let mut log = self.0.borrow_mut();
        let bytes = answer.bytes();
        if log.bytes + bytes > limit {
            return Err(ExternalError::LogFull {
                cycles: log.answers.len(),
                limit,
            });
        }
        log.bytes += bytes;
        log.answers.push(answer);
        Ok(())
    }
}

/// Why an external answer was refused.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ExternalError {
    /// No robot has this 0-based index.
    NoRobot(usize),
    /// The robot is driven by an in-process agent.
    NotExternal(usize),
    /// This cycle is answered already (or replayed from the log).
    NotPending(usize),
    /// A drawing command is malformed or over a limit (the message says which).
    Draw(String),
    /// The robot's answer log is full ([`MAX_LOG_BYTES`]): the run cannot go on.
    LogFull {
        /// Cycles answered and logged.
        cycles: usize,
        /// The log's limit in bytes.
        limit: usize,
    },
}

impl std::fmt::Display for ExternalError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ExternalError::NoRobot(i) => write!(f, "no robot {}", i + 1),
            ExternalError::NotExternal(i) => {
                write!(f, "robot {} is driven by a built-in agent", i + 1)
            }
            ExternalError::NotPending(i) => {
                write!(f, "robot {} has answered this cycle already", i + 1)
            }
            ExternalError::Draw(m) => f.write_str(m),
            ExternalError::LogFull { cycles, limit } => write!(
                f,
                "the run's answer log is full after {cycles} answered cycles ({} MB, its \
                 limit: time travel re-simulates every answer, so none is dropped); the agent \
                 was stopped here. Draw less per cycle (draw.clear() and redraw only what \
                 changed) for a longer run",
                limit >> 20
            ),
        }
    }
}

impl std::error::Error for ExternalError {}

/// The stand-in kept in an external robot's slot: never stepped, it only names the robot (its
/// state is the slot's: a checkpoint copies it like any agent).
pub(crate) struct Placeholder(pub RobotSpec);

impl Agent for Placeholder {
    fn spec(&self) -> RobotSpec {
        self.0.clone()
    }
    fn start(&mut self, _params: &SimParams) {}
    fn step(&mut self, _m: &Measures) -> Actions {
        Actions::default()
    }
    fn snapshot(&self) -> Option<Box<dyn Agent>> {
        Some(Box::new(Placeholder(self.0.clone())))
    }
}

/// The external part of a slot.
#[derive(Debug, Clone)]
pub(crate) struct External {
    pub log: AnswerLog,
    /// Whether the current cycle's answer was queued.
    pub answered: bool,
}

impl Slot {
    /// Queues `answer` (already checked) and applies its drawing, recording both.
    pub(crate) fn apply_answer(
        &mut self,
        sim: &mut rato_sim::world::Simulator,
        cycle: u32,
        answer: Answer,
        record_io: bool,
        events: &mut Vec<Event>,
    ) {
        if record_io {
            self.io.push(crate::slot::IoRecord {
                measures: self.measures.clone(),
                actions: answer.actions.clone(),
            });
        }
        self.actions = answer.actions.clone();
        sim.queue_actions(self.id, answer.actions);
        if answer.draw.is_empty() {
            return;
        }
        for c in &answer.draw {
            match c {
                DrawCommand::Clear => self.drawing.clear(),
                DrawCommand::Add(shape) => self.drawing.push(shape.clone()),
            }
        }
        events.push(Event {
            cycle,
            robot: self.id,
            kind: EventKind::Draw {
                commands: answer.draw,
            },
        });
    }

    /// After new Measures: an external robot answers from its log if it can.
    pub(crate) fn replay_if_logged(
        &mut self,
        sim: &mut rato_sim::world::Simulator,
        cycle: u32,
        record_io: bool,
        events: &mut Vec<Event>,
    ) {
        let Some(ext) = &self.external else { return };
        if ext.answered {
            return;
        }
        if let Some(a) = ext.log.get(cycle) {
            if let Some(e) = self.external.as_mut() {
                e.answered = true;
            }
            self.apply_answer(sim, cycle, a, record_io, events);
        }
    }
}

impl Session {
    /// Whether robot `index` (0-based) is external.
    pub fn is_external(&self, index: usize) -> bool {
        self.slots.get(index).is_some_and(|s| s.external.is_some())
    }

    /// The Measures external robot `index` must answer now (those of the last cycle run), or
    /// `None` for an in-process agent, no such robot, or a cycle already answered or replayed
    /// from its log.
    pub fn pending_measures(&self, index: usize) -> Option<&Measures> {
        let s = self.slots.get(index)?;
        let ext = s.external.as_ref()?;
        let logged = ext.log.len() > self.sim.time() as usize;
        (!ext.answered && !logged).then_some(&s.measures)
    }

    /// Answers [`Session::pending_measures`] of external robot `index`: `actions` are applied in
    /// the next cycle, `draw` (agent frame: the lab frame moved to the robot's start) at once,
    /// in order, and recorded in the event trace. Nothing is applied if a drawing command is
    /// malformed or the robot would keep more than [`rato_types::draw::MAX_SHAPES`] shapes.
    pub fn answer(
        &mut self,
        index: usize,
        actions: Actions,
        draw: Vec<DrawCommand>,
    ) -> Result<(), ExternalError> {
        if self.slots.get(index).is_none() {
            return Err(ExternalError::NoRobot(index));
        }
        if !self.is_external(index) {
            return Err(ExternalError::NotExternal(index));
        }
        if self.pending_measures(index).is_none() {
            return Err(ExternalError::NotPending(index));
        }
        let cycle = self.sim.time();
        let record_io = self.options.record_io;
        let slot = &mut self.slots[index];
        check_drawing(slot.drawing.len(), &draw)?;
        let answer = Answer { actions, draw };
        if let Some(ext) = slot.external.as_mut() {
            ext.log
                .push(answer.clone(), self.options.answer_log_bytes)?;
            ext.answered = true;
        }
        slot.apply_answer(&mut self.sim, cycle, answer, record_io, &mut self.events);
        if !self.options.record_events {
            self.events.clear();
        }
        Ok(())
    }
}

/// Checks a batch of drawing commands against a robot that keeps `kept` shapes.
fn check_drawing(mut kept: usize, commands: &[DrawCommand]) -> Result<(), ExternalError> {
    for c in commands {
        match c {
            DrawCommand::Clear => kept = 0,
            DrawCommand::Add(shape) => {
                if let Some(p) = shape.problem() {
                    return Err(ExternalError::Draw(p));
                }
                kept += 1;
                if kept > rato_types::draw::MAX_SHAPES {
                    return Err(ExternalError::Draw(format!(
                        "draw: at most {} shapes at a time (call draw.clear() first)",
                        rato_types::draw::MAX_SHAPES
                    )));
                }
            }
        }
    }
    Ok(())
}
