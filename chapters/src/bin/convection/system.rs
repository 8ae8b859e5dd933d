//! The system of §5.1: its state, the scene it builds, the circulation C, and the run that relaxes
//! it and records C cycle by cycle, resumable from a checkpoint.
use super::*;

pub(crate) const T_BOTTOM: f64 = 1.0;

/// J(n) of eq 95, Ra = (ΔT/T)² (N Fr/λ) J: with Ra = gαΔT L³/(νκ), g = Fr ΔT/L and L² = N/(nλ),
/// Ra = (ΔT)² Fr (N/(nλ)) α/(νκ). For hard disks every factor scales with T: α = a(ρ_A)/T with
/// a = H/(H + ρ_AH′) (Henderson), ν = η/(mn) and κ = k/(n c_p) with η, k ∝ √T (Enskog, eqs 67–68).
/// So J = n a c_p/(η₀ k₀), with η₀, k₀ the coefficients at T = 1 (σ = m = k_B = 1).
pub fn j_factor(rho: f64) -> f64 {
    let n = 4.0 * rho / PI;
    let h = theory::henderson_z(rho);
    let a = h / (h + rho * theory::henderson_z_slope(rho));
    let chi = theory::chi_henderson(rho);
    let y = 2.0 * rho * chi;
    let eta0 = 0.511 / chi / PI.sqrt() * (1.0 + y + 0.8729 * y * y);
    n * a * theory::isobaric_heat_capacity(rho) / (eta0 * theory::enskog_conductivity(rho, 1.0))
}

/// The side walls of the box.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
pub(crate) enum Sides {
    /// Normal velocity reversed: free slip, no heat through the sides.
    #[default]
    Specular,
    /// Thermal non-slip walls at the linear conduction profile (`Wall::ProfiledNonSlip`).
    Thermal,
}

/// Samples of the side walls' linear profile, at the centres of equal segments of the side.
pub(crate) const SIDE_PROFILE_SAMPLES: usize = 64;

/// One state: N, ρ_A, Ra and Fr, and what they fix.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub(crate) struct State {
    pub(crate) gas: Gas,
    pub(crate) ra: f64,
    pub(crate) fr: f64,
    pub(crate) sides: Sides,
}

impl State {
    /// ΔT from Ra (eq 95 with T = T_b − ΔT/2): x = ΔT/T = √(Ra/(N Fr J)), ΔT = x T_b/(1 + x/2).
    pub(crate) fn delta_t(&self) -> f64 {
        let x = (self.ra / (self.gas.n.get() as f64 * self.fr * j_factor(self.gas.density.get())))
            .sqrt();
        T_BOTTOM * x / (1.0 + 0.5 * x)
    }
    pub(crate) fn g(&self) -> f64 {
        self.fr * self.delta_t() / self.side()
    }
    pub(crate) fn check(&self) -> Result<(), InputError> {
        self.gas.check(16..=200_000, 0.5, "")?;
        if !(self.fr > 0.0 && self.fr <= 10.0) {
            return Err(InputError::range("fr", self.fr, "0 < Fr ≤ 10"));
        }
        if !(self.ra > 0.0 && self.ra.is_finite()) {
            return Err(InputError::range("ra", self.ra, "Ra > 0"));
        }
        let dt = self.delta_t();
        if dt >= 0.95 * T_BOTTOM {
            let max = self.gas.n.get() as f64
                * self.fr
                * j_factor(self.gas.density.get())
                * (0.95f64 / (1.0 - 0.475)).powi(2);
            return Err(InputError::range(
                "ra",
                self.ra,
                format!(
                    "< {max:.0} for N = {}, Fr = {} (T_t = T_b − ΔT must stay above 0.05 T_b)",
                    self.gas.n, self.fr
                ),
            ));
        }
        Ok(())
    }
}

impl SquareGas for State {
    fn gas(&self) -> Gas {
        self.gas
    }
    fn mean_temperature(&self) -> f64 {
        T_BOTTOM - 0.5 * self.delta_t()
    }
}

/// The circulation about the centre of the box, C = (2π/N) Σ (r − r_c) × v, at the present time.
pub(crate) fn circulation(sim: &Simulation<Gravity>) -> f64 {
    let [lx, ly] = sim.box_size();
    let centre = Vec2::new(0.5 * lx, 0.5 * ly);
    let sum: f64 = (0..sim.len())
        .map(|i| {
            let (r, v) = sim.state(i);
            let d = r - centre;
            d.x * v.y - d.y * v.x
        })
        .sum();
    2.0 * PI * sum / sim.len() as f64
}

/// How long each run is, in collisions.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub(crate) struct Plan {
    pub(crate) relax: u64,
    pub(crate) collisions: u64,
    pub(crate) cycle: u64,
    /// Whether to measure the roll's fields on a mesh after the cycles.
    pub(crate) mesh: bool,
}

/// Blocks of the roll's fields, each a twentieth of the measured collisions long.
pub(crate) const FIELD_BLOCKS: usize = 4;

/// One run, on its way or done: relaxing in cycle-long chunks, then measuring C in cycles, then
/// (for the Fig. 12 runs) the roll's fields on a 16 × 16 mesh. It advances a chunk at a time and can
/// be saved in between ([`Resumable`]).
#[derive(Serialize, Deserialize)]
pub(crate) struct Run {
    pub(crate) state: State,
    pub(crate) plan: Plan,
    pub(crate) sim: Simulation<Gravity>,
    pub(crate) relaxed: u64,
    /// Collisions when the measurement began.
    pub(crate) c0: u64,
    /// Cycle means of C: (time, C).
    pub(crate) cycles: Vec<(f64, f64)>,
    pub(crate) mesh: Option<Mesh<Gravity>>,
    pub(crate) seconds: f64,
}

