//! The channel of §6.1: its parameters, the scene it builds, and the run that relaxes it and
//! measures it in blocks, resumable from a checkpoint.
use super::*;

/// Temperature of the walls.
pub(crate) const T0: f64 = 1.0;

/// One channel: N disks at area density ρ_A between walls at ±v₀.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub(crate) struct Channel {
    pub(crate) n: DiskCount,
    pub(crate) density: AreaDensity,
    pub(crate) v0: f64,
    pub(crate) mesh: usize,
}

impl Channel {
    pub(crate) fn new(
        n: DiskCount,
        density: AreaDensity,
        v0: f64,
        mesh: Option<usize>,
    ) -> Result<Self, InputError> {
        Gas { n, density }.check(
            16..=1_000_000,
            0.1,
            "a dilute gas, where Grad's theory applies",
        )?;
        if !(v0 > 0.0 && v0 <= 1000.0) {
            return Err(InputError::range("v0", v0, "0 < v₀ ≤ 1000"));
        }
        let mesh = mesh.unwrap_or(match n.get() {
            7680 => 20,
            2539 => 23,
            n => ((n as f64 / 19.2).sqrt().round() as usize).max(4),
        });
        if !(4..=200).contains(&mesh) {
            return Err(InputError::range("mesh", mesh, "4 … 200 cells per side"));
        }
        Ok(Channel {
            n,
            density,
            v0,
            mesh,
        })
    }
    /// ε = (v₀/2)√(m/(ρ_A T₀ N)) (eq 108): the strain of a uniform shear without slip.
    pub(crate) fn epsilon(&self) -> f64 {
        0.5 * self.v0 / (self.density.get() * T0 * self.n.get() as f64).sqrt()
    }
    pub(crate) fn scene(&self) -> Scene {
        let wall = |velocity| Wall::MovingThermal {
            temperature: T0,
            velocity,
        };
        let l = self.side();
        let mut scene = Scene::new(
            l,
            l,
            Walls::new(
                Wall::Periodic,
                Wall::Periodic,
                wall(-self.v0),
                wall(self.v0),
            ),
        );
        // algorithm cells holding about one disk each, as in the thermal-slip scene
        let n = self.n.get() as f64 / (l * l);
        scene.cell_side = Some((1.0 / n.sqrt()).max(1.0));
        scene
    }

    /// One initial condition: disks at random, Maxwellian at T₀ about the linear shear profile.
    pub(crate) fn run(&self, plan: Plan, seed: u64) -> MeshRun {
        let clock = Instant::now();
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
        let l = self.side();
        let r = exit_on_input_error(init::positions(
            self.n,
            [l, l],
            [true, false],
            1.0,
            init::Placement::Random,
            &mut rng,
        ));
        let mut disks = init::disks_of_one_species(&r, 1.0, T0, &mut rng);
        for d in &mut disks {
            d.v.x += self.v0 * (2.0 * d.r.y / l - 1.0);
        }
        let sim = exit_on_input_error(Simulation::new(&self.scene(), &disks, Free, seed));
        MeshRun::new(
            sim,
            plan.relax,
            self.mesh,
            plan.blocks,
            plan.per_block,
            clock.elapsed().as_secs_f64(),
        )
    }
}

impl SquareGas for Channel {
    fn gas(&self) -> Gas {
        Gas {
            n: self.n,
            density: self.density,
        }
    }
    fn mean_temperature(&self) -> f64 {
        T0
    }
}

/// The channels and their plans: the stages of the computation, one channel each. A checkpoint saves
/// them with the stages done and the current one's runs.
#[derive(Serialize, Deserialize)]
pub(crate) struct Channels {
    pub(crate) channels: Vec<Channel>,
    pub(crate) sweep: bool,
    pub(crate) same_strain: bool,
    pub(crate) plans: Vec<Plan>,
}

pub(crate) type Progress = MeshStages<Channels>;

impl StagePlan for Channels {
    fn next_stage(&self, done: &[Stage], runs: usize, seed: u64) -> Option<Vec<MeshRun>> {
        let k = done.len();
        let (channel, plan) = (self.channels.get(k)?, self.plans[k]);
        Some(replicas(runs, seed + 1000 * k as u64, |s| {
            channel.run(plan, s)
        }))
    }
}

/// The plan of a channel; a `--quick` run relaxes for at most 2 τ and measures at most 4.
pub(crate) fn plan_for(channel: &Channel, args: &Args) -> Plan {
    args.schedule
        .plan(channel, args.common.quick.then_some((2.0, 4.0)))
}

/// The notes' γ* for N = 7680, v₀ = 1.4 (§7): 0.0669 ± 0.0004.
pub(crate) fn notes_gamma(c: &Channel) -> Option<f64> {
    (c.n.get() == 7680 && (c.v0 - 1.4).abs() < 1e-12 && (c.density.get() - 0.01).abs() < 1e-12)
        .then_some(0.0669)
}

pub(crate) fn new_progress(args: &Args) -> Result<Progress, InputError> {
    let mut v0s = vec![args.v0];
    if args.sweep {
        v0s.extend(SWEEP.iter().filter(|&&v| v != args.v0));
    }
    let mut channels = Vec::new();
    for &n in &args.n {
        // ε (eq 108) goes as v₀/√N
        let scale = if args.same_strain {
            (n.get() as f64 / args.n[0].get() as f64).sqrt()
        } else {
            1.0
        };
        for &v0 in &v0s {
            channels.push(Channel::new(n, args.density, scale * v0, args.mesh)?);
        }
    }
    let states = Channels {
        plans: channels.iter().map(|c| plan_for(c, args)).collect(),
        channels,
        sweep: args.sweep,
        same_strain: args.same_strain,
    };
    Ok(MeshStages::new(
        states,
        args.schedule.runs,
        args.common.seed,
    ))
}
