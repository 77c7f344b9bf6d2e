//! Sensor latency FIFOs (spec §4.0): length L+1, initially full of "no measure"; every update
//! pops the oldest entry and pushes the new one; the reported value is the oldest entry, the
//! measure from L cycles ago (`None` during the first L updates: the sensor's default).

use std::collections::VecDeque;

/// A latency FIFO of measures of type `T`.
#[derive(Debug, Clone)]
pub struct Fifo<T> {
    queue: VecDeque<Option<T>>,
}

impl<T: Clone> Fifo<T> {
    /// A FIFO delaying measures by `latency` cycles.
    pub fn new(latency: u32) -> Self {
        let len = latency.min(10_000) as usize + 1;
        Self {
            queue: std::iter::repeat_with(|| None).take(len).collect(),
        }
    }

    /// Push this cycle's measure (popping the oldest).
    pub fn push(&mut self, value: T) {
        self.queue.pop_front();
        self.queue.push_back(Some(value));
    }

    /// The reported measure: the one from `latency` cycles ago, or `None` (the default).
    pub fn read(&self) -> Option<&T> {
        self.queue.front().and_then(|v| v.as_ref())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn latency_delays_by_l_cycles() {
        let mut f = Fifo::new(2);
        f.push(1);
        assert_eq!(f.read(), None);
        f.push(2);
        assert_eq!(f.read(), None);
        f.push(3);
        assert_eq!(f.read(), Some(&1));
        let mut g = Fifo::new(0);
        g.push(5);
        assert_eq!(g.read(), Some(&5));
    }
}
