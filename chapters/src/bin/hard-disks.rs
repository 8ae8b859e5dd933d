//! `hard-disks`: hard disks at equilibrium (Problem 1.4; Fig. 4; eqs 3–5, 28–31; Table 4).
//!
//! A periodic square box of N unit disks at area density ρ_A, started on a triangular lattice with
//! Maxwellian velocities at T = 1, relaxed, then measured in blocks:
//! - the time-weighted speed histogram against the 2D Maxwell distribution (Fig. 4);
//! - Z = pA/(N k_B T) from the collisional virial against Henderson's eq 4, χ = (Z − 1)/(2ρ_A) against
//!   eq 5, the collision frequency and mean free path against Table 4;
//! - the exact equilibrium identity Z − 1 = (√π/4) ν σ √(m/k_B T) between pressure and collision rate.
//!
//! `--sweep` measures the equation of state over ρ_A = 0.05 … 0.70 in parallel.

use chapters::checkpoint;
use chapters::exit_on_input_error;
use chapters::output::{Headline, Summary, write_csv};
use chapters::plot::{Chart, Figure, Series};
use clap::Parser;
use engine::stats::mean_stderr;
use engine::{
    Counters, Free, InputError, Observer, Particle, Simulation, SpeedHistogram, Walls, init, theory,
};
use rand::SeedableRng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::time::Instant;

#[derive(Parser, Debug)]
#[command(
    about = "Hard disks at equilibrium: Fig. 4, the equation of state, Table 4 (Problem 1.4)",
    allow_negative_numbers = true
)]
struct Args {
    /// Number of disks.
    #[arg(long, default_value_t = 24_000)]
    n: usize,
    /// Area density ρ_A = πNσ²/(4L²) (eq 2), 0 < ρ_A < 0.9069.
    #[arg(long, default_value_t = 0.16)]
    density: f64,
    /// Collisions in the measured run (per density with --sweep) [default: 60 000 000, or 4 000 000
    /// per density with --sweep].
    #[arg(long)]
    collisions: Option<u64>,
    /// Relaxation before measuring, in collisions per disk.
    #[arg(long, default_value_t = 20)]
    relax: u64,
    /// Blocks for the error bars.
    #[arg(long, default_value_t = 20)]
    blocks: usize,
    /// Seed of the initial state.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Output folder.
    #[arg(long, default_value = "out/hard-disks")]
    out: PathBuf,
    /// A reduced run that finishes in seconds.
    #[arg(long)]
    quick: bool,
    /// Measure the equation of state over ρ_A = 0.05 … 0.70.
    #[arg(long)]
    sweep: bool,
    #[command(flatten)]
    saving: checkpoint::Flags,
}

/// Validated parameters of one run.
#[derive(Clone, Copy, Debug)]
struct Params {
    n: usize,
    collisions: u64,
    relax: u64,
    blocks: usize,
    seed: u64,
}

impl Params {
    fn from(args: &Args) -> Result<Self, InputError> {
        let (n, default_collisions) = match (args.quick, args.sweep) {
            (false, false) => (args.n, 60_000_000),
            (false, true) => (args.n, 4_000_000),
            (true, false) => (args.n.min(2_000), 1_000_000),
            (true, true) => (args.n.min(1_000), 200_000),
        };
        if n < 2 {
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
            seed: args.seed,
        })
    }
}

/// What the measurement observes: the speed histogram and the time integral of the speed.
struct Measure {
    speeds: SpeedHistogram,
    speed_time: f64,
}

impl Observer for Measure {
    fn flight(&mut self, i: usize, p: &Particle, dt: f64) {
        self.speeds.flight(i, p, dt);
        self.speed_time += p.v.norm() * dt;
    }
}

const SPEED_BINS: usize = 100;
const SPEED_WIDTH: f64 = 0.05;

/// Block results of one state.
struct State {
    n: usize,
    density: f64,
    temperature: f64,
    z: Vec<f64>,
    nu: Vec<f64>,
    v_th: Vec<f64>,
    speed_density: Vec<Vec<f64>>,
    counters: Counters,
    simulated_time: f64,
    seconds: f64,
    measured_collisions: u64,
    bytes_per_particle: f64,
    closest_contact: f64,
}

