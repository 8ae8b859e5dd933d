//! What the studies of stationary non-equilibrium states share (conduction, thermal slip,
//! convection): how long to run them, from the physics, and the measured phase on the observation
//! mesh, a block at a time.
//!
//! Run lengths are set in units of the slowest thermal relaxation time of the box,
//! τ = L²/(π²κ) with κ = k/(n c_p) (Enskog's k, eq 67): the e-folding time of the gravest
//! temperature mode between two walls held at fixed temperatures, L apart. The conduction chapter of
//! the book measures it.

use crate::checkpoint::Resumable;
use crate::driver::{Common, Stages};
use engine::mesh::{Block, Mesh};
use engine::{
    AreaDensity, DiskCount, EventQueue, Flight, Free, InputError, Simulation, init, theory,
};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::time::Instant;

/// N unit disks (σ = m = k_B = 1) at area density ρ_A: the gas of a stationary study. As flags,
/// `--n` and `--density`, whose defaults the study sets ([`Study::DEFAULTS`]).
///
/// [`Study::DEFAULTS`]: crate::driver::Study::DEFAULTS
#[derive(clap::Args, Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Gas {
    /// Number of disks.
    #[arg(long)]
    pub n: DiskCount,
    /// Mean area density ρ̄_A = πNσ²/(4A) over the box.
    #[arg(long)]
    pub density: AreaDensity,
}

impl Gas {
    /// The gas of a run: a `--quick` run has at most `quick` disks.
    pub fn reduced(self, common: &Common, quick: usize) -> Gas {
        Gas {
            n: common.reduced(self.n, self.n.at_most(quick)),
            ..self
        }
    }

    /// Checks that the study's theory describes the gas: N within `disks`, and ρ_A at most
    /// `max_density` (`why` says why, in words, or is empty).
    pub fn check(
        &self,
        disks: std::ops::RangeInclusive<usize>,
        max_density: f64,
        why: &str,
    ) -> Result<(), InputError> {
        if !disks.contains(&self.n.get()) {
            return Err(InputError::range(
                "n",
                self.n,
                format!("{} … {}", disks.start(), disks.end()),
            ));
        }
        if self.density.get() > max_density {
            let why = if why.is_empty() {
                String::new()
            } else {
                format!(" ({why})")
            };
            return Err(InputError::range(
                "density",
                self.density,
                format!("0 < ρ_A ≤ {max_density}{why}"),
            ));
        }
        Ok(())
    }
}

/// A gas of N unit disks (σ = m = k_B = 1) at area density ρ_A in a square box between walls that
/// hold it near a mean temperature: what sets a stationary study's box, its mean free path and its
/// time scales. A study's state supplies N, ρ_A and the mean temperature; the rest follows.
pub trait SquareGas {
    /// The number of disks N and the area density ρ_A.
    fn gas(&self) -> Gas;
    /// The temperature at which the time scales are estimated (the mean of the walls').
    fn mean_temperature(&self) -> f64;

