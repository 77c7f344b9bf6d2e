//! [`PathfinderAgent`]: one cycle of the seed agent (spec §1.3): read the Measures into a
//! [`Percept`], update the [`Belief`] (pose, map, coverage), run the current behaviour state,
//! apply the reverse reflex and the position corrections, then drive the motors.
//!
//! The agent works in its own frame: the start is the origin and the axes are the lab's (the
//! compass is absolute). CiberRato never tells it its start pose; its debug view is in that
//! frame too, and the session moves it into the lab frame.

use rato_types::{
    Actions, Agent, AgentDebug, AgentStatus, CourseOutput, Measures, Pose, RobotSpec, SimParams,
};

use crate::behaviour::{self, Ctx, Drive, Leds, Mode, Search};
use crate::belief::Belief;
use crate::config::AgentConfig;
use crate::controller::{clip, reverse_reflex};
use crate::course::Challenge;
use crate::occupancy::OccupancyGrid;
use crate::planner::Planner;
use crate::sensing::{Percept, Senses, BACK, FRONT};
use crate::state::AgentState;

/// The seed paper's pathfinder agent.
#[derive(Debug, Clone)]
pub struct PathfinderAgent {
    pub(crate) config: AgentConfig,
    pub(crate) senses: Senses,
    pub(crate) belief: Belief,
    pub(crate) planner: Planner,
    pub(crate) mode: Mode,
    pub(crate) drive: Drive,
    /// The course challenge of this run (from the scoring mode given to `start`), if any.
    pub(crate) challenge: Option<Challenge>,
    /// A course run without a compass: the wall-alignment heading corrector.
    pub(crate) wall_heading: Option<crate::course::heading::WallHeading>,
}

impl PathfinderAgent {
    /// A fresh agent with the given constants, in STOPPED at its own origin.
    pub fn new(config: AgentConfig) -> Self {
        Self {
            senses: Senses::new(
                config.sensing.ir_filter_sizes,
                config.sensing.ir_infinite_distance,
            ),
            belief: Belief::new(&config),
            planner: Planner::default(),
            mode: Mode::Stopped,
            drive: Drive::default(),
            challenge: None,
            wall_heading: None,
            config,
        }
    }

    /// The constants in use.
    pub fn config(&self) -> &AgentConfig {
        &self.config
    }

    /// The current state.
    pub fn state(&self) -> AgentState {
        self.mode.state()
    }

    /// The estimated pose in the agent's own frame (start at the origin).
    pub fn estimated_pose(&self) -> Pose {
        self.belief.pose.pose
    }

    /// The occupancy grid (agent frame).
    pub fn grid(&self) -> &OccupancyGrid {
        &self.belief.grid
    }

    /// Runs `f` on this cycle's context (the behaviour's view of the agent).
    pub(crate) fn with_ctx<R>(
        &mut self,
        p: &Percept,
        leds: &mut Leds,
        f: impl FnOnce(&mut Ctx) -> R,
    ) -> R {
        let mut cx = Ctx {
            c: &self.config,
            p,
            b: &mut self.belief,
            plan: &mut self.planner,
            d: &mut self.drive,
            leds,
        };
        f(&mut cx)
    }
}

/// Cycles the grinding back-off reverses.
const BACKOFF_CYCLES: u32 = 8;
/// Cycles after a back-off began before another may begin.
const BACKOFF_COOLDOWN: u32 = 40;

impl PathfinderAgent {
    /// The grinding back-off of the return legs (profile `swift`): a robot with a contact
    /// every 2–3 cycles (the contact guard's count within its window) is pressed against a
    /// wall end it keeps turning or driving into; the one-cycle reverse reflex only bounces it
    /// back onto it. So it reverses for [`BACKOFF_CYCLES`] (stopping if the back sensor sees a
    /// wall as near), and the leg's stuck guard then plans from there. Begins only on a return
    /// leg (`leg`): in the exploring states it was measured worse (an open field's explorer
    /// backed into 10× the contacts).
    fn grinding_backoff(&mut self, p: &crate::sensing::Percept, leg: bool) -> Option<(f64, f64)> {
        let (window, count) = self.config.guards.contact_guard?;
        let (left, began) = &mut self.drive.backoff;
        if *left == 0
            && leg
            && p.contacts_within(window) >= count
            && began.is_none_or(|t| p.time >= t + BACKOFF_COOLDOWN)
        {
            *left = BACKOFF_CYCLES;
            *began = Some(p.time);
        }
        if *left == 0 {
            return None;
        }
        *left -= 1;
        let c = &self.config.control;
        if p.nearest[BACK].is_some_and(|d| d <= c.reverse_distance + 0.1) {
            *left = 0;
            return Some((0.0, 0.0));
        }
        Some((c.reverse_power, c.reverse_power))
    }
}

