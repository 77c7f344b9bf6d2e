//! The behaviour: the state machine of the paper (§VII-D…J, spec §1.8–1.9) as a [`Mode`] whose
//! variants carry their own data, one function per state. Each cycle a state reads the
//! [`Percept`] and the [`Belief`], asks the [`Planner`] for paths, and returns the next mode and
//! the motor powers (LED commands in [`Leds`]).
//!
//! - `exploring`: EXPLORING_OBJECTIVE and EXPLORING_FINAL_PATH (flood fill and the
//!   known-versus-unknown test, probes in place);
//! - `returning`: the legs back to the target and home, PREPARE_TO_RETURN;
//! - `guards`: the stuck, blocked-path and contact guards;
//! - `second_look`: a close look at the walls closing the explored region before giving up;
//! - `drive`: the waypoint follower shared by all states;
//! - `course`: the course challenges' states (C2 mapping, C3/C4 planning; [`crate::course`]).

pub(crate) mod course;
mod drive;
mod exploring;
mod guards;
mod returning;
mod second_look;

pub use drive::Drive;

use rato_types::Point;

use crate::belief::Belief;
use crate::config::AgentConfig;
use crate::planner::Planner;
use crate::pursuit::Pursuit;
use crate::sensing::Percept;
use crate::state::AgentState;

/// Motor powers (left, right).
pub(crate) type Cmd = (f64, f64);

/// Both motors off.
pub(crate) const STOP: Cmd = (0.0, 0.0);

/// The behaviour state with its data.
#[derive(Debug, Clone, Default)]
pub enum Mode {
    /// Waiting for the start.
    #[default]
    Stopped,
    /// Looking for the target area.
    ExploringObjective(Search),
    /// Target found: exploring until the known way back is provably the best.
    ExploringFinalPath(FinalPath),
    /// Driving back to the target.
    ReturnToObjective(Leg),
    /// On the target, turning toward the way home.
    PrepareToReturn(Leg),
    /// Driving home.
    ReturnToStart(Leg),
    /// Home.
    Finished,
    /// Nothing left to explore and no target found.
    TargetUnreachable,
    /// Course challenge (C2–C4): exploring every reachable cell, noting the targets.
    CourseExploring(Box<crate::course::CourseRun>),
    /// Course challenge (C3/C4): passing over the cells not driven over yet (the ground sensor
    /// finds targets only there), then driving home and the shortest tour through the targets.
    CourseTour(Box<crate::course::CourseRun>),
    /// Course challenge: the map or tour is handed in.
    CourseDone(Box<crate::course::CourseRun>),
}

/// EXPLORING_OBJECTIVE's data.
#[derive(Debug, Clone, Default)]
pub struct Search {
    /// The look-around in place, while one runs.
    pub probe: Option<Probe>,
    /// Consecutive flood fills that found nothing (unreachable-target confirmation).
    pub empty_floods: u32,
    /// Trips through weak walls since the last ordinary exploration goal.
    pub hopeful_trips: u32,
    /// The second look at a closing wall, while one runs (`swift`; `second_look`).
    pub look: Option<second_look::Look>,
    /// The wall segments looked at so far.
    pub looked: second_look::Looked,
}

/// EXPLORING_FINAL_PATH's data.
#[derive(Debug, Clone, Default)]
pub struct FinalPath {
    /// The look-around in place, while one runs.
    pub probe: Option<Probe>,
    /// Cycles stood still since the best path was confirmed.
    pub settle: u32,
}

/// The data of a leg over known cells (back to the target, turning on it, home), carried from
/// one of these states to the next.
#[derive(Debug, Clone, Default)]
pub struct Leg {
    /// The any-angle path being followed (profile `swift`).
    pub pursuit: Option<Pursuit>,
    /// Contacts during this leg; at the limit the leg falls back to cell-centre waypoints.
    pub contacts: u32,
    /// Points visited round the target spot (see `returning::look_round_target`).
    pub target_probes: u32,
}

/// An in-place look-around used when an exploration goal lies in the robot's own maze cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Probe {
    /// Cycles of turning left.
    pub cycles_left: u32,
    /// Whether unknown cells of the robot's maze cell get a wall observation when it ends.
    pub mark: bool,
}