    /// The side L of the square box that holds N disks at ρ_A.
    fn side(&self) -> f64 {
        let gas = self.gas();
        init::square_box_side(gas.n, gas.density, 1.0)
    }
    /// The number density n = N/L² = 4ρ_A/π.
    fn number_density(&self) -> f64 {
        4.0 * self.gas().density.get() / PI
    }
    /// Enskog's mean free path ℓ (Table 4) with Henderson's χ (eq 5).
    fn mean_free_path(&self) -> f64 {
        let rho = self.gas().density.get();
        theory::mean_free_path(rho, theory::chi_henderson(rho), 1.0)
    }
    /// The slowest thermal relaxation time τ = L²/(π²κ) between walls L apart, κ = k/(n c_p) at
    /// the mean temperature.
    fn tau(&self) -> f64 {
        let l = self.side();
        l * l
            / (PI
                * PI
                * theory::thermal_diffusivity(self.gas().density.get(), self.mean_temperature()))
    }
    /// The disk–disk collisions in a time `time` at the mean state: N ν time/2, with Enskog's
    /// collision frequency ν (Table 4).
    fn collisions_in(&self, time: f64) -> u64 {
        let rho = self.gas().density.get();
        let chi = theory::chi_henderson(rho);
        let nu = theory::collision_frequency(rho, chi, 1.0, self.mean_temperature(), 1.0);
        (0.5 * self.gas().n.get() as f64 * nu * time).ceil() as u64
    }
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

/// A study's stationary states, measured one stage after another: each stage runs `runs`
/// independent initial conditions on the mesh and pools them into a [`Stage`]. The study says what
/// its stages are ([`StagePlan`]); [`Driver::run_stages`](crate::driver::Driver::run_stages) runs
/// them, saving them with the stages done so far.
#[derive(Serialize, Deserialize)]
pub struct MeshStages<P> {
    /// The study's states and their plans.
    pub states: P,
    /// Independent initial conditions per stage.
    pub runs: usize,
    /// The seed the stages' seeds derive from.
    pub seed: u64,
    /// The stages finished so far.
    pub done: Vec<Stage>,
}

/// What a study's stages are.
pub trait StagePlan {
    /// The `runs` initial conditions of the stage after `done`, their seeds derived from `seed`;
    /// `None` once every stage is done.
    fn next_stage(&self, done: &[Stage], runs: usize, seed: u64) -> Option<Vec<MeshRun>>;
}

impl<P> MeshStages<P> {
    /// No stage done yet.
    pub fn new(states: P, runs: usize, seed: u64) -> Self {
        MeshStages {
            states,
            runs,
            seed,
            done: Vec::new(),
        }
    }
}

impl<P: StagePlan + Serialize + DeserializeOwned> Stages for MeshStages<P> {
    type Run = MeshRun;
    fn next_runs(&self) -> Option<Vec<MeshRun>> {
        self.states.next_stage(&self.done, self.runs, self.seed)
    }
    fn record(&mut self, runs: Vec<MeshRun>) {
        self.done.push(Stage::pool(&runs));
    }
}

/// How long a stationary study runs, in units of its relaxation time τ: the flags that conduction,
/// thermal slip and Couette flow share. Each study sets their defaults ([`Study::DEFAULTS`]).
///
/// [`Study::DEFAULTS`]: crate::driver::Study::DEFAULTS
#[derive(clap::Args, Clone, Copy, Debug)]
pub struct Schedule {
    /// Relaxation before measuring, in units of the thermal relaxation time τ = L²/(π²κ).
    #[arg(long)]
    pub relax: f64,
    /// Measurement per initial condition, in units of τ.
    #[arg(long)]
    pub measure: f64,
    /// Collisions measured per initial condition (overrides --measure).
    #[arg(long)]
    pub collisions: Option<u64>,
    /// Independent initial conditions (run in parallel).
    #[arg(long)]
    pub runs: usize,
    /// Blocks per initial condition, for the error bars.
    #[arg(long)]
    pub blocks: usize,
}

impl Schedule {
    /// Checks every length; a study's error bars need at least `min_blocks` blocks.
    pub fn check(&self, min_blocks: usize) -> Result<(), InputError> {
        if !(1..=256).contains(&self.runs) {
            return Err(InputError::range("runs", self.runs, "1 … 256"));
        }
        if !(min_blocks..=1000).contains(&self.blocks) {
            return Err(InputError::range(
                "blocks",
                self.blocks,
                format!("{min_blocks} … 1000"),
            ));
        }
        if !(0.0..=1e4).contains(&self.relax) {
            return Err(InputError::range(
                "relax",
                self.relax,
                "0 … 10000 relaxation times",
            ));
        }
        if !(self.measure > 0.0 && self.measure <= 1e5) {
            return Err(InputError::range(
                "measure",
                self.measure,
                "0 < x ≤ 100000 relaxation times",
            ));
        }
        if self.collisions == Some(0) {
            return Err(InputError::range("collisions", 0, "≥ 1"));
        }
        Ok(())
    }

    /// The collisions of the relaxation and of the measurement of one state of `gas`. A `--quick`
    /// run passes `quick`, the caps in τ of its relaxation and its measurement.
    pub fn collisions(&self, gas: &impl SquareGas, quick: Option<(f64, f64)>) -> (u64, u64) {
        let (relax, measure) = match quick {
            Some((r, m)) => (self.relax.min(r), self.measure.min(m)),
            None => (self.relax, self.measure),
        };
        let tau = gas.tau();
        let measured = self
            .collisions
            .unwrap_or_else(|| gas.collisions_in(measure * tau));
        (gas.collisions_in(relax * tau), measured)
    }

    /// The plan of one state of `gas`: its relaxation, and its measurement cut into blocks.
    pub fn plan(&self, gas: &impl SquareGas, quick: Option<(f64, f64)>) -> Plan {
        let (relax, measured) = self.collisions(gas, quick);
        Plan {
            relax,
            blocks: self.blocks,
            per_block: measured.div_ceil(self.blocks as u64).max(1),
        }
    }
}

/// The independent initial conditions of one state: `runs` of them, seeded `seed`, `seed + 1`, ….
pub fn replicas<R>(runs: usize, seed: u64, run: impl Fn(u64) -> R) -> Vec<R> {
    (0..runs as u64).map(|r| run(seed + r)).collect()
}

/// How long a state runs, in collisions: a relaxation, then `blocks` blocks of `per_block`.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Plan {
    pub relax: u64,
    pub blocks: usize,
    pub per_block: u64,
}
