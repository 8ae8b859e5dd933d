//! The two-species gas of Problem 2.5: its scene, the cooling stages (a thermostat, then a run at
//! constant energy), and what a stage measures: U/N, the diffusion, g(r) and the bond orders.
use super::*;

/// Unwrapped displacement of every disk, from its flights (exact for straight flights).
pub(crate) struct Displacements(Vec<Vec2>);

impl Observer for Displacements {
    fn flight(&mut self, i: usize, p: &Particle, dt: f64) {
        self.0[i] += dt * p.v;
    }
}

pub(crate) const R_MAX: f64 = 4.0;

pub(crate) const RDF_BINS: usize = 80;

/// Like neighbours closer than this count as bonded for ψ₆ (the first minimum of g_AA at low T).
pub(crate) const PSI6_CUTOFF: f64 = 1.4;

/// What one stage measured.
#[derive(Clone, Debug)]
pub(crate) struct Stage {
    pub(crate) density: f64,
    pub(crate) target: f64,
    pub(crate) temperature: f64,
    pub(crate) energy: (f64, f64),
    pub(crate) diffusion: (f64, f64),
    pub(crate) psi6: (f64, f64),
    pub(crate) psi4: (f64, f64),
    pub(crate) rdf: [Vec<f64>; 3],
    pub(crate) snapshot: Vec<(Vec2, usize)>,
    pub(crate) collisions: u64,
    pub(crate) seconds: f64,
}

impl Stage {
    /// The columns of `stages.csv`, one row per stage.
    pub(crate) const COLUMNS: [&'static str; 11] = [
        "density",
        "T_target",
        "T",
        "U_per_particle",
        "U_stderr",
        "diffusion",
        "diffusion_stderr",
        "psi6",
        "psi6_stderr",
        "psi4",
        "psi4_stderr",
    ];

    /// The stage's row of `stages.csv`.
    pub(crate) fn row(&self) -> Vec<f64> {
        let pairs = [self.energy, self.diffusion, self.psi6, self.psi4];
        [self.density, self.target, self.temperature]
            .into_iter()
            .chain(
                pairs
                    .into_iter()
                    .flat_map(|(value, stderr)| [value, stderr]),
            )
            .collect()
    }
}

pub(crate) fn build(n: DiskCount, density: f64, seed: u64) -> Result<Simulation, InputError> {
    let (mut scene, mut disks) = init::periodic_lattice_gas(n, AreaDensity::new(density)?, seed)?;
    for (k, d) in disks.iter_mut().enumerate() {
        d.species = k % 2;
    }
    with_two_kinds(&mut scene);
    Simulation::new(&scene, &disks, Free, seed)
}

/// The model's two kinds: unit hard disks of the same kind, a penetrable well of depth ε = 1 and
/// width σ between kinds.
pub(crate) fn with_two_kinds(scene: &mut Scene) {
    scene.species = vec![Species::UNIT, Species::UNIT];
    scene.potentials = vec![PairPotential {
        species: [0, 1],
        steps: Steps::penetrable_well(1.0, 1.0),
    }];
}

/// Scales the velocities to kinetic temperature `t` (k_B = m = 1, d = 2).
pub(crate) fn thermostat(sim: &mut Simulation, t: f64) {
    let now = sim.temperature();
    if now > 0.0 {
        sim.rescale_velocities((t / now).sqrt());
    }
}

/// g_AA, g_AB, g_BB, the global bond-orientational order Ψ₆ = |Σ e^{6iθ}|/(bonds) of like
/// neighbours closer than the cutoff, and Ψ₄ = |Σ e^{4iθ}|/(bonds) of unlike ones, from the present
/// positions.
pub(crate) fn structure(sim: &Simulation) -> ([Vec<f64>; 3], f64, f64) {
    let n = sim.len();
    let [lx, ly] = sim.box_size();
    let pos: Vec<(Vec2, usize)> = (0..n)
        .map(|i| (sim.state(i).0, sim.particle(i).species as usize))
        .collect();
    let w = R_MAX / RDF_BINS as f64;
    let mut hist = [
        vec![0.0; RDF_BINS],
        vec![0.0; RDF_BINS],
        vec![0.0; RDF_BINS],
    ];
    // the global bond order: |Σ e^{6iθ}| over like bonds, over their number
    let (mut re, mut im, mut bonds) = (0.0, 0.0, 0u64);
    let (mut re4, mut im4, mut bonds4) = (0.0, 0.0, 0u64);
    for i in 0..n {
        for j in i + 1..n {
            let mut d = pos[i].0 - pos[j].0;
            d.x -= lx * (d.x / lx).round();
            d.y -= ly * (d.y / ly).round();
            let r = d.norm();
            if r >= R_MAX {
                continue;
            }
            let kind = pos[i].1 + pos[j].1; // 0 AA, 1 AB, 2 BB
            hist[kind][(r / w) as usize] += 1.0;
            if kind != 1 && r < PSI6_CUTOFF {
                // a bond seen from either end: six-fold symmetry does not see the turn by π
                let (s, c) = (6.0 * d.y.atan2(d.x)).sin_cos();
                re += c;
                im += s;
                bonds += 1;
            }
            if kind == 1 && r < PSI6_CUTOFF {
                // four-fold symmetry does not see the turn by π either
                let (s, c) = (4.0 * d.y.atan2(d.x)).sin_cos();
                re4 += c;
                im4 += s;
                bonds4 += 1;
            }
        }
    }
    let area = lx * ly;
    let half = n as f64 / 2.0;
    let norm = |kind: usize, k: usize| {
        let shell = std::f64::consts::PI * w * w * ((k + 1).pow(2) - k.pow(2)) as f64;
        let pairs = if kind == 1 {
            half * half
        } else {
            half * (half - 1.0) / 2.0
        };
        pairs * shell / area
    };
    let rdf = [0, 1, 2].map(|kind| {
        (0..RDF_BINS)
            .map(|k| hist[kind][k] / norm(kind, k))
            .collect::<Vec<f64>>()
    });
    let order = |re: f64, im: f64, bonds: u64| {
        if bonds == 0 {
            0.0
        } else {
            (re * re + im * im).sqrt() / bonds as f64
        }
    };
    (rdf, order(re, im, bonds), order(re4, im4, bonds4))
}

