//! Gathering the candidates of a prediction: the walk of the cell lists around a disk, into a
//! buffer that keeps its storage.
use super::*;

/// The walk of cell lists behind [`Cells::gather_around`]: the lists, the records and the
/// candidate buffer held as slices and the count in a register for a whole neighbourhood (written
/// through the buffer's fields, they were read again at every step).
pub(crate) struct Walk<'a, R> {
    pub(super) head: &'a [u32],
    pub(super) next: &'a [u32],
    pub(super) sentinel: usize,
    pub(super) records: &'a [R],
    pub(super) last: usize,
    pub(super) not: [u32; 2],
    pub(super) slots: &'a mut [(u32, Vec2)],
    pub(super) len: usize,
}

impl<R> Walk<'_, R> {
    /// Writes the disks of the cell `nb` as candidates, but those in `not`, and requests each
    /// one's record from memory.
    ///
    /// Most cells hold no disk or one, at random, so the walk of a cell's list is written with its
    /// first step unconditional: the first entry (perhaps [`NONE`]) is written and kept or not by a
    /// select, and the only branch, "is there a second disk?", is almost always "no".
    #[inline(always)]
    pub(crate) fn cell(&mut self, nb: Neighbour) {
        self.walk(nb, self.not);
    }

    /// As [`cell`](Self::cell), for a cell that cannot hold the first disk of `not`: the disk
    /// gathered for, whose own cell is another. Only the second is left out, which saves the
    /// walk one comparison per entry.
    #[inline(always)]
    pub(crate) fn cell_beside(&mut self, nb: Neighbour) {
        self.walk(nb, [NONE, self.not[1]]);
    }

    #[inline(always)]
    fn walk(&mut self, nb: Neighbour, not: [u32; 2]) {
        let (mut k, count) = Cells::split(self.head[nb.cell]);
        let [a, b] = not;
        // the first disk without a branch on whether there is one (for an empty cell, the hint
        // and the slot are written for a disk that is not counted)
        self.offer(k, nb.shift, (count != 0) & (k != a) & (k != b));
        if count < 2 {
            return;
        }
        loop {
            k = self.next[(k as usize).min(self.sentinel)];
            if k == NONE {
                break;
            }
            self.offer(k, nb.shift, (k != a) & (k != b));
        }
    }

    /// Requests disk `k`'s record and writes it in the next free slot, which it takes if `keep`.
    #[inline(always)]
    fn offer(&mut self, k: u32, shift: Vec2, keep: bool) {
        crate::memory::prefetch(&self.records[(k as usize).min(self.last)]);
        if let Some(slot) = self.slots.get_mut(self.len) {
            *slot = (k, shift);
        }
        self.len += usize::from(keep);
    }
}

/// The disks gathered from the cells around one disk, each with its periodic shift: a buffer that
/// keeps its storage from one prediction to the next.
#[derive(Clone, Debug, Default)]
pub(crate) struct Candidates {
    pub(super) buf: Vec<(u32, Vec2)>,
    pub(super) len: usize,
}

impl Candidates {
    /// Empties the buffer.
    #[inline]
    pub(crate) fn clear(&mut self) {
        self.len = 0;
    }

    /// The candidates held.
    #[inline]
    pub(crate) fn as_slice(&self) -> &[(u32, Vec2)] {
        &self.buf[..self.len]
    }
}
