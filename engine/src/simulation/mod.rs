//! The event loop of the notes' Fig. 2 over the data structures of §1.3.
//!
//! [`Simulation::step`] is the whole algorithm: take the root of the queue (1), drop it if stale, bring
//! the disks involved to the present (2), apply the rule of the event (3), predict their new events (4)
//! and put the new local minima back into the queue (5).
use derive_more::{Add, Sub};
use serde::{Deserialize, Serialize};

use crate::cells::{Candidates, Cells, NONE};
use crate::error::InputError;
use crate::fel::{Cbt4, Event, EventLists, EventQueue, MAX_DISKS, Target};
use crate::flight::{Flight, Free};
use crate::observe::{Contact, Observer};
use crate::particles::{Particle, Species};
use crate::potential::{PairPotential, Steps};
use crate::vec2::Vec2;
use crate::walls::{Side, Wall, Walls, profile_temperature, validate_profiles};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

mod measure;
mod predict;
mod setup;

/// A disk to put in the box: position, velocity and species index.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Disk {
    /// Position.
    pub r: Vec2,
    /// Velocity.
    pub v: Vec2,
    /// Index into the species table.
    pub species: usize,
}

/// The box and what is in it: everything a [`Simulation`] needs besides the law of flight.
#[derive(Clone, Debug)]
pub struct Scene {
    /// Box width L_X.
    pub lx: f64,
    /// Box height L_Y.
    pub ly: f64,
    /// The four sides.
    pub walls: Walls,
    /// Species table.
    pub species: Vec<Species>,
    /// Number of timer leaves (measurement, snapshot or stop events scheduled by the caller).
    pub timers: usize,
    /// Piecewise-constant potentials between species pairs; a pair not listed is a pair of hard
    /// disks at contact distance (σ_a + σ_b)/2.
    pub potentials: Vec<PairPotential>,
    /// Smallest side of the algorithm cells (at least the largest interaction range); `None` for
    /// the default, [`Cells::default_side`]: the range, or wider in a dilute gas.
    pub cell_side: Option<f64>,
    /// Slots of each disk's event list (1 … 255).
    pub list_capacity: usize,
    /// Temperatures along each [`Wall::ProfiledNonSlip`] side, indexed by [`Side`] (empty for the
    /// others); see [`crate::walls::profile_temperature`].
    pub profiles: [Vec<f64>; 4],
}

impl Scene {
    /// An `lx × ly` box of unit disks with the given walls and no timers.
    pub fn new(lx: f64, ly: f64, walls: Walls) -> Self {
        Scene {
            lx,
            ly,
            walls,
            species: vec![Species::UNIT],
            timers: 0,
            potentials: Vec::new(),
            cell_side: None,
            list_capacity: EventLists::DEFAULT_CAPACITY,
            profiles: Default::default(),
        }
    }
}

/// What one call of [`Simulation::step`] did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// Disks `i` and `j` collided.
    Collision(usize, usize),
    /// Disk `i` hit the wall on the given side.
    Wall(usize, Side),
    /// Disk `i` crossed into a new algorithm cell.
    Crossing(usize),
    /// Timer `k` went off.
    Timer(usize),
    /// Nothing will ever happen again (every disk at rest, no timer set).
    Quiescent,
}

/// How many events of each kind have been executed, and how many were found stale. The
/// difference of two readings counts the events between them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, Add, Sub)]
pub struct Counters {
    /// Disk–disk collisions.
    pub collisions: u64,
    /// Disk–wall collisions.
    pub wall_hits: u64,
    /// Cell crossings.
    pub crossings: u64,
    /// Timer events.
    pub timers: u64,
    /// Disk events dropped because the partner's velocity had changed since prediction.
    pub stale: u64,
    /// Events dropped from a full per-disk list (each is recovered by a re-prediction, see
    /// [`EventLists`]).
    pub overflows: u64,
    /// Hard-core collisions executed with the disks closer than contact by more than 10⁻¹⁰ of σ:
    /// round-off had let them overlap, and the engine collided them at once (an approaching
    /// overlapped pair has event time 0), so the overlap did not deepen. Zero in a healthy run.
    pub overlapped: u64,
}

/// Momentum and energy that one wall gave the gas, summed over its hits.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WallTally {
    /// Number of hits.
    pub hits: u64,
    /// Momentum given to the gas.
    pub momentum: Vec2,
    /// Energy given to the gas.
    pub energy: f64,
}

/// Rebase the clocks after this many events per disk (keeps event times O(1), so no digits are lost).
const REBASE_EVENTS_PER_DISK: u64 = 16;

