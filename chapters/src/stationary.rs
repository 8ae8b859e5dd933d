//! What the studies of stationary non-equilibrium states share (conduction, thermal slip,
//! convection): how long to run them, from the physics, and the measured phase on the observation
//! mesh, a block at a time.
//!
//! Run lengths are set in units of the slowest thermal relaxation time of the box,
//! τ = L²/(π²κ) with κ = k/(n c_p) (Enskog's k, eq 67): the e-folding time of the gravest
//! temperature mode between two walls held at fixed temperatures, L apart. The conduction chapter of
//! the book measures it.

use engine::mesh::{Block, Mesh};
use engine::{EventQueue, Flight, InputError, Simulation, theory};
use std::f64::consts::PI;

/// The slowest thermal relaxation time τ = L²/(π²κ) of a gas at area density `rho` and temperature
/// `t` between walls `l` apart (σ = m = k_B = 1).
pub fn thermal_relaxation_time(l: f64, rho: f64, t: f64) -> f64 {
    l * l / (PI * PI * theory::thermal_diffusivity(rho, t))
}

/// Disk–disk collisions that `n` disks at area density `rho` and temperature `t` undergo in a time
/// `time`: N ν time/2, with Enskog's collision frequency ν (Table 4).
pub fn collisions_in(n: usize, rho: f64, t: f64, time: f64) -> u64 {
    let chi = theory::chi_henderson(rho);
    let nu = theory::collision_frequency(rho, chi, 1.0, t, 1.0);
    (0.5 * n as f64 * nu * time).ceil() as u64
}

/// One step of a measurement on the observation mesh: the mesh is laid over the box at the first
/// step (bringing the disks to the present), then each step runs and closes one block of
/// `per_block` collisions. False, doing nothing, once `blocks` blocks are closed.
pub fn measure_block<F: Flight, Q: EventQueue>(
    sim: &mut Simulation<F, Q>,
    mesh: &mut Option<Mesh<F>>,
    cells: [usize; 2],
    blocks: usize,
    per_block: u64,
) -> Result<bool, InputError> {
    if mesh.is_none() {
        *mesh = Some(Mesh::new(cells, sim)?);
    }
    let m = mesh.as_mut().expect("laid above");
    if m.blocks().len() >= blocks {
        return Ok(false);
    }
    sim.run_collisions(per_block, m);
    m.close_block(sim);
    Ok(true)
}

/// Mean and standard error of `f` over the blocks (NaN for the error of a single block).
pub fn over(blocks: &[Block], f: impl Fn(&Block) -> f64) -> (f64, f64) {
    let (m, s) = engine::mesh::over_blocks(blocks, f);
    (m, s.unwrap_or(f64::NAN))
}
