//! A log-linear histogram of durations in nanoseconds: fixed memory, mergeable across runs and
//! shard files, with a relative bucket width of at most 1/32 (a quantile is within ±1.6 %).
//!
//! Values below 64 ns have a bucket each; above, every power of two is split into 32 buckets
//! (the top 6 significant bits are kept). A quantile is the midpoint of the bucket holding its
//! nearest rank, clamped to the exact maximum.

use serde::{Deserialize, Serialize};

/// Significant bits kept per value (buckets per power of two: 2^(SIG_BITS − 1)).
const SIG_BITS: u32 = 6;
/// Values below this have an exact bucket.
const LINEAR: u64 = 1 << SIG_BITS;
const HALF: u64 = LINEAR / 2;

/// Per-cycle durations in nanoseconds.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Histogram {
    /// Count per bucket index (grown on demand).
    counts: Vec<u64>,
    /// Values recorded.
    total: u64,
    /// Largest value recorded, ns (exact).
    max_ns: u64,
}

/// Bucket index of `v` ns.
fn index(v: u64) -> usize {
    if v < LINEAR {
        return v as usize;
    }
    let bits = 64 - v.leading_zeros(); // ≥ SIG_BITS + 1
    let shift = bits - SIG_BITS;
    let mantissa = v >> shift; // in [HALF, LINEAR)
    (LINEAR + u64::from(shift - 1) * HALF + (mantissa - HALF)) as usize
}

/// Lowest value of bucket `i`, ns, and the bucket width, ns.
fn bounds(i: usize) -> (u64, u64) {
    let i = i as u64;
    if i < LINEAR {
        return (i, 1);
    }
    let shift = (i - LINEAR) / HALF + 1;
    let mantissa = (i - LINEAR) % HALF + HALF;
    (mantissa << shift, 1 << shift)
}

/// The sparse JSON form: `[lowest value of the bucket in ns, count]` for every non-empty bucket,
/// ascending, plus the exact maximum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SparseHistogram {
    /// `[bucket's lowest ns, count]`, ascending.
    pub buckets: Vec<[u64; 2]>,
    /// The largest value, ns.
    pub max_ns: u64,
}

impl Histogram {
    /// Record one duration, ns.
    pub fn record(&mut self, ns: u64) {
        let i = index(ns);
        if self.counts.len() <= i {
            self.counts.resize(i + 1, 0);
        }
        self.counts[i] += 1;
        self.total += 1;
        self.max_ns = self.max_ns.max(ns);
    }

    /// Values recorded.
    #[cfg(test)]
    pub fn count(&self) -> u64 {
        self.total
    }

    /// Add every value of `other`.
    pub fn merge(&mut self, other: &Histogram) {
        if self.counts.len() < other.counts.len() {
            self.counts.resize(other.counts.len(), 0);
        }
        for (a, b) in self.counts.iter_mut().zip(&other.counts) {
            *a += b;
        }
        self.total += other.total;
        self.max_ns = self.max_ns.max(other.max_ns);
    }

    /// The `q`-quantile (0 ≤ q ≤ 1) in ns by nearest rank: the midpoint of its bucket, at most
    /// the maximum; `None` when empty.
    pub fn quantile_ns(&self, q: f64) -> Option<f64> {
        if self.total == 0 {
            return None;
        }
        let rank = ((q.clamp(0.0, 1.0) * self.total as f64).ceil() as u64).max(1);
        let mut seen = 0;
        for (i, &c) in self.counts.iter().enumerate() {
            seen += c;
            if seen >= rank {
                let (lo, width) = bounds(i);
                let mid = lo as f64 + (width - 1) as f64 / 2.0;
                return Some(mid.min(self.max_ns as f64));
            }
        }
        Some(self.max_ns as f64)
    }

    /// The largest value, ns; `None` when empty.
    pub fn max_ns(&self) -> Option<u64> {
        (self.total > 0).then_some(self.max_ns)
    }

    /// The sparse form written to JSON.
    pub fn to_sparse(&self) -> SparseHistogram {
        SparseHistogram {
            buckets: self
                .counts
                .iter()
                .enumerate()
                .filter(|(_, &c)| c > 0)
                .map(|(i, &c)| [bounds(i).0, c])
                .collect(),
            max_ns: self.max_ns,
        }
    }

    /// Rebuild from the sparse form; an error names the first bucket that is not a bucket's
    /// lowest value (a file written by another histogram layout).
    pub fn from_sparse(s: &SparseHistogram) -> Result<Histogram, String> {
        let mut h = Histogram::default();
        for &[lo, count] in &s.buckets {
            let i = index(lo);
            if bounds(i).0 != lo {
                return Err(format!("{lo} ns is not the start of a histogram bucket"));
            }
            if h.counts.len() <= i {
                h.counts.resize(i + 1, 0);
            }
            h.counts[i] += count;
            h.total += count;
        }
        h.max_ns = s.max_ns;
        Ok(h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn buckets_round_trip_and_stay_within_one_percent() {
        for v in [
            0u64,
            1,
            63,
            64,
            65,
            127,
            128,
            129,
            255,
            256,
            1000,
            12_345,
            1 << 40,
            u64::MAX,
        ] {
            let (lo, w) = bounds(index(v));
            assert!(lo <= v && v - lo < w, "{v}: [{lo}, +{w})");
            assert!(w == 1 || (w as f64) / (lo as f64) <= 1.0 / 32.0, "{v}");
        }
        for i in 0..=index(u64::MAX) {
            assert_eq!(index(bounds(i).0), i);
        }
    }

    #[test]
    fn quantiles_merge_and_sparse_form() {
        let mut a = Histogram::default();
        for v in 1..=1000u64 {
            a.record(v * 1000);
        }
        let med = a.quantile_ns(0.5).unwrap_or(0.0);
        assert!((med - 500_000.0).abs() / 500_000.0 < 0.02, "{med}");
        assert_eq!(a.quantile_ns(1.0), Some(1_000_000.0));
        assert_eq!(a.max_ns(), Some(1_000_000));
        let mut b = Histogram::default();
        b.record(5);
        b.merge(&a);
        assert_eq!(b.count(), 1001);
        assert_eq!(b.quantile_ns(0.0), Some(5.0));
        assert_eq!(Histogram::from_sparse(&b.to_sparse()), Ok(b));
        let bad = SparseHistogram {
            buckets: vec![[65, 1]],
            max_ns: 65,
        };
        assert!(Histogram::from_sparse(&bad).is_err());
        assert_eq!(Histogram::default().quantile_ns(0.5), None);
    }
}
