//! Algorithm cells (notes §1.3, "Cells and a new type of event").
//!
//! The box is cut into M_X × M_Y cells of side D ≥ the largest interaction range, so a disk can only
//! meet disks in its own cell and the eight around it. Membership is logical: a disk changes cell only
//! at its cell-crossing event, so round-off in a position can never put it in two cells or none.
//! Each cell holds an intrusive doubly linked list of its disks (O(1) insertion and removal, no
//! allocation).
use serde::{Deserialize, Serialize};

use crate::error::InputError;
use crate::vec2::Vec2;

/// The end of a cell's list.
pub const NONE: u32 = u32::MAX;

/// Where a cell's head holds the length of its list: the top bits, above the first disk's index.
const COUNT_SHIFT: u32 = 28;
/// The bits of a head that hold the first disk.
const FIRST: u32 = (1 << COUNT_SHIFT) - 1;
/// The largest length a head records; a list that reaches it keeps it until it empties, and is
/// then walked to its end along the links.
const MANY: u32 = u32::MAX >> COUNT_SHIFT;
/// The head of an empty cell: no disk, length 0.
const EMPTY: u32 = 0;
/// The most disks a grid can hold: their indices fit below the length in a head.
pub const MAX_DISKS: usize = FIRST as usize;

/// The grid of cells and the lists of disks in each.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Cells {
    /// Number of cells along x and y.
    pub m: [usize; 2],
    /// Cell side along x and y.
    pub d: [f64; 2],
    /// Box lengths.
    pub l: [f64; 2],
    periodic: [bool; 2],
    /// For each cell, the first disk of its list and the list's length (up to [`MANY`]) in the
    /// top bits: a walk then knows, from the head alone, whether the first disk is the last, and
    /// reads no link for the cells of one disk (most cells that hold one), which at large N is a
    /// load from memory.
    head: Vec<u32>,
    /// The disk after each disk in its cell's list, plus one entry for [`NONE`] (itself [`NONE`]),
    /// so that the list can be walked a step past its end without a branch.
    next: Vec<u32>,
    prev: Vec<u32>,
}

/// A cell next to a given one, with the shift to add to positions of its disks so that they are seen
/// from the given cell across a periodic boundary.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Neighbour {
    /// Cell index.
    pub cell: usize,
    /// Periodic image shift.
    pub shift: Vec2,
}

impl Neighbour {
    /// A cell seen with no shift (no periodic boundary between).
    #[inline]
    pub fn unshifted(cell: usize) -> Self {
        Neighbour {
            cell,
            shift: Vec2::ZERO,
        }
    }
}

/// Relative margin by which a cell exceeds its requested side after rounding.
const SIDE_MARGIN: f64 = 1e-12;

mod gather;
mod side;
pub(crate) use gather::Candidates;
use gather::Walk;
#[cfg(test)]
mod tests;

impl Cells {
    /// A grid over an `l[0] × l[1]` box with cells no smaller than `range`, for `n` disks.
    ///
    /// Along a periodic axis at least three cells are needed (so that the neighbourhood of a cell holds
    /// each other cell at most once); that requires L ≥ 3 × range.
    pub fn new(l: [f64; 2], periodic: [bool; 2], range: f64, n: usize) -> Result<Self, InputError> {
        if n > MAX_DISKS {
            return Err(InputError::range("n", n, format!("n ≤ {MAX_DISKS}")));
        }
        let mut m = [1usize; 2];
        for a in 0..2 {
            // Cells at least `range` wide; the tiny margin keeps D ≥ range after rounding.
            m[a] = ((l[a] / (range * (1.0 + SIDE_MARGIN))).floor() as usize).max(1);
            if periodic[a] && m[a] < 3 {
                let name = if a == 0 { "box width" } else { "box height" };
                return Err(InputError::range(
                    name,
                    l[a],
                    format!(
                        "≥ 3 × interaction range = {} along a periodic axis",
                        3.0 * range
                    ),
                ));
            }
        }
        // Very large dilute boxes: cap the cell count near one cell per disk (memory stays O(N)).
        let cap = (4 * n.max(1)) as f64;
        while (m[0] * m[1]) as f64 > cap && m[0].max(m[1]) > 3 {
            let a = if m[0] >= m[1] { 0 } else { 1 };
            m[a] = (m[a] / 2).max(3);
        }
        let d = [l[0] / m[0] as f64, l[1] / m[1] as f64];
        Ok(Cells {
            m,
            d,
            l,
            periodic,
            head: crate::memory::filled(m[0] * m[1], EMPTY),
            next: crate::memory::filled(n + 1, NONE),
            prev: crate::memory::filled(n, NONE),
        })
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.head.len()
    }

