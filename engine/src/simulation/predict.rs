//! Prediction: the events of a disk against the disks of the nine cells around it, and its next
//! boundary (a cell side or a wall), in the stable form of eq 19.
use super::*;
use crate::prediction::{contact_time, linear_exit_time};

impl<F: Flight, Q: EventQueue> Simulation<F, Q> {
    /// Predicts every event of `i` in its neighbourhood (own cell and the eight around it), plus its
    /// next boundary (cell side or wall). `skip` is a partner known not to be met first.
    pub(super) fn predict_all(&mut self, i: usize, skip: Option<usize>) {
        let c = self.particles[i].cell;
        self.near.clear();
        let not = [i as u32, skip.map_or(NONE, |s| s as u32)];
        (self.cells).gather_around(&mut self.near, c, not, &self.particles);
        self.predict_near(i);
        self.predict_boundary(i);
    }

    /// Predicts the collisions of `i` (already at the present) with the candidates in `near`, each
    /// seen through its periodic shift.
    ///
    /// The candidates are gathered first, so that this loop carries no dependence from one disk to
    /// the next but the list's header: the loads of the partners and the square roots and divisions
    /// of eq 19 can overlap; the split also keeps the arithmetic apart from the linked lists.
    #[inline]
    pub(super) fn predict_near(&mut self, i: usize) {
        if self.steps.is_empty() {
            self.predict_near_in::<false>(i);
        } else {
            self.predict_near_stepped(i);
        }
    }

    /// [`predict_near`](Self::predict_near) in a scene with stepped potentials, out of line.
    #[inline(never)]
    pub(super) fn predict_near_stepped(&mut self, i: usize) {
        self.predict_near_in::<true>(i);
    }

    /// [`predict_near`](Self::predict_near), compiled once for scenes with stepped potentials and
    /// once for plain hard disks (`STEPPED` false), whose loop has no call in it.
    #[inline(always)]
    pub(super) fn predict_near_in<const STEPPED: bool>(&mut self, i: usize) {
        let pi = self.particles[i];
        let ns = self.species.len();
        let row = pi.species as usize * ns;
        let (particles, mut list) = (&self.particles, self.lists.list_mut(i));
        let (now, flight, contact, steps) = (self.now, self.flight, &self.contact, &self.steps);
        let overflows = &mut self.counters.overflows;
        for &(k, shift) in self.near.as_slice() {
            let pk = &particles[k as usize];
            let (rk, vk) = flight.advance(pk.r, pk.v, now - pk.t);
            let pair = row + pk.species as usize;
            let (r, v) = (pi.r - (rk + shift), pi.v - vk);
            let (dt, meets) = match steps.get(pair).filter(|_| STEPPED) {
                Some(Some(st)) => st.next_time(r, v).map_or((0.0, false), |t| (t, true)),
                _ => contact_time(r, v, contact[pair]),
            };
            let target = Target::Disk {
                partner: k,
                counter: pk.counter,
            };
            if !list.push_if(Event::new(now + dt, target), meets) {
                *overflows += 1;
            }
        }
    }

    /// Predicts when `i` (at the present) leaves its cell, and whether through a wall: in a cell at a
    /// wall, that side's level is where the disk's rim touches the wall.
    #[inline]
    pub(super) fn predict_boundary(&mut self, i: usize) {
        if self.periodic == [true, true] {
            self.predict_boundary_in::<false>(i);
        } else {
            self.predict_boundary_walled(i);
        }
    }

    /// [`predict_boundary`](Self::predict_boundary) in a box with walls, out of line.
    #[inline(never)]
    pub(super) fn predict_boundary_walled(&mut self, i: usize) {
        self.predict_boundary_in::<true>(i);
    }

    /// [`predict_boundary`](Self::predict_boundary), compiled once for a box with walls and once
    /// for a box periodic along both axes (`WALLS` false), where every boundary is a cell side.
    #[inline(always)]
    pub(super) fn predict_boundary_in<const WALLS: bool>(&mut self, i: usize) {
        let p = self.particles[i];
        let c = p.cell;
        // per axis: time to the exit, whether through the upper side, whether that side is a wall
        let mut exits = [(f64::INFINITY, false, false); 2];
        for (axis, &ca) in c.iter().enumerate() {
            let (mut lo, mut hi) = self.cells.bounds(axis, ca);
            let walled = WALLS && !self.periodic[axis];
            let at_lo = walled && ca == 0;
            let at_hi = walled && ca as usize + 1 == self.cells.m[axis];
            if at_lo {
                lo = self.wall_level(i, Side::of(axis, false));
            }
            if at_hi {
                hi = self.wall_level(i, Side::of(axis, true));
            }
            let exit = if axis == 0 {
                linear_exit_time(p.r.x, p.v.x, lo, hi)
            } else {
                self.flight.exit_time_y(p.r.y, p.v.y, lo, hi)
            };
            if let Some((dt, upper)) = exit {
                exits[axis] = (dt, upper, if upper { at_hi } else { at_lo });
            }
        }
        // x on a tie, as a select: which axis comes first is a coin toss
        let y_first = exits[1].0 < exits[0].0;
        let (dt, upper, wall) = std::hint::select_unpredictable(y_first, exits[1], exits[0]);
        if dt < f64::INFINITY {
            let side = Side::of(usize::from(y_first), upper);
            let target = if wall {
                Target::Wall(side)
            } else {
                Target::Cross(side)
            };
            if !self.lists.push(i, Event::new(self.now + dt, target)) {
                self.counters.overflows += 1;
            }
        }
    }

    /// The coordinate of the centre of disk `i` when it touches the wall on `side`.
    #[inline]
    pub(super) fn wall_level(&self, i: usize, side: Side) -> f64 {
        let half = 0.5 * self.species[self.particles[i].species as usize].sigma;
        if side.is_upper() {
            self.l[side.axis()] - half
        } else {
            half
        }
    }
}
