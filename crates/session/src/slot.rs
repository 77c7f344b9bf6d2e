//! One robot of a session: its agent, what it last saw and did, and the observations that turn
//! cycle-by-cycle changes into [`Event`]s.

use std::collections::VecDeque;

use rato_types::{Actions, Agent, AgentDebug, AgentStatus, DrawShape, Leds, Measures, Point, Pose};

use crate::event::{Event, EventKind};

/// One recorded agent exchange: the measures it saw and the actions it returned.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct IoRecord {
    /// What the agent received.
    pub measures: Measures,
    /// What it returned.
    pub actions: Actions,
}

/// One cycle of a robot, as a live plot shows it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HistorySample {
    /// The cycle.
    pub cycle: u32,
    /// The IR readings the agent received (`None`: not sent that cycle).
    pub ir: [Option<f64>; rato_types::NUM_IR_SENSORS],
    /// Distance between the agent's estimated position and the true one, if it reports one.
    pub pose_error: Option<f64>,
}

/// The per-robot state of a session.
pub(crate) struct Slot {
    /// The simulator's id for this robot (its grid position, 1-based).
    pub id: u32,
    pub agent: Box<dyn Agent>,
    /// Where the robot started in the lab: the agent's own frame has its origin there (the
    /// debug view and status are moved by it into the lab frame).
    pub origin: Point,
    /// Registry name of the agent (`paper`, `reactive`, …).
    pub agent_name: String,
    /// The agent's state names (from its debug view at start), display order.
    pub states: Vec<String>,
    /// The measures last given to the agent.
    pub measures: Measures,
    /// The actions the agent last returned.
    pub actions: Actions,
    pub status: Option<AgentStatus>,
    pub trail: VecDeque<Point>,
    /// The last cycles' plot samples (capped by `SessionOptions::history_len`).
    pub history: VecDeque<HistorySample>,
    pub collisions_seen: u32,
    pub leds: Leds,
    pub targets_found: Vec<bool>,
    pub finished: bool,
    /// Exchanges recorded when the session records I/O.
    pub io: Vec<IoRecord>,
    /// Answered from outside the session (`Session::answer`), not by `agent`.
    pub external: Option<crate::external::External>,
    /// What an external agent drew, in its own frame.
    pub drawing: Vec<DrawShape>,
}

impl Slot {
    pub fn new(id: u32, agent: Box<dyn Agent>, agent_name: String, n_targets: usize) -> Self {
        Self {
            id,
            agent,
            origin: Point::default(),
            agent_name,
            states: Vec::new(),
            measures: Measures::default(),
            actions: Actions::default(),
            status: None,
            trail: VecDeque::new(),
            history: VecDeque::new(),
            collisions_seen: 0,
            leds: Leds::default(),
            targets_found: vec![false; n_targets],
            finished: false,
            io: Vec::new(),
            external: None,
            drawing: Vec::new(),
        }
    }

    /// A copy of this slot with a copy of its agent ([`Agent::snapshot`]); `None` when the
    /// agent cannot be copied.
    pub fn snapshot(&self) -> Option<Slot> {
        Some(Slot {
            id: self.id,
            agent: self.agent.snapshot()?,
            origin: self.origin,
            agent_name: self.agent_name.clone(),
            states: self.states.clone(),
            measures: self.measures.clone(),
            actions: self.actions.clone(),
            status: self.status.clone(),
            trail: self.trail.clone(),
            history: self.history.clone(),
            collisions_seen: self.collisions_seen,
            leds: self.leds,
            targets_found: self.targets_found.clone(),
            finished: self.finished,
            io: self.io.clone(),
            external: self.external.clone(),
            drawing: self.drawing.clone(),
        })
    }

    /// Give the agent its measures, keep its answer (and record both if asked).
    pub fn think(&mut self, m: Measures, record: bool) -> Actions {
        let actions = self.agent.step(&m);
        if record {
            self.io.push(IoRecord {
                measures: m.clone(),
                actions: actions.clone(),
            });
        }
        self.measures = m;
        self.actions = actions.clone();
        actions
    }

