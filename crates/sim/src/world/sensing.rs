//! The simulator's sensor pass and the Measures each robot is sent (spec §4, §8.4):
//! every sensor is updated (and its latency FIFO advanced) on every cycle, running or not;
//! Measures then honour the on/off switches and the requestable flags.

use super::kinematics::wrap_once;
use super::sensor::beacon::{beacon_bearing, beacon_reading};
use super::sensor::compass::{compass_reading, gps_reading};
use super::sensor::ground::ground_reading;
use super::sensor::ir::{ir_distance, reading, sensor_ray};
use super::simulator::Simulator;
use super::SimState;
use glam::DVec2;
use rato_types::{BeaconReading, Buttons, Measures, Message, ScoreReading, NUM_IR_SENSORS};

/// Distance within which robots hear each other's messages (centre to centre, strict).
const MESSAGE_RANGE: f64 = 8.0;

/// Degrees to radians the way cbSimulator converts noise parameters.
fn deg_to_rad(d: f64) -> f64 {
    d * std::f64::consts::PI / 180.0
}

impl Simulator {
    /// Update the sensors of every robot that is not removed.
    pub(super) fn update_sensors(&mut self) {
        for i in 0..self.robots.len() {
            if self.robots[i].as_ref().is_some_and(|r| !r.removed) {
                self.update_sensors_of(i);
            }
        }
    }

    /// Update the sensors of the robot in slot `idx` (creation order: collision, ground,
    /// compass, IR 0..3, GPS, beacons).
    pub(super) fn update_sensors_of(&mut self, idx: usize) {
        let others: Vec<DVec2> = self
            .robots
            .iter()
            .enumerate()
            .filter(|(j, r)| *j != idx && r.as_ref().is_some_and(|r| !r.removed))
            .filter_map(|(_, r)| r.as_ref().map(|r| DVec2::new(r.pose.x, r.pose.y)))
            .collect();
        let (walls, lab, params, offset) = (
            &self.walls,
            &self.maze.lab,
            &self.maze.params,
            self.gps_offset,
        );
        let Some(r) = self.robots[idx].as_mut() else {
            return;
        };
        let pos = r.pose.position();
        let collided = r.collided();
        r.fifos.collision.push(collided);
        r.fifos.ground.push(ground_reading(&lab.targets, pos));
        let cn = r
            .noise
            .compass
            .normal(0.0, deg_to_rad(params.compass_noise_deg));
        r.fifos.compass.push(compass_reading(r.pose.heading, cn));
        for s in 0..NUM_IR_SENSORS {
            let ray = sensor_ray(r.pose, r.ir_angles[s]);
            let d = ir_distance(walls, &ray, &others);
            let noise = r.noise.ir[s].normal(0.0, params.obstacle_noise);
            let v = reading(d, noise);
            r.ir_distances[s] = d;
            r.ir_values[s] = v;
            r.fifos.ir[s].push(v);
        }
        let gx = r.noise.gps.normal(0.0, params.gps_lin_noise);
        let gy = r.noise.gps.normal(0.0, params.gps_lin_noise);
        r.fifos.gps.push(gps_reading(pos, (gx, gy), offset));
        let aperture = params.beacon_aperture_rad;
        for (b, beacon) in lab.beacons.iter().enumerate() {
            let value = beacon_bearing(walls, r.pose, beacon).and_then(|bearing| {
                let noise = r.noise.beacons[b].normal(0.0, deg_to_rad(params.beacon_noise_deg));
                beacon_reading(wrap_once(bearing), noise, aperture)
            });
            r.fifos.beacons[b].push(value);
        }
    }

    /// The Measures robot slot `idx` is sent after this cycle.
    pub(super) fn build_measures(&self, idx: usize) -> Measures {
        let Some(r) = self.robots[idx].as_ref() else {
            return Measures::default();
        };
        let p = &self.maze.params;
        let sent = |requestable: bool, requested: bool| !requestable || requested;
        let mut m = Measures {
            time: self.time(),
            leds: r.leds,
            ..Measures::default()
        };
        if sent(p.collision_requestable, r.requests.collision) {
            m.collision = Some(r.fifos.collision.read().copied().unwrap_or(false));
        }
        if p.compass_sensor && sent(p.compass_requestable, r.requests.compass) {
            m.compass = Some(r.fifos.compass.read().copied().unwrap_or(0.0));
        }
        if sent(p.ground_requestable, r.requests.ground) {
            m.ground = Some(r.fifos.ground.read().copied().unwrap_or(-1));
        }
        for s in 0..NUM_IR_SENSORS {
            if sent(p.obstacle_requestable, r.requests.ir[s]) {
                m.ir[s] = Some(r.fifos.ir[s].read().copied().unwrap_or(0.0));
            }
        }
        if p.beacon_sensor {
            for (b, fifo) in r.fifos.beacons.iter().enumerate() {
                if sent(
                    p.beacon_requestable,
                    r.requests.beacons.get(b).copied().unwrap_or(false),
                ) {
                    m.beacons.push(BeaconReading {
                        id: b,
                        value: fifo.read().copied().flatten(),
                    });
                }
            }
        }
        if p.gps {
            m.gps = Some(r.fifos.gps.read().copied().unwrap_or_default());
        }
        let here = r.pose.position();
        for o in self.robots.iter().flatten() {
            if !o.removed && !o.say.is_empty() && o.pose.position().distance(here) < MESSAGE_RANGE {
                m.messages.push(Message {
                    from: o.id,
                    text: o.say.clone(),
                });
            }
        }
        if p.score_sensor {
            let s = &r.score;
            m.score = Some(ScoreReading {
                score: s.score,
                arrival_time: s.arrival_time,
                returning_time: s.returning_time,
                collisions: s.collisions,
                collision: r.collided(),
                visited_mask: s
                    .visited
                    .iter()
                    .map(|&v| if v { '1' } else { '0' })
                    .collect(),
            });
        }
        m.buttons = Buttons {
            start: self.state() == SimState::Running,
            stop: self.state() == SimState::Stopped,
        };
        m
    }
}
