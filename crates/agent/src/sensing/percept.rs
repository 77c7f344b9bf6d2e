//! The per-cycle [`Percept`]: one Measures read once — filtered and raw IR distances, bumper,
//! ground, compass, time and the simulator cycles it stands for. [`Senses`] keeps what that
//! needs from earlier cycles (the mean filters, the recent contacts, the ground streak).

use std::collections::VecDeque;

use rato_types::{Measures, NUM_IR_SENSORS};

use super::IrFilters;

/// Index of the left (+60°), front, right (−60°) and back sensors in the paper's order.
pub const LEFT: usize = 0;
/// Front sensor index.
pub const FRONT: usize = 1;
/// Right sensor index.
pub const RIGHT: usize = 2;
/// Back sensor index.
pub const BACK: usize = 3;

/// Contact cycles remembered for the intermittent-contact guard.
pub const CONTACT_MEMORY: usize = 16;

/// Most simulator cycles one Measures is taken to stand for (see [`crate::pose`]).
const MAX_MISSED_CYCLES: u32 = 20;

/// What the agent keeps from earlier Measures to read the next one.
#[derive(Debug, Clone)]
pub struct Senses {
    filters: IrFilters,
    last_time: Option<u32>,
    contacts: VecDeque<u32>,
    ground_streak: u32,
}

/// One cycle's Measures, read once.
#[derive(Debug, Clone, PartialEq)]
pub struct Percept {
    /// The Measures' time (cycle).
    pub time: u32,
    /// Simulator cycles since the previous Measures: more than one when a real-time client
    /// missed some (the simulator kept applying the last command), capped against absurd jumps.
    pub cycles: u32,
    /// The start button.
    pub start_button: bool,
    /// The bumper.
    pub bumped: bool,
    /// The compass heading, radians, when sent and finite.
    pub compass: Option<f64>,
    /// The ground sensor: the target's index, or −1 off every target (or not sent).
    pub ground: i32,
    /// Consecutive Measures with the ground sensor on a target.
    pub ground_streak: u32,
    /// Mean-filtered distance per sensor, units (`None` before its first reading).
    pub distance: [Option<f64>; NUM_IR_SENSORS],
    /// The smaller of the filtered and the latest raw distance per sensor (reflexes at speed).
    pub nearest: [Option<f64>; NUM_IR_SENSORS],
    /// The latest raw distance per sensor.
    pub latest: [Option<f64>; NUM_IR_SENSORS],
    /// Times of the recent cycles with the bumper on (at most [`CONTACT_MEMORY`]).
    contacts: [u32; CONTACT_MEMORY],
    n_contacts: usize,
}

impl Senses {
    /// Filters with the given windows (samples per sensor) and "infinite" distance (units).
    pub fn new(filter_sizes: [usize; NUM_IR_SENSORS], infinite: f64) -> Self {
        Self {
            filters: IrFilters::new(filter_sizes, infinite),
            last_time: None,
            contacts: VecDeque::with_capacity(CONTACT_MEMORY),
            ground_streak: 0,
        }
    }

    /// Reads one Measures.
    pub fn perceive(&mut self, m: &Measures) -> Percept {
        let bumped = m.collision == Some(true);
        if bumped {
            if self.contacts.len() == CONTACT_MEMORY {
                self.contacts.pop_front();
            }
            self.contacts.push_back(m.time);
        }
        let ground = m.ground.unwrap_or(-1);
        self.ground_streak = if ground >= 0 {
            self.ground_streak + 1
        } else {
            0
        };
        self.filters.update(&m.ir);
        let cycles = self
            .last_time
            .map_or(1, |t| m.time.saturating_sub(t).clamp(1, MAX_MISSED_CYCLES));
        self.last_time = Some(m.time);
        let mut contacts = [0; CONTACT_MEMORY];
        for (slot, &t) in contacts.iter_mut().zip(&self.contacts) {
            *slot = t;
        }
        let f = &self.filters;
        Percept {
            time: m.time,
            cycles,
            start_button: m.buttons.start,
            bumped,
            compass: m.compass.filter(|c| c.is_finite()).map(f64::to_radians),
            ground,
            ground_streak: self.ground_streak,
            distance: [0, 1, 2, 3].map(|i| f.distance(i)),
            nearest: [0, 1, 2, 3].map(|i| f.nearest(i)),
            latest: [0, 1, 2, 3].map(|i| f.latest(i)),
            contacts,
            n_contacts: self.contacts.len(),
        }
    }
}

impl Percept {
    /// The filtered front distance.
    pub fn front(&self) -> Option<f64> {
        self.distance[FRONT]
    }

    /// Whether the ground sensor is on a target.
    pub fn on_target(&self) -> bool {
        self.ground >= 0
    }

    /// Cycles with the bumper on among the last `window` (intermittent contacts count too).
    pub fn contacts_within(&self, window: u32) -> u32 {
        let since = self.time.saturating_sub(window);
        self.contacts[..self.n_contacts]
            .iter()
            .filter(|&&t| t > since)
            .count() as u32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(time: u32, collision: bool, ground: i32) -> Measures {
        Measures {
            time,
            collision: Some(collision),
            ground: Some(ground),
            ir: [Some(2.0), Some(0.5), None, Some(f64::NAN)],
            ..Measures::default()
        }
    }

    #[test]
    fn a_percept_counts_missed_cycles_contacts_and_the_ground_streak() {
        let mut s = Senses::new([1; 4], 2.5);
        let p = s.perceive(&m(1, true, 0));
        assert_eq!((p.cycles, p.ground_streak), (1, 1));
        assert_eq!(p.distance, [Some(0.5), Some(2.0), None, None]);
        let p = s.perceive(&m(4, true, 0));
        assert_eq!((p.cycles, p.ground_streak), (3, 2));
        assert_eq!(p.contacts_within(10), 2);
        assert_eq!(p.contacts_within(2), 1);
        let p = s.perceive(&m(500, false, -1));
        assert_eq!((p.cycles, p.ground_streak), (MAX_MISSED_CYCLES, 0));
        assert!(!p.on_target() && !p.bumped);
    }
}
