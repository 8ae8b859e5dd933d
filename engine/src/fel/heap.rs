//! A binary heap with lazy deletion, for comparison.
use super::EventQueue;
use serde::{Deserialize, Serialize};

/// A binary heap with lazy deletion: `set` pushes a new (time, leaf) entry and leaves the old one in
/// place; `peek` drops entries whose time is no longer their leaf's. The usual alternative to the CBT
/// in event-driven codes, kept for comparison (the `bench` binary). Stale entries are purged by
/// rebuilding the heap when they outnumber the live leaves three to one.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct LazyHeap {
    times: Vec<f64>,
    heap: std::collections::BinaryHeap<HeapEntry>,
}

/// A heap entry ordered so that the max-heap pops the earliest time, then the lowest leaf.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
struct HeapEntry {
    time: f64,
    leaf: u32,
}

impl PartialEq for HeapEntry {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == std::cmp::Ordering::Equal
    }
}

impl Eq for HeapEntry {}

impl PartialOrd for HeapEntry {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}

impl Ord for HeapEntry {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        o.time.total_cmp(&self.time).then(o.leaf.cmp(&self.leaf))
    }
}

impl LazyHeap {
    fn rebuild(&mut self) {
        self.heap = self
            .times
            .iter()
            .enumerate()
            .filter(|(_, t)| t.is_finite())
            .map(|(k, &time)| HeapEntry {
                time,
                leaf: k as u32,
            })
            .collect();
    }
}

impl EventQueue for LazyHeap {
    fn with_leaves(n: usize) -> Self {
        LazyHeap {
            times: vec![f64::INFINITY; n],
            heap: std::collections::BinaryHeap::with_capacity(4 * n),
        }
    }

    fn set(&mut self, leaf: usize, time: f64) {
        self.times[leaf] = time;
        if time.is_finite() {
            self.heap.push(HeapEntry {
                time,
                leaf: leaf as u32,
            });
        }
        if self.heap.len() > 4 * self.times.len() + 16 {
            self.rebuild();
        }
    }

    fn peek(&mut self) -> (usize, f64) {
        while let Some(&top) = self.heap.peek() {
            // the same bits as the leaf's time: the entry is live (a duplicate of a live entry is
            // harmless, it points at the same leaf and time)
            if self.times[top.leaf as usize].to_bits() == top.time.to_bits() {
                return (top.leaf as usize, top.time);
            }
            self.heap.pop();
        }
        (0, f64::INFINITY)
    }

    fn heap_bytes(&self) -> usize {
        self.times.capacity() * 8 + self.heap.capacity() * std::mem::size_of::<HeapEntry>()
    }
}
