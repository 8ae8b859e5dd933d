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

/// Time integrals over one mesh cell of sums over the particles in it (per unit time and area once
/// divided by the block's duration and the cell's area).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, Add)]
pub struct CellSums {
    /// ∫ N dt: particle-time.
    pub time: f64,
    /// ∫ Σ πσ²/4 dt: area-time.
    pub area: f64,
    /// ∫ Σ m dt.
    pub mass: f64,
    /// ∫ Σ m c dt.
    pub momentum: Vec2,
    /// ∫ Σ m c⊗c dt.
    pub stress: Tensor2,
    /// ∫ Σ ½ m c² c dt.
    pub energy_flux: Vec2,
    /// ∫ Σ uᵢ dt, with uᵢ each disk's share (half of each pair energy) of the stepped potentials.
    pub potential: f64,
    /// ∫ Σ uᵢ c dt.
    pub potential_flux: Vec2,
}

/// What went across one mesh face in the positive direction (+x for a vertical face, +y for a
/// horizontal one) during a block; what went the other way counts negative.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, Add)]
pub struct FaceSums {
    /// Net number of crossings.
    pub crossings: f64,
    /// Net mass carried across.
    pub mass: f64,
    /// Momentum carried across by crossings: Σ ± m c (its normal component is Σ m |c_n|).
    pub momentum: Vec2,
    /// Kinetic energy carried across by crossings: Σ ± ½ m c².
    pub energy: f64,
    /// Potential energy carried across by crossings: Σ ± uᵢ (the disk's share of its bonds).
    pub potential: f64,
    /// Momentum handed across in collisions (received by the disk on the positive side).
    pub coll_momentum: Vec2,
    /// Energy handed across in collisions.
    pub coll_energy: f64,
}

impl FaceSums {
    /// Every sum multiplied by `f` (e.g. 1/(τ L) for fluxes per unit time and length).
    pub fn scaled(self, f: f64) -> FaceSums {
        FaceSums {
            crossings: f * self.crossings,
            mass: f * self.mass,
            momentum: f * self.momentum,
            energy: f * self.energy,
            potential: f * self.potential,
            coll_momentum: f * self.coll_momentum,
            coll_energy: f * self.coll_energy,
        }
    }

    /// Total momentum across: kinetic plus collisional.
    pub fn total_momentum(&self) -> Vec2 {
        self.momentum + self.coll_momentum
    }

    /// Total energy across: kinetic, potential (carried by bound disks) and collisional.
    pub fn total_energy(&self) -> f64 {
        self.energy + self.potential + self.coll_energy
    }
}

/// What one segment of a box wall exchanged with the disks during a block (given to the disks).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, Add, AddAssign)]
pub struct WallSums {
    /// Number of hits.
    pub hits: f64,
    /// Momentum given to the disks.
    pub momentum: Vec2,
    /// Kinetic energy given to the disks.
    pub energy: f64,
}

/// The local hydrodynamic fields of a cell or a region of cells, averaged over a block (notes §2.3,
/// Table 3). Tensors follow the convention P_ij = flux in direction i of j-momentum.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Fields {
    /// Number density n (disks per unit area).
    pub number_density: f64,
    /// Area density: fraction of the area covered by disks (eq 2).
    pub area_density: f64,
    /// Mass density ρ.
    pub mass_density: f64,
    /// Flow velocity v = ⟨Σ m c⟩ / ⟨Σ m⟩.
    pub velocity: Vec2,
    /// Temperature in the co-moving frame, m⟨C²⟩/d with C = c − v (eqs 24, 26).
    pub temperature: f64,
    /// Kinetic pressure tensor ⟨Σ m C⊗C⟩ / A.
    pub kinetic_pressure: Tensor2,
    /// Collisional pressure tensor: momentum handed across the cell's faces per unit time and length,
    /// averaged over the two opposite faces.
    pub collisional_pressure: Tensor2,
    /// Kinetic heat flux ⟨Σ ½ m C² C⟩ / A.
    pub kinetic_heat_flux: Vec2,
    /// Collisional heat flux: energy handed across the faces per unit time and length, less the work
    /// of the collisional stress carried by the flow (P_coll·v).
    pub collisional_heat_flux: Vec2,
    /// Potential energy density of the stepped potentials (each pair's energy shared by its disks).
    pub potential_energy_density: f64,
    /// Potential energy carried by the peculiar velocities, ⟨Σ uᵢ Cᵢ⟩/A (q_φ1 of eq 78).
    pub potential_heat_flux: Vec2,
}

