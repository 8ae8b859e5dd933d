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

/// What one cell crossing costs, in predictions of a candidate pair: the cell-side sweep of step
/// 11 in the book's speed diary, at ρ_A = 0.05 (N = 10⁴), fits about 115 ns per crossing and 21 ns
/// per candidate.
const CROSSING_OVER_CANDIDATE: f64 = 5.6;

/// Below this multiple of the interaction range the cost model's optimum is too shallow to be worth
/// a different grid (at ρ_A = 0.16, where the optimum is 1.28 σ, square cells of 1.15 σ to 1.5 σ
/// measured within −2 % to +4 % of the capped grid of 2 σ × σ).
const DILUTE_FACTOR: f64 = 1.5;

/// The cell side D that makes a collision cheapest in a gas of `density` disks per unit area, with
/// the interaction range `range` taken as their hard-disk diameter.
///
/// Per collision a disk crosses X = (8/π) ℓ/D cell sides (two free paths of Enskog's mean free path
/// ℓ, eq 29 and Table 4 with χ from eq 5, each crossing (4/π) ℓ/D sides on average), and the engine
/// predicts against 18 n D² + 3 X n D² candidates (both partners against nine cells, each crossing
/// against three new ones). With a crossing worth r candidates, the cost r X + 18 n D² + 3 X n D²
/// is least where 36 n D³ + 3 n X_ℓ D² = r X_ℓ, with X_ℓ = (8/π) ℓ.
fn cost_model_side(density: f64, range: f64) -> f64 {
    let rho_a = std::f64::consts::FRAC_PI_4 * density * range * range;
    let free_path =
        crate::theory::mean_free_path(rho_a, crate::theory::chi_henderson(rho_a), range);
    let x_l = 8.0 / std::f64::consts::PI * free_path;
    let r = CROSSING_OVER_CANDIDATE;
    let excess = |d: f64| 36.0 * density * d * d * d + 3.0 * density * x_l * d * d - r * x_l;
    // the left side grows with D: bisect between 0 and the root of its first term alone
    let (mut lo, mut hi) = (0.0, (r * x_l / (36.0 * density)).cbrt());
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if excess(mid) > 0.0 {
            hi = mid
        } else {
            lo = mid
        }
    }
    hi
}

impl Cells {
    /// The default cell side for `n` disks in an `l[0] × l[1]` box with interaction range `range`.
    ///
    /// Cells of the range are the smallest the method allows (§1.3), and the fastest in dense
    /// gases. In a dilute gas they make a disk cross many cells per free path, and the side of the
    /// cost model (`cost_model_side`, above) is used instead where it is at least 1.5 times the range
    /// (ρ_A below about 0.13 for hard disks): 2.85 σ at ρ_A = 0.05 (N = 10⁴: 6–12 % faster than
    /// the capped grid of 2 σ), 1.8 σ at 0.1. Along a periodic axis the side stays within a third
    /// of the box. Any side from the range up gives the same dynamics in kind; only the round-off,
    /// and the speed, differ.
    pub fn default_side(l: [f64; 2], periodic: [bool; 2], range: f64, n: usize) -> f64 {
        let area = l[0] * l[1];
        let density = n as f64 / area;
        if !(range > 0.0 && area > 0.0 && n > 0)
            || std::f64::consts::FRAC_PI_4 * density * range * range >= 1.0
        {
            return range;
        }
        let best = (0..2)
            .filter(|&a| periodic[a])
            .fold(cost_model_side(density, range), |d, a| {
                d.min(l[a] / (3.0 * (1.0 + 2.0 * SIDE_MARGIN)))
            });
        if best >= DILUTE_FACTOR * range {
            best
        } else {
            range
        }
    }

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

/// The walk of cell lists behind [`Cells::gather_around`]: the lists, the records and the
/// candidate buffer held as slices and the count in a register for a whole neighbourhood (written
/// through the buffer's fields, they were read again at every step).
pub(crate) struct Walk<'a, R> {
    head: &'a [u32],
    next: &'a [u32],
    sentinel: usize,
    records: &'a [R],
    last: usize,
    not: [u32; 2],
    slots: &'a mut [(u32, Vec2)],
    len: usize,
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
    buf: Vec<(u32, Vec2)>,
    len: usize,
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

#[cfg(test)]
mod tests {
    use super::*;

