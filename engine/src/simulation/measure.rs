//! What a study reads of a running simulation: the present state without moving it, the running
//! sums (virial, wall tallies, counters), energies, and the fingerprint of the state; and the few
//! controls a study applies between events (timers, velocity rescaling).
use super::*;

impl<F: Flight, Q: EventQueue> Simulation<F, Q> {
    /// Schedules timer `k` to go off at absolute time `t` (replacing any earlier setting).
    pub fn set_timer(&mut self, k: usize, t: f64) {
        let rel = t - self.origin;
        self.timers[k] = rel;
        self.queue.set(self.particles.len() + k, rel);
    }

    /// Tells `obs` of every disk's flight up to the present (needed before closing a time average),
    /// without moving any disk: the stored states stay as the dynamics left them, so a run observed
    /// in 20 blocks or in 40 follows the same trajectory bit for bit. Read positions with
    /// [`Simulation::state`].
    pub fn sync<O: Observer>(&mut self, obs: &mut O) {
        // in index order, so that what observers add up does not depend on the storage order
        for i in 0..self.particles.len() {
            self.report_flight(self.slot(i), obs);
        }
    }

    /// Multiplies every velocity by `factor` at the present (a velocity-rescaling thermostat step:
    /// it changes the kinetic energy, and every predicted event with it, so all are predicted again).
    pub fn rescale_velocities(&mut self, factor: f64) {
        for i in 0..self.particles.len() {
            self.advance(i, &mut ());
        }
        for p in &mut self.particles {
            p.v = factor * p.v;
            p.counter = p.counter.wrapping_add(1);
        }
        for i in 0..self.particles.len() {
            self.lists.clear(i);
            self.predict_all(i, None);
            self.queue.set(i, self.lists.min_time(i));
        }
    }

    /// Current time since the start of the run.
    pub fn time(&self) -> f64 {
        self.origin + self.now
    }

    /// Number of disks.
    pub fn len(&self) -> usize {
        self.particles.len()
    }

    /// Whether there are no disks (never, for a built simulation).
    pub fn is_empty(&self) -> bool {
        self.particles.is_empty()
    }

    /// Disk `i` as stored: exact at its own clock `t` (see [`Simulation::state`]).
    pub fn particle(&self, i: usize) -> &Particle {
        &self.particles[self.slot(i)]
    }

    /// Position and velocity of disk `i` at the present, without moving it.
    pub fn state(&self, i: usize) -> (Vec2, Vec2) {
        let p = self.particle(i);
        self.flight.advance(p.r, p.v, self.now - p.t)
    }

    /// Position and velocity of disk `i` at the absolute time `t`, without moving it: exact for any
    /// `t` from its last event up to its next, as after [`Simulation::run_before`]`(t)`.
    pub fn state_at(&self, i: usize, t: f64) -> (Vec2, Vec2) {
        let p = self.particle(i);
        self.flight.advance(p.r, p.v, t - self.origin - p.t)
    }

    /// The species table.
    pub fn species(&self) -> &[Species] {
        &self.species
    }

    /// Mass and diameter of disk `i`.
    pub fn species_of(&self, i: usize) -> Species {
        self.species[self.particle(i).species as usize]
    }

    /// Box lengths.
    pub fn box_size(&self) -> [f64; 2] {
        self.l
    }

    /// The four sides.
    pub fn walls(&self) -> Walls {
        self.walls
    }

    /// The law of flight.
    pub fn flight(&self) -> F {
        self.flight
    }

    /// Counts of executed and stale events.
    pub fn counters(&self) -> Counters {
        self.counters
    }

    /// The smallest separation, in units of the contact distance, at which two hard cores have
    /// collided so far (1 up to round-off; see [`Counters::overlapped`]).
    pub fn closest_contact(&self) -> f64 {
        self.closest_contact2.sqrt()
    }

    /// Σ r_ij · Δp_i over all collisions so far: the collisional virial (notes §1.3, eq 3), from
    /// which p A = N k_B T + virial / (d τ).
    pub fn virial(&self) -> f64 {
        self.virial
    }

    /// What each wall gave the gas so far, indexed by [`Side`].
    pub fn wall_tally(&self) -> [WallTally; 4] {
        self.tally
    }

    /// The algorithm cells (their lists name storage slots, not disk indices).
    pub fn cells(&self) -> &Cells {
        &self.cells
    }

    /// Total kinetic energy at the present.
    pub fn kinetic_energy(&self) -> f64 {
        (0..self.len())
            .map(|i| 0.5 * self.species_of(i).mass * self.state(i).1.norm2())
            .sum()
    }

