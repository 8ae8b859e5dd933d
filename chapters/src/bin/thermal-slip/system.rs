//! The system of §2.7: its parameters and walls, the two stages (the gas between plain walls, then
//! with the measured profile on its sides), and the runs, resumable from a checkpoint.
use super::*;

pub(crate) const T_BOTTOM: f64 = 1.0;

/// The side walls of stage (B).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
pub(crate) enum SideWalls {
    /// Thermal non-slip walls at the conduction profile of stage (A) (`Wall::ProfiledNonSlip`).
    #[default]
    Profiled,
    /// Specular walls: the normal velocity reversed, the tangential kept.
    Specular,
}

/// One system of Table 5.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub(crate) struct System {
    pub(crate) n: DiskCount,
    pub(crate) density: AreaDensity,
    pub(crate) t_top: f64,
    pub(crate) mesh: usize,
    pub(crate) sides: SideWalls,
}

impl System {
    pub(crate) fn new(
        n: DiskCount,
        density: AreaDensity,
        t_top: f64,
        mesh: Option<usize>,
        sides: SideWalls,
    ) -> Result<Self, InputError> {
        Gas { n, density }.check(16..=1_000_000, 0.1, "a dilute gas, where eq 58 applies")?;
        if !(t_top > 0.0 && t_top < T_BOTTOM) {
            return Err(InputError::range("t-top", t_top, "0 < T_t/T_b < 1"));
        }
        let mut s = System {
            n,
            density,
            t_top,
            mesh: 0,
            sides,
        };
        let fit = (s.side() / s.mean_free_path()).round().max(4.0) as usize;
        s.mesh = mesh.unwrap_or(fit);
        if !(4..=200).contains(&s.mesh) {
            return Err(InputError::range("mesh", s.mesh, "4 … 200 cells per side"));
        }
        Ok(s)
    }
    /// Walls of a stage: thermal non-slip floor and ceiling; periodic sides ((A)) or sides at the
    /// profile `sides` ((B)).
    pub(crate) fn scene(&self, sides: Option<&[f64]>) -> Scene {
        let l = self.side();
        let (bottom, top) = (
            Wall::ThermalNonSlip {
                temperature: T_BOTTOM,
            },
            Wall::ThermalNonSlip {
                temperature: self.t_top,
            },
        );
        let mut scene = match sides {
            None => Scene::new(
                l,
                l,
                Walls::new(Wall::Periodic, Wall::Periodic, bottom, top),
            ),
            Some(_) if self.sides == SideWalls::Specular => Scene::new(
                l,
                l,
                Walls::new(Wall::Specular, Wall::Specular, bottom, top),
            ),
            Some(profile) => {
                let side = Wall::ProfiledNonSlip;
                let mut s = Scene::new(l, l, Walls::new(side, side, bottom, top));
                s.profiles[0] = profile.to_vec();
                s.profiles[1] = profile.to_vec();
                s
            }
        };
        // algorithm cells holding about one disk each: a dilute gas would otherwise spend most of
        // its events crossing cells of side σ
        scene.cell_side = Some((1.0 / self.number_density().sqrt()).max(1.0));
        scene
    }
}

impl SquareGas for System {
    fn gas(&self) -> Gas {
        Gas {
            n: self.n,
            density: self.density,
        }
    }
    fn mean_temperature(&self) -> f64 {
        0.5 * (T_BOTTOM + self.t_top)
    }
}

/// How long each stage runs, in collisions.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub(crate) struct Plan {
    pub(crate) relax: u64,
    pub(crate) blocks: usize,
    pub(crate) per_block_a: u64,
    pub(crate) per_block_b: u64,
}

/// One initial condition of stage (A) (`sides` = None, periodic sides) or (B) (side walls at the
/// profile `sides`).
pub(crate) fn stage_run(system: &System, sides: Option<&[f64]>, plan: Plan, seed: u64) -> MeshRun {
    let clock = Instant::now();
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    let l = system.side();
    let periodic = [sides.is_none(), false];
    let r = exit_on_input_error(init::positions(
        system.n,
        [l, l],
        periodic,
        1.0,
        init::Placement::Random,
        &mut rng,
    ));
    let disks = init::disks_of_one_species(&r, 1.0, system.mean_temperature(), &mut rng);
    let sim = exit_on_input_error(Simulation::new(&system.scene(sides), &disks, Free, seed));
    let per_block = if sides.is_none() {
        plan.per_block_a
    } else {
        plan.per_block_b
    };
    MeshRun::new(
        sim,
        plan.relax,
        system.mesh,
        plan.blocks,
        per_block,
        clock.elapsed().as_secs_f64(),
    )
}

/// The systems and their plans: the stages of the computation, (A) then (B) for each system in turn.
/// A checkpoint saves them with the stages done and the current one's runs.
#[derive(Serialize, Deserialize)]
pub(crate) struct Systems {
    pub(crate) systems: Vec<System>,
    pub(crate) plans: Vec<Plan>,
}

pub(crate) type Progress = MeshStages<Systems>;

impl StagePlan for Systems {
    /// Stage (A) then (B) for each system in turn; (B)'s side walls carry (A)'s T(z).
    fn next_stage(&self, done: &[Stage], runs: usize, seed: u64) -> Option<Vec<MeshRun>> {
        let k = done.len();
        let (system, plan, is_b) = (*self.systems.get(k / 2)?, self.plans[k / 2], k % 2 == 1);
        let profile = is_b.then(|| temperature_profile(&done[k - 1], system.mesh));
        let seed = seed + if is_b { 1000 } else { 0 };
        Some(replicas(runs, seed, |s| {
            stage_run(&system, profile.as_deref(), plan, s)
        }))
    }
}

/// T(z) of stage (A), row by row: the profile its side walls carry in (B).
pub(crate) fn temperature_profile(a: &Stage, rows: usize) -> Vec<f64> {
    (0..rows)
        .map(|k| over(&a.blocks, |b| b.row(k).temperature).0)
        .collect()
}

/// The plan of both stages of a system; a `--quick` run relaxes for at most 5 τ and measures (B)
/// for at most 25.
pub(crate) fn plan_for(system: &System, args: &Args) -> Plan {
    let (relax, b_total) = args
        .schedule
        .collisions(system, args.common.quick.then_some((5.0, 25.0)));
    let blocks = args.schedule.blocks;
    Plan {
        relax,
        blocks,
        per_block_a: (b_total / 5).div_ceil(blocks as u64).max(1),
        per_block_b: b_total.div_ceil(blocks as u64).max(1),
    }
}

pub(crate) fn new_progress(args: &Args) -> Result<Progress, InputError> {
    let density = match args.density {
        Some(rho) => rho,
        None => AreaDensity::new(PI / 4.0 * 0.05)?,
    };
    let mut systems = vec![System::new(
        args.n, density, args.t_top, args.mesh, args.sides,
    )?];
    if args.table5 {
        let big = DiskCount::new(if args.common.quick { 900 } else { 8100 })?;
        systems.push(System::new(
            big,
            AreaDensity::new(PI / 4.0 * 0.01)?,
            args.t_top,
            args.mesh,
            args.sides,
        )?);
    }
    let states = Systems {
        plans: systems.iter().map(|s| plan_for(s, args)).collect(),
        systems,
    };
    Ok(MeshStages::new(
        states,
        args.schedule.runs,
        args.common.seed,
    ))
}