    fn walk(cells: &Cells, cell: usize) -> Vec<u32> {
        let mut disks = Vec::new();
        let mut k = cells.first(cell);
        while k != NONE {
            disks.push(k);
            k = cells.after(k);
        }
        disks
    }

    #[test]
    fn the_walk_past_a_list_end_reads_none_and_visits_what_for_each_in_does() {
        let mut cells = Cells::new([10.0, 10.0], [true, true], 1.0, 5).expect("a valid grid");
        for (k, cell) in [(0, 7), (1, 3), (2, 7), (4, 7)] {
            cells.insert(k, cell);
        }
        cells.remove(2, 7);
        cells.insert(3, 7);
        for cell in 0..cells.len() {
            let mut seen = Vec::new();
            cells.for_each_in(cell, |k| seen.push(k as u32));
            assert_eq!(walk(&cells, cell), seen, "cell {cell}");
        }
        assert_eq!(walk(&cells, 7), [3, 4, 0]);
        assert_eq!(cells.first(0), NONE);
        assert_eq!(cells.after(NONE), NONE);
        // a grid for more disks than a head can name is refused, before anything is allocated
        let refused = Cells::new([10.0, 10.0], [true, true], 1.0, MAX_DISKS + 1);
        assert!(refused.is_err_and(|e| e.to_string().contains("n ≤ 268435455")));
    }

    proptest::proptest! {
        /// Moves between cells, from any place in a list (head, middle, end, alone), leave every
        /// cell's list holding exactly the disks put there, walked both ways along the links and
        /// by the gathering walk, which trusts the length in the head. The 20 disks start in one
        /// cell, past the longest length a head records.
        #[test]
        fn moves_keep_every_list_exactly_its_disks(
            moves in proptest::collection::vec((0usize..20, 0usize..9), 1..300)
        ) {
            let mut cells = Cells::new([3.5, 3.5], [true, true], 1.0, 20).expect("a valid grid");
            let mut home = [0usize; 20];
            for k in 0..20 {
                cells.insert(k, 0);
            }
            let records = [0u8; 20];
            let mut near = Candidates::default();
            for (k, to) in moves {
                cells.remove(k, home[k]);
                cells.insert(k, to);
                home[k] = to;
                for cell in 0..cells.len() {
                    let mut listed = walk(&cells, cell);
                    // backwards from the end along `prev`, which must mirror `next`
                    let mut back = Vec::new();
                    let mut k = listed.last().copied().unwrap_or(NONE);
                    while k != NONE {
                        back.push(k);
                        k = cells.prev[k as usize];
                    }
                    back.reverse();
                    proptest::prop_assert_eq!(&back, &listed, "cell {}", cell);
                    near.clear();
                    cells.gather(&mut near, [NONE, NONE], &records, |w| {
                        w.cell(Neighbour::unshifted(cell));
                    });
                    let gathered: Vec<u32> = near.as_slice().iter().map(|&(k, _)| k).collect();
                    proptest::prop_assert_eq!(&gathered, &listed, "cell {}", cell);
                    listed.sort_unstable();
                    let mut expected: Vec<u32> =
                        (0..20).filter(|&d| home[d] == cell).map(|d| d as u32).collect();
                    expected.sort_unstable();
                    proptest::prop_assert_eq!(listed, expected, "cell {}", cell);
                }
            }
        }
    }

    /// The default side for N = 10⁴ unit disks at area density `rho_a` in a periodic square box.
    fn side_at(rho_a: f64) -> f64 {
        let l = (10_000.0 * std::f64::consts::FRAC_PI_4 / rho_a).sqrt();
        Cells::default_side([l, l], [true, true], 1.0, 10_000)
    }