    /// Potential energy at the present: in the gravity field, Σ m g y, plus that of the stepped pair
    /// potentials.
    pub fn potential_energy(&self) -> f64 {
        let g = self.flight.g();
        let gravity: f64 = (0..self.len())
            .map(|i| self.species_of(i).mass * g * self.state(i).0.y)
            .sum();
        gravity + self.well_energy
    }

    /// Potential energy of the stepped pair potentials alone (kept up to date at every step).
    pub fn well_energy(&self) -> f64 {
        self.well_energy
    }

    /// The stepped potential energy recomputed from the positions: every pair within range.
    pub fn stepped_energy(&self) -> f64 {
        self.well_energy_shares().iter().sum()
    }

    /// Each disk's share of the stepped potential energy: half of every pair energy it takes part in
    /// (they sum to [`well_energy`](Self::well_energy)), at the present.
    pub fn well_energy_shares(&self) -> Vec<f64> {
        let ns = self.species.len();
        let mut shares = vec![0.0; self.len()];
        if self.steps.is_empty() {
            return shares;
        }
        self.for_each_close_pair(|i, k, r| {
            let pair = self.particle(i).species as usize * ns + self.particle(k).species as usize;
            if let Some(st) = &self.steps[pair] {
                let u = st.energy_of(r, self.state(i).1 - self.state(k).1);
                shares[i] += 0.5 * u;
                shares[k] += 0.5 * u;
            }
        });
        shares
    }

    /// Calls `f(i, k, r_i − r_k)` for every pair of disks i < k in neighbouring cells, at the
    /// present.
    pub(super) fn for_each_close_pair(&self, mut f: impl FnMut(usize, usize, Vec2)) {
        for i in 0..self.len() {
            let (ri, _) = self.state(i);
            let c = self.particle(i).cell;
            let (xs, ys) = (
                self.cells.line_through(0, c[0]),
                self.cells.line_through(1, c[1]),
            );
            for &y in ys.steps() {
                for &x in xs.steps() {
                    let nb = self.cells.neighbour(x, y);
                    self.cells.for_each_in(nb.cell, |slot| {
                        let k = self.id(slot);
                        if k > i {
                            f(i, k, ri - self.state(k).0 - nb.shift);
                        }
                    });
                }
            }
        }
    }

    /// Total momentum at the present.
    pub fn momentum(&self) -> Vec2 {
        (0..self.len()).fold(Vec2::ZERO, |acc, i| {
            acc + self.species_of(i).mass * self.state(i).1
        })
    }

    /// Kinetic temperature 2K/(d N) (notes eq 26, d = 2, k_B = 1).
    pub fn temperature(&self) -> f64 {
        self.kinetic_energy() / self.len() as f64
    }

    /// Smallest pair distance over the hard-core contact distance, at the present (≥ 1 unless cores
    /// overlap; pairs without a core are left out).
    pub fn min_contact_ratio(&self) -> f64 {
        let ns = self.species.len();
        let mut best = f64::INFINITY;
        self.for_each_close_pair(|i, k, r| {
            let pair = self.particle(i).species as usize * ns + self.particle(k).species as usize;
            let sigma = self.contact[pair];
            if sigma > 0.0 {
                best = best.min(r.norm() / sigma);
            }
        });
        best
    }

    /// A hash of the exact state at the present: every disk's position and velocity (in index
    /// order), the collisional virial and the clock, as bits (FNV-1a over the 64-bit words, a hash
    /// that no library update can change). Two runs with the same fingerprint are the same run to
    /// the last bit; an optimisation that leaves the dynamics alone leaves it unchanged.
    pub fn fingerprint(&self) -> u64 {
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let mut eat = |x: f64| h = (h ^ x.to_bits()).wrapping_mul(0x0100_0000_01b3);
        for i in 0..self.len() {
            let (r, v) = self.state(i);
            [r.x, r.y, v.x, v.y].into_iter().for_each(&mut eat);
        }
        eat(self.virial);
        eat(self.time());
        h
    }

    /// Bytes of memory held per disk by the engine's arrays and lists.
    pub fn bytes_per_particle(&self) -> f64 {
        // particles, the cells' two link arrays, and the slot tables
        let fixed = std::mem::size_of::<Particle>() + 8 + 8;
        let heap = self.lists.heap_bytes() + self.queue.heap_bytes() + 4 * self.cells.len();
        heap as f64 / self.len() as f64 + fixed as f64
    }
}