pub(crate) fn stage(
    sim: &mut Simulation,
    density: f64,
    target: f64,
    args: &Args,
    plan: (u64, u64),
) -> Stage {
    let (relax, collisions) = plan;
    let n = sim.len() as u64;
    let clock = Instant::now();
    let c0 = sim.counters().collisions;
    for _ in 0..relax {
        thermostat(sim, target);
        sim.run_collisions(n, &mut ());
    }
    thermostat(sim, target);
    let per_block = collisions * n / args.blocks as u64;
    let (mut energies, mut slopes, mut temps) = (vec![], vec![], vec![]);
    let (mut psis, mut psi4s) = (vec![], vec![]);
    let mut rdf = [
        vec![0.0; RDF_BINS],
        vec![0.0; RDF_BINS],
        vec![0.0; RDF_BINS],
    ];
    for _ in 0..args.blocks {
        let mut disp = Displacements(vec![Vec2::ZERO; sim.len()]);
        sim.sync(&mut disp);
        let t0 = sim.time();
        // U is constant between events: its time integral is exact
        let (mut u_time, mut last) = (0.0, t0);
        let target_c = sim.counters().collisions + per_block;
        let (mut k_time, mut msd_mid, mut t_mid) = (0.0, None, 0.0);
        while sim.counters().collisions < target_c {
            let u = sim.well_energy();
            sim.step_observed(&mut disp);
            let now = sim.time();
            u_time += u * (now - last);
            k_time += sim.kinetic_energy() * (now - last);
            last = now;
            if msd_mid.is_none() && sim.counters().collisions >= target_c - per_block / 2 {
                sim.sync(&mut disp);
                msd_mid = Some(msd(&disp));
                t_mid = sim.time() - t0;
            }
        }
        sim.sync(&mut disp);
        let tau = sim.time() - t0;
        energies.push(u_time / (tau * n as f64));
        temps.push(k_time / (tau * n as f64));
        // diffusion from the growth of the MSD over the block's second half: 4D Δt in 2D
        let m1 = msd(&disp);
        slopes.push((m1 - msd_mid.unwrap_or(0.0)) / (4.0 * (tau - t_mid)));
        let (g, psi, psi4) = structure(sim);
        psi4s.push(psi4);
        for k in 0..3 {
            for b in 0..RDF_BINS {
                rdf[k][b] += g[k][b] / args.blocks as f64;
            }
        }
        psis.push(psi);
    }
    let pair = |v: &[f64]| {
        let (m, s) = mean_stderr(v);
        (m, s.unwrap_or(f64::NAN))
    };
    Stage {
        density,
        target,
        temperature: mean_stderr(&temps).0,
        energy: pair(&energies),
        diffusion: pair(&slopes),
        psi6: pair(&psis),
        psi4: pair(&psi4s),
        rdf,
        snapshot: (0..sim.len())
            .map(|i| (sim.state(i).0, sim.particle(i).species as usize))
            .collect(),
        collisions: sim.counters().collisions - c0,
        seconds: clock.elapsed().as_secs_f64(),
    }
}

pub(crate) fn msd(d: &Displacements) -> f64 {
    d.0.iter().map(|x| x.norm2()).sum::<f64>() / d.0.len() as f64
}

/// Gas, liquid or solid, by a rule of thumb on the measurements (the book discusses it): arrested
/// diffusion, D < 0.01 σ√(ε/m), is solid; otherwise most particles bound (U/N < −ε) is liquid; the
/// rest is gas.
pub(crate) fn phase(s: &Stage) -> &'static str {
    if s.diffusion.0 < 0.01 {
        "solid"
    } else if s.energy.0 < -1.0 {
        "liquid"
    } else {
        "gas"
    }
}

pub(crate) fn cool(
    args: &Args,
    density: f64,
    plan: (u64, u64),
    n: DiskCount,
    bar: &ProgressBar,
) -> Vec<Stage> {
    let mut sim = exit_on_input_error(build(n, density, args.common.seed));
    args.temperatures
        .iter()
        .map(|&t| {
            let s = stage(&mut sim, density, t, args, plan);
            bar.inc(1);
            s
        })
        .collect()
}
