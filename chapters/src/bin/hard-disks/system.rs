//! The gas of Problem 1.4: its parameters, what is measured during a block (the speed histogram and
//! the collisional virial), and the run in blocks, resumable from a checkpoint.
use super::*;

/// Validated parameters of one run.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Params {
    pub(crate) n: DiskCount,
    pub(crate) collisions: u64,
    pub(crate) relax: u64,
    pub(crate) blocks: usize,
    pub(crate) seed: u64,
}

impl Params {
    pub(crate) fn from(args: &Args) -> Result<Self, InputError> {
        let (n, default_collisions) = match (args.common.quick, args.sweep) {
            (false, false) => (args.n, 60_000_000),
            (false, true) => (args.n, 4_000_000),
            (true, false) => (args.n.at_most(2_000), 1_000_000),
            (true, true) => (args.n.at_most(1_000), 200_000),
        };
        if n.get() < 2 {
            return Err(InputError::range("n", n, "n ≥ 2"));
        }
        if !(2..=10_000).contains(&args.blocks) {
            return Err(InputError::range("blocks", args.blocks, "2 … 10000"));
        }
        let collisions = args.collisions.unwrap_or(default_collisions);
        if collisions < args.blocks as u64 * 100 {
            return Err(InputError::range(
                "collisions",
                collisions,
                format!("≥ 100 × blocks = {}", 100 * args.blocks),
            ));
        }
        if args.relax > 1_000_000 {
            return Err(InputError::range(
                "relax",
                args.relax,
                "0 … 1000000 collisions per disk",
            ));
        }
        Ok(Params {
            n,
            collisions,
            relax: args.relax,
            blocks: args.blocks,
            seed: args.common.seed,
        })
    }
}

/// What the measurement observes: the speed histogram and the time integral of the speed.
pub(crate) struct Measure {
    pub(crate) speeds: SpeedHistogram,
    pub(crate) speed_time: f64,
}

impl Observer for Measure {
    fn flight(&mut self, i: usize, p: &Particle, dt: f64) {
        self.speeds.flight(i, p, dt);
        self.speed_time += p.v.norm() * dt;
    }
}

pub(crate) const SPEED_BINS: usize = 100;

pub(crate) const SPEED_WIDTH: f64 = 0.05;

/// Block results of one state.
pub(crate) struct State {
    pub(crate) n: usize,
    pub(crate) density: f64,
    pub(crate) temperature: f64,
    pub(crate) z: Vec<f64>,
    pub(crate) nu: Vec<f64>,
    pub(crate) v_th: Vec<f64>,
    pub(crate) speed_density: Vec<Vec<f64>>,
    pub(crate) counters: Counters,
    pub(crate) simulated_time: f64,
    pub(crate) seconds: f64,
    pub(crate) measured_collisions: u64,
    pub(crate) bytes_per_particle: f64,
    pub(crate) closest_contact: f64,
}

/// A run of one state between blocks: the simulation and what the blocks so far measured. This is
/// what `--checkpoint` saves and `--resume` continues.
#[derive(Serialize, Deserialize)]
pub(crate) struct Run {
    pub(crate) n: DiskCount,
    pub(crate) density: f64,
    pub(crate) seed: u64,
    pub(crate) relax: u64,
    pub(crate) per_block: u64,
    /// Blocks to measure in all.
    pub(crate) target: usize,
    pub(crate) sim: Simulation,
    pub(crate) temperature: f64,
    pub(crate) z: Vec<f64>,
    pub(crate) nu: Vec<f64>,
    pub(crate) v_th: Vec<f64>,
    pub(crate) speed_density: Vec<Vec<f64>>,
    pub(crate) c0: Counters,
    pub(crate) t_start: f64,
    /// Wall-clock seconds spent measuring, over every session of the run.
    pub(crate) seconds: f64,
}

impl Run {
    /// Builds the periodic box at `density` and relaxes it.
    pub(crate) fn start(density: AreaDensity, p: Params) -> Result<Run, InputError> {
        let (scene, disks) = init::periodic_lattice_gas(p.n, density, p.seed)?;
        let mut sim: Simulation = Simulation::new(&scene, &disks, Free, p.seed)?;
        sim.run_collisions(p.relax * p.n.get() as u64, &mut ());
        Ok(Run {
            n: p.n,
            density: density.get(),
            seed: p.seed,
            relax: p.relax,
            per_block: p.collisions / p.blocks as u64,
            target: p.blocks,
            temperature: sim.temperature(), // constant: elastic collisions in a periodic box
            c0: sim.counters(),
            t_start: sim.time(),
            sim,
            z: vec![],
            nu: vec![],
            v_th: vec![],
            speed_density: vec![],
            seconds: 0.0,
        })
    }

    // ANCHOR: run_state
    /// Measures one block of `per_block` collisions.
    pub(crate) fn block(&mut self) {
        let start = Instant::now();
        let sim = &mut self.sim;
        let n = self.n.get() as f64;
        let mut m = Measure {
            speeds: SpeedHistogram::new(SPEED_BINS, SPEED_WIDTH),
            speed_time: 0.0,
        };
        sim.sync(&mut ()); // flights before the block belong to no block
        let (collisions0, virial0, t0) = (sim.counters().collisions, sim.virial(), sim.time());
        sim.run_collisions(self.per_block, &mut m);
        sim.sync(&mut m);
        let tau = sim.time() - t0;
        // p A = N k_B T + virial/(d τ), d = 2
        self.z
            .push(1.0 + (sim.virial() - virial0) / (2.0 * n * self.temperature * tau));
        self.nu
            .push(2.0 * (sim.counters().collisions - collisions0) as f64 / (n * tau));
        self.v_th.push(m.speed_time / (n * tau));
        self.speed_density.push(m.speeds.density());
        self.seconds += start.elapsed().as_secs_f64();
    }
    // ANCHOR_END: run_state

    pub(crate) fn blocks_done(&self) -> usize {
        self.z.len()
    }

    pub(crate) fn finish(self) -> State {
        let counters = self.sim.counters() - self.c0;
        State {
            n: self.n.get(),
            density: self.density,
            temperature: self.temperature,
            simulated_time: self.sim.time() - self.t_start,
            bytes_per_particle: self.sim.bytes_per_particle(),
            closest_contact: self.sim.closest_contact(),
            z: self.z,
            nu: self.nu,
            v_th: self.v_th,
            speed_density: self.speed_density,
            counters,
            seconds: self.seconds,
            measured_collisions: counters.collisions,
        }
    }
}

impl checkpoint::Resumable for Run {
    fn advance(&mut self) -> bool {
        if self.blocks_done() >= self.target {
            return false;
        }
        self.block();
        true
    }
    fn progress(&self) -> String {
        format!("{} of {} blocks", self.blocks_done(), self.target)
    }
    fn collisions(&self) -> (u64, u64) {
        (
            self.blocks_done() as u64 * self.per_block,
            self.target as u64 * self.per_block,
        )
    }
}

/// Builds, relaxes and measures one state in `p.blocks` blocks.
pub(crate) fn run_state(density: f64, p: Params) -> Result<State, InputError> {
    let mut run = Run::start(AreaDensity::new(density)?, p)?;
    while checkpoint::Resumable::advance(&mut run) {}
    Ok(run.finish())
}
