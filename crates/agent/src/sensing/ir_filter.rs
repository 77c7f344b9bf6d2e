//! Mean filters over the IR obstacle distances (paper §IV: "a mean filter with 3 values").
//!
//! A reading r is turned into a distance 1/r before filtering; a reading ≤ 0 (nothing in range,
//! or noise below zero) becomes the configured "infinite" distance (2.5 in the original).

use rato_types::NUM_IR_SENSORS;

/// A fixed-window running mean. Window 0 is treated as 1.
#[derive(Debug, Clone, PartialEq)]
pub struct MeanFilter {
    window: usize,
    values: Vec<f64>,
    next: usize,
}

impl MeanFilter {
    /// An empty filter of `window` samples.
    pub fn new(window: usize) -> Self {
        let window = window.max(1);
        Self {
            window,
            values: Vec::with_capacity(window),
            next: 0,
        }
    }

    /// Adds one sample, dropping the oldest once the window is full.
    pub fn push(&mut self, v: f64) {
        if self.values.len() < self.window {
            self.values.push(v);
        } else {
            self.values[self.next] = v;
        }
        self.next = (self.next + 1) % self.window;
    }

    /// The mean of the samples held, or `None` before the first.
    pub fn mean(&self) -> Option<f64> {
        if self.values.is_empty() {
            None
        } else {
            Some(self.values.iter().sum::<f64>() / self.values.len() as f64)
        }
    }
}

/// The four IR distance filters, indexed like the registered sensors.
#[derive(Debug, Clone, PartialEq)]
pub struct IrFilters {
    filters: [MeanFilter; NUM_IR_SENSORS],
    latest: [Option<f64>; NUM_IR_SENSORS],
    infinite: f64,
}

impl IrFilters {
    /// Filters with the given window per sensor; `infinite` is the distance for readings ≤ 0.
    pub fn new(sizes: [usize; NUM_IR_SENSORS], infinite: f64) -> Self {
        Self {
            filters: sizes.map(MeanFilter::new),
            latest: [None; NUM_IR_SENSORS],
            infinite,
        }
    }

    /// The distance (units) a raw 1/d reading stands for.
    pub fn distance_of(&self, reading: f64) -> f64 {
        if reading > 0.0 {
            (1.0 / reading).min(self.infinite.max(0.01))
        } else {
            self.infinite
        }
    }

    /// Feeds one cycle's readings; `None` or NaN readings are skipped.
    pub fn update(&mut self, readings: &[Option<f64>; NUM_IR_SENSORS]) {
        for (i, r) in readings.iter().enumerate() {
            if let Some(r) = r.filter(|r| r.is_finite()) {
                let d = self.distance_of(r);
                self.filters[i].push(d);
                self.latest[i] = Some(d);
            }
        }
    }

    /// The smaller of the filtered and the latest raw distance of sensor `i`: the mean lags a
    /// cycle, which matters for reflexes at speed.
    pub fn nearest(&self, i: usize) -> Option<f64> {
        match (self.distance(i), self.latest.get(i).copied().flatten()) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// The latest raw distance of sensor `i` (units), `None` before its first reading.
    pub fn latest(&self, i: usize) -> Option<f64> {
        self.latest.get(i).copied().flatten()
    }

    /// Filtered distance of sensor `i` (units), `None` before its first reading.
    pub fn distance(&self, i: usize) -> Option<f64> {
        self.filters.get(i).and_then(MeanFilter::mean)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_of_the_last_three() {
        let mut f = MeanFilter::new(3);
        assert_eq!(f.mean(), None);
        for v in [1.0, 2.0, 3.0, 7.0] {
            f.push(v);
        }
        assert_eq!(f.mean(), Some(4.0));
    }

    #[test]
    fn readings_become_distances_and_odd_values_are_skipped() {
        let mut f = IrFilters::new([1; 4], 2.5);
        f.update(&[Some(2.0), Some(0.0), Some(-0.1), None]);
        assert_eq!(f.distance(0), Some(0.5));
        assert_eq!(f.distance(1), Some(2.5));
        assert_eq!(f.distance(2), Some(2.5));
        assert_eq!(f.distance(3), None);
        f.update(&[Some(f64::NAN), None, None, Some(4.0)]);
        assert_eq!(f.distance(0), Some(0.5));
        assert_eq!(f.distance(3), Some(0.25));
    }
}