/// A run of one state between blocks: the simulation and what the blocks so far measured. This is
/// what `--checkpoint` saves and `--resume` continues.
#[derive(Serialize, Deserialize)]
struct Run {
    n: usize,
    density: f64,
    seed: u64,
    relax: u64,
    per_block: u64,
    /// Blocks to measure in all.
    target: usize,
    sim: Simulation,
    temperature: f64,
    z: Vec<f64>,
    nu: Vec<f64>,
    v_th: Vec<f64>,
    speed_density: Vec<Vec<f64>>,
    c0: Counters,
    t_start: f64,
    /// Wall-clock seconds spent measuring, over every session of the run.
    seconds: f64,
}

impl Run {
    /// Builds the periodic box at `density` and relaxes it.
    fn start(density: f64, p: Params) -> Result<Run, InputError> {
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(p.seed);
        let (scene, disks) = init::square_box_gas(
            p.n,
            density,
            Walls::periodic(),
            init::Placement::Triangular,
            1.0,
            &mut rng,
        )?;
        let mut sim: Simulation = Simulation::new(&scene, &disks, Free, p.seed)?;
        sim.run_collisions(p.relax * p.n as u64, &mut ());
        Ok(Run {
            n: p.n,
            density,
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
    fn block(&mut self) {
        let start = Instant::now();
        let sim = &mut self.sim;
        let n = self.n as f64;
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

    fn blocks_done(&self) -> usize {
        self.z.len()
    }

    fn finish(self) -> State {
        let counters = self.sim.counters() - self.c0;
        State {
            n: self.n,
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
}

/// Builds, relaxes and measures one state in `p.blocks` blocks.
fn run_state(density: f64, p: Params) -> Result<State, InputError> {
    let mut run = Run::start(density, p)?;
    while checkpoint::Resumable::advance(&mut run) {}
    Ok(run.finish())
}

fn headline(values: &[f64], reference: Option<f64>, source: &str) -> Headline {
    let (value, stderr) = mean_stderr(values);
    Headline {
        value,
        stderr,
        reference,
        source: source.into(),
    }
}

fn run_facts(summary: &mut Summary, states: &[State]) {
    let c = states
        .iter()
        .fold(Counters::default(), |a, s| a + s.counters);
    let seconds: f64 = states.iter().map(|s| s.seconds).sum();
    summary.run("collisions", c.collisions);
    summary.run(
        "events",
        serde_json::json!({
            "collisions": c.collisions, "cell_crossings": c.crossings, "wall_hits": c.wall_hits,
            "stale": c.stale, "list_overflows": c.overflows,
            "overlapped_collisions": c.overlapped,
        }),
    );
    summary.run(
        "simulated_time",
        states.iter().map(|s| s.simulated_time).sum::<f64>(),
    );
    summary.run("wall_seconds", seconds);
    summary.run("collisions_per_second", c.collisions as f64 / seconds);
    summary.run("bytes_per_particle", states[0].bytes_per_particle);
    summary.run(
        "closest_contact",
        states
            .iter()
            .map(|s| s.closest_contact)
            .fold(f64::INFINITY, f64::min),
    );
    summary.run("note", "wall_seconds and collisions_per_second cover the measured blocks, summed over states; one core per state");
}

/// The run of a single state: new, or resumed from a checkpoint and extended to `--collisions`;
/// saved at the end with `--checkpoint`, or on Ctrl-C ([`checkpoint::Session`]).
fn single(args: &Args, p: Params) -> Result<(), Box<dyn std::error::Error>> {
    let session = checkpoint::Session::new(PROGRAM, args.saving.checkpoint.clone(), &args.out);
    let mut run = match &args.saving.resume {
        Some(file) => {
            let ((), mut saved): ((), Vec<Run>) = exit_on_input_error(session.resume(file));
            exit_on_input_error(saved.pop().ok_or_else(|| {
                InputError::Contradiction(format!("resume: {} holds no run", file.display()))
            }))
        }
        None => exit_on_input_error(Run::start(args.density, p)),
    };
    let target = (p.collisions / run.per_block) as usize;
    if target < run.blocks_done() {
        exit_on_input_error::<(), _>(Err(InputError::range(
            "collisions",
            p.collisions,
            format!(
                "≥ {} (the saved run has measured {} blocks of {})",
                run.blocks_done() as u64 * run.per_block,
                run.blocks_done(),
                run.per_block
            ),
        )));
    }
    run.target = target;
    let run = session.run(&(), vec![run])?.pop().expect("one run");
    let p = Params {
        n: run.n,
        collisions: target as u64 * run.per_block,
        relax: run.relax,
        blocks: target,
        seed: run.seed,
    };
    let s = run.finish();
    let rho = s.density;
    let t = s.temperature;
    let mut summary = Summary::default();
    inputs(&mut summary, args, s.density, p);
    if let Some(file) = &args.saving.resume {
        summary.input("resumed_from", file.display().to_string());
    }
    run_facts(&mut summary, std::slice::from_ref(&s));

    // Fig. 4: the speed histogram against Maxwell, with a χ² built from the block error bars.
    let (mut rows, mut chi2, mut dof) = (Vec::new(), 0.0, 0usize);
    let mut max_dev: f64 = 0.0;
    for k in 0..SPEED_BINS {
        let column: Vec<f64> = s.speed_density.iter().map(|b| b[k]).collect();
        let (h, e) = mean_stderr(&column);
        let (a, b) = (k as f64 * SPEED_WIDTH, (k + 1) as f64 * SPEED_WIDTH);
        let maxwell = theory::maxwell_speed_bin(a, b, t, 1.0) / SPEED_WIDTH;
        let e = e.unwrap_or(0.0);
        if e > 0.0 {
            chi2 += ((h - maxwell) / e).powi(2);
            dof += 1;
        }
        max_dev = max_dev.max((h - maxwell).abs());
        rows.push(vec![0.5 * (a + b), h, maxwell, e]);
    }
    write_csv(
        &args.out,
        "speeds.csv",
        &["speed", "density", "maxwell", "stderr"],
        &rows,
    )?;
    let chart = Chart {
        title: format!(
            "Speed distribution, N = {}, ρ_A = {rho}, {} collisions",
            p.n, s.measured_collisions
        ),
        x_label: "speed c (units of √(k_B T₀/m))".into(),
        y_label: "probability density of c".into(),
        series: vec![
            Series::line(
                "2D Maxwell (m c/k_B T) exp(−m c²/2k_B T)",
                rows.iter().map(|r| (r[0], r[2])).collect(),
            ),
            Series::data(
                "simulation (time average)",
                rows.iter().map(|r| (r[0], r[1])).collect(),
                Some(rows.iter().map(|r| r[3]).collect()),
            ),
        ],
    };
    chart.write(&args.out, "speeds")?;
    summary.result(
        "speed_chi2_per_dof",
        Headline::measured(
            (chi2 / dof as f64, (2.0 / dof as f64).sqrt()),
            Some(1.0),
            &format!("χ²/dof of the histogram against 2D Maxwell, {dof} bins, block error bars"),
        ),
    );
    summary.result(
        "speed_max_deviation",
        Headline {
            value: max_dev,
            stderr: None,
            reference: Some(0.0),
            source: "max |histogram − Maxwell| over bins".into(),
        },
    );

    equilibrium_results(&mut summary, &s);
    let path = summary.write(&args.out)?;
    print_headlines(&s);
    println!(
        "speed histogram: χ²/dof = {:.3} over {dof} bins (1 ± {:.2} expected)",
        chi2 / dof as f64,
        (2.0 / dof as f64).sqrt()
    );
    println!(
        "wrote {} and speeds.csv, speeds.png, speeds.svg",
        path.display()
    );
    Ok(())
}

/// Z, χ, ν, ℓ, T and the pressure–collision-rate identity for one state.
fn equilibrium_results(summary: &mut Summary, s: &State) {
    let (rho, t) = (s.density, s.temperature);
    let chi: Vec<f64> = s.z.iter().map(|z| (z - 1.0) / (2.0 * rho)).collect();
    let chi_h = theory::chi_henderson(rho);
    let ell: Vec<f64> = s.v_th.iter().zip(&s.nu).map(|(v, nu)| v / nu).collect();
    let identity: Vec<f64> =
        s.z.iter()
            .zip(&s.nu)
            .map(|(z, nu)| z - theory::z_from_collision_frequency(*nu, 1.0, t, 1.0))
            .collect();
    summary.result(
        "Z",
        headline(
            &s.z,
            Some(theory::henderson_z(rho)),
            "Henderson eq 4; stderr from block averages",
        ),
    );
    summary.result(
        "chi",
        headline(&chi, Some(chi_h), "eq 5 (Henderson); χ = (Z − 1)/(2ρ_A)"),
    );
    summary.result(
        "collision_frequency",
        headline(
            &s.nu,
            Some(theory::collision_frequency(rho, chi_h, 1.0, t, 1.0)),
            "Table 4 with eq 5: ν = 2χnσ√(πk_BT/m)",
        ),
    );
    summary.result(
        "mean_free_path",
        headline(
            &ell,
            Some(theory::mean_free_path(rho, chi_h, 1.0)),
            "Table 4 with eq 5: ℓ = πσ/(8√2 χ ρ_A); measured ℓ = ⟨|c|⟩/ν",
        ),
    );
    summary.result(
        "thermal_velocity",
        headline(
            &s.v_th,
            Some(theory::thermal_velocity(t, 1.0)),
            "Table 4: v_th = √(πk_BT/2m)",
        ),
    );
    summary.result(
        "temperature",
        Headline {
            value: t,
            stderr: None,
            reference: Some(1.0),
            source: "kinetic temperature 2K/(dN), constant in an elastic periodic box".into(),
        },
    );
    summary.result(
        "identity_residual",
        headline(
            &identity,
            Some(0.0),
            "Z − [1 + (√π/4) ν σ √(m/k_BT)]: exact at equilibrium (book, hard-disks)",
        ),
    );
}

fn print_headlines(s: &State) {
    if s.counters.overlapped > 0 {
        println!(
            "  note: {} collisions found the disks overlapping by round-off (closest {:.12} σ); the engine collided them at once, so no overlap deepened",
            s.counters.overlapped, s.closest_contact
        );
    }
    let rho = s.density;
    let (z, ze) = mean_stderr(&s.z);
    let (nu, nue) = mean_stderr(&s.nu);
    let chi_h = theory::chi_henderson(rho);
    println!(
        "hard disks, N = {}, ρ_A = {rho}: {} collisions in {:.1} s ({:.2} M collisions/s)",
        s.n,
        s.measured_collisions,
        s.seconds,
        s.measured_collisions as f64 / s.seconds / 1e6
    );
    println!(
        "  Z = {z:.4} ± {:.4}   (Henderson eq 4: {:.4})",
        ze.unwrap_or(f64::NAN),
        theory::henderson_z(rho)
    );
    println!(
        "  ν = {nu:.4} ± {:.4}   (Enskog, Table 4 + eq 5: {:.4})",
        nue.unwrap_or(f64::NAN),
        theory::collision_frequency(rho, chi_h, 1.0, s.temperature, 1.0)
    );
    println!(
        "  identity Z − 1 = (√π/4) ν √(m/T): {:.5} vs {:.5}",
        z - 1.0,
        theory::z_from_collision_frequency(nu, 1.0, s.temperature, 1.0) - 1.0
    );
}

fn inputs(summary: &mut Summary, args: &Args, density: f64, p: Params) {
    summary.input("n", p.n);
    summary.input("density", density);
    summary.input("collisions", p.collisions);
    summary.input("relax_collisions_per_disk", p.relax);
    summary.input("blocks", p.blocks);
    summary.input("seed", p.seed);
    summary.input("quick", args.quick);
    summary.input("sweep", args.sweep);
    summary.input("walls", "periodic");
    summary.input("temperature", 1.0);
}

fn sweep(args: &Args, p: Params) -> Result<(), Box<dyn std::error::Error>> {
    let densities: Vec<f64> = if args.quick {
        vec![0.1, 0.3, 0.5, 0.7]
    } else {
        (1..=14).map(|k| 0.05 * k as f64).collect()
    };
    let states: Vec<State> = exit_on_input_error(
        densities
            .par_iter()
            .map(|&d| run_state(d, p))
            .collect::<Result<_, _>>(),
    );
    let mut summary = Summary::default();
    inputs(&mut summary, args, args.density, p);
    summary.input("densities", densities.clone());
    run_facts(&mut summary, &states);
    let mut rows = Vec::new();
    for s in &states {
        let rho = s.density;
        let (z, ze) = mean_stderr(&s.z);
        let (nu, nue) = mean_stderr(&s.nu);
        let chi_h = theory::chi_henderson(rho);
        let ze = ze.unwrap_or(f64::NAN);
        rows.push(vec![
            rho,
            z,
            ze,
            theory::henderson_z(rho),
            (z - 1.0) / (2.0 * rho),
            ze / (2.0 * rho),
            chi_h,
            nu,
            nue.unwrap_or(f64::NAN),
            theory::collision_frequency(rho, chi_h, 1.0, s.temperature, 1.0),
            theory::z_from_collision_frequency(nu, 1.0, s.temperature, 1.0),
        ]);
        println!(
            "ρ_A = {rho:.2}: Z = {z:.4} ± {ze:.4} (Henderson {:.4}), ν = {nu:.4} (Enskog {:.4})",
            theory::henderson_z(rho),
            rows.last().unwrap()[9]
        );
    }
    write_csv(
        &args.out,
        "eos.csv",
        &[
            "density",
            "Z",
            "Z_stderr",
            "Z_henderson",
            "chi",
            "chi_stderr",
            "chi_henderson",
            "nu",
            "nu_stderr",
            "nu_enskog",
            "Z_from_nu",
        ],
        &rows,
    )?;
    let fine: Vec<f64> = (0..=140).map(|k| 0.005 * k as f64).collect();
    Chart {
        title: format!("Equation of state of hard disks, N = {}", p.n),
        x_label: "area density ρ_A".into(),
        y_label: "Z = pA/(N k_B T)".into(),
        series: vec![
            Series::line(
                "Henderson eq 4",
                fine.iter().map(|&r| (r, theory::henderson_z(r))).collect(),
            ),
            Series::data(
                "simulation (virial)",
                rows.iter().map(|r| (r[0], r[1])).collect(),
                Some(rows.iter().map(|r| r[2]).collect()),
            ),
            Series::data(
                "from collision rate (exact identity)",
                rows.iter().map(|r| (r[0], r[10])).collect(),
                None,
            ),
        ],
    }
    .write(&args.out, "eos")?;
    Chart {
        title: "Contact value of the pair correlation".into(),
        x_label: "area density ρ_A".into(),
        y_label: "χ = g(σ⁺)".into(),
        series: vec![
            Series::line(
                "eq 5 (Henderson)",
                fine.iter()
                    .map(|&r| (r, theory::chi_henderson(r)))
                    .collect(),
            ),
            Series::data(
                "simulation, (Z − 1)/(2ρ_A)",
                rows.iter().map(|r| (r[0], r[4])).collect(),
                Some(rows.iter().map(|r| r[5]).collect()),
            ),
        ],
    }
    .write(&args.out, "chi")?;
    // The headline keys describe the state at --density if the sweep has it, else the sweep's first.
    let pick = states
        .iter()
        .find(|s| (s.density - args.density).abs() < 1e-9)
        .unwrap_or(&states[0]);
    equilibrium_results(&mut summary, pick);
    summary.input("headline_density", pick.density);
    let path = summary.write(&args.out)?;
    println!(
        "wrote {} and eos.csv, eos.png/svg, chi.png/svg",
        path.display()
    );
    Ok(())
}

const PROGRAM: &str = "hard-disks";

/// Flags that describe the run itself, which a resumed run takes from its checkpoint.
const FIXED_BY_CHECKPOINT: [&str; 6] = ["n", "density", "relax", "blocks", "seed", "quick"];

fn check_checkpointing(args: &Args) -> Result<(), InputError> {
    if args.sweep && (args.saving.checkpoint.is_some() || args.saving.resume.is_some()) {
        return Err(InputError::Contradiction(
            "checkpoint/resume: a --sweep runs many states at once; checkpoint single runs".into(),
        ));
    }
    checkpoint::refuse_fixed_flags::<Args>(
        args.saving.resume.is_some(),
        &FIXED_BY_CHECKPOINT,
        "--collisions (the new total), --out and --checkpoint",
    )
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Args = chapters::parse_args();
    exit_on_input_error(check_checkpointing(&args));
    let p = exit_on_input_error(Params::from(&args));
    exit_on_input_error(init::check_density(args.density));
    // The output helpers create `--out` on their first write, after the run: a refused input leaves
    // nothing behind.
    if args.sweep {
        sweep(&args, p)
    } else {
        single(&args, p)
    }
}
