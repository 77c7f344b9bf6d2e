//! The tiny reactive fixture agent: drive forward, turn away from close walls, switch
//! `VisitingLed` on when the ground sensor reports a target. A test and benchmark fixture, not
//! the product agent (that is `rato-agent`).
//!
//! It sees only [`Measures`], like every agent, and keeps no map.

use rato_types::{Actions, Agent, AgentDebug, AgentStatus, Measures, RobotSpec, SimParams};

/// Cruise power of both wheels (units per cycle).
const CRUISE: f64 = 0.12;
/// In-place turn power (units per cycle).
const TURN: f64 = 0.1;
/// Front IR reading above which the robot turns in place (1/d: a wall closer than ~0.67).
const FRONT_LIMIT: f64 = 1.5;
/// Side IR reading above which the robot veers away (a wall closer than ~0.4 from a ±60° sensor).
const SIDE_LIMIT: f64 = 2.6;

/// The states of [`ReactiveAgent`], in display order.
pub const REACTIVE_STATES: [&str; 4] = ["DRIVING", "VEERING", "TURNING", "ON_TARGET"];

/// A reactive fixture agent (wall avoidance plus `VisitingLed` on a target).
///
/// Sensor layout: the CiberRato default, IR 0 at 0°, IR 1 at +60° (left), IR 2 at −60° (right),
/// IR 3 at 180°.
#[derive(Debug, Clone, Default)]
pub struct ReactiveAgent {
    state: usize,
    /// Cycles left in the current in-place turn (keeps a turn going long enough to clear a wall).
    turn_cycles: u32,
    /// Direction of the current turn: +1 left (counter-clockwise), −1 right.
    turn_sign: f64,
    visited: bool,
}

impl ReactiveAgent {
    /// Its constants, as a replay file records an agent's configuration.
    pub fn config_json() -> serde_json::Value {
        serde_json::json!({
            "cruise": CRUISE,
            "turn": TURN,
            "front_limit": FRONT_LIMIT,
            "side_limit": SIDE_LIMIT,
        })
    }

    /// A fresh agent, in state `DRIVING`.
    pub fn new() -> Self {
        Self {
            turn_sign: 1.0,
            ..Self::default()
        }
    }

    fn decide(&mut self, m: &Measures) -> (f64, f64) {
        let front = m.ir[0].unwrap_or(0.0);
        let left = m.ir[1].unwrap_or(0.0);
        let right = m.ir[2].unwrap_or(0.0);
        if self.turn_cycles > 0 {
            self.turn_cycles -= 1;
            self.state = 2;
            return (-TURN * self.turn_sign, TURN * self.turn_sign);
        }
        if front > FRONT_LIMIT || m.collision == Some(true) {
            // Turn toward the more open side; a tie turns left.
            self.turn_sign = if left <= right { 1.0 } else { -1.0 };
            self.turn_cycles = 4;
            self.state = 2;
            return (-TURN * self.turn_sign, TURN * self.turn_sign);
        }
        if left > SIDE_LIMIT && left >= right {
            self.state = 1;
            return (CRUISE, CRUISE * 0.4);
        }
        if right > SIDE_LIMIT {
            self.state = 1;
            return (CRUISE * 0.4, CRUISE);
        }
        self.state = 0;
        (CRUISE, CRUISE)
    }
}

impl Agent for ReactiveAgent {
    fn snapshot(&self) -> Option<Box<dyn Agent>> {
        Some(Box::new(self.clone()))
    }

    fn spec(&self) -> RobotSpec {
        RobotSpec {
            name: "reactive".into(),
            ..RobotSpec::default()
        }
    }

    fn start(&mut self, _params: &SimParams) {
        *self = Self::new();
    }

    fn step(&mut self, m: &Measures) -> Actions {
        let (left, right) = self.decide(m);
        let mut actions = Actions::drive(left, right);
        if m.ground.is_some_and(|g| g >= 0) && !self.visited {
            self.visited = true;
            actions.visiting_led = Some(true);
        } else if m.leds.visiting {
            // The visit is counted once; a VisitingLed left on off-target costs 5 points a cycle.
            actions.visiting_led = Some(false);
        }
        if self.visited && m.ground.is_some_and(|g| g >= 0) {
            self.state = 3;
        }
        actions
    }

    fn debug(&self) -> Option<AgentDebug> {
        Some(AgentDebug {
            state: REACTIVE_STATES[self.state].into(),
            states: REACTIVE_STATES.iter().map(|s| (*s).into()).collect(),
            ..AgentDebug::default()
        })
    }

    fn status(&self) -> Option<AgentStatus> {
        Some(AgentStatus {
            state: REACTIVE_STATES[self.state].into(),
            ..AgentStatus::default()
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn measures(ir: [f64; 4], ground: i32) -> Measures {
        Measures {
            time: 1,
            ir: ir.map(Some),
            ground: Some(ground),
            collision: Some(false),
            ..Measures::default()
        }
    }

    #[test]
    fn drives_forward_in_free_space() {
        let mut a = ReactiveAgent::new();
        let act = a.step(&measures([0.3, 0.3, 0.3, 0.3], -1));
        assert_eq!(
            (act.left_motor, act.right_motor),
            (Some(CRUISE), Some(CRUISE))
        );
        assert_eq!(a.status().map(|s| s.state), Some("DRIVING".to_string()));
    }

    #[test]
    fn turns_toward_the_open_side_when_blocked() {
        let mut a = ReactiveAgent::new();
        // Wall ahead, left side more open than the right: turn left (CCW: L < R).
        let act = a.step(&measures([3.0, 0.5, 2.0, 0.3], -1));
        assert!(act.left_motor < act.right_motor);
        // Keeps turning for a few cycles even once the front clears.
        let act = a.step(&measures([0.3, 0.3, 0.3, 0.3], -1));
        assert!(act.left_motor < act.right_motor);
        let mut b = ReactiveAgent::new();
        let act = b.step(&measures([3.0, 2.0, 0.5, 0.3], -1));
        assert!(act.left_motor > act.right_motor);
    }

    #[test]
    fn veers_away_from_a_close_side_wall() {
        let mut a = ReactiveAgent::new();
        let act = a.step(&measures([0.3, 3.0, 0.4, 0.3], -1));
        assert!(
            act.left_motor > act.right_motor,
            "veers right, away from the left wall"
        );
    }

    #[test]
    fn visiting_led_once_on_target() {
        let mut a = ReactiveAgent::new();
        assert_eq!(a.step(&measures([0.3; 4], -1)).visiting_led, None);
        assert_eq!(a.step(&measures([0.3; 4], 0)).visiting_led, Some(true));
        assert_eq!(a.step(&measures([0.3; 4], 0)).visiting_led, None);
        let mut lit = measures([0.3; 4], -1);
        lit.leds.visiting = true;
        assert_eq!(
            a.step(&lit).visiting_led,
            Some(false),
            "switched off once counted"
        );
        assert_eq!(a.step(&measures([0.3; 4], 0)).visiting_led, None);
        assert_eq!(a.status().map(|s| s.state), Some("ON_TARGET".to_string()));
    }
}
