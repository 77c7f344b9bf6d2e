//! Seeded, portable noise: one ChaCha8 stream per noise source per robot, uniform and normal
//! deviates computed with `libm` so native and WASM builds agree bit for bit.
//!
//! Stream keys derive from the run seed (SplitMix64 expansion to a 256-bit key); the stream
//! number encodes (robot id, source), so adding a source never shifts another's draws.
//! A source with σ = 0 draws nothing and returns the exact mean.

use rand_chacha::ChaCha8Rng;
use rand_core::{Rng, SeedableRng};

/// Which noise source a stream feeds (one stream each, per robot).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoiseSource {
    /// Left motor gain.
    MotorLeft,
    /// Right motor gain.
    MotorRight,
    /// Compass.
    Compass,
    /// IR sensor `i` (0..4).
    Ir(u8),
    /// GPS (x, y, heading draws).
    Gps,
    /// Beacon sensor `b`.
    Beacon(u16),
}

impl NoiseSource {
    fn code(self) -> u64 {
        match self {
            NoiseSource::MotorLeft => 0,
            NoiseSource::MotorRight => 1,
            NoiseSource::Compass => 2,
            NoiseSource::Ir(i) => 3 + u64::from(i),
            NoiseSource::Gps => 16,
            NoiseSource::Beacon(b) => 32 + u64::from(b),
        }
    }
}

/// One independent random stream.
#[derive(Debug, Clone)]
pub struct NoiseStream {
    rng: ChaCha8Rng,
}

fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl NoiseStream {
    /// The stream of `source` for robot `robot_id` in a run seeded with `seed`.
    pub fn new(seed: u64, robot_id: u32, source: NoiseSource) -> Self {
        let mut state = seed;
        let mut key = [0u8; 32];
        for chunk in key.chunks_exact_mut(8) {
            chunk.copy_from_slice(&splitmix64(&mut state).to_le_bytes());
        }
        let mut rng = ChaCha8Rng::from_seed(key);
        rng.set_stream((u64::from(robot_id) << 16) | source.code());
        Self { rng }
    }

    /// Uniform in [0, 1) with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        (self.rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A normal deviate N(mean, sigma²) by Box–Muller (libm `log`/`cos`); exactly `mean`
    /// without drawing when `sigma == 0`.
    pub fn normal(&mut self, mean: f64, sigma: f64) -> f64 {
        if sigma == 0.0 || !sigma.is_finite() {
            return mean;
        }
        // u1 in (0, 1] so the logarithm is finite.
        let u1 = ((self.rng.next_u64() >> 11) + 1) as f64 * (1.0 / (1u64 << 53) as f64);
        let u2 = self.uniform();
        let z = (-2.0 * libm::log(u1)).sqrt() * libm::cos(2.0 * std::f64::consts::PI * u2);
        mean + sigma * z
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_draws_and_streams_independent() {
        let mut a = NoiseStream::new(7, 1, NoiseSource::Compass);
        let mut b = NoiseStream::new(7, 1, NoiseSource::Compass);
        let mut c = NoiseStream::new(7, 1, NoiseSource::Ir(0));
        let xa: Vec<f64> = (0..8).map(|_| a.normal(0.0, 1.0)).collect();
        let xb: Vec<f64> = (0..8).map(|_| b.normal(0.0, 1.0)).collect();
        let xc: Vec<f64> = (0..8).map(|_| c.normal(0.0, 1.0)).collect();
        assert_eq!(xa, xb);
        assert_ne!(xa, xc);
    }

    #[test]
    fn normal_statistics() {
        let mut s = NoiseStream::new(42, 3, NoiseSource::MotorLeft);
        let n = 20_000;
        let xs: Vec<f64> = (0..n).map(|_| s.normal(1.0, 0.5)).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!((mean - 1.0).abs() < 0.02, "mean {mean}");
        assert!((var.sqrt() - 0.5).abs() < 0.02, "sd {}", var.sqrt());
    }

    #[test]
    fn zero_sigma_is_exact() {
        let mut s = NoiseStream::new(1, 1, NoiseSource::Gps);
        assert_eq!(s.normal(0.3, 0.0), 0.3);
    }
}
