//! The engine's default queue: the tournament tree with four children per node, in one cache line.
use super::EventQueue;
use super::cbt::Entry;
use serde::{Deserialize, Serialize};

/// The children of one node of a [`Cbt4`], in one cache line: their keys, then their leaves
/// (the slots of one array each, so that a slot's address is the line's plus a scaled index).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[repr(C, align(64))]
struct Quad {
    keys: [u64; 4],
    leaves: [u32; 4],
}

impl Quad {
    const EMPTY: Quad = Quad {
        keys: [Entry::new(f64::INFINITY, 0).key; 4],
        leaves: [0; 4],
    };

    /// The entry in slot `s`.
    #[inline]
    fn get(&self, s: usize) -> Entry {
        Entry {
            key: self.keys[s],
            leaf: self.leaves[s],
        }
    }

    /// Writes `e` into slot `s`.
    #[inline]
    fn put(&mut self, s: usize, e: Entry) {
        (self.keys[s], self.leaves[s]) = (e.key, e.leaf);
    }

    /// The winner of the four, on equal times the leftmost (the lowest leaf): each match is
    /// played as from a left child (`k` = 0), which keeps its entry on a tie.
    #[inline]
    fn winner(&self) -> Entry {
        let [a, b, c, d] = [0, 1, 2, 3].map(|s| self.get(s));
        a.climb(b, 0).climb(c.climb(d, 0), 0)
    }
}

/// The tournament tree of [`Cbt`](super::Cbt) with four children per node instead of two, the four in one cache
/// line: a path from a leaf to the root has half the levels, and touches half the lines.
///
/// It is the binary tree with every other level left out: a match of four is the binary match of
/// the climbing entry with its sibling, then with the winner of the other pair, which does not
/// depend on the climbing entry (so it is off the chain of dependent instructions).
/// P = 4^d leaf positions, d ≥ 1; the nodes below the root are numbered level by level from 0
/// (flat index f), the children of the root at 0 … 3 and the children of node f at 4f + 4 … 4f + 7,
/// so that line q holds the children of node q − 1 (of the root for q = 0).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Cbt4 {
    /// Flat index of leaf 0.
    first: usize,
    root: Entry,
    quads: Vec<Quad>,
}

impl Cbt4 {
    /// As [`Cbt::replay`]: puts `time` at `leaf`, replays the matches up to the root, with `STOP`
    /// ending at the first node whose winner is unchanged, and returns the last winner.
    ///
    /// The climb goes by line and slot: node f is slot f mod 4 of line f / 4, and its parent, node
    /// f / 4 − 1, is the slot of line (f / 4 − 1) / 4 that the next level reads, checks and writes.
    /// Each level then indexes the array once, and the slots within a line need no check.
    #[inline]
    fn replay<const STOP: bool>(&mut self, leaf: usize, time: f64) -> Entry {
        let Cbt4 { first, root, quads } = self;
        let f = *first + leaf;
        let (mut line, mut s) = (f / 4, f % 4);
        let mut w = Entry::new(time, leaf as u32);
        loop {
            let q = &mut quads[line];
            if STOP && q.get(s) == w {
                return w;
            }
            q.put(s, w);
            // the other pair's match first: it does not wait for w
            let pair = (s & 2) ^ 2;
            let other = q.get(pair).climb(q.get(pair | 1), 0);
            w = w.climb(q.get(s ^ 1), s).climb(other, s >> 1);
            if line == 0 {
                *root = w;
                return w;
            }
            (line, s) = ((line - 1) / 4, (line - 1) % 4);
        }
    }
}

impl EventQueue for Cbt4 {
    fn with_leaves(n: usize) -> Self {
        assert!(
            n >= 1 && n < u32::MAX as usize,
            "a CBT needs between 1 and 2³² − 1 leaves"
        );
        let mut p = 4;
        while p < n {
            p *= 4;
        }
        // (4^d − 1)/3 lines: 4 + 16 + … + 4^d nodes below the root
        let lines = (p - 1) / 3;
        let first = 4 * lines - p;
        let quads = crate::memory::filled(lines, Quad::EMPTY);
        let mut tree = Cbt4 {
            first,
            root: Entry::new(f64::INFINITY, 0),
            quads,
        };
        for leaf in 0..p {
            let f = first + leaf;
            tree.quads[f / 4].put(f % 4, Entry::new(f64::INFINITY, leaf as u32));
        }
        // node f's children are line f + 1
        for f in (0..first).rev() {
            let w = tree.quads[f + 1].winner();
            tree.quads[f / 4].put(f % 4, w);
        }
        tree.root = tree.quads[0].winner();
        tree
    }

    #[inline]
    fn set(&mut self, leaf: usize, time: f64) {
        self.replay::<true>(leaf, time);
    }

    #[inline]
    fn peek(&mut self) -> (usize, f64) {
        (self.root.leaf as usize, self.root.time())
    }

    /// The lines on the path from `leaf`, below the top levels (which stay in cache anyway).
    #[inline]
    fn prefetch(&self, leaf: usize) {
        let mut f = self.first + leaf;
        while f > 1 << 12 {
            crate::memory::prefetch(&self.quads[f / 4]);
            f = f / 4 - 1;
        }
    }

    /// As for [`Cbt`](super::Cbt): the root's leaf replayed at +∞ all the way up.
    #[inline]
    fn take_root(&mut self) -> Option<usize> {
        let root = self.replay::<false>(self.root.leaf as usize, f64::INFINITY);
        Some(root.leaf as usize)
    }

    fn heap_bytes(&self) -> usize {
        self.quads.capacity() * std::mem::size_of::<Quad>()
    }
}
