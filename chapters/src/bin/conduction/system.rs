//! The system of §4.1: its state, the scene it builds, and the run that relaxes it and measures it
//! in blocks, resumable from a checkpoint.
use super::*;

/// The thermal walls at the floor and the ceiling.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
pub(crate) enum Floors {
    /// The normal speed thermalised, the tangential velocity kept (`Wall::ThermalSlip`).
    #[default]
    Slip,
    /// Both components thermalised (`Wall::ThermalNonSlip`).
    NonSlip,
}

/// One macroscopic state: what the user controls.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub(crate) struct State {
    pub(crate) gas: Gas,
    pub(crate) fr: f64,
    pub(crate) ct: f64,
    pub(crate) walls: Floors,
}

pub(crate) const T_BOTTOM: f64 = 1.0;

impl State {
    pub(crate) fn t_top(&self) -> f64 {
        T_BOTTOM * (1.0 - self.ct)
    }
    pub(crate) fn delta_t(&self) -> f64 {
        T_BOTTOM * self.ct
    }
    pub(crate) fn g(&self) -> f64 {
        self.fr * self.delta_t() / self.side()
    }
    /// The floor or ceiling at temperature `t`.
    pub(crate) fn wall(&self, temperature: f64) -> Wall {
        match self.walls {
            Floors::Slip => Wall::ThermalSlip { temperature },
            Floors::NonSlip => Wall::ThermalNonSlip { temperature },
        }
    }
    /// The mean energy a wall hit exchanges, in units of k_B(T_wall − T_in): 1 for a slip wall (the
    /// flux-weighted normal motion), 3/2 for a non-slip one (the tangential motion's ½ besides).
    pub(crate) fn exchange_per_hit(&self) -> f64 {
        match self.walls {
            Floors::Slip => 1.0,
            Floors::NonSlip => 1.5,
        }
    }
    pub(crate) fn check(&self) -> Result<(), InputError> {
        self.gas.check(
            2..=1_000_000,
            0.6,
            "a fluid that gravity does not crystallise",
        )?;
        if !(self.ct > 0.0 && self.ct < 1.0) {
            return Err(InputError::range("ct", self.ct, "0 < C_t < 1"));
        }
        if !(self.fr >= 0.0 && self.fr <= 10.0) {
            return Err(InputError::range("fr", self.fr, "0 ≤ Fr ≤ 10"));
        }
        Ok(())
    }
}

impl SquareGas for State {
    fn gas(&self) -> Gas {
        self.gas
    }
    fn mean_temperature(&self) -> f64 {
        0.5 * (T_BOTTOM + self.t_top())
    }
}

/// What one initial condition produced.
pub(crate) struct Run {
    pub(crate) blocks: Vec<Block>,
    /// (time/τ, energy per disk, kinetic plus gravitational) during the relaxation.
    pub(crate) relaxation: Vec<(f64, f64)>,
    pub(crate) counters: Counters,
    pub(crate) seconds: f64,
}

pub(crate) fn build<F: Flight>(
    state: &State,
    flight: F,
    seed: u64,
) -> Result<Simulation<F>, InputError> {
    let l = state.side();
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    let r = init::positions(
        state.gas.n,
        [l, l],
        [false, false],
        1.0,
        init::Placement::Triangular,
        &mut rng,
    )?;
    let disks = init::disks_of_one_species(&r, 1.0, T_BOTTOM, &mut rng);
    let walls = Walls::new(
        Wall::Specular,
        Wall::Specular,
        state.wall(T_BOTTOM),
        state.wall(state.t_top()),
    );
    Simulation::new(&Scene::new(l, l, walls), &disks, flight, seed)
}

// ANCHOR: run
/// One initial condition on its way: relaxing (recording the relaxation curve), then measured in
/// blocks on the mesh. It advances a sample or a block at a time, and can be saved in between.
#[derive(Serialize, Deserialize)]
pub(crate) struct Progress<F: Flight> {
    pub(crate) sim: Simulation<F>,
    pub(crate) tau: f64,
    pub(crate) plan: Plan,
    pub(crate) mesh_cells: usize,
    /// (time/τ, energy per disk, kinetic plus gravitational) during the relaxation.
    pub(crate) relaxation: Vec<(f64, f64)>,
    pub(crate) mesh: Option<Mesh<F>>,
    pub(crate) seconds: f64,
}

/// Samples of the relaxation curve.
pub(crate) const RELAXATION_SAMPLES: usize = 200;

impl<F: Flight> Progress<F> {
    pub(crate) fn new(state: &State, plan: Plan, mesh_cells: usize, flight: F, seed: u64) -> Self {
        let mut sim = exit_on_input_error(build(state, flight, seed));
        let relaxation = vec![(0.0, Self::energy(&mut sim))];
        Progress {
            sim,
            tau: state.tau(),
            plan,
            mesh_cells,
            relaxation,
            mesh: None,
            seconds: 0.0,
        }
    }