impl Agent for PathfinderAgent {
    fn spec(&self) -> RobotSpec {
        RobotSpec {
            name: "pathfinder".into(),
            ir_angles_deg: self.config.sensing.ir_angles_deg,
        }
    }

    fn start(&mut self, params: &SimParams) {
        self.belief.sim_time = params.sim_time;
        self.challenge = Challenge::of(&self.config, params.scoring_mode);
        // Only a course run without a compass integrates its heading (crate::course::heading).
        let compass_free = self.challenge.is_some() && !params.compass_sensor;
        self.belief.pose.integrate_heading = compass_free;
        self.wall_heading = compass_free.then(crate::course::heading::WallHeading::new);
    }

    fn step(&mut self, m: &Measures) -> Actions {
        let p = self.senses.perceive(m);
        self.drive.bump_streak = if p.bumped {
            self.drive.bump_streak + 1
        } else {
            0
        };
        if let Some(shift) = self.belief.update(&p, &self.config) {
            self.planner.remap(&shift);
        }
        if let Some(h) = self.wall_heading.as_mut() {
            h.update(&mut self.belief.pose, &p, &self.config);
        }
        self.planner.begin_cycle(&self.belief, &self.config);

        let mut leds = Leds::default();
        let mode = std::mem::take(&mut self.mode);
        let challenge = self.challenge;
        let (mode, (mut l, mut r)) = self.with_ctx(&p, &mut leds, |cx| {
            let mode = match mode {
                Mode::Stopped if p.start_button || p.time > 0 => match challenge {
                    Some(ch) => cx.enter(behaviour::course::first_mode(ch, cx.c)),
                    None => cx.enter(Mode::ExploringObjective(Search::default())),
                },
                m => m,
            };
            behaviour::decide(mode, cx)
        });
        let moving = mode.state().is_moving();
        if moving && mode.probe().is_none() {
            let c = &self.config;
            if let Some(rev) = reverse_reflex(p.nearest[FRONT], p.nearest[BACK], p.bumped, c) {
                (l, r) = rev;
            }
            let leg = matches!(
                mode.state(),
                AgentState::ReturnToObjective | AgentState::ReturnToStart
            );
            if let Some(rev) = self.grinding_backoff(&p, leg) {
                (l, r) = rev;
            }
        }
        self.mode = mode;
        self.belief.localise(&p, &self.config, moving);

        let max = self.config.control.max_speed;
        let (l, r) = (clip(l, max), clip(r, max));
        self.belief.pose.commanded(l, r, moving);
        Actions {
            left_motor: Some(l),
            right_motor: Some(r),
            end_led: leds.end,
            returning_led: leds.returning,
            visiting_led: leds.visiting,
            ..Actions::default()
        }
    }

    fn snapshot(&self) -> Option<Box<dyn Agent>> {
        Some(Box::new(self.clone()))
    }

    fn debug(&self) -> Option<AgentDebug> {
        Some(crate::debug_view::build(self))
    }

    fn course_output(&self) -> Option<CourseOutput> {
        let run = match &self.mode {
            Mode::CourseExploring(r) | Mode::CourseTour(r) | Mode::CourseDone(r) => Some(&**r),
            _ => None,
        };
        let challenge = self.challenge?;
        Some(crate::course::output(
            challenge,
            run,
            &self.belief.grid,
            &self.config,
        ))
    }

    fn status(&self) -> Option<AgentStatus> {
        Some(AgentStatus {
            state: self.state().name().to_string(),
            estimated_pose: Some(self.belief.pose.pose),
            replans: self.planner.replans,
            last_replan_reason: self.planner.last_replan_reason.clone(),
        })
    }
}
