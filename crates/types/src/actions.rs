//! The `Actions` an agent returns each cycle (CiberRato §8.3).

use serde::{Deserialize, Serialize};

/// What one robot asks of the simulator for the next cycle: CiberRato's `<Actions>` message.
///
/// Every field is optional and only those present are applied: a motor command persists until
/// replaced, and the LEDs latch.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Actions {
    /// Left motor power, clamped by the simulator to ±0.15.
    pub left_motor: Option<f64>,
    /// Right motor power, clamped by the simulator to ±0.15.
    pub right_motor: Option<f64>,
    /// Set or clear `EndLed`.
    pub end_led: Option<bool>,
    /// Set or clear `ReturningLed`.
    pub returning_led: Option<bool>,
    /// Set or clear `VisitingLed`.
    pub visiting_led: Option<bool>,
    /// Names of sensors requested for this cycle (`IRSensor0`, `Compass`, `Ground`, …).
    pub sensor_requests: Vec<String>,
    /// A broadcast message (ignored by the simulator when longer than 100 characters).
    pub say: Option<String>,
}

impl Actions {
    /// Drive both motors.
    pub fn drive(left: f64, right: f64) -> Self {
        Self {
            left_motor: Some(left),
            right_motor: Some(right),
            ..Self::default()
        }
    }

    /// Stop both motors.
    pub fn stop() -> Self {
        Self::drive(0.0, 0.0)
    }
}