    /// Whether the grid is empty (never, for a built grid).
    pub fn is_empty(&self) -> bool {
        self.head.is_empty()
    }

    /// Cell index from column and row.
    #[inline]
    pub fn index(&self, c: [u32; 2]) -> usize {
        c[0] as usize + self.m[0] * c[1] as usize
    }

    /// Column and row of the cell containing position `r` (clamped into the grid).
    pub fn locate(&self, r: Vec2) -> [u32; 2] {
        let c = |a: usize, x: f64| ((x / self.d[a]).floor().max(0.0) as usize).min(self.m[a] - 1);
        [c(0, r.x) as u32, c(1, r.y) as u32]
    }

    /// Lower and upper bound of cell coordinate `c` along `axis`.
    #[inline]
    pub fn bounds(&self, axis: usize, c: u32) -> (f64, f64) {
        let lo = c as f64 * self.d[axis];
        let hi = if c as usize + 1 == self.m[axis] {
            self.l[axis]
        } else {
            lo + self.d[axis]
        };
        (lo, hi)
    }

    /// Puts disk `i` at the head of the list of `cell`.
    ///
    /// Whether the cell was empty is a coin toss in a dilute gas, so the link that depends on it
    /// is written without a branch: the old head's `prev` if there was one, else `i`'s own again.
    #[inline]
    pub fn insert(&mut self, i: usize, cell: usize) {
        let (h, count) = Self::unpack(self.head[cell]);
        self.next[i] = h;
        self.prev[i] = NONE;
        let (at, value) = if h != NONE {
            (h as usize, i as u32)
        } else {
            (i, NONE)
        };
        self.prev[at] = value;
        self.head[cell] = i as u32 | ((count + 1).min(MANY) << COUNT_SHIFT);
    }

    /// Takes disk `i` out of the list of `cell`.
    ///
    /// As in [`insert`](Self::insert), without a branch on whether `i` ends its list: with no
    /// disk after it, its `prev` is written to itself, unchanged. (Whether it heads its list
    /// picks where its successor is written; the compiler keeps that a branch.)
    #[inline]
    pub fn remove(&mut self, i: usize, cell: usize) {
        let (p, n) = (self.prev[i], self.next[i]);
        // `i` is in the list, so its length is at least 1 and its first disk is a disk
        let (h, count) = Self::split(self.head[cell]);
        debug_assert!(count > 0, "disk {i} is not in cell {cell}");
        let first = if p == NONE {
            n
        } else {
            self.next[p as usize] = n;
            h
        };
        // a list at MANY may hold fewer: it stays there until it empties
        let count = if count == MANY { MANY } else { count - 1 };
        self.head[cell] = if first == NONE {
            EMPTY
        } else {
            first | (count << COUNT_SHIFT)
        };
        let at = if n != NONE { n as usize } else { i };
        self.prev[at] = p;
    }

    /// A head's first disk ([`NONE`] for an empty cell) and the length it records.
    #[inline]
    fn unpack(head: u32) -> (u32, u32) {
        let (first, count) = Self::split(head);
        (if count == 0 { NONE } else { first }, count)
    }