/// From this many disks on, the lookahead has its second stage ([`Simulation::prefetch_ahead`]).
/// Below, the arrays (326 bytes per disk at this N, 16 MB) fit in the last-level cache, the
/// next event's lines come from there in time anyway, and the stage only adds its work: at 10⁴
/// disks it costs 6–10 % in the median of paired runs, at 10⁶ it gains 6–7 %, and near 10⁵ it
/// is about even (the book's speed chapter gives the paired measurements).
const SECOND_STAGE_DISKS: usize = 50_000;

/// The simulator: disks in a box under a law of flight `F`, with future event list queue `Q` (by
/// default the tournament tree of the notes with four children per node, [`Cbt4`]).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Simulation<F: Flight = Free, Q: EventQueue = Cbt4> {
    flight: F,
    walls: Walls,
    /// Temperatures along profiled walls (see [`Scene::profiles`]).
    profiles: [Vec<f64>; 4],
    l: [f64; 2],
    /// Whether each axis is periodic (from `walls`, kept apart for the hot path).
    periodic: [bool; 2],
    species: Vec<Species>,
    /// Contact distance of the hard core for each species pair, row-major (0 for a pair without one).
    contact: Vec<f64>,
    /// The stepped potential of each species pair, row-major (None: plain hard disks).
    steps: Vec<Option<Steps>>,
    /// Potential energy of the stepped potentials, kept up to date at every step crossing.
    well_energy: f64,
    /// The disks in storage order: cell order, renewed at every rebase (see [`crate::reorder`]).
    particles: Vec<Particle>,
    /// The index each stored disk was given (its name at the interface), by storage slot.
    ids: Vec<u32>,
    /// The storage slot of each disk, by index: the inverse of `ids`.
    slots: Vec<u32>,
    lists: EventLists,
    cells: Cells,
    queue: Q,
    timers: Vec<f64>,
    now: f64,
    origin: f64,
    rng: Xoshiro256PlusPlus,
    counters: Counters,
    virial: f64,
    /// Smallest (separation/contact)² seen at a hard-core collision.
    closest_contact2: f64,
    tally: [WallTally; 4],
    events_since_rebase: u64,
    /// Scratch: the disks near the one being predicted for, with their periodic shifts.
    #[serde(skip)]
    near: Candidates,
}

impl<F: Flight, Q: EventQueue> Simulation<F, Q> {
    /// Executes the next event, skipping stale ones, with no observer.
    pub fn step(&mut self) -> Outcome {
        self.step_observed(&mut ())
    }

    /// Executes the next event (Fig. 2, steps 1–5), reporting what happened to `obs`.
    pub fn step_observed<O: Observer>(&mut self, obs: &mut O) -> Outcome {
        self.step_before(f64::INFINITY, obs)
            .unwrap_or(Outcome::Quiescent)
    }

    /// Runs every event that comes before the absolute time `t`, and no other; then
    /// [`Simulation::state_at`] reads any disk at `t`. Stopping there changes nothing that follows:
    /// a film sampled at any times follows the run that nobody watched, bit for bit.
    pub fn run_before<O: Observer>(&mut self, t: f64, obs: &mut O) {
        while let Some(outcome) = self.step_before(t, obs) {
            if outcome == Outcome::Quiescent {
                break;
            }
        }
    }

