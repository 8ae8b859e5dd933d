//! The observation mesh of the notes' §1.3 ("Measurements", eqs 9–11): an M_X × M_Y grid over the box,
//! independent of the algorithm cells, that integrates the hydrodynamic densities exactly between events
//! and sums what crosses each of its walls.
//!
//! The [`Mesh`] is an [`Observer`]: a scene that does not ask for it pays nothing. It sees three things.
//!
//! - **Flights.** Every stretch of every trajectory is cut where it crosses a mesh line (exact crossing
//!   times, straight or parabolic) and each piece is integrated into its cell: particle-time, area,
//!   mass, momentum m c, the kinetic stress m c⊗c, the kinetic energy flux ½ m c² c, and, with stepped
//!   potentials, the disk's share uᵢ of its pair energies (half of each) and uᵢ c. Along a flight
//!   the velocity is at most linear in time, so these integrands are polynomials of degree ≤ 3, which
//!   two-point Gauss–Legendre quadrature integrates exactly: the time averages are exact under gravity
//!   too, not sampled (eq 10).
//! - **Crossings** of mesh lines: the mass, momentum and kinetic energy carried across, signed by the
//!   direction (the kinetic part of the fluxes of eq 11).
//! - **Collisions.** The impulse and energy that one disk gives the other travel along the line of
//!   centres; they are booked on every mesh line that segment crosses, on the face it crosses it
//!   through (the collisional part of eq 11). Two disks in diagonal neighbour cells (the notes' corner
//!   case) exchange through one vertical and one horizontal face: the two faces the segment actually
//!   passes through. A segment through a mesh vertex itself (probability zero) is booked on the face
//!   above or to the right of it.
//!
//! Wall hits are tallied per wall segment (one per mesh column or row) as momentum and energy exchanged.
//! The sums are closed into [`Block`]s; [`Block::region`] turns a block into the local fields of
//! [`Fields`] (number and area density, velocity, co-moving temperature, pressure tensor and heat flux,
//! kinetic and collisional parts kept apart), for one cell or any rectangle of cells such as a row.
use serde::{Deserialize, Serialize};

use crate::error::InputError;
use crate::fel::EventQueue;
use crate::flight::Flight;
use crate::observe::{Contact, Observer};
use crate::particles::Particle;
use crate::prediction::linear_exit_time;
use crate::simulation::Simulation;
use crate::stats::mean_stderr;
use crate::vec2::{Tensor2, Vec2};
use crate::walls::Side;
use derive_more::{Add, AddAssign};
use std::ops::Range;

mod block;
pub use block::*;

/// Mass and area of a disk's species, and its share of the stepped potential energy.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
struct Body {
    mass: f64,
    area: f64,
    share: f64,
}

/// The observation mesh: an [`Observer`] that accumulates the current block.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Mesh<F: Flight> {
    flight: F,
    bodies: Vec<Body>,
    /// Each disk's share of the stepped potential energy (half of each of its pair energies).
    shares: Vec<f64>,
    /// The mesh cell each disk is in, followed logically along its flights.
    home: Vec<[usize; 2]>,
    current: Block,
    start: f64,
    blocks: Vec<Block>,
}

impl<F: Flight> Mesh<F> {
    /// A mesh of `cells[0] × cells[1]` over the box of `sim`, starting to measure now (the disks are
    /// brought to the present first). Run the relaxation phase before this.
    pub fn new<Q: EventQueue>(
        cells: [usize; 2],
        sim: &mut Simulation<F, Q>,
    ) -> Result<Self, InputError> {
        for (name, m) in ["mesh cells along x", "mesh cells along y"]
            .iter()
            .zip(cells)
        {
            if m == 0 || m > 1 << 20 {
                return Err(InputError::range(name, m as f64, "1 to 2^20"));
            }
        }
        let walls = sim.walls();
        let grid = Grid {
            cells,
            size: sim.box_size(),
            periodic: [walls.periodic_axis(0), walls.periodic_axis(1)],
        };
        sim.sync(&mut ());
        let bodies = sim
            .species()
            .iter()
            .map(|s| Body {
                mass: s.mass,
                area: std::f64::consts::FRAC_PI_4 * s.sigma * s.sigma,
                share: 0.0,
            })
            .collect();
        let home = (0..sim.len())
            .map(|i| grid.cell_of(sim.state(i).0))
            .collect();
        Ok(Mesh {
            flight: sim.flight(),
            bodies,
            shares: sim.well_energy_shares(),
            home,
            current: Block::empty(grid),
            start: sim.time(),
            blocks: Vec::new(),
        })
    }

