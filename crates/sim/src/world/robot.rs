//! One simulated robot: pose, motors, LEDs, collision flags, sensors with latency FIFOs,
//! request bookkeeping, noise streams and score state (spec §2–§4, §9).

use super::latency::Fifo;
use super::motor::Motor;
use super::noise::{NoiseSource, NoiseStream};
use super::score::ScoreState;
use super::RobotState;
use rato_types::{Lab, Leds, Point, Pose, SimParams, NUM_IR_SENSORS};

/// The latency FIFOs of one robot's sensors (the reported values, before requests).
#[derive(Debug, Clone)]
pub struct SensorFifos {
    /// Bumper.
    pub collision: Fifo<bool>,
    /// Ground.
    pub ground: Fifo<i32>,
    /// Compass (whole degrees).
    pub compass: Fifo<f64>,
    /// IR sensors.
    pub ir: [Fifo<f64>; NUM_IR_SENSORS],
    /// GPS (rounded, with offset).
    pub gps: Fifo<Point>,
    /// Beacons (`None` = NotVisible).
    pub beacons: Vec<Fifo<Option<f64>>>,
}

impl SensorFifos {
    fn new(params: &SimParams, n_beacons: usize) -> Self {
        Self {
            collision: Fifo::new(params.collision_latency),
            ground: Fifo::new(params.ground_latency),
            compass: Fifo::new(params.compass_latency),
            ir: std::array::from_fn(|_| Fifo::new(params.obstacle_latency)),
            gps: Fifo::new(0),
            beacons: (0..n_beacons)
                .map(|_| Fifo::new(params.beacon_latency))
                .collect(),
        }
    }
}

/// Noise streams of one robot, one per source.
#[derive(Debug, Clone)]
pub struct RobotNoise {
    /// Left motor gain.
    pub motor_left: NoiseStream,
    /// Right motor gain.
    pub motor_right: NoiseStream,
    /// Compass.
    pub compass: NoiseStream,
    /// IR sensors.
    pub ir: [NoiseStream; NUM_IR_SENSORS],
    /// GPS.
    pub gps: NoiseStream,
    /// Beacons.
    pub beacons: Vec<NoiseStream>,
}

impl RobotNoise {
    fn new(seed: u64, id: u32, n_beacons: usize) -> Self {
        Self {
            motor_left: NoiseStream::new(seed, id, NoiseSource::MotorLeft),
            motor_right: NoiseStream::new(seed, id, NoiseSource::MotorRight),
            compass: NoiseStream::new(seed, id, NoiseSource::Compass),
            ir: std::array::from_fn(|i| NoiseStream::new(seed, id, NoiseSource::Ir(i as u8))),
            gps: NoiseStream::new(seed, id, NoiseSource::Gps),
            beacons: (0..n_beacons)
                .map(|b| {
                    NoiseStream::new(
                        seed,
                        id,
                        NoiseSource::Beacon(b.min(u16::MAX as usize) as u16),
                    )
                })
                .collect(),
        }
    }
}

/// Per-cycle request flags (cleared at the start of every cycle).
#[derive(Debug, Clone, Default)]
pub struct Requests {
    /// Collision requested.
    pub collision: bool,
    /// Ground requested.
    pub ground: bool,
    /// Compass requested.
    pub compass: bool,
    /// IR sensors requested.
    pub ir: [bool; NUM_IR_SENSORS],
    /// GPS requested.
    pub gps: bool,
    /// Beacons requested.
    pub beacons: Vec<bool>,
    /// Requests counted this cycle.
    pub count: u32,
}

/// Everything the simulator keeps about one robot.
#[derive(Debug, Clone)]
pub struct Robot {
    /// Robot id (1-based grid position).
    pub id: u32,
    /// Registered name.
    pub name: String,
    /// Start pose (grid position; heading in radians, not normalised, as the official code).
    pub start: Pose,
    /// Current pose.
    pub pose: Pose,
    /// Proposed next pose (this cycle).
    pub next: Pose,
    /// Linear speed of this cycle's proposal.
    pub vel: f64,
    /// Left and right motors.
    pub motors: [Motor; 2],
    /// LEDs (latched).
    pub leds: Leds,
    /// ReturningLed was received this cycle.
    pub received_returning: bool,
    /// What the robot said this cycle (empty: nothing).
    pub say: String,
    /// Requests of this cycle.
    pub requests: Requests,
    /// Wall collision flag of this cycle.
    pub collision_wall: bool,
    /// Robot collision flag of this cycle.
    pub collision_robot: bool,
    /// State machine state.
    pub state: RobotState,
    /// State to resume when the simulator leaves STOPPED.
    pub unstopped: RobotState,
    /// Removed by the viewer (takes effect at the end of the cycle).
    pub removed: bool,
    /// IR angles in radians relative to the heading.
    pub ir_angles: [f64; NUM_IR_SENSORS],
    /// Last IR distances (−1 = nothing seen).
    pub ir_distances: [f64; NUM_IR_SENSORS],
    /// Last IR readings computed (before latency).
    pub ir_values: [f64; NUM_IR_SENSORS],
    /// Latency FIFOs.
    pub fifos: SensorFifos,
    /// Noise streams.
    pub noise: RobotNoise,
    /// Score bookkeeping.
    pub score: ScoreState,
    /// Shortest disc path from the centre of target 0 to the start (computed on first use).
    pub target_to_start: std::cell::OnceCell<Option<f64>>,
}