    // ANCHOR: step
    /// Executes the next event if it comes before the absolute time `limit`, else nothing (`None`).
    /// The clock origin moves at the same events whether or not the run pauses at `limit`.
    fn step_before<O: Observer>(&mut self, limit: f64, obs: &mut O) -> Option<Outcome> {
        if self.events_since_rebase > REBASE_EVENTS_PER_DISK * self.particles.len() as u64 {
            self.rebase();
        }
        let limit = limit - self.origin;
        loop {
            // 1. the next event is the root of the queue
            let (leaf, time) = self.queue.peek();
            if time == f64::INFINITY {
                self.events_since_rebase += 1;
                return Some(Outcome::Quiescent);
            }
            if time >= limit {
                return None;
            }
            self.now = time.max(self.now);
            let n = self.particles.len();
            if leaf >= n {
                let k = leaf - n;
                self.timers[k] = f64::INFINITY;
                self.queue.set(leaf, f64::INFINITY);
                self.counters.timers += 1;
                self.events_since_rebase += 1;
                return Some(Outcome::Timer(k));
            }
            let i = leaf;
            self.take_root();
            // (left in the list: a collision or a wall clears it, the others remove it)
            let event = self
                .lists
                .earliest(i)
                .expect("a leaf with a finite time has an event");
            // 2–5 for the kind of event at hand
            let outcome = match event.target() {
                Target::Disk { partner, counter } => {
                    let j = partner as usize;
                    if self.particles[j].counter != counter {
                        self.counters.stale += 1;
                        self.lists.remove_earliest(i);
                        self.queue.set(i, self.lists.min_time(i));
                        continue;
                    }
                    self.queue.prefetch(j);
                    self.lists.prefetch(j);
                    // (in large systems the previous event's lookahead requested the cells around `i`)
                    if !self.second_stage() {
                        self.cells.prefetch_around(self.particles[i].cell);
                    }
                    self.cells.prefetch_around(self.particles[j].cell);
                    self.collide(i, j, obs);
                    Outcome::Collision(self.id(i), self.id(j))
                }
                Target::Wall(side) => {
                    self.hit_wall(i, side, obs);
                    Outcome::Wall(self.id(i), side)
                }
                Target::Cross(side) => {
                    self.lists.remove_earliest(i);
                    self.cross(i, side, obs);
                    Outcome::Crossing(self.id(i))
                }
                Target::Repredict => {
                    self.advance(i, obs);
                    self.lists.clear(i);
                    self.predict_all(i, None);
                    self.queue.set(i, self.lists.min_time(i));
                    continue;
                }
            };
            self.events_since_rebase += 1;
            return Some(outcome);
        }
    }

    // ANCHOR_END: step

    /// Runs until `collisions` more disk–disk collisions have happened (or nothing can happen).
    pub fn run_collisions<O: Observer>(&mut self, collisions: u64, obs: &mut O) {
        let target = self.counters.collisions + collisions;
        while self.counters.collisions < target {
            if self.step_observed(obs) == Outcome::Quiescent {
                break;
            }
        }
    }

    // ANCHOR: collide
    /// Disks `i` and `j` meet: an elastic collision, the impulse along the line of centres that
    /// conserves momentum and kinetic energy, dp = −2μ (v·r) r / r² on `i`. For a stepped potential,
    /// the step's rule gives the new radial relative velocity instead, and the potential energy
    /// changes by ΔU.
    fn collide<O: Observer>(&mut self, i: usize, j: usize, obs: &mut O) {
        self.advance(i, obs);
        self.advance(j, obs);
        let (pi, pj) = (self.particles[i], self.particles[j]);
        let r = self.nearest_image(pi.r - pj.r);
        let v = pi.v - pj.v;
        let (mi, mj) = (self.mass(i), self.mass(j));
        let mu = mi * mj / (mi + mj);
        let ns = self.species.len();
        let steps = self
            .steps
            .get(pi.species as usize * ns + pj.species as usize)
            .and_then(Option::as_ref);
        let (dp, du) = match steps {
            None => {
                let r2 = r.norm2();
                let contact = self.contact[pi.species as usize * ns + pj.species as usize];
                let ratio2 = r2 / (contact * contact);
                self.closest_contact2 = self.closest_contact2.min(ratio2);
                if ratio2 < 1.0 - 2e-10 {
                    self.counters.overlapped += 1;
                }
                ((-2.0 * mu * r.dot(v) / r2) * r, 0.0)
            }
            Some(st) => {
                let (vr_new, du) = st.cross(r, v, mu);
                self.well_energy += du;
                let norm = r.norm();
                ((mu * (vr_new - r.dot(v) / norm) / norm) * r, du)
            }
        };
        // a stepped pair can meet again at once (the core after falling in, the rim after a bounce)
        let stepped = steps.is_some();
        self.particles[i].v += (1.0 / mi) * dp;
        self.particles[j].v -= (1.0 / mj) * dp;
        self.virial += r.dot(dp);
        self.counters.collisions += 1;
        // energy gained by i: dp·(v_i + v_i')/2
        let de = 0.5 * dp.dot(pi.v + self.particles[i].v);
        obs.collision(&Contact {
            i: self.id(i),
            j: self.id(j),
            ri: pi.r,
            r,
            dp,
            de,
            du,
        });
        for a in [i, j] {
            self.particles[a].counter = self.particles[a].counter.wrapping_add(1);
            self.lists.clear(a);
        }
        // Having just parted, hard disks i and j cannot meet again before one of them crosses a
        // cell boundary.
        let (skip_j, skip_i) = if stepped {
            (None, None)
        } else {
            (Some(j), Some(i))
        };
        self.predict_all(i, skip_j);
        self.prefetch_ahead();
        self.predict_all(j, skip_i);
        self.queue.set(i, self.lists.min_time(i));
        self.queue.set(j, self.lists.min_time(j));
    }

