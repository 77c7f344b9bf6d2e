//! The robot's sensors (spec §4), as pure functions of the world state and a noise draw:
//! IR obstacle sensors, compass, ground, beacons and GPS. Latency and requests are handled by
//! the robot ([`super::robot`]).

pub mod beacon;
pub mod compass;
pub mod ground;
pub mod ir;

/// CiberRato's rounding to one decimal: `floor(10·v + 0.5) / 10`.
pub fn round_tenth(v: f64) -> f64 {
    libm::floor(10.0 * v + 0.5) / 10.0
}

/// Radians to whole degrees, CiberRato style: `floor(rad·180/π + 0.5)`.
pub fn whole_degrees(rad: f64) -> f64 {
    libm::floor(rad * 180.0 / std::f64::consts::PI + 0.5)
}