impl Fields {
    /// Full pressure tensor P = P_K + P_coll.
    pub fn pressure_tensor(&self) -> Tensor2 {
        self.kinetic_pressure + self.collisional_pressure
    }

    /// Hydrostatic pressure: half the trace of the full pressure tensor.
    pub fn pressure(&self) -> f64 {
        0.5 * self.pressure_tensor().trace()
    }

    /// Full heat flux q = q_K + q_coll + q_φ1.
    pub fn heat_flux(&self) -> Vec2 {
        self.kinetic_heat_flux + self.collisional_heat_flux + self.potential_heat_flux
    }
}

/// The shape of the mesh: cells per axis over an `lx × ly` box, and which axes are periodic.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Grid {
    /// Number of mesh cells along x and y.
    pub cells: [usize; 2],
    /// Box lengths.
    pub size: [f64; 2],
    /// Whether each axis is periodic.
    pub periodic: [bool; 2],
}

impl Grid {
    /// Side of a mesh cell along `axis`.
    pub fn h(&self, axis: usize) -> f64 {
        self.size[axis] / self.cells[axis] as f64
    }

    /// Area of one mesh cell.
    pub fn cell_area(&self) -> f64 {
        self.h(0) * self.h(1)
    }

    /// Centre of mesh cell `c` along `axis`.
    pub fn centre(&self, axis: usize, c: usize) -> f64 {
        (c as f64 + 0.5) * self.h(axis)
    }

    /// Index of the cell holding coordinate `x` along `axis` (periodic axes wrap; others clamp).
    fn index(&self, axis: usize, x: f64) -> usize {
        let m = self.cells[axis] as i64;
        let k = (x / self.h(axis)).floor() as i64;
        if self.periodic[axis] {
            k.rem_euclid(m) as usize
        } else {
            k.clamp(0, m - 1) as usize
        }
    }

    fn cell_of(&self, r: Vec2) -> [usize; 2] {
        [self.index(0, r.x), self.index(1, r.y)]
    }

    fn flat(&self, c: [usize; 2]) -> usize {
        c[1] * self.cells[0] + c[0]
    }

    /// Flat index of a face normal to `axis` at line `k` (0..=M along the axis), at `across` along
    /// the other axis.
    fn face(&self, axis: usize, k: usize, across: usize) -> usize {
        k * self.cells[1 - axis] + across
    }

    /// The image of `r` nearest to the centre of cell `c` (periodic axes).
    fn image_near(&self, mut r: Vec2, c: [usize; 2]) -> Vec2 {
        for (a, &ca) in c.iter().enumerate() {
            if self.periodic[a] {
                let d = r.get(a) - self.centre(a, ca);
                *r.get_mut(a) -= self.size[a] * (d / self.size[a]).round();
            }
        }
        r
    }
}

/// The sums of one block of the measurement, and its duration.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Block {
    /// Shape of the mesh.
    pub grid: Grid,
    /// Duration τ of the block.
    pub duration: f64,
    /// Per cell, row-major from the bottom left.
    pub cells: Vec<CellSums>,
    /// Faces normal to x (index k·M_Y + row, k = 0..=M_X) and normal to y (k·M_X + column).
    pub faces: [Vec<FaceSums>; 2],
    /// Per wall (indexed by [`Side`]), per segment along it.
    pub walls: [Vec<WallSums>; 4],
}

impl Block {
    fn empty(grid: Grid) -> Self {
        let [mx, my] = grid.cells;
        Block {
            grid,
            duration: 0.0,
            cells: vec![CellSums::default(); mx * my],
            faces: [
                vec![FaceSums::default(); (mx + 1) * my],
                vec![FaceSums::default(); mx * (my + 1)],
            ],
            walls: [
                vec![WallSums::default(); my],
                vec![WallSums::default(); my],
                vec![WallSums::default(); mx],
                vec![WallSums::default(); mx],
            ],
        }
    }

    /// Face sums of the face normal to `axis` at line `k`, across-index `c` (periodic lines fold, so
    /// line M is line 0).
    fn face(&self, axis: usize, k: usize, c: usize) -> FaceSums {
        let k = if self.grid.periodic[axis] {
            k % self.grid.cells[axis]
        } else {
            k
        };
        self.faces[axis][self.grid.face(axis, k, c)]
    }