    // ANCHOR_END: collide

    /// Disk `i` reaches the wall on `side`: the wall's rule gives its new velocity.
    fn hit_wall<O: Observer>(&mut self, i: usize, side: Side, obs: &mut O) {
        self.advance(i, obs);
        let axis = side.axis();
        let level = self.wall_level(i, side);
        let m = self.mass(i);
        let p = &mut self.particles[i];
        *p.r.get_mut(axis) = level;
        let old = p.v;
        let wall = match self.walls.side(side) {
            Wall::ProfiledNonSlip => {
                let along = 1 - axis;
                Wall::ThermalNonSlip {
                    temperature: profile_temperature(
                        &self.profiles[side as usize],
                        p.r.get(along) / self.l[along],
                    ),
                }
            }
            w => w,
        };
        p.v = wall.bounce(side, old, m, &mut self.rng);
        p.counter = p.counter.wrapping_add(1);
        let dp = m * (p.v - old);
        let de = 0.5 * m * (p.v.norm2() - old.norm2());
        let tally = &mut self.tally[side as usize];
        tally.hits += 1;
        tally.momentum += dp;
        tally.energy += de;
        self.counters.wall_hits += 1;
        obs.wall(self.ids[i] as usize, p, side, dp, de);
        self.lists.clear(i);
        self.predict_all(i, None);
        self.queue.set(i, self.lists.min_time(i));
    }

    /// Disk `i` leaves its cell through `side`: move it to the next cell and add the events with the
    /// disks that just became neighbours (the three cells beyond the new one) and its next boundary.
    fn cross<O: Observer>(&mut self, i: usize, side: Side, obs: &mut O) {
        let (axis, upper) = (side.axis(), side.is_upper());
        let old = self.particles[i].cell;
        let (new, wraps) = self
            .cells
            .across(old, axis, upper)
            .expect("a crossing has a cell beyond");
        // everything the move and the gathering below touch, at once (the row beyond is among the
        // rows around the new cell)
        self.cells.prefetch_around(new);
        self.advance(i, obs);
        self.near.clear();
        if wraps {
            let shift = if upper { -self.l[axis] } else { self.l[axis] };
            *self.particles[i].r.get_mut(axis) += shift;
        }
        self.cells.remove(i, self.cells.index(old));
        self.cells.insert(i, self.cells.index(new));
        self.particles[i].cell = new;
        self.counters.crossings += 1;
        self.prefetch_ahead();
        // the row (or column) of three cells beyond the new one; `i` is not among their disks, as
        // the row lies at another coordinate along the axis (a periodic axis has three cells or
        // more), so no disk is left out, and the walk's filter folds to its end-of-list test
        let side = (new, axis, upper);
        (self.cells).gather_beyond(&mut self.near, side, [NONE, NONE], &self.particles);
        debug_assert!(self.near.as_slice().iter().all(|&(k, _)| k as usize != i));
        self.predict_near(i);
        self.predict_boundary(i);
        self.queue.set(i, self.lists.min_time(i));
    }

    /// Takes the root's disk out of the queue until its event is done (see
    /// [`EventQueue::take_root`]), and starts loading the disk of the new root, the next event's
    /// most likely: its record, list, tree path and cell links (a crossing's first reads). When
    /// that event comes, they are in the cache; [`prefetch_ahead`](Self::prefetch_ahead) follows
    /// them up.
    #[inline]
    fn take_root(&mut self) {
        if let Some(u) = self.queue.take_root().filter(|&u| u < self.particles.len()) {
            crate::memory::prefetch(&self.particles[u]);
            self.lists.prefetch(u);
            self.queue.prefetch(u);
            self.cells.prefetch_links(u);
        }
    }

    /// The second stage of the lookahead, issued halfway through an event: the next event's disk
    /// and list, requested by [`take_root`](Self::take_root) when this event began, have arrived,
    /// so its cell and its likely partner are known. Start loading the heads of the cells around
    /// it and the partner's record, which the next event's first lines wait on otherwise.
    ///
    /// Only from [`SECOND_STAGE_DISKS`] disks on; below, the test is a branch that never misses
    /// (inlined, unlike the loads, which the compiler would otherwise call for at every event).
    #[inline(always)]
    fn prefetch_ahead(&mut self) {
        if self.second_stage() {
            self.request_next_neighbourhood();
        }
    }

