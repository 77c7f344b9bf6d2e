//! The agent's per-cycle CPU time: a wrapper implementing [`Agent`] that delegates everything to
//! the real agent and times only its `step` with the wall clock (allowed in the CLI; never in
//! sim, agent or session). The wrapper changes no decision: a timed run equals an untimed one.

use std::cell::RefCell;
use std::rc::Rc;
use std::time::Instant;

use rato_types::{Actions, Agent, AgentDebug, AgentStatus, Measures, RobotSpec, SimParams};

use super::histogram::Histogram;

/// An agent whose `step` calls are timed into a shared [`Histogram`] (ns per call).
pub struct TimedAgent {
    inner: Box<dyn Agent>,
    clock: Rc<RefCell<Histogram>>,
}

impl TimedAgent {
    /// Wraps `inner`; the returned handle reads the step times after (or during) the run.
    pub fn new(inner: Box<dyn Agent>) -> (TimedAgent, Rc<RefCell<Histogram>>) {
        let clock = Rc::new(RefCell::new(Histogram::default()));
        let agent = TimedAgent {
            inner,
            clock: Rc::clone(&clock),
        };
        (agent, clock)
    }
}

impl Agent for TimedAgent {
    fn spec(&self) -> RobotSpec {
        self.inner.spec()
    }

    fn start(&mut self, params: &SimParams) {
        self.inner.start(params);
    }

    fn step(&mut self, m: &Measures) -> Actions {
        let started = Instant::now();
        let actions = self.inner.step(m);
        let ns = u64::try_from(started.elapsed().as_nanos()).unwrap_or(u64::MAX);
        self.clock.borrow_mut().record(ns);
        actions
    }

    fn debug(&self) -> Option<AgentDebug> {
        self.inner.debug()
    }

    fn status(&self) -> Option<AgentStatus> {
        self.inner.status()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_every_step_and_delegates() {
        let inner = rato_session::by_name(rato_session::agents::REACTIVE);
        let Ok(inner) = inner else {
            panic!("the fixture agent exists");
        };
        let name = inner.spec().name;
        let (mut agent, clock) = TimedAgent::new(inner);
        assert_eq!(agent.spec().name, name);
        agent.start(&SimParams::default());
        for _ in 0..3 {
            agent.step(&Measures::default());
        }
        assert_eq!(clock.borrow().count(), 3);
    }
}
