//! What the studies of stationary non-equilibrium states share (conduction, thermal slip,
//! convection): how long to run them, from the physics, and the measured phase on the observation
//! mesh, a block at a time.
//!
//! Run lengths are set in units of the slowest thermal relaxation time of the box,
//! τ = L²/(π²κ) with κ = k/(n c_p) (Enskog's k, eq 67): the e-folding time of the gravest
//! temperature mode between two walls held at fixed temperatures, L apart. The conduction chapter of
//! the book measures it.

use crate::checkpoint::Resumable;
use engine::mesh::{Block, Mesh};
use engine::{EventQueue, Flight, Free, InputError, Simulation, theory};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::time::Instant;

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

/// One initial condition of a stationary study without gravity on its way: relaxing in block-long
/// chunks, then measured in `blocks` blocks of `per_block` collisions on a square mesh of
/// `mesh_cells` per side. It advances a chunk at a time and can be saved in between
/// ([`Resumable`]).
#[derive(Serialize, Deserialize)]
pub struct MeshRun {
    /// The simulation.
    pub sim: Simulation,
    relax: u64,
    relaxed: u64,
    mesh_cells: usize,
    blocks: usize,
    per_block: u64,
    /// The mesh, laid at the first measured block.
    pub mesh: Option<Mesh<Free>>,
    /// CPU seconds spent on this run, its setup included.
    pub seconds: f64,
}

impl MeshRun {
    /// A run of `sim` that relaxes for `relax` collisions, then measures; `setup` is the CPU time
    /// spent building `sim`.
    pub fn new(
        sim: Simulation,
        relax: u64,
        mesh_cells: usize,
        blocks: usize,
        per_block: u64,
        setup: f64,
    ) -> Self {
        MeshRun {
            sim,
            relax,
            relaxed: 0,
            mesh_cells,
            blocks,
            per_block,
            mesh: None,
            seconds: setup,
        }
    }

    /// The blocks measured so far.
    pub fn blocks(&self) -> &[Block] {
        self.mesh.as_ref().map_or(&[], |m| m.blocks())
    }
}

impl Resumable for MeshRun {
    fn advance(&mut self) -> bool {
        let clock = Instant::now();
        let sim = &mut self.sim;
        if self.relaxed < self.relax {
            let chunk = self.per_block.min(self.relax - self.relaxed);
            sim.run_collisions(chunk, &mut ());
            self.relaxed += chunk;
        } else {
            let cells = [self.mesh_cells; 2];
            if !crate::exit_on_input_error(measure_block(
                sim,
                &mut self.mesh,
                cells,
                self.blocks,
                self.per_block,
            )) {
                return false;
            }
        }
        self.seconds += clock.elapsed().as_secs_f64();
        true
    }

    fn collisions(&self) -> (u64, u64) {
        let measured = self.blocks().len() as u64 * self.per_block;
        (
            self.relaxed + measured,
            self.relax + self.blocks as u64 * self.per_block,
        )
    }

    fn progress(&self) -> String {
        format!(
            "{} of {} relaxation collisions, {} of {} blocks",
            self.relaxed,
            self.relax,
            self.blocks().len(),
            self.blocks
        )
    }
}

/// One stage of a stationary study, pooled over its initial conditions: every block, the summed
/// event counters and CPU seconds.
#[derive(Serialize, Deserialize)]
pub struct Stage {
    /// The blocks of every run, run after run.
    pub blocks: Vec<Block>,
    /// Events of every run, relaxation included.
    pub counters: engine::Counters,
    /// CPU seconds of every run.
    pub seconds: f64,
}

impl Stage {
    /// Pools finished runs.
    pub fn pool(runs: &[MeshRun]) -> Self {
        Stage {
            blocks: runs.iter().flat_map(|r| r.blocks().to_vec()).collect(),
            counters: runs
                .iter()
                .fold(engine::Counters::default(), |a, r| a + r.sim.counters()),
            seconds: runs.iter().map(|r| r.seconds).sum(),
        }
    }
}

/// Checks the flags that schedule a stationary study: `runs` initial conditions of `blocks` blocks
/// each, relaxing for `relax` and measuring for `measure` relaxation times, or for `collisions`.
pub fn check_schedule(
    runs: usize,
    blocks: usize,
    relax: f64,
    measure: f64,
    collisions: Option<u64>,
) -> Result<(), InputError> {
    if !(1..=256).contains(&runs) {
        return Err(InputError::range("runs", runs, "1 … 256"));
    }
    if !(2..=1000).contains(&blocks) {
        return Err(InputError::range("blocks", blocks, "2 … 1000"));
    }
    if !(0.0..=1e4).contains(&relax) {
        return Err(InputError::range(
            "relax",
            relax,
            "0 … 10000 relaxation times",
        ));
    }
    if !(measure > 0.0 && measure <= 1e5) {
        return Err(InputError::range(
            "measure",
            measure,
            "0 < x ≤ 100000 relaxation times",
        ));
    }
    if collisions == Some(0) {
        return Err(InputError::range("collisions", 0, "≥ 1"));
    }
    Ok(())
}
