//! A calendar queue, for comparison.
use super::{EventQueue, winner};
use serde::{Deserialize, Serialize};

/// A calendar queue (Brown 1988; used for event-driven MD by Paul 2007): leaf times hashed into
/// buckets of width w by ⌊t/w⌋ mod B, with lazy deletion as in [`LazyHeap`](super::LazyHeap). The next event is looked
/// for bucket by bucket from the last one returned, within one "year" of B buckets; when that finds
/// nothing, a full scan does. The width is re-estimated at every rebuild (when stale entries
/// outnumber live ones three to one) as three mean gaps between the live times.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Calendar {
    times: Vec<f64>,
    buckets: Vec<Vec<(f64, u32)>>,
    width: f64,
    /// Bucket count where the search starts (⌊t/w⌋ of the last event returned, not reduced mod B).
    cursor: i64,
    entries: usize,
}

impl Calendar {
    fn slot(&self, t: f64) -> i64 {
        (t / self.width).floor() as i64
    }

    fn insert(&mut self, leaf: usize, t: f64) {
        let b = self.slot(t).rem_euclid(self.buckets.len() as i64) as usize;
        self.buckets[b].push((t, leaf as u32));
        self.entries += 1;
    }

    fn rebuild(&mut self) {
        let live: Vec<f64> = self
            .times
            .iter()
            .copied()
            .filter(|t| t.is_finite())
            .collect();
        if let Some(lo) = live.iter().copied().reduce(f64::min) {
            let mean = live.iter().map(|t| t - lo).sum::<f64>() / live.len() as f64;
            if mean > 0.0 {
                self.width = 3.0 * mean / live.len() as f64;
            }
            self.cursor = self.slot(lo);
        }
        for b in &mut self.buckets {
            b.clear();
        }
        self.entries = 0;
        for leaf in 0..self.times.len() {
            let t = self.times[leaf];
            if t.is_finite() {
                self.insert(leaf, t);
            }
        }
    }
}

impl EventQueue for Calendar {
    fn with_leaves(n: usize) -> Self {
        Calendar {
            times: vec![f64::INFINITY; n],
            buckets: vec![Vec::new(); n.next_power_of_two()],
            width: 1.0 / n as f64,
            cursor: 0,
            entries: 0,
        }
    }

    fn set(&mut self, leaf: usize, time: f64) {
        self.times[leaf] = time;
        if time.is_finite() {
            self.insert(leaf, time);
            self.cursor = self.cursor.min(self.slot(time));
        }
        if self.entries > 4 * self.times.len() + 16 {
            self.rebuild();
        }
    }

    fn peek(&mut self) -> (usize, f64) {
        let nb = self.buckets.len() as i64;
        for k in 0..nb {
            let year = self.cursor + k;
            let upper = (year + 1) as f64 * self.width;
            let times = &self.times;
            let bucket = &mut self.buckets[year.rem_euclid(nb) as usize];
            // drop the stale entries of this bucket while looking at it
            let before = bucket.len();
            bucket.retain(|&(t, leaf)| times[leaf as usize].to_bits() == t.to_bits());
            self.entries -= before - bucket.len();
            let best = bucket
                .iter()
                .filter(|&&(t, _)| t < upper)
                .copied()
                .reduce(winner);
            if let Some((t, leaf)) = best {
                self.cursor = year;
                return (leaf as usize, t);
            }
        }
        // nothing within a year of the cursor: find the earliest directly
        let mut best = (f64::INFINITY, 0u32);
        for (k, &t) in self.times.iter().enumerate() {
            best = winner(best, (t, k as u32));
        }
        if best.0.is_finite() {
            self.cursor = self.slot(best.0);
        }
        (best.1 as usize, best.0)
    }

    fn heap_bytes(&self) -> usize {
        self.times.capacity() * 8
            + self.buckets.capacity() * std::mem::size_of::<Vec<(f64, u32)>>()
            + self
                .buckets
                .iter()
                .map(|b| b.capacity() * std::mem::size_of::<(f64, u32)>())
                .sum::<usize>()
    }

    /// None: the calendar's peek searches its buckets, and a second one per event cost more than
    /// the prefetch it buys (two `bench --n-max 1000000` runs, without and with: 2–18 % slower up to
    /// N = 10⁴, as much as 14 % slower at 10⁶, 3–18 % faster only at 10⁵).
    fn take_root(&mut self) -> Option<usize> {
        None
    }
}