impl Run {
    pub(crate) fn c_values(&self) -> Vec<f64> {
        self.cycles.iter().map(|c| c.1).collect()
    }
    /// ⟨C²⟩ over the cycles.
    pub(crate) fn c2(&self) -> f64 {
        let c = self.c_values();
        c.iter().map(|x| x * x).sum::<f64>() / c.len() as f64
    }
    /// The r.m.s. fluctuation of C about its mean.
    pub(crate) fn rms(&self) -> f64 {
        let c = self.c_values();
        let m = c.iter().sum::<f64>() / c.len() as f64;
        (c.iter().map(|x| (x - m).powi(2)).sum::<f64>() / c.len() as f64).sqrt()
    }
    /// The notes' rule (§5.2): convective if C kept its sign over the measurement.
    pub(crate) fn convective(&self) -> bool {
        let c = self.c_values();
        c.iter().all(|&x| x > 0.0) || c.iter().all(|&x| x < 0.0)
    }
}

/// Samples per cycle of the circulation: about one per collision per disk.
pub(crate) fn sample_every(n: DiskCount, cycle: u64) -> u64 {
    (n.get() as u64 / 2).clamp(1, cycle)
}

impl Run {
    pub(crate) fn new(state: State, plan: Plan, seed: u64) -> Run {
        let clock = Instant::now();
        let l = state.side();
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
        let r = exit_on_input_error(init::positions(
            state.gas.n,
            [l, l],
            [false, false],
            1.0,
            init::Placement::Triangular,
            &mut rng,
        ));
        let t_top = T_BOTTOM - state.delta_t();
        let disks = init::disks_of_one_species(&r, 1.0, 0.5 * (T_BOTTOM + t_top), &mut rng);
        let side = match state.sides {
            Sides::Specular => Wall::Specular,
            Sides::Thermal => Wall::ProfiledNonSlip,
        };
        let walls = Walls::new(
            side,
            side,
            Wall::ThermalSlip {
                temperature: T_BOTTOM,
            },
            Wall::ThermalSlip { temperature: t_top },
        );
        let mut scene = Scene::new(l, l, walls);
        if state.sides == Sides::Thermal {
            let profile: Vec<f64> = (0..SIDE_PROFILE_SAMPLES)
                .map(|k| {
                    let s = (k as f64 + 0.5) / SIDE_PROFILE_SAMPLES as f64;
                    T_BOTTOM + s * (t_top - T_BOTTOM)
                })
                .collect();
            scene.profiles[0] = profile.clone();
            scene.profiles[1] = profile;
        }
        let sim = exit_on_input_error(Simulation::new(
            &scene,
            &disks,
            Gravity { g: state.g() },
            seed,
        ));
        Run {
            state,
            plan,
            sim,
            relaxed: 0,
            c0: 0,
            cycles: Vec::new(),
            mesh: None,
            seconds: clock.elapsed().as_secs_f64(),
        }
    }

    /// The fields of the roll, if measured.
    pub(crate) fn blocks(&self) -> &[Block] {
        self.mesh.as_ref().map_or(&[], |m| m.blocks())
    }

    /// Collisions measured (cycles and fields).
    pub(crate) fn collisions(&self) -> u64 {
        self.sim.counters().collisions - self.c0
    }
}

impl Resumable for Run {
    fn collisions(&self) -> (u64, u64) {
        let plan = self.plan;
        let fields = if plan.mesh {
            FIELD_BLOCKS as u64 * (plan.collisions / 20)
        } else {
            0
        };
        // the cycles as they run: each of ⌈collisions/cycle⌉ samples C every `every` collisions
        let every = sample_every(self.state.gas.n, plan.cycle);
        let cycles = plan.collisions.div_ceil(plan.cycle) * (plan.cycle / every) * every;
        let done = self.sim.counters().collisions;
        (done, (plan.relax + cycles + fields).max(done))
    }

    fn advance(&mut self) -> bool {
        let clock = Instant::now();
        let (plan, sim) = (self.plan, &mut self.sim);
        let cycles = plan.collisions.div_ceil(plan.cycle) as usize;
        if self.relaxed < plan.relax {
            let chunk = plan.cycle.min(plan.relax - self.relaxed);
            sim.run_collisions(chunk, &mut ());
            self.relaxed += chunk;
            self.c0 = sim.counters().collisions;
        } else if self.cycles.len() < cycles {
            let every = sample_every(self.state.gas.n, plan.cycle);
            let (mut sum, mut k) = (0.0, 0);
            for _ in 0..plan.cycle / every {
                sim.run_collisions(every, &mut ());
                sum += circulation(sim);
                k += 1;
            }
            self.cycles.push((sim.time(), sum / k as f64));
        } else if !plan.mesh
            || !exit_on_input_error(measure_block(
                sim,
                &mut self.mesh,
                [16, 16],
                FIELD_BLOCKS,
                plan.collisions / 20,
            ))
        {
            return false;
        }
        self.seconds += clock.elapsed().as_secs_f64();
        true
    }

    fn progress(&self) -> String {
        format!(
            "Ra = {}: {} of {} relaxation collisions, {} cycles",
            self.state.ra,
            self.relaxed,
            self.plan.relax,
            self.cycles.len()
        )
    }
}