    /// A head's two fields as stored: the first disk's bits (meaningless when the length is 0)
    /// and the length.
    #[inline(always)]
    fn split(head: u32) -> (u32, u32) {
        (head & FIRST, head >> COUNT_SHIFT)
    }

    /// Every disk, cell by cell in index order (row by row): the storage order that keeps
    /// neighbours in space close in memory (the simulation renumbers its disks in this order at every
    /// clock rebase).
    pub fn disks_in_cell_order(&self) -> Vec<u32> {
        let mut order = Vec::with_capacity(self.prev.len());
        for cell in 0..self.head.len() {
            self.for_each_in(cell, |k| order.push(k as u32));
        }
        order
    }

    /// Empties every cell and puts disk k in the cell at column and row `coords(k)` for every k, so
    /// that each list runs in increasing k.
    pub fn refill(&mut self, coords: impl Fn(usize) -> [u32; 2]) {
        self.head.fill(EMPTY);
        for k in (0..self.prev.len()).rev() {
            self.insert(k, self.index(coords(k)));
        }
    }

    /// Starts loading the heads of the cells around `c`: its row and the rows below and above.
    #[inline]
    pub fn prefetch_around(&self, c: [u32; 2]) {
        let last = self.m[1] as u32 - 1;
        let below = if c[1] > 0 { c[1] - 1 } else { last };
        let above = if c[1] < last { c[1] + 1 } else { 0 };
        for y in [below, c[1], above] {
            crate::memory::prefetch(&self.head[self.index([c[0], y])]);
        }
    }

    /// Starts loading the links of disk `i` in its cell's list.
    #[inline]
    pub fn prefetch_links(&self, i: usize) {
        crate::memory::prefetch(&self.next[i]);
        crate::memory::prefetch(&self.prev[i]);
    }

    /// Calls `f` for every disk in `cell`.
    #[inline]
    pub fn for_each_in(&self, cell: usize, mut f: impl FnMut(usize)) {
        let mut k = self.first(cell);
        while k != NONE {
            f(k as usize);
            k = self.next[k as usize];
        }
    }

    /// Writes the disks of the nine cells around cell `c` (itself included) after the candidates
    /// in `near`, each with its periodic shift, leaving out the disks in `not` ([`NONE`] for
    /// none: the first a disk of `c`, the disk gathered for, the second a disk anywhere), and
    /// requests each one's record in `records` from memory as it goes. Interior cells
    /// take their nine cells as fixed offsets ([`interior_block`](Self::interior_block)), the
    /// others the lines of [`line_through`](Self::line_through): the same cells in the same order.
    #[inline(always)]
    pub(crate) fn gather_around<R>(
        &self,
        near: &mut Candidates,
        c: [u32; 2],
        not: [u32; 2],
        records: &[R],
    ) {
        debug_assert!(
            not[0] == NONE || {
                let mut own = false;
                self.for_each_in(self.index(c), |k| own |= k as u32 == not[0]);
                own
            }
        );
        if let Some(block) = self.interior_block(c) {
            // unrolled by hand: the loop's own counter and exit test cost about 11 instructions a
            // cell (the walk of an empty one about 27), and whether the compiler unrolls a loop
            // over the array depends on how the loop is written; the disk gathered for, `not[0]`,
            // can only be in the fifth, its own cell
            let [a, b, c, d, e, f, g, h, k] = block.map(Neighbour::unshifted);
            self.gather(near, not, records, |w| {
                w.cell_beside(a);
                w.cell_beside(b);
                w.cell_beside(c);
                w.cell_beside(d);
                w.cell(e);
                w.cell_beside(f);
                w.cell_beside(g);
                w.cell_beside(h);
                w.cell_beside(k);
            });
        } else {
            let (xs, ys) = (self.line_through(0, c[0]), self.line_through(1, c[1]));
            self.gather(near, not, records, |w| {
                for &y in ys.steps() {
                    for &x in xs.steps() {
                        w.cell(self.neighbour(x, y));
                    }
                }
            });
        }
    }

