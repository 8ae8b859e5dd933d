//! What a block of the mesh holds (per cell, per face, per wall segment), and the local fields it
//! gives for a cell or any rectangle of cells.
use super::*;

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
    pub(crate) fn index(&self, axis: usize, x: f64) -> usize {
        let m = self.cells[axis] as i64;
        let k = (x / self.h(axis)).floor() as i64;
        if self.periodic[axis] {
            k.rem_euclid(m) as usize
        } else {
            k.clamp(0, m - 1) as usize
        }
    }

    pub(crate) fn cell_of(&self, r: Vec2) -> [usize; 2] {
        [self.index(0, r.x), self.index(1, r.y)]
    }

    pub(crate) fn flat(&self, c: [usize; 2]) -> usize {
        c[1] * self.cells[0] + c[0]
    }

    /// Flat index of a face normal to `axis` at line `k` (0..=M along the axis), at `across` along
    /// the other axis.
    pub(crate) fn face(&self, axis: usize, k: usize, across: usize) -> usize {
        k * self.cells[1 - axis] + across
    }

    /// The image of `r` nearest to the centre of cell `c` (periodic axes).
    pub(crate) fn image_near(&self, mut r: Vec2, c: [usize; 2]) -> Vec2 {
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
    pub(crate) fn empty(grid: Grid) -> Self {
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
    pub(crate) fn face(&self, axis: usize, k: usize, c: usize) -> FaceSums {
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