    /// The shape of the mesh.
    pub fn grid(&self) -> Grid {
        self.current.grid
    }

    /// Closes the current block at the present time of `sim` (bringing every disk to the present, so
    /// the integrals are complete) and starts the next.
    pub fn close_block<Q: EventQueue>(&mut self, sim: &mut Simulation<F, Q>) {
        sim.sync(self);
        let now = sim.time();
        let grid = self.current.grid;
        let mut block = std::mem::replace(&mut self.current, Block::empty(grid));
        block.duration = now - self.start;
        self.start = now;
        self.blocks.push(block);
    }

    /// The closed blocks.
    pub fn blocks(&self) -> &[Block] {
        &self.blocks
    }

    /// Adds the flight of a disk of `body` with velocity `v0` at flight time 0, over [t0, t1], to `cell`.
    #[inline]
    fn integrate(&mut self, cell: [usize; 2], body: Body, v0: Vec2, t0: f64, t1: f64) {
        let dt = t1 - t0;
        let s = &mut self.current.cells[self.current.grid.flat(cell)];
        s.time += dt;
        s.area += body.area * dt;
        s.mass += body.mass * dt;
        s.potential += body.share * dt;
        let mut add = |c: Vec2, w: f64| {
            let mw = body.mass * w;
            s.momentum += mw * c;
            s.stress += mw * Tensor2::outer(c, c);
            s.energy_flux += (0.5 * mw * c.norm2()) * c;
            s.potential_flux += (body.share * w) * c;
        };
        if self.flight.g() == 0.0 {
            add(v0, dt);
        } else {
            // two-point Gauss–Legendre: exact for the cubic ½ m c² c along a parabola
            let (mid, half) = (0.5 * (t0 + t1), 0.5 * dt / 3f64.sqrt());
            for t in [mid - half, mid + half] {
                add(self.flight.advance(Vec2::ZERO, v0, t).1, 0.5 * dt);
            }
        }
    }

    /// Books a crossing of the face of `cell` on its `upper` (or lower) side along `axis`, by a disk of
    /// `body` with velocity `c`, and returns the cell beyond (None at a non-periodic box edge).
    fn cross(
        &mut self,
        cell: [usize; 2],
        axis: usize,
        upper: bool,
        body: Body,
        c: Vec2,
    ) -> Option<[usize; 2]> {
        let g = self.current.grid;
        let m = g.cells[axis];
        let (line, next) = if upper {
            (
                cell[axis] + 1,
                (cell[axis] + 1 < m).then_some(cell[axis] + 1),
            )
        } else {
            (cell[axis], cell[axis].checked_sub(1))
        };
        let next = match next {
            Some(k) => k,
            None if g.periodic[axis] => {
                if upper {
                    0
                } else {
                    m - 1
                }
            }
            None => return None,
        };
        let line = if g.periodic[axis] { line % m } else { line };
        let sign = if upper { 1.0 } else { -1.0 };
        let f = &mut self.current.faces[axis][g.face(axis, line, cell[1 - axis])];
        f.crossings += sign;
        f.mass += sign * body.mass;
        f.momentum += (sign * body.mass) * c;
        f.energy += sign * 0.5 * body.mass * c.norm2();
        f.potential += sign * body.share;
        let mut beyond = cell;
        beyond[axis] = next;
        Some(beyond)
    }

