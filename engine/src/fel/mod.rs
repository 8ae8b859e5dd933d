//! The future event list of Marín, Risso & Cordero (1993) (notes §1.3, "The future event list", Fig. 3).
//!
//! Two levels:
//! 1. every disk i owns a short unsorted list L_i of the events predicted *for it*; an event of i with
//!    disk k lives in L_i only, stamped with k's collision counter so that it can be recognised as stale
//!    once k's velocity changed (nothing is ever searched for and deleted);
//! 2. a queue over the local minima of the lists, with one fixed leaf per disk plus leaves for timers.
//!    The queue of the notes is the complete binary tree ([`Cbt`]): a tournament in which every
//!    internal node holds the earlier of its two children, so the root is the next event and changing a
//!    leaf replays the O(log N) matches on the path to the root. The default queue, [`Cbt4`], is the
//!    same tournament with four children per node: it orders events exactly as the binary tree does
//!    (same bits of every run) and touches half the cache lines per update, a few per cent faster up
//!    to 10⁴ disks (the book's speed chapter measures both).
//!
//! The queue sits behind [`EventQueue`] so that other strategies can be measured on the same scene;
//! [`LinearScan`] is the slow, obviously right reference every queue is tested against.
use serde::{Deserialize, Serialize};

use crate::walls::Side;

/// What a predicted event is with.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Target {
    /// Another disk, and its collision counter when the event was predicted.
    Disk {
        /// Partner index.
        partner: u32,
        /// Partner's counter at prediction time.
        counter: u32,
    },
    /// A side of the box that is a wall (not periodic).
    Wall(Side),
    /// Leaving the current algorithm cell through one of its sides.
    Cross(Side),
    /// The disk's list overflowed and events from this time on were dropped: rebuild its list here.
    Repredict,
}

/// Partner codes at the top of the u32 range stand for the targets that are not disks.
const CODE_BASE: u32 = u32::MAX - 16;

/// A predicted event of one disk, packed in 16 bytes (time, partner code, partner counter).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Event {
    /// When, on the simulation's clock.
    pub time: f64,
    code: u32,
    counter: u32,
}

impl Event {
    /// An event at `time` with `target`.
    #[inline]
    pub fn new(time: f64, target: Target) -> Self {
        let (code, counter) = match target {
            Target::Disk { partner, counter } => (partner, counter),
            Target::Wall(side) => (CODE_BASE + side as u32, 0),
            Target::Cross(side) => (CODE_BASE + 4 + side as u32, 0),
            Target::Repredict => (CODE_BASE + 8, 0),
        };
        Event {
            time,
            code,
            counter,
        }
    }

    /// What the event is with.
    #[inline]
    pub fn target(&self) -> Target {
        if self.code < CODE_BASE {
            return Target::Disk {
                partner: self.code,
                counter: self.counter,
            };
        }
        match self.code - CODE_BASE {
            k @ 0..4 => Target::Wall(Side::ALL[k as usize]),
            k @ 4..8 => Target::Cross(Side::ALL[k as usize - 4]),
            _ => Target::Repredict,
        }
    }
}

mod calendar;
mod cbt;
mod cbt4;
mod heap;
mod lists;
mod scan;

pub use calendar::Calendar;
pub use cbt::Cbt;
pub use cbt4::Cbt4;
pub use heap::LazyHeap;
pub use lists::{EventLists, List, MAX_DISKS};
pub use scan::LinearScan;

/// A priority queue over a fixed set of leaves, each holding one time.
pub trait EventQueue {
    /// A queue of `leaves` leaves, all at +∞.
    fn with_leaves(leaves: usize) -> Self;
    /// Sets the time of `leaf`.
    fn set(&mut self, leaf: usize, time: f64);
    /// The leaf with the earliest time, and that time (ties go to the lower leaf).
    fn peek(&mut self) -> (usize, f64);
    /// Bytes of heap memory held.
    fn heap_bytes(&self) -> usize;

    /// Hints that `leaf` is about to be set: the queue may start fetching what that will touch.
    #[inline]
    fn prefetch(&self, _leaf: usize) {}

    /// Takes the root's leaf out of the running (its time to +∞) while its event is executed, and
    /// returns the new root: most likely the next event's, worth prefetching. The leaf's next time
    /// comes with [`set`](Self::set), which every event ends with. `None`, and nothing done, if the
    /// queue gains nothing from this.
    ///
    /// By default: the root's leaf set to +∞, and a peek. For the lazy queues that is no extra work:
    /// setting +∞ only marks the leaf's entry stale, and the peek does what the next one would.
    #[inline]
    fn take_root(&mut self) -> Option<usize> {
        let (leaf, _) = self.peek();
        self.set(leaf, f64::INFINITY);
        Some(self.peek().0)
    }
}

/// The earlier of two (time, leaf) entries; on equal times the lower leaf wins, so every queue agrees.
#[inline]
fn winner(a: (f64, u32), b: (f64, u32)) -> (f64, u32) {
    if b.0 < a.0 || (b.0 == a.0 && b.1 < a.1) {
        b
    } else {
        a
    }
}