impl Robot {
    /// A robot registered at `start` with IR angles in degrees, in `lab` (its targets and
    /// beacons size the score and beacon sensors), noise streams derived from `seed`.
    pub fn new(
        id: u32,
        name: &str,
        start: Pose,
        ir_deg: [f64; NUM_IR_SENSORS],
        params: &SimParams,
        lab: &Lab,
        seed: u64,
    ) -> Self {
        let (n_targets, n_beacons) = (lab.targets.len(), lab.beacons.len());
        Self {
            id,
            name: name.to_string(),
            start,
            pose: start,
            next: start,
            vel: 0.0,
            motors: [Motor::default(); 2],
            leds: Leds::default(),
            received_returning: false,
            say: String::new(),
            requests: Requests {
                beacons: vec![false; n_beacons],
                ..Requests::default()
            },
            collision_wall: false,
            collision_robot: false,
            state: RobotState::Stopped,
            unstopped: RobotState::Running,
            removed: false,
            // cbReceptionHandler: Angle / 180 · π.
            ir_angles: ir_deg.map(|d| {
                if d.is_finite() {
                    d / 180.0 * std::f64::consts::PI
                } else {
                    0.0
                }
            }),
            ir_distances: [-1.0; NUM_IR_SENSORS],
            ir_values: [0.0; NUM_IR_SENSORS],
            fifos: SensorFifos::new(params, n_beacons),
            noise: RobotNoise::new(seed, id, n_beacons),
            score: ScoreState::new(params.scoring_mode, n_targets),
            target_to_start: std::cell::OnceCell::new(),
        }
    }

    /// Collided this cycle (wall or robot).
    pub fn collided(&self) -> bool {
        self.collision_wall || self.collision_robot
    }

    /// STOPPED, FINISHED and REMOVED robots do not move.
    pub fn blocked(&self) -> bool {
        matches!(
            self.state,
            RobotState::Stopped | RobotState::Finished | RobotState::Removed
        )
    }

    /// Clear the per-cycle flags, message and requests (start of every cycle).
    pub fn reset_cycle_inputs(&mut self) {
        self.received_returning = false;
        self.say.clear();
        self.requests.collision = false;
        self.requests.ground = false;
        self.requests.compass = false;
        self.requests.ir = [false; NUM_IR_SENSORS];
        self.requests.gps = false;
        self.requests.beacons.iter_mut().for_each(|b| *b = false);
        self.requests.count = 0;
    }

    /// Apply one Actions message (motors, LEDs, requests, say), as cbSimulator::RobotActions.
    pub fn apply(&mut self, a: &rato_types::Actions, max_requests: u32) {
        if let Some(l) = a.left_motor {
            self.motors[0].set_input(l);
        }
        if let Some(r) = a.right_motor {
            self.motors[1].set_input(r);
        }
        if let Some(e) = a.end_led {
            self.leds.end = e;
        }
        if let Some(r) = a.returning_led {
            self.leds.returning = r;
            self.received_returning = true;
        }
        if let Some(v) = a.visiting_led {
            self.leds.visiting = v;
        }
        for name in &a.sensor_requests {
            self.request(name, max_requests);
        }
        if let Some(s) = &a.say {
            if s.chars().count() <= 100 {
                self.say = s.clone();
            }
        }
    }

    /// One sensor request: counted (duplicates included) until the limit; unknown names ignored.
    fn request(&mut self, name: &str, max: u32) {
        if self.requests.count >= max {
            return;
        }
        let r = &mut self.requests;
        let slot: Option<&mut bool> = match name {
            "Collision" => Some(&mut r.collision),
            "Ground" => Some(&mut r.ground),
            "Compass" => Some(&mut r.compass),
            "GPS" => Some(&mut r.gps),
            _ => {
                if let Some(i) = name
                    .strip_prefix("IRSensor")
                    .and_then(|s| s.parse::<usize>().ok())
                {
                    r.ir.get_mut(i)
                } else if let Some(b) = name
                    .strip_prefix("Beacon")
                    .and_then(|s| s.parse::<usize>().ok())
                {
                    r.beacons.get_mut(b)
                } else {
                    None
                }
            }
        };
        if let Some(flag) = slot {
            *flag = true;
            r.count += 1;
        }
    }
}
