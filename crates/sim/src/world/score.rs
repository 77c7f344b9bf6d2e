//! Scoring and the per-mode robot state machines (spec §9): mode 0, the 2016 competitive
//! "visit the target and return" penalty score (lower is better) with its quirks, and mode 1,
//! the RMI C1 "control" lap score (higher is better). Modes 2 and 3 (mapping, planning) use
//! the competitive updater from P = 0, as the official simulator does (their real score is
//! computed offline from the agent's files, [`crate::course`]); other modes score as mode 0.

use super::RobotState;
use rato_types::{Leds, SimParams};

/// Penalty added on the last cycle when a returning robot has not switched EndLed on.
const NOT_FINISH_PENALTY: i64 = 15;
/// The base the competitive score shows while VisitingLed is on.
const BASE_SCORE: i64 = 100;

/// Score bookkeeping of one robot.
#[derive(Debug, Clone, Default)]
pub struct ScoreState {
    /// Scoring mode (0 competitive, 1 control).
    pub mode: u32,
    /// The running penalty P (mode 0) or penalty sum (mode 1).
    pub penalties: i64,
    /// The shown score S.
    pub score: i64,
    /// Lap credit (mode 1).
    pub control_credit: i64,
    /// Visited flags per target.
    pub visited: Vec<bool>,
    /// Official ArrivalTime (frozen at the first visit).
    pub arrival_time: u32,
    /// Official ReturningTime.
    pub returning_time: u32,
    /// Cycle the current return started.
    pub start_returning_time: u32,
    /// d0: path distance from the start at the return start.
    pub dist_at_arrival: f64,
    /// Collided in the previous running cycle.
    pub collision_prev: bool,
    /// Collision onsets so far.
    pub collisions: u32,
    /// Cycle of the first target visit.
    pub arrival_cycle: Option<u32>,
    /// Cycle the return (RETURNING state) started.
    pub return_start_cycle: Option<u32>,
    /// Cycle the robot finished (EndLed).
    pub finish_cycle: Option<u32>,
    /// Finished with EndLed after the return started, within 1.0 of the start.
    pub returned: bool,
    /// Control-mode loop of cells (mode 1), and the index of the next one.
    pub control_path: Vec<(i64, i64)>,
    /// Index of the next loop cell (mode 1).
    pub next_path_index: usize,
    /// The reference `mapping.out` / `planning.out` built at Time 0 (modes 2 and 3).
    pub reference: Option<std::sync::Arc<crate::course::CourseReference>>,
}

/// What one cycle's score update needs to know.
pub struct ScoreInput<'a> {
    /// Robot state at update time (before this cycle's transition).
    pub state: RobotState,
    /// LEDs.
    pub leds: Leds,
    /// ReturningLed received this cycle.
    pub received_returning: bool,
    /// Wall collision flag of this cycle.
    pub collided_wall: bool,
    /// Robot collision flag of this cycle.
    pub collided_robot: bool,
    /// First target containing the robot (targetAtPos).
    pub target: Option<usize>,
    /// Current cycle.
    pub now: u32,
    /// SimTime.
    pub sim_time: u32,
    /// The robot's cell (⌊x/2⌋, ⌊y/2⌋ truncated), for mode 1.
    pub cell: (i64, i64),
    /// Parameters (penalties).
    pub params: &'a SimParams,
}

impl ScoreState {
    /// Initial state: P = 100 + 100·nTargets in mode 0 (and the modes scored as 0), 0 in
    /// modes 1 to 3 (`cbRobot::setSimulator`).
    pub fn new(mode: u32, n_targets: usize) -> Self {
        let penalties = if (1..=3).contains(&mode) {
            0
        } else {
            100 + 100 * n_targets as i64
        };
        Self {
            mode,
            penalties,
            score: penalties,
            visited: vec![false; n_targets],
            ..Self::default()
        }
    }

    /// Every target visited.
    pub fn all_visited(&self) -> bool {
        self.visited.iter().all(|&v| v)
    }