    /// The fields averaged over the rectangle of cells `xs × ys` (one cell, a row, a column, the box).
    pub fn region(&self, xs: Range<usize>, ys: Range<usize>) -> Fields {
        let g = &self.grid;
        let (hx, hy) = (g.h(0), g.h(1));
        let mut c = CellSums::default();
        let mut across = [FaceSums::default(); 2];
        let mut count = 0usize;
        for iy in ys.clone() {
            for ix in xs.clone() {
                c = c + self.cells[g.flat([ix, iy])];
                across[0] = across[0] + self.face(0, ix, iy) + self.face(0, ix + 1, iy);
                across[1] = across[1] + self.face(1, iy, ix) + self.face(1, iy + 1, ix);
                count += 1;
            }
        }
        let area = count as f64 * hx * hy;
        let per = 1.0 / (self.duration * area);
        let u = if c.mass > 0.0 {
            (1.0 / c.mass) * c.momentum
        } else {
            Vec2::ZERO
        };
        // co-moving moments: Σ m C⊗C = M2 − M1⊗u, Σ ½mC²C = M3 − ½ tr(M2) u − M2·u + M0 u² u
        let comoving = c.stress - Tensor2::outer(c.momentum, u);
        let q_k = c.energy_flux - (0.5 * c.stress.trace()) * u - c.stress.dot(u)
            + (c.mass * u.norm2()) * u;
        // each face carries half its sums to each of the two cells it borders
        let (fx, fy) = (0.5 * hx * per, 0.5 * hy * per);
        let p_coll = Tensor2 {
            xx: fx * across[0].coll_momentum.x,
            xy: fx * across[0].coll_momentum.y,
            yx: fy * across[1].coll_momentum.x,
            yy: fy * across[1].coll_momentum.y,
        };
        let j_coll = Vec2::new(fx * across[0].coll_energy, fy * across[1].coll_energy);
        Fields {
            number_density: c.time * per,
            area_density: c.area * per,
            mass_density: c.mass * per,
            velocity: u,
            temperature: if c.time > 0.0 {
                comoving.trace() / (2.0 * c.time)
            } else {
                0.0
            },
            kinetic_pressure: per * comoving,
            collisional_pressure: p_coll,
            kinetic_heat_flux: per * q_k,
            collisional_heat_flux: j_coll - p_coll.dot(u),
            potential_energy_density: c.potential * per,
            potential_heat_flux: per * (c.potential_flux - c.potential * u),
        }
    }

    /// Fields of one cell.
    pub fn cell(&self, ix: usize, iy: usize) -> Fields {
        self.region(ix..ix + 1, iy..iy + 1)
    }

    /// Fields of row `iy`, averaged over x (for scenes invariant along x).
    pub fn row(&self, iy: usize) -> Fields {
        self.region(0..self.grid.cells[0], iy..iy + 1)
    }

    /// Fields of column `ix`, averaged over y.
    pub fn column(&self, ix: usize) -> Fields {
        self.region(ix..ix + 1, 0..self.grid.cells[1])
    }

    /// What crossed the whole mesh line `k` normal to `axis` (k = 0..=M along it), per unit time and
    /// length of the line: the momentum and energy flux densities through it.
    pub fn line_flux(&self, axis: usize, k: usize) -> FaceSums {
        let n = self.grid.cells[1 - axis];
        let sum = (0..n).fold(FaceSums::default(), |s, c| s + self.face(axis, k, c));
        sum.scaled(1.0 / (self.duration * self.grid.size[1 - axis]))
    }

    /// What the wall on `side` gave the disks, per unit time and length of wall.
    pub fn wall_flux(&self, side: Side) -> WallSums {
        let along = self.grid.size[1 - side.axis()];
        let sum = self.walls[side as usize]
            .iter()
            .fold(WallSums::default(), |s, &w| s + w);
        let f = 1.0 / (self.duration * along);
        WallSums {
            hits: f * sum.hits,
            momentum: f * sum.momentum,
            energy: f * sum.energy,
        }
    }
}

/// Mean over blocks of any quantity computed from a block, with the standard error from the spread of
/// the block values (blocks long enough to be nearly independent).
pub fn over_blocks(blocks: &[Block], f: impl Fn(&Block) -> f64) -> (f64, Option<f64>) {
    let values: Vec<f64> = blocks.iter().map(f).collect();
    mean_stderr(&values)
}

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
            .map(|i| grid.cell_of(sim.particle(i).r))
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