    /// The loads of [`prefetch_ahead`](Self::prefetch_ahead).
    fn request_next_neighbourhood(&mut self) {
        let (u, time) = self.queue.peek();
        if u >= self.particles.len() || time == f64::INFINITY {
            return;
        }
        self.cells.prefetch_around(self.particles[u].cell);
        if let Target::Disk { partner, .. } = self.lists.earliest_hint(u).target()
            && let Some(p) = self.particles.get(partner as usize)
        {
            crate::memory::prefetch(p);
        }
    }

    /// Whether the system is large enough for the lookahead's second stage to pay.
    #[inline]
    fn second_stage(&self) -> bool {
        self.particles.len() >= SECOND_STAGE_DISKS
    }

    /// Brings disk `i` to the present along its flight (the lazy update of Fig. 2).
    #[inline]
    fn advance<O: Observer>(&mut self, i: usize, obs: &mut O) {
        self.report_flight(i, obs);
        let p = &mut self.particles[i];
        let dt = self.now - p.t;
        if dt > 0.0 {
            (p.r, p.v) = self.flight.advance(p.r, p.v, dt);
        }
        p.t = self.now;
    }

    /// Tells `obs` of disk `i`'s flight from where it was last told (its clock, or a later
    /// measurement's) to the present, without moving the disk.
    pub(super) fn report_flight<O: Observer>(&mut self, i: usize, obs: &mut O) {
        let p = &mut self.particles[i];
        if p.seen < p.t {
            p.seen = p.t;
        }
        let dt = self.now - p.seen;
        if dt > 0.0 {
            let mut from = *p;
            if from.seen > from.t {
                (from.r, from.v) = self.flight.advance(p.r, p.v, p.seen - p.t);
                from.t = from.seen;
            }
            obs.flight(self.ids[i] as usize, &from, dt);
        }
        p.seen = self.now;
    }

    /// The index of the disk in storage slot `i`.
    #[inline]
    pub(super) fn id(&self, i: usize) -> usize {
        self.ids[i] as usize
    }

    /// The storage slot of disk `i`.
    #[inline]
    pub(super) fn slot(&self, i: usize) -> usize {
        self.slots[i] as usize
    }

    #[inline]
    pub(super) fn mass(&self, i: usize) -> f64 {
        self.species[self.particles[i].species as usize].mass
    }

    /// The separation of two colliding disks reduced to its nearest periodic image.
    ///
    /// Both disks lie in the box (within round-off of its sides), so along a periodic axis the
    /// separation is within one period of its image, and the image of a pair that meets is within
    /// the interaction range of zero, at most L/3 (three cells of at least the range per periodic
    /// axis). So one period is added or taken away, by a select: baseline x86-64 has no rounding
    /// instruction, and `round` is a call to the C library. The numbers are those of
    /// x − L·round(x/L), since such a separation is never within L/6 of ±L/2.
    #[inline]
    pub(super) fn nearest_image(&self, mut r: Vec2) -> Vec2 {
        for a in 0..2 {
            if self.periodic[a] {
                let (x, l) = (r.get_mut(a), self.l[a]);
                let wrapped = if *x > 0.0 { *x - l } else { *x + l };
                *x = std::hint::select_unpredictable(x.abs() > 0.5 * l, wrapped, *x);
            }
        }
        r
    }

    /// Moves the clock origin to the present: every stored time shifts by −now, so the times between
    /// events keep their digits however long the run.
    pub(super) fn rebase(&mut self) {
        let dt = self.now;
        for p in &mut self.particles {
            p.t -= dt;
            p.seen -= dt;
        }
        self.lists.shift(dt);
        for t in &mut self.timers {
            *t -= dt;
        }
        self.origin += dt;
        self.now = 0.0;
        self.sort_by_cell();
        for i in 0..self.particles.len() {
            self.queue.set(i, self.lists.min_time(i));
        }
        let n = self.particles.len();
        for (k, &t) in self.timers.iter().enumerate() {
            self.queue.set(n + k, t);
        }
        self.events_since_rebase = 0;
    }

    /// Renumbers the storage in cell order (see [`crate::reorder`]): particles, their event lists
    /// and the partners named in them, the cells' lists and the slot tables. The queue's leaves are
    /// left to the caller (every leaf must be set again).
    pub(super) fn sort_by_cell(&mut self) {
        let order = self.cells.disks_in_cell_order();
        let renamed = crate::reorder::inverse(&order);
        crate::reorder::permute_chunks(&mut self.particles, 1, &order);
        crate::reorder::permute_chunks(&mut self.ids, 1, &order);
        self.slots = crate::reorder::inverse(&self.ids);
        self.lists.renumber(&order, &renamed);
        let particles = &self.particles;
        self.cells.refill(|k| particles[k].cell);
    }
}