    #[test]
    fn dense_gases_keep_cells_of_the_range_and_dilute_ones_get_the_cost_models_side() {
        for rho_a in [0.9, 0.6, 0.3, 0.2, 0.16, 0.14] {
            assert_eq!(side_at(rho_a), 1.0, "ρ_A = {rho_a}");
        }
        let (s05, s10) = (side_at(0.05), side_at(0.1));
        assert!((2.7..2.95).contains(&s05), "ρ_A = 0.05: {s05}");
        assert!((1.7..1.9).contains(&s10), "ρ_A = 0.1: {s10}");
        // wider as the gas thins, and the same in every unit of length
        let sides: Vec<f64> = [0.12, 0.1, 0.05, 0.02, 0.01].map(side_at).into();
        assert!(sides.windows(2).all(|w| w[0] < w[1]), "{sides:?}");
        // the model's optimum passes 1.5 σ near ρ_A = 0.13; at 0.16 it is 1.28 σ, too close to σ
        assert!(side_at(0.125) > 1.5 && side_at(0.135) == 1.0);
        let n = |rho_a: f64| rho_a / std::f64::consts::FRAC_PI_4;
        let at_016 = cost_model_side(n(0.16), 1.0);
        assert!((1.27..1.29).contains(&at_016), "{at_016}");
        let l = (10_000.0 * std::f64::consts::FRAC_PI_4 / 0.05).sqrt();
        let scaled = Cells::default_side([3.0 * l, 3.0 * l], [true, true], 3.0, 10_000);
        assert!((scaled / 3.0 - s05).abs() < 1e-12 * s05);
    }

    #[test]
    fn the_default_side_leaves_three_cells_on_a_periodic_axis_and_takes_any_box() {
        // 50 disks in a 200 × 15 box: the cost model wants cells of about 6.7
        let d = Cells::default_side([200.0, 15.0], [true, true], 1.0, 50);
        assert!((d - 5.0).abs() < 1e-9, "{d}");
        assert_eq!(
            Cells::new([200.0, 15.0], [true, true], d, 50).map(|c| c.m),
            Ok([40, 3])
        );
        // a walled short axis does not limit it
        let walled = Cells::default_side([200.0, 15.0], [true, false], 1.0, 50);
        assert!((6.5..7.0).contains(&walled), "{walled}");
        assert_eq!(Cells::default_side([10.0, 10.0], [true, true], 1.0, 0), 1.0);
        assert_eq!(Cells::default_side([0.5, 0.5], [false, false], 1.0, 3), 1.0);
    }