    /// One running cycle's score update (before the state transition). `dist` gives the path
    /// distance from the robot's start to its current position.
    pub fn update(&mut self, inp: &ScoreInput, dist: &mut dyn FnMut() -> f64) {
        if matches!(inp.state, RobotState::Removed | RobotState::Finished) {
            return;
        }
        let collided = inp.collided_wall || inp.collided_robot;
        if collided && !self.collision_prev {
            let pen = inp.params.collision_wall_penalty * i64::from(inp.collided_wall)
                + inp.params.collision_robot_penalty * i64::from(inp.collided_robot);
            self.penalties += if self.mode == 1 { -pen } else { pen };
            self.collisions += 1;
        }
        self.collision_prev = collided;
        if self.mode == 1 {
            self.update_control(inp);
        } else {
            self.update_competitive(inp, dist);
        }
    }

    /// ⌊100·d/d0⌋ with the official `float` rounding of d.
    fn dist_score(&self, d: f64) -> i64 {
        let v = 100.0 * f64::from(d as f32) / self.dist_at_arrival;
        if v.is_nan() {
            0
        } else {
            v as u32 as i64
        }
    }

    fn visit(&mut self, inp: &ScoreInput) {
        match inp.target {
            Some(t) => {
                if !self.visited[t] {
                    self.visited[t] = true;
                    self.penalties -= 100;
                    if self.arrival_cycle.is_none() {
                        self.arrival_cycle = Some(inp.now);
                    }
                }
            }
            None => self.penalties += 5,
        }
    }

    fn start_return(&mut self, inp: &ScoreInput, dist: &mut dyn FnMut() -> f64) -> f64 {
        let d = dist();
        self.dist_at_arrival = d;
        self.start_returning_time = inp.now;
        self.returning_time = 0;
        d
    }

    fn update_competitive(&mut self, inp: &ScoreInput, dist: &mut dyn FnMut() -> f64) {
        let on_target_all = inp.target.is_some() && self.all_visited();
        match inp.state {
            RobotState::Running => {
                self.score = self.penalties;
                if inp.leds.end && on_target_all {
                    let d = self.start_return(inp, dist);
                    self.arrival_time = inp.now;
                    self.score = self.penalties + self.dist_score(d);
                } else if inp.leds.returning && on_target_all {
                    let d = self.start_return(inp, dist);
                    self.penalties -= 100;
                    self.score = self.penalties + self.dist_score(d);
                } else if inp.leds.visiting {
                    self.visit(inp);
                    self.score = BASE_SCORE + self.penalties;
                }
                if self.visited.iter().all(|&v| !v) {
                    self.arrival_time = inp.now;
                }
            }
            RobotState::Returning => {
                if inp.now == inp.sim_time && !inp.leds.end {
                    self.penalties += NOT_FINISH_PENALTY;
                }
                self.returning_time = inp.now.saturating_sub(self.start_returning_time);
                let d = dist();
                self.score = self.penalties + self.dist_score(d);
                if inp.leds.returning && inp.received_returning && on_target_all {
                    let d = self.start_return(inp, dist);
                    self.score = self.penalties + self.dist_score(d);
                } else if inp.leds.visiting {
                    self.visit(inp);
                    self.score = self.penalties + self.dist_score(d);
                }
            }
            _ => {}
        }
    }

    fn update_control(&mut self, inp: &ScoreInput) {
        if inp.state != RobotState::Running {
            return;
        }
        if let Some(&next) = self.control_path.get(self.next_path_index) {
            if inp.cell == next {
                self.next_path_index += 1;
                if self.next_path_index >= self.control_path.len() {
                    self.next_path_index = 0;
                }
                self.control_credit += 10;
            }
        }
        self.score = self.penalties + self.control_credit;
        if inp.leds.end {
            self.score = self.penalties;
        }
    }
}

/// Modes with a return phase: 0 (and unknown modes, which score as 0). Modes 1 (control),
/// 2 (mapping) and 3 (planning) only finish on EndLed.
fn returns(mode: u32) -> bool {
    !matches!(mode, 1..=3)
}

