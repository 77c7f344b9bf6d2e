//! The per-cycle `Measures` an agent receives (CiberRato §4 and §8.4).

use serde::{Deserialize, Serialize};

use crate::geometry::Point;
use crate::NUM_IR_SENSORS;

/// Everything the simulator tells one robot after one cycle: CiberRato's `<Measures>` message.
///
/// A field is `None` when the simulator did not send it this cycle (a switched-off or
/// requestable sensor that was not requested, or one still filling its latency FIFO).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Measures {
    /// The cycle number (`Time`); 0 until the first running cycle, then 1, 2, … up to SimTime.
    pub time: u32,
    /// Bumper: `true` when the move proposed in this cycle was refused (a collision step).
    pub collision: Option<bool>,
    /// Compass heading in whole degrees, −180..=180 (noisy).
    pub compass: Option<f64>,
    /// Ground sensor: index of the target area fully containing the robot, else −1.
    pub ground: Option<i32>,
    /// IR obstacle sensors 0..=3: value ≈ 1/d (d = distance in lab units), capped at 100,
    /// rounded to 0.1, noisy. The sensor angles are those the robot registered with.
    pub ir: [Option<f64>; NUM_IR_SENSORS],
    /// Beacon sensors, one per beacon that was sent.
    pub beacons: Vec<BeaconReading>,
    /// GPS position in lab units plus the simulator's random offset (only with `GPS="On"`).
    pub gps: Option<Point>,
    /// Messages said this cycle by robots within 8 units (the sender itself included).
    pub messages: Vec<Message>,
    /// The score sensor (only with `ScoreSensor="On"`).
    pub score: Option<ScoreReading>,
    /// LED states as the simulator sees them.
    pub leds: Leds,
    /// The simulator's Start / Stop buttons.
    pub buttons: Buttons,
}

/// One beacon reading.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct BeaconReading {
    /// Beacon index in the lab.
    pub id: usize,
    /// Bearing relative to the robot heading, whole degrees; `None` is `NotVisible`.
    pub value: Option<f64>,
}

/// A broadcast message heard this cycle.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Message {
    /// The speaker's robot id (grid position, 1-based).
    pub from: u32,
    /// The text (at most 100 characters).
    pub text: String,
}

/// The score sensor's content (a debugging aid, §4.8).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ScoreReading {
    /// Current score.
    pub score: i64,
    /// Arrival time in cycles.
    pub arrival_time: u32,
    /// Returning time in cycles.
    pub returning_time: u32,
    /// Collision count so far.
    pub collisions: u32,
    /// Whether the robot is in collision now.
    pub collision: bool,
    /// Visited-target mask as '0'/'1' characters.
    pub visited_mask: String,
}

/// The three LEDs of a CiberRato robot. They latch until changed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Leds {
    /// `EndLed`: the robot declares its run finished.
    pub end: bool,
    /// `ReturningLed`: the robot starts its return home.
    pub returning: bool,
    /// `VisitingLed`: the robot declares it is on the target.
    pub visiting: bool,
}

/// The simulator's buttons as reported in every Measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Buttons {
    /// The simulator's next state is RUNNING.
    pub start: bool,
    /// The simulator's next state is STOPPED.
    pub stop: bool,
}