    /// The heat content per disk: only the walls change it, so it relaxes with the thermal modes.
    pub(crate) fn energy(sim: &mut Simulation<F>) -> f64 {
        (sim.kinetic_energy() + sim.potential_energy()) / sim.len() as f64
    }

    pub(crate) fn advance(&mut self) -> bool {
        let clock = Instant::now();
        let sim = &mut self.sim;
        if self.relaxation.len() <= RELAXATION_SAMPLES {
            sim.run_collisions(self.plan.relax.div_ceil(RELAXATION_SAMPLES as u64), &mut ());
            let e = Self::energy(sim);
            self.relaxation.push((sim.time() / self.tau, e));
        } else {
            let cells = [self.mesh_cells; 2];
            let (blocks, per_block) = (self.plan.blocks, self.plan.per_block);
            if !exit_on_input_error(measure_block(sim, &mut self.mesh, cells, blocks, per_block)) {
                return false;
            }
        }
        self.seconds += clock.elapsed().as_secs_f64();
        true
    }

    pub(crate) fn finish(self) -> Run {
        Run {
            blocks: self.mesh.map(|m| m.blocks().to_vec()).unwrap_or_default(),
            relaxation: self.relaxation,
            counters: self.sim.counters(),
            seconds: self.seconds,
        }
    }
}
// ANCHOR_END: run

/// An initial condition under gravity, or without it (Fr = 0).
#[derive(Serialize, Deserialize)]
pub(crate) enum Initial {
    Free(Progress<Free>),
    Gravity(Progress<Gravity>),
}

impl Initial {
    pub(crate) fn new(state: &State, plan: Plan, mesh: usize, seed: u64) -> Self {
        let g = state.g();
        if g > 0.0 {
            Initial::Gravity(Progress::new(state, plan, mesh, Gravity { g }, seed))
        } else {
            Initial::Free(Progress::new(state, plan, mesh, Free, seed))
        }
    }
    pub(crate) fn finish(self) -> Run {
        match self {
            Initial::Free(p) => p.finish(),
            Initial::Gravity(p) => p.finish(),
        }
    }
    /// A film of a copy of this initial condition from where it stands, the disks coloured by
    /// speed on the scale of the floor's temperature; and the box.
    pub(crate) fn film(&self, schedule: film::Schedule) -> (Vec<film::Frame>, [f64; 2]) {
        fn shoot<F: Flight>(p: &Progress<F>, schedule: film::Schedule) -> Vec<film::Frame> {
            let colour = |_, v: Vec2| film::speed_colour(v.norm(), T_BOTTOM);
            film::record(&mut p.sim.clone(), schedule, p.sim.box_size(), colour)
        }
        match self {
            Initial::Free(p) => (shoot(p, schedule), p.sim.box_size()),
            Initial::Gravity(p) => (shoot(p, schedule), p.sim.box_size()),
        }
    }
    /// Extends (or keeps) the measurement to `blocks` blocks.
    pub(crate) fn measure_blocks(&mut self, blocks: usize) {
        match self {
            Initial::Free(p) => p.plan.blocks = blocks,
            Initial::Gravity(p) => p.plan.blocks = blocks,
        }
    }
}

impl Resumable for Initial {
    fn collisions(&self) -> (u64, u64) {
        let (done, plan) = match self {
            Initial::Free(p) => (p.sim.counters().collisions, p.plan),
            Initial::Gravity(p) => (p.sim.counters().collisions, p.plan),
        };
        // the relaxation runs in RELAXATION_SAMPLES chunks, rounded up
        let relax = RELAXATION_SAMPLES as u64 * plan.relax.div_ceil(RELAXATION_SAMPLES as u64);
        (
            done,
            (relax + plan.blocks as u64 * plan.per_block).max(done),
        )
    }

    fn advance(&mut self) -> bool {
        match self {
            Initial::Free(p) => p.advance(),
            Initial::Gravity(p) => p.advance(),
        }
    }
    fn progress(&self) -> String {
        let (relaxed, blocks) = match self {
            Initial::Free(p) => (
                p.relaxation.len(),
                p.mesh.as_ref().map_or(0, |m| m.blocks().len()),
            ),
            Initial::Gravity(p) => (
                p.relaxation.len(),
                p.mesh.as_ref().map_or(0, |m| m.blocks().len()),
            ),
        };
        format!(
            "relaxation {}/{RELAXATION_SAMPLES}, {blocks} blocks",
            relaxed - 1
        )
    }
}

/// One initial condition run to its end.
pub(crate) fn run(state: &State, plan: Plan, mesh: usize, seed: u64) -> Run {
    let mut r = Initial::new(state, plan, mesh, seed);
    while r.advance() {}
    r.finish()
}
