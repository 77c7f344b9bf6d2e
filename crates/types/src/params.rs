//! Simulation parameters (CiberRato's `<Parameters>`, spec §5).

use serde::{Deserialize, Serialize};

/// The simulation parameters, with CiberRato's effective defaults (static defaults overlaid by
/// the built-in `SIMPARAM` string). Parsing and writing the XML lives in `rato-sim`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimParams {
    /// End of the run, in cycles; 0 means untimed. Default 1800.
    pub sim_time: u32,
    /// Timer period in milliseconds. Default 50.
    pub cycle_time_ms: u32,
    /// Key time in cycles (cooperative scoring only). Default 1350.
    pub key_time: u32,
    /// Compass noise σ in degrees. Default 2.
    pub compass_noise_deg: f64,
    /// Beacon noise σ in degrees. Default 2.
    pub beacon_noise_deg: f64,
    /// IR obstacle noise σ in IR units (additive to 1/d). Default 0.1.
    pub obstacle_noise: f64,
    /// Motor noise σ in percent (multiplicative gain N(100, σ)/100). Default 1.5.
    pub motors_noise_percent: f64,
    /// GPS sensor on. Default off.
    pub gps: bool,
    /// GPS linear noise σ in units. Default 0.5.
    pub gps_lin_noise: f64,
    /// GPS direction noise σ in degrees (Dir is never sent). Default 5.
    pub gps_dir_noise_deg: f64,
    /// Beacon sensor on. Default off.
    pub beacon_sensor: bool,
    /// Compass sensor on. Default on.
    pub compass_sensor: bool,
    /// Score sensor on. Default off.
    pub score_sensor: bool,
    /// Maximum sensor requests per cycle. Default 0.
    pub n_requests_per_cycle: u32,
    /// IR sensors only sent when requested. Default off.
    pub obstacle_requestable: bool,
    /// Beacon sensors only sent when requested. Default off.
    pub beacon_requestable: bool,
    /// Ground sensor only sent when requested. Default off.
    pub ground_requestable: bool,
    /// Compass only sent when requested. Default off.
    pub compass_requestable: bool,
    /// Collision sensor only sent when requested. Default off.
    pub collision_requestable: bool,
    /// IR latency FIFO length in cycles. Default 0.
    pub obstacle_latency: u32,
    /// Beacon latency in cycles. Default 0.
    pub beacon_latency: u32,
    /// Ground latency in cycles. Default 0.
    pub ground_latency: u32,
    /// Compass latency in cycles. Default 0.
    pub compass_latency: u32,
    /// Collision latency in cycles (parsed from the lower-case `collisionLatency`). Default 0.
    pub collision_latency: u32,
    /// Beacon aperture half-angle in radians. Default π.
    pub beacon_aperture_rad: f64,
    /// Cycles per penalty point of return time (cooperative). Default 25.
    pub return_time_penalty: i64,
    /// Arrival time penalty (its term is disabled in the official source). Default 100.
    pub arrival_time_penalty: i64,
    /// Points per wall collision. Default 2.
    pub collision_wall_penalty: i64,
    /// Points per robot collision. Default 2.
    pub collision_robot_penalty: i64,
    /// Target reward (cooperative). Default 100.
    pub target_reward: i64,
    /// Home reward (cooperative). Default 100.
    pub home_reward: i64,
    /// Scoring mode: 0 = 2016 competitive "visit and return" (default), 1 = RMI C1 control.
    pub scoring_mode: u32,
    /// `Lab` attribute (a file path), if given.
    pub lab_file: Option<String>,
    /// `Grid` attribute (a file path), if given.
    pub grid_file: Option<String>,
}