    /// Books the collisional exchange of `c` on the faces normal to `axis` that the segment between the
    /// two centres crosses.
    fn book_exchange(&mut self, c: &Contact, axis: usize) {
        let g = self.current.grid;
        let (ri, rj) = (c.ri, c.ri - c.r);
        let (a, b) = (rj.get(axis), ri.get(axis));
        if a == b {
            return;
        }
        // the disk on the positive side of a line receives (dp, de) if it is i; a step's potential
        // energy du is shared by the two, so the energy handed across is de + du/2 (or its opposite)
        let (dp, de) = if b > a {
            (c.dp, c.de + 0.5 * c.du)
        } else {
            (-c.dp, -c.de - 0.5 * c.du)
        };
        let h = g.h(axis);
        let (lo, hi) = (a.min(b), a.max(b));
        let m = g.cells[axis] as i64;
        for k in ((lo / h).floor() as i64 + 1)..=((hi / h).floor() as i64) {
            let line = if g.periodic[axis] {
                k.rem_euclid(m)
            } else if (1..m).contains(&k) {
                k
            } else {
                continue;
            };
            let s = (k as f64 * h - a) / (b - a);
            let other = 1 - axis;
            let at = rj.get(other) + s * (ri.get(other) - rj.get(other));
            let across = g.index(other, at);
            let f = &mut self.current.faces[axis][g.face(axis, line as usize, across)];
            f.coll_momentum += dp;
            f.coll_energy += de;
        }
    }
}

impl<F: Flight> Observer for Mesh<F> {
    fn flight(&mut self, i: usize, p: &Particle, dt: f64) {
        let body = Body {
            share: self.shares[i],
            ..self.bodies[p.species as usize]
        };
        let g = self.current.grid;
        let mut cell = self.home[i];
        let (mut r0, v0) = (g.image_near(p.r, cell), p.v);
        let mut t = 0.0;
        loop {
            let (r, v) = self.flight.advance(r0, v0, t);
            let (h0, h1) = (g.h(0), g.h(1));
            let (x0, y0) = (cell[0] as f64 * h0, cell[1] as f64 * h1);
            let ex = linear_exit_time(r.x, v.x, x0, x0 + h0).map(|(t, up)| (t, 0, up));
            let ey = self
                .flight
                .exit_time_y(r.y, v.y, y0, y0 + h1)
                .map(|(t, up)| (t, 1, up));
            let exit = match (ex, ey) {
                (Some(a), Some(b)) => Some(if a.0 <= b.0 { a } else { b }),
                (a, b) => a.or(b),
            };
            match exit {
                Some((te, axis, upper)) if t + te < dt => {
                    self.integrate(cell, body, v0, t, t + te);
                    t += te;
                    let c = self.flight.advance(r0, v0, t).1;
                    match self.cross(cell, axis, upper, body, c) {
                        Some(next) => {
                            // through a periodic edge: follow the disk into the image it enters
                            let last = g.cells[axis] - 1;
                            if upper && cell[axis] == last {
                                *r0.get_mut(axis) -= g.size[axis];
                            } else if !upper && cell[axis] == 0 {
                                *r0.get_mut(axis) += g.size[axis];
                            }
                            cell = next;
                        }
                        None => {
                            // a box edge that is a wall: only round-off gets a centre there
                            self.integrate(cell, body, v0, t, dt);
                            break;
                        }
                    }
                }
                _ => {
                    self.integrate(cell, body, v0, t, dt);
                    break;
                }
            }
        }
        self.home[i] = cell;
    }

    fn collision(&mut self, c: &Contact) {
        self.book_exchange(c, 0);
        self.book_exchange(c, 1);
        // a step crossed: the pair's energy changes, shared equally
        self.shares[c.i] += 0.5 * c.du;
        self.shares[c.j] += 0.5 * c.du;
    }

    fn wall(&mut self, _i: usize, p: &Particle, side: Side, dp: Vec2, de: f64) {
        let along = 1 - side.axis();
        let k = self.current.grid.index(along, p.r.get(along));
        self.current.walls[side as usize][k] += WallSums {
            hits: 1.0,
            momentum: dp,
            energy: de,
        };
    }
}