/// The robot state machine of modes 0 to 3 (updateStateCompetitive / updateStateControl),
/// given whether the simulator is stopped. Returns the new state.
pub fn next_state(
    mode: u32,
    state: RobotState,
    unstopped: &mut RobotState,
    sim_stopped: bool,
    removed: bool,
    leds: Leds,
    on_target_all: bool,
) -> RobotState {
    if removed {
        return RobotState::Removed;
    }
    match state {
        RobotState::Running | RobotState::Returning if sim_stopped => {
            *unstopped = state;
            RobotState::Stopped
        }
        RobotState::Running if leds.end => RobotState::Finished,
        RobotState::Running if returns(mode) && leds.returning => {
            if on_target_all {
                RobotState::Returning
            } else {
                RobotState::Finished
            }
        }
        RobotState::Returning if leds.end => RobotState::Finished,
        RobotState::Stopped if !sim_stopped => *unstopped,
        s => s,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input<'a>(
        p: &'a SimParams,
        state: RobotState,
        leds: Leds,
        target: Option<usize>,
        now: u32,
    ) -> ScoreInput<'a> {
        ScoreInput {
            state,
            leds,
            received_returning: leds.returning,
            collided_wall: false,
            collided_robot: false,
            target,
            now,
            sim_time: 1800,
            cell: (0, 0),
            params: p,
        }
    }

    #[test]
    fn perfect_run_scores_zero_at_home() {
        let p = SimParams::default();
        let mut s = ScoreState::new(0, 1);
        assert_eq!(s.penalties, 200);
        let mut d = 10.0;
        let vis = Leds {
            visiting: true,
            ..Leds::default()
        };
        s.update(&input(&p, RobotState::Running, vis, Some(0), 50), &mut || d);
        assert_eq!(
            (s.penalties, s.score, s.arrival_cycle),
            (100, 200, Some(50))
        );
        let ret = Leds {
            returning: true,
            visiting: true,
            ..Leds::default()
        };
        s.update(&input(&p, RobotState::Running, ret, Some(0), 51), &mut || d);
        assert_eq!((s.penalties, s.score), (0, 100));
        d = 5.0;
        s.update(
            &input(&p, RobotState::Returning, Leds::default(), None, 60),
            &mut || d,
        );
        assert_eq!(s.score, 50);
        d = 0.0;
        s.update(
            &input(&p, RobotState::Returning, Leds::default(), None, 90),
            &mut || d,
        );
        assert_eq!((s.score, s.returning_time), (0, 39));
    }

    #[test]
    fn visiting_off_target_costs_five_per_cycle_and_collisions_count_onsets() {
        let p = SimParams::default();
        let mut s = ScoreState::new(0, 1);
        let vis = Leds {
            visiting: true,
            ..Leds::default()
        };
        for now in 1..=3 {
            let mut inp = input(&p, RobotState::Running, vis, None, now);
            inp.collided_wall = true;
            s.update(&inp, &mut || 1.0);
        }
        assert_eq!(s.penalties, 200 + 15 + 2);
        assert_eq!(s.collisions, 1);
    }

    #[test]
    fn visiting_and_returning_in_the_same_cycle_skip_the_return_bonus() {
        let p = SimParams::default();
        let mut s = ScoreState::new(0, 1);
        let both = Leds {
            visiting: true,
            returning: true,
            ..Leds::default()
        };
        s.update(
            &input(&p, RobotState::Running, both, Some(0), 10),
            &mut || 7.0,
        );
        // The visit counts (P = 100) but the return branch came first and failed.
        assert_eq!((s.penalties, s.score), (100, 200));
        let mut un = RobotState::Running;
        let next = next_state(
            0,
            RobotState::Running,
            &mut un,
            false,
            false,
            both,
            s.all_visited(),
        );
        assert_eq!(next, RobotState::Returning, "and yet the robot returns");
    }

    #[test]
    fn returning_led_off_target_finishes() {
        let mut un = RobotState::Running;
        let leds = Leds {
            returning: true,
            ..Leds::default()
        };
        assert_eq!(
            next_state(0, RobotState::Running, &mut un, false, false, leds, false),
            RobotState::Finished
        );
        assert_eq!(
            next_state(0, RobotState::Running, &mut un, false, false, leds, true),
            RobotState::Returning
        );
        assert_eq!(
            next_state(0, RobotState::Running, &mut un, true, false, leds, true),
            RobotState::Stopped
        );
        assert_eq!(
            next_state(0, RobotState::Stopped, &mut un, false, false, leds, true),
            RobotState::Running
        );
    }
}