    /// The agent's debug view, in the lab frame.
    pub fn debug(&self) -> Option<AgentDebug> {
        self.agent.debug().map(|d| d.shifted(self.origin))
    }

    /// The agent's status now, in the lab frame.
    pub fn status_now(&self) -> Option<AgentStatus> {
        self.agent.status().map(|s| s.shifted(self.origin))
    }

    /// Compare the agent's fresh status with the previous one and log the changes.
    pub fn observe_agent(&mut self, cycle: u32, events: &mut Vec<Event>) {
        let status = self.status_now();
        if let (Some(old), Some(new)) = (&self.status, &status) {
            if old.state != new.state {
                self.push(
                    events,
                    cycle,
                    EventKind::State {
                        from: old.state.clone(),
                        to: new.state.clone(),
                    },
                );
            }
            let recounted = new.replans != old.replans;
            let reason_changed = new.last_replan_reason != old.last_replan_reason;
            if recounted
                || (new.replans == 0 && reason_changed && !new.last_replan_reason.is_empty())
            {
                let reason = new.last_replan_reason.clone();
                self.push(events, cycle, EventKind::Replan { reason });
            }
        }
        self.status = status;
    }

    /// Log LED changes, a first entry into each target, collision onsets and the end of the run.
    pub fn observe_world(
        &mut self,
        cycle: u32,
        collisions: u32,
        finished: bool,
        events: &mut Vec<Event>,
    ) {
        let leds = self.measures.leds;
        for (name, old, new) in [
            ("visiting", self.leds.visiting, leds.visiting),
            ("returning", self.leds.returning, leds.returning),
            ("end", self.leds.end, leds.end),
        ] {
            if old != new {
                self.push(
                    events,
                    cycle,
                    EventKind::Led {
                        led: name.into(),
                        on: new,
                    },
                );
            }
        }
        self.leds = leds;
        if let Some(g) = self.measures.ground {
            if let Some(found) = usize::try_from(g)
                .ok()
                .and_then(|i| self.targets_found.get_mut(i))
            {
                if !*found {
                    *found = true;
                    self.push(events, cycle, EventKind::TargetFound { target: g });
                }
            }
        }
        for _ in self.collisions_seen..collisions {
            self.push(events, cycle, EventKind::Collision);
        }
        self.collisions_seen = self.collisions_seen.max(collisions);
        if finished && !self.finished {
            self.finished = true;
            self.push(events, cycle, EventKind::Finished);
        }
    }

    /// The agent's estimated pose (lab frame), if it reports one.
    pub fn estimated_pose(&self) -> Option<Pose> {
        self.status.as_ref().and_then(|s| s.estimated_pose)
    }

    /// Distance between the agent's estimated position and `truth`, if it reports an estimate.
    pub fn pose_error(&self, truth: Pose) -> Option<f64> {
        self.estimated_pose()
            .map(|e| e.position().distance(truth.position()))
    }

    /// Append a position to the trail, dropping the oldest beyond `cap`.
    pub fn push_trail(&mut self, p: Point, cap: usize) {
        push_capped(&mut self.trail, p, cap);
    }

    /// Append a plot sample to the history, dropping the oldest beyond `cap`.
    pub fn push_history(&mut self, sample: HistorySample, cap: usize) {
        push_capped(&mut self.history, sample, cap);
    }

    fn push(&self, events: &mut Vec<Event>, cycle: u32, kind: EventKind) {
        events.push(Event {
            cycle,
            robot: self.id,
            kind,
        });
    }
}

/// Appends `item` to `queue`, dropping the oldest items beyond `cap` (nothing is kept at 0).
fn push_capped<T>(queue: &mut VecDeque<T>, item: T, cap: usize) {
    if cap == 0 {
        return;
    }
    while queue.len() >= cap {
        queue.pop_front();
    }
    queue.push_back(item);
}
