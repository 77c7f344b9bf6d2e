//! One wheel motor: CiberRato's first-order filter with multiplicative Gaussian noise
//! (spec §2.2): `out = (0.5·in + 0.5·prev) · g`, g ~ N(1, (MotorsNoise/100)²), input clamped
//! to ±0.15, a command persisting until replaced.

use rato_types::MAX_MOTOR_POWER;

/// The filter state of one motor.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Motor {
    input: f64,
    output: f64,
}

impl Motor {
    /// Set the commanded power, clamped to ±0.15 (a NaN command is taken as 0).
    pub fn set_input(&mut self, power: f64) {
        self.input = if power.is_nan() {
            0.0
        } else {
            power.clamp(-MAX_MOTOR_POWER, MAX_MOTOR_POWER)
        };
    }

    /// The commanded (clamped) power.
    pub fn input(&self) -> f64 {
        self.input
    }

    /// The last output (units per cycle).
    pub fn output(&self) -> f64 {
        self.output
    }

    /// Advance one cycle with noise gain `gain` (1.0 without noise); returns the new output.
    /// An output that is no longer finite (an absurd gain compounding over cycles) stalls the
    /// motor at 0 rather than turn the pose into NaN.
    pub fn step(&mut self, gain: f64) -> f64 {
        let out = (0.5 * self.input + 0.5 * self.output) * gain;
        self.output = if out.is_finite() { out } else { 0.0 };
        self.output
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_response_and_clamp() {
        let mut m = Motor::default();
        m.set_input(0.5);
        assert_eq!(m.input(), 0.15);
        for k in 1..=10 {
            let out = m.step(1.0);
            let expected = 0.15 * (1.0 - 0.5f64.powi(k));
            assert!((out - expected).abs() < 1e-15, "k={k}");
        }
        m.set_input(f64::NAN);
        assert_eq!(m.input(), 0.0);
    }

    #[test]
    fn a_non_finite_output_stalls_the_motor() {
        let mut m = Motor::default();
        m.set_input(0.15);
        assert_eq!(m.step(f64::INFINITY), 0.0);
        assert_eq!(m.step(f64::NAN), 0.0);
        assert!(m.step(1.0) > 0.0);
    }
}
