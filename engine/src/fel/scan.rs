//! The reference queue: a linear scan of every leaf.
use super::{EventQueue, winner};
use serde::{Deserialize, Serialize};

/// The reference queue: a plain array scanned in full at every peek. O(N), obviously right.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct LinearScan {
    times: Vec<f64>,
}

impl EventQueue for LinearScan {
    fn with_leaves(n: usize) -> Self {
        LinearScan {
            times: vec![f64::INFINITY; n],
        }
    }

    fn set(&mut self, leaf: usize, time: f64) {
        self.times[leaf] = time;
    }

    fn peek(&mut self) -> (usize, f64) {
        let mut best = (f64::INFINITY, 0u32);
        for (k, &t) in self.times.iter().enumerate() {
            best = winner(best, (t, k as u32));
        }
        (best.1 as usize, best.0)
    }

    fn heap_bytes(&self) -> usize {
        self.times.capacity() * 8
    }

    /// None: a scan would pay a second full scan to know the next event early.
    fn take_root(&mut self) -> Option<usize> {
        None
    }
}
