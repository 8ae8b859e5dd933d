//! The complete binary tree of the notes (Fig. 3), a tournament over the lists' minima.
use super::EventQueue;
use serde::{Deserialize, Serialize};

/// The complete binary tree of the notes (Fig. 3) over P leaf positions, P the power of two at or
/// above the number of leaves: leaf i at array position P + i (the positions past the last leaf
/// stay at +∞), internal node k holding the winner of its children 2k and 2k + 1, the root at
/// position 1.
///
/// With the leaves in order and all at one depth, every subtree holds a run of consecutive leaves,
/// the lower half on the left. A left child that wins ties is then the lower leaf winning them, as
/// in every queue here, and a match needs one comparison: the chain of dependent instructions up
/// the tree is a compare and a conditional move per level.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Cbt {
    /// P: the position of leaf 0, and the number of leaf positions.
    first: usize,
    nodes: Vec<Entry>,
}

/// A (time, leaf) pair, with the time as an integer: its bits mapped to an unsigned integer of the
/// same order. A match of the tree is then an integer compare and conditional moves, with no branch
/// to mispredict (a floating-point select compiles to a branch on x86-64, and so does one on a
/// 128-bit integer).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(super) struct Entry {
    pub(super) key: u64,
    pub(super) leaf: u32,
}

impl Entry {
    const SIGN: u64 = 1 << 63;

    #[inline]
    pub(super) const fn new(time: f64, leaf: u32) -> Self {
        // + 0.0 turns −0 into +0, which `<` does not tell apart; then positive times get the sign bit
        // set and negative ones are flipped whole, so the integer order is the order of the times
        // (no time is NaN, so no key is 0, which `climb` relies on)
        debug_assert!(!time.is_nan());
        let bits = (time + 0.0).to_bits();
        let key = bits ^ (((bits as i64 >> 63) as u64) | Self::SIGN);
        Entry { key, leaf }
    }

    #[inline]
    pub(super) fn time(self) -> f64 {
        f64::from_bits(self.key ^ ((self.key >> 63).wrapping_sub(1) | Self::SIGN))
    }

    /// The match between `self`, coming up from node `k`, and `o`, the entry of its sibling: the
    /// earlier time wins, and on equal times the left child (`o` when `k` is odd), which holds the
    /// lower leaves (see [`Cbt`]).
    #[inline]
    pub(super) fn climb(self, o: Entry, k: usize) -> Entry {
        // o.key < self.key + [k odd], as o.key − [k odd] < self.key (no key is 0): the subtraction
        // does not wait for `self`, so the compare is all that lies on the path's chain
        let take = o.key.wrapping_sub((k & 1) as u64) < self.key;
        Entry {
            key: std::hint::select_unpredictable(take, o.key, self.key),
            leaf: std::hint::select_unpredictable(take, o.leaf, self.leaf),
        }
    }
}

impl Cbt {
    /// Puts `time` at `leaf` and replays the matches up the tree; the winner climbs in a register
    /// and meets only the sibling at each level. With `STOP`, the replay ends at the first node
    /// whose winner is unchanged (nothing above it can change). Returns the last winner: the new
    /// root when the replay went all the way.
    #[inline]
    fn replay<const STOP: bool>(&mut self, leaf: usize, time: f64) -> Entry {
        let mut k = self.first + leaf;
        let mut w = Entry::new(time, leaf as u32);
        self.nodes[k] = w;
        while k > 1 {
            w = w.climb(self.nodes[k ^ 1], k);
            k /= 2;
            if STOP && w == self.nodes[k] {
                break;
            }
            self.nodes[k] = w;
        }
        w
    }
}

impl EventQueue for Cbt {
    fn with_leaves(n: usize) -> Self {
        assert!(
            n >= 1 && n < u32::MAX as usize,
            "a CBT needs between 1 and 2³² − 1 leaves"
        );
        let first = n.next_power_of_two();
        let mut nodes = crate::memory::filled(2 * first, Entry::new(f64::INFINITY, 0));
        for leaf in 0..first {
            nodes[first + leaf] = Entry::new(f64::INFINITY, leaf as u32);
        }
        for k in (1..first).rev() {
            nodes[k] = nodes[2 * k].climb(nodes[2 * k + 1], 2 * k);
        }
        Cbt { first, nodes }
    }

    /// Replays the matches from `leaf` towards the root, stopping at the first node whose winner
    /// is unchanged.
    #[inline]
    fn set(&mut self, leaf: usize, time: f64) {
        self.replay::<true>(leaf, time);
    }

    #[inline]
    fn peek(&mut self) -> (usize, f64) {
        let root = self.nodes[1];
        (root.leaf as usize, root.time())
    }

    /// The siblings on the path from `leaf`, below the top levels (which stay in cache anyway).
    #[inline]
    fn prefetch(&self, leaf: usize) {
        let mut k = self.first + leaf;
        while k > 1 << 12 {
            crate::memory::prefetch(&self.nodes[k ^ 1]);
            k /= 2;
        }
    }

    /// Replays the root's leaf at +∞. The [`set`](Self::set) that follows, with the leaf's next
    /// time, then stops where that time loses, most often within a level or two: the two replays
    /// cost hardly more than one, and the next root is known an event ahead.
    #[inline]
    fn take_root(&mut self) -> Option<usize> {
        // The root's leaf won every match on its path, so every node there changes: no early stop.
        let root = self.replay::<false>(self.nodes[1].leaf as usize, f64::INFINITY);
        Some(root.leaf as usize)
    }

    fn heap_bytes(&self) -> usize {
        self.nodes.capacity() * std::mem::size_of::<Entry>()
    }
}