    /// As [`gather_around`](Self::gather_around), for the row (or column) of three cells beyond
    /// cell `c` on its `upper` or lower side along `axis`: the cells a disk that has just crossed
    /// into `c` has come next to. None past a wall.
    #[inline(always)]
    pub(crate) fn gather_beyond<R>(
        &self,
        near: &mut Candidates,
        (c, axis, upper): ([u32; 2], usize, bool),
        not: [u32; 2],
        records: &[R],
    ) {
        if let Some(line) = self.interior_line_beyond(c, axis, upper) {
            let [a, b, c] = line.map(Neighbour::unshifted);
            self.gather(near, not, records, |w| {
                w.cell(a);
                w.cell(b);
                w.cell(c);
            });
        } else if let Some(ahead) = self.line_through(axis, c[axis]).beyond(upper) {
            let beside = self.line_through(1 - axis, c[1 - axis]);
            self.gather(near, not, records, |w| {
                for &b in beside.steps() {
                    w.cell(match axis {
                        0 => self.neighbour(ahead, b),
                        _ => self.neighbour(b, ahead),
                    });
                }
            });
        }
    }

    /// Runs `visit` on a [`Walk`] of this grid's lists that writes after the candidates in `near`.
    ///
    /// The walk never grows the buffer: an entry beyond its end is counted and not written, and
    /// then the buffer is lengthened and the walk done again (only the first few neighbourhoods of
    /// a run, until the buffer has the length of the largest).
    #[inline(always)]
    fn gather<R>(
        &self,
        near: &mut Candidates,
        not: [u32; 2],
        records: &[R],
        visit: impl Fn(&mut Walk<'_, R>),
    ) {
        loop {
            let mut walk = Walk {
                // the bounds that the clamped indices stay within, as checked differences, so that
                // the compiler drops the checks
                head: &self.head,
                next: &self.next,
                sentinel: (self.next.len().checked_sub(1)).expect("the links end with a sentinel"),
                records,
                last: records.len().checked_sub(1).expect("a disk to gather for"),
                not,
                slots: near.buf.as_mut_slice(),
                len: near.len,
            };
            visit(&mut walk);
            let len = walk.len;
            if len <= near.buf.len() {
                near.len = len;
                return;
            }
            near.buf.resize(len, (NONE, Vec2::ZERO));
        }
    }

    /// The first disk of `cell`'s list, [`NONE`] if it is empty.
    #[inline]
    pub fn first(&self, cell: usize) -> u32 {
        Self::unpack(self.head[cell]).0
    }

    /// The disk after `k` in its cell's list, [`NONE`] at the end and after [`NONE`] itself.
    #[inline]
    pub fn after(&self, k: u32) -> u32 {
        // `prev` has one entry per disk, so its length is the index of the sentinel
        self.next[(k as usize).min(self.prev.len())]
    }

    /// The coordinates at offsets −1, 0 and +1 from `c` along `axis`, each with the shift to add to
    /// positions seen across a periodic boundary; those past a wall are left out. The neighbourhood
    /// of a cell is the product of the two axes' lines (see [`Cells::neighbour`]).
    #[inline]
    pub fn line_through(&self, axis: usize, c: u32) -> Line {
        let last = self.m[axis] as u32 - 1;
        let (periodic, l) = (self.periodic[axis], self.l[axis]);
        let below = if c > 0 { (c - 1, 0.0) } else { (last, -l) };
        let above = if c < last { (c + 1, 0.0) } else { (0, l) };
        Line {
            steps: [below, (c, 0.0), above],
            first: usize::from(c == 0 && !periodic),
            end: 3 - usize::from(c == last && !periodic),
        }
    }

    /// The cell at column `x` and row `y`, each a coordinate with its shift from
    /// [`line_through`](Self::line_through).
    #[inline]
    pub fn neighbour(&self, x: (u32, f64), y: (u32, f64)) -> Neighbour {
        Neighbour {
            cell: self.index([x.0, y.0]),
            shift: Vec2::new(x.1, y.1),
        }
    }

    /// The index of cell `c` if it is off the edge of the grid (so its neighbours are its index
    /// plus fixed offsets, with no side of the box between), `None` on the edge.
    #[inline]
    fn interior_index(&self, c: [u32; 2]) -> Option<usize> {
        let inside = |a: usize| c[a] > 0 && c[a] as usize + 1 < self.m[a];
        (inside(0) && inside(1)).then(|| self.index(c))
    }

    /// The nine cells around `c` (itself included), row by row from below and each row from the
    /// left, the order of [`line_through`](Self::line_through) taken along y then x, if none of
    /// them lies across a side of the box: then every periodic shift is zero and the indices are
    /// `c`'s plus fixed offsets. `None` for a cell on the edge of the grid.
    #[inline]
    fn interior_block(&self, c: [u32; 2]) -> Option<[usize; 9]> {
        let (mid, row) = (self.interior_index(c)?, self.m[0]);
        let (below, above) = (mid - row, mid + row);
        Some([
            below - 1,
            below,
            below + 1,
            mid - 1,
            mid,
            mid + 1,
            above - 1,
            above,
            above + 1,
        ])
    }

    /// The three cells beyond interior cell `c` on its upper or lower side along `axis`, in the
    /// order of [`line_through`](Self::line_through) across it, if `c` is not on the edge of the
    /// grid (see [`interior_block`](Self::interior_block)): then none of them lies across a side
    /// of the box.
    #[inline]
    fn interior_line_beyond(&self, c: [u32; 2], axis: usize, upper: bool) -> Option<[usize; 3]> {
        let mid = self.interior_index(c)?;
        let (along, across) = if axis == 0 {
            (1, self.m[0])
        } else {
            (self.m[0], 1)
        };
        let centre = if upper { mid + along } else { mid - along };
        Some([centre - across, centre, centre + across])
    }

    /// Coordinates reached by leaving cell `c` through its side on `axis` (`upper` or lower), and
    /// whether that wraps around a periodic boundary. `None` at a wall.
    #[inline]
    pub fn across(&self, c: [u32; 2], axis: usize, upper: bool) -> Option<([u32; 2], bool)> {
        let (m, ca) = (self.m[axis] as u32, c[axis]);
        // selects throughout, not branches (the side of a crossing is a coin toss), nor a remainder
        // (an integer division), nor a write through a variable index (a round trip through memory
        // that the store buffer cannot forward whole)
        let edge = std::hint::select_unpredictable(upper, m - 1, 0);
        let wraps = ca == edge;
        if wraps && !self.periodic[axis] {
            return None;
        }
        let inside = std::hint::select_unpredictable(upper, ca + 1, ca.wrapping_sub(1));
        // past the edge: the opposite edge
        let step = std::hint::select_unpredictable(wraps, m - 1 - edge, inside);
        let x_axis = axis == 0;
        Some((
            [
                std::hint::select_unpredictable(x_axis, step, c[0]),
                std::hint::select_unpredictable(x_axis, c[1], step),
            ],
            wraps,
        ))
    }
}

/// The coordinates next to a cell along one axis, in increasing order: below, itself, above (see
/// [`Cells::line_through`]).
#[derive(Clone, Copy, Debug)]
pub struct Line {
    steps: [(u32, f64); 3],
    first: usize,
    end: usize,
}

impl Line {
    /// The coordinates with their periodic shifts.
    #[inline]
    pub fn steps(&self) -> &[(u32, f64)] {
        &self.steps[self.first..self.end]
    }

    /// The coordinate beyond the cell on the upper or lower side, `None` past a wall.
    #[inline]
    pub fn beyond(&self, upper: bool) -> Option<(u32, f64)> {
        if upper {
            (self.end == 3).then_some(self.steps[2])
        } else {
            (self.first == 0).then_some(self.steps[0])
        }
    }
}