    #[test]
    fn interior_cells_name_the_same_neighbours_in_the_same_order_as_the_general_lines() {
        // periodic and walled grids, down to three cells along an axis (one interior column)
        for (l, periodic) in [
            ([7.0, 4.0], [true, true]),
            ([3.0, 9.0], [false, true]),
            ([5.0, 5.0], [false, false]),
            ([6.0, 2.0], [true, false]),
        ] {
            let cells = Cells::new(l, periodic, 1.0, 10).expect("a valid grid");
            for y in 0..cells.m[1] as u32 {
                for x in 0..cells.m[0] as u32 {
                    let c = [x, y];
                    let edge = |a: usize| c[a] == 0 || c[a] as usize + 1 == cells.m[a];
                    let (xs, ys) = (cells.line_through(0, x), cells.line_through(1, y));
                    let around: Vec<Neighbour> = ys
                        .steps()
                        .iter()
                        .flat_map(|&yy| xs.steps().iter().map(move |&xx| (xx, yy)))
                        .map(|(xx, yy)| cells.neighbour(xx, yy))
                        .collect();
                    let Some(block) = cells.interior_block(c) else {
                        assert!(edge(0) || edge(1), "cell {c:?} of {:?}", cells.m);
                        for (axis, upper) in [(0, false), (0, true), (1, false), (1, true)] {
                            assert_eq!(cells.interior_line_beyond(c, axis, upper), None);
                        }
                        continue;
                    };
                    assert!(!edge(0) && !edge(1));
                    assert_eq!(around.len(), 9);
                    for (nb, cell) in around.iter().zip(block) {
                        assert_eq!((nb.cell, nb.shift), (cell, Vec2::ZERO), "around {c:?}");
                    }
                    for (axis, upper) in [(0, false), (0, true), (1, false), (1, true)] {
                        let ahead = cells.line_through(axis, c[axis]).beyond(upper);
                        let ahead = ahead.expect("an interior cell has cells beyond");
                        let beside = cells.line_through(1 - axis, c[1 - axis]);
                        let general: Vec<usize> = beside
                            .steps()
                            .iter()
                            .map(|&b| {
                                let nb = if axis == 0 {
                                    cells.neighbour(ahead, b)
                                } else {
                                    cells.neighbour(b, ahead)
                                };
                                assert_eq!(nb.shift, Vec2::ZERO);
                                nb.cell
                            })
                            .collect();
                        let line = cells.interior_line_beyond(c, axis, upper);
                        assert_eq!(line.map(Vec::from), Some(general), "beyond {c:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn a_crossing_reaches_the_next_cell_wraps_on_a_periodic_axis_and_stops_at_a_wall() {
        // periodic along x (5 cells), walled along y (4 cells)
        let cells = Cells::new([10.5, 8.5], [true, false], 2.0, 10).expect("a valid grid");
        assert_eq!(cells.m, [5, 4]);
        for cx in 0..5u32 {
            for cy in 0..4u32 {
                let c = [cx, cy];
                assert_eq!(
                    cells.across(c, 0, true),
                    Some(([(cx + 1) % 5, cy], cx == 4))
                );
                assert_eq!(
                    cells.across(c, 0, false),
                    Some(([(cx + 4) % 5, cy], cx == 0))
                );
                let up = (cy < 3).then_some(([cx, cy + 1], false));
                let down = (cy > 0).then(|| ([cx, cy - 1], false));
                assert_eq!(
                    (cells.across(c, 1, true), cells.across(c, 1, false)),
                    (up, down)
                );
            }
        }
    }

    #[test]
    fn the_row_beyond_a_crossing_holds_the_disks_ahead_and_never_the_crossing_disk() {
        // what lets `Simulation::cross` walk that row with no disk to leave out: down to three
        // cells on a periodic axis, where the row beyond the new cell wraps onto the old one's
        for (l, periodic) in [
            ([3.5, 3.5], [true, true]),
            ([4.5, 3.5], [true, false]),
            ([3.5, 5.5], [false, true]),
        ] {
            // (16 disks, so that the cap of 4N cells leaves cells of side 1)
            let mut cells = Cells::new(l, periodic, 1.0, 16).expect("a valid grid");
            assert_eq!(cells.m, l.map(|x| x.floor() as usize));
            let records = [0u8; 16];
            let mut near = Candidates::default();
            for y in 0..cells.m[1] as u32 {
                for x in 0..cells.m[0] as u32 {
                    for (axis, upper) in [(0, false), (0, true), (1, false), (1, true)] {
                        let new = [x, y];
                        cells.refill(|_| new);
                        // every disk in the new cell but disk 1, one cell further on, where the
                        // row beyond lies (none past a wall)
                        let ahead = cells.across(new, axis, upper).map(|(c, _)| c);
                        if let Some(c) = ahead {
                            cells.remove(1, cells.index(new));
                            cells.insert(1, cells.index(c));
                        }
                        near.clear();
                        cells.gather_beyond(&mut near, (new, axis, upper), [NONE, NONE], &records);
                        let found: Vec<u32> = near.as_slice().iter().map(|&(k, _)| k).collect();
                        let expected = if ahead.is_some() { vec![1] } else { vec![] };
                        assert_eq!(
                            found, expected,
                            "{new:?} along {axis}, upper {upper}, {l:?}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn gathering_keeps_every_disk_of_the_cells_but_the_excluded_and_reuses_its_storage() {
        // 12 disks in a 5 × 5 grid: cells 6 and 7 hold three each, 12 holds two, 8 one, 0 three
        let mut cells = Cells::new([10.0, 10.0], [true, true], 2.0, 12).expect("a valid grid");
        let homes = [6, 7, 6, 12, 7, 6, 0, 8, 12, 7, 0, 0];
        for (k, &cell) in homes.iter().enumerate() {
            cells.insert(k, cell);
        }
        let records = [0u8; 12];
        let shift = |c: usize| Vec2::new(c as f64, -(c as f64));
        let block = [6, 7, 8, 11, 12, 13, 0];
        let mut near = Candidates::default();
        for (round, not) in [[NONE, NONE], [2, NONE], [6, 9], [NONE, NONE]]
            .iter()
            .enumerate()
        {
            near.clear();
            let nbs = block.map(|cell| Neighbour {
                cell,
                shift: shift(cell),
            });
            // (the first round starts with no storage: the walk is done again once it has grown)
            cells.gather(&mut near, *not, &records, |w| {
                for nb in nbs {
                    w.cell(nb);
                }
            });
            let expected: Vec<(u32, Vec2)> = (block.iter())
                .flat_map(|&c| walk(&cells, c).into_iter().map(move |k| (k, shift(c))))
                .filter(|(k, _)| !not.contains(k))
                .collect();
            assert_eq!(near.as_slice(), expected.as_slice(), "round {round}");
        }
        // a slot is written only at the count kept so far, at most 12
        assert!(near.buf.len() <= 13, "{}", near.buf.len());
    }
}