/// LED commands of this cycle.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Leds {
    /// VisitingLed.
    pub visiting: Option<bool>,
    /// ReturningLed.
    pub returning: Option<bool>,
    /// EndLed.
    pub end: Option<bool>,
}

impl Mode {
    /// The state's name-level value.
    pub fn state(&self) -> AgentState {
        match self {
            Mode::Stopped => AgentState::Stopped,
            Mode::ExploringObjective(_) => AgentState::ExploringObjective,
            Mode::ExploringFinalPath(_) => AgentState::ExploringFinalPath,
            Mode::ReturnToObjective(_) => AgentState::ReturnToObjective,
            Mode::PrepareToReturn(_) => AgentState::PrepareToReturn,
            Mode::ReturnToStart(_) => AgentState::ReturnToStart,
            Mode::Finished => AgentState::Finished,
            Mode::TargetUnreachable => AgentState::TargetUnreachable,
            Mode::CourseExploring(_) => AgentState::ExploringObjective,
            Mode::CourseTour(r) if r.tour.is_none() => AgentState::ExploringObjective,
            Mode::CourseTour(_) => AgentState::ReturnToStart,
            Mode::CourseDone(_) => AgentState::Finished,
        }
    }

    /// The look-around in place, if one runs.
    pub fn probe(&self) -> Option<Probe> {
        match self {
            Mode::ExploringObjective(s) => s.probe,
            Mode::ExploringFinalPath(s) => s.probe,
            Mode::CourseExploring(r) => r.search.probe,
            _ => None,
        }
    }

    /// The leg's any-angle path, in the leg states.
    pub fn pursuit(&self) -> Option<&Pursuit> {
        match self {
            Mode::ReturnToObjective(l) | Mode::PrepareToReturn(l) | Mode::ReturnToStart(l) => {
                l.pursuit.as_ref()
            }
            _ => None,
        }
    }
}

/// What a state sees and may change in one cycle.
pub(crate) struct Ctx<'a> {
    pub c: &'a AgentConfig,
    pub p: &'a Percept,
    pub b: &'a mut Belief,
    pub plan: &'a mut Planner,
    pub d: &'a mut Drive,
    pub leds: &'a mut Leds,
}

impl Ctx<'_> {
    /// Enters `next` (a different state, see [`Self::state_changed`]).
    pub fn enter(&mut self, next: Mode) -> Mode {
        self.state_changed();
        next
    }

    /// The state changes: the PD memory is reset where the profile says so
    /// ([`crate::config::ControlConfig::reset_derivative`]).
    pub fn state_changed(&mut self) {
        if self.c.control.reset_derivative {
            self.d.pd.reset();
        }
    }

    /// Logs a replan.
    pub fn replanned(&mut self, reason: &str) {
        self.plan.replanned(reason);
    }

    /// The robot's estimated position.
    pub fn robot(&self) -> Point {
        self.b.robot()
    }

    /// The waypoints of a cell path seen from `robot` ([`crate::path::waypoints`] with this
    /// profile's square size and corner rule).
    pub fn path_waypoints(&self, cells: &[usize], robot: Point) -> Vec<Point> {
        crate::path::waypoints(
            &self.b.grid,
            cells,
            robot,
            self.c.mapping.square_size,
            self.c.control.corner_clearance,
        )
    }
}

/// One cycle of the current state: the next mode and the motor powers.
pub(crate) fn decide(mode: Mode, cx: &mut Ctx) -> (Mode, Cmd) {
    match mode {
        Mode::Stopped => (Mode::Stopped, STOP),
        Mode::ExploringObjective(s) => exploring::objective(cx, s),
        Mode::ExploringFinalPath(s) => exploring::final_path(cx, s),
        Mode::ReturnToObjective(l) => returning::to_objective(cx, l),
        Mode::PrepareToReturn(l) => returning::prepare(cx, l),
        Mode::ReturnToStart(l) => returning::to_start(cx, l),
        Mode::CourseExploring(r) => course::exploring(cx, r),
        Mode::CourseTour(r) => course::touring(cx, r),
        m @ (Mode::Finished | Mode::TargetUnreachable | Mode::CourseDone(_)) => {
            cx.leds.end = Some(true);
            (m, STOP)
        }
    }
}