impl Default for SimParams {
    fn default() -> Self {
        Self {
            sim_time: 1800,
            cycle_time_ms: 50,
            key_time: 1350,
            compass_noise_deg: 2.0,
            beacon_noise_deg: 2.0,
            obstacle_noise: 0.1,
            motors_noise_percent: 1.5,
            gps: false,
            gps_lin_noise: 0.5,
            gps_dir_noise_deg: 5.0,
            beacon_sensor: false,
            compass_sensor: true,
            score_sensor: false,
            n_requests_per_cycle: 0,
            obstacle_requestable: false,
            beacon_requestable: false,
            ground_requestable: false,
            compass_requestable: false,
            collision_requestable: false,
            obstacle_latency: 0,
            beacon_latency: 0,
            ground_latency: 0,
            compass_latency: 0,
            collision_latency: 0,
            beacon_aperture_rad: std::f64::consts::PI,
            return_time_penalty: 25,
            arrival_time_penalty: 100,
            collision_wall_penalty: 2,
            collision_robot_penalty: 2,
            target_reward: 100,
            home_reward: 100,
            scoring_mode: 0,
            lab_file: None,
            grid_file: None,
        }
    }
}

impl SimParams {
    /// These parameters with every noise σ (compass, beacon, IR, motors, GPS) multiplied by
    /// `factor`: 0 is noiseless, 1 unchanged, 2 the web app's "double" preset. A negative or
    /// non-finite factor counts as 0.
    pub fn with_noise_scale(self, factor: f64) -> Self {
        let k = if factor.is_finite() && factor > 0.0 {
            factor
        } else {
            0.0
        };
        Self {
            compass_noise_deg: self.compass_noise_deg * k,
            beacon_noise_deg: self.beacon_noise_deg * k,
            obstacle_noise: self.obstacle_noise * k,
            motors_noise_percent: self.motors_noise_percent * k,
            gps_lin_noise: self.gps_lin_noise * k,
            gps_dir_noise_deg: self.gps_dir_noise_deg * k,
            ..self
        }
    }

    /// These parameters with every noise σ (compass, beacon, IR, motors, GPS) taken from
    /// `reference`: what `ratolab run --noise default|none` does with [`SimParams::default`]
    /// and [`SimParams::noiseless`] (and the `trace` example's `--noise`).
    pub fn with_noise_of(self, reference: &SimParams) -> Self {
        Self {
            compass_noise_deg: reference.compass_noise_deg,
            beacon_noise_deg: reference.beacon_noise_deg,
            obstacle_noise: reference.obstacle_noise,
            motors_noise_percent: reference.motors_noise_percent,
            gps_lin_noise: reference.gps_lin_noise,
            gps_dir_noise_deg: reference.gps_dir_noise_deg,
            ..self
        }
    }

    /// The defaults with every noise source set to zero (exact, repeatable readings).
    pub fn noiseless() -> Self {
        Self {
            compass_noise_deg: 0.0,
            beacon_noise_deg: 0.0,
            obstacle_noise: 0.0,
            motors_noise_percent: 0.0,
            gps_lin_noise: 0.0,
            gps_dir_noise_deg: 0.0,
            ..Self::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn noise_of_copies_only_the_noise() {
        let loud = SimParams {
            sim_time: 7,
            motors_noise_percent: 9.0,
            gps_dir_noise_deg: 3.0,
            ..SimParams::default()
        };
        let quiet = loud.clone().with_noise_of(&SimParams::noiseless());
        assert_eq!(quiet.sim_time, 7);
        assert_eq!(
            quiet.with_noise_scale(1.0),
            SimParams {
                sim_time: 7,
                ..SimParams::noiseless()
            }
        );
        let back = SimParams::noiseless().with_noise_of(&loud);
        assert_eq!(
            (back.motors_noise_percent, back.gps_dir_noise_deg),
            (9.0, 3.0)
        );
    }

    #[test]
    fn noise_scale_zero_is_noiseless_and_two_doubles() {
        assert_eq!(
            SimParams::default().with_noise_scale(0.0),
            SimParams::noiseless()
        );
        assert_eq!(
            SimParams::default().with_noise_scale(f64::NAN),
            SimParams::noiseless()
        );
        let d = SimParams::default().with_noise_scale(2.0);
        assert_eq!(d.motors_noise_percent, 3.0);
        assert_eq!(d.obstacle_noise, 0.2);
        assert_eq!(d.sim_time, 1800);
    }
}
