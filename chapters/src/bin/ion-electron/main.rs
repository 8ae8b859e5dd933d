//! `ion-electron`: the two-species model of Problem 2.5. Like kinds repel as hard disks of diameter σ.
//! An A and a B have no core, and get potential energy −ε while their centres are closer than σ.
//!
//! A periodic box at area density ρ_A (πNσ²/4A) is cooled in stages from a hot gas. At each stage the
//! velocities are rescaled to the stage's temperature for a relaxation run (a velocity-rescaling
//! thermostat, applied once per collision per particle). The measurement then runs at constant energy
//! and records: the time-averaged potential energy per particle (exact, since U is constant between
//! events), the mean squared displacement and diffusion coefficient (from exact flights), g_AA, g_AB
//! and g_BB, the global bond-orientational orders Ψ₆ of like neighbours and Ψ₄ of unlike ones (1 for
//! an alternating square lattice), and a snapshot. `--map` repeats the cooling at several densities
//! for a small phase map. The stages run in the order given, so a list that cools and then heats
//! again traces a hysteresis loop.

use chapters::driver::{self, Common, Driver, RunResult, Study};
use chapters::exit_on_input_error;
use chapters::output::{Headline, Summary, write_csv};
use chapters::plot::{Chart, Figure, Panels, Series};
use clap::Parser;
use engine::stats::mean_stderr;
use engine::{AreaDensity, DiskCount};
use engine::{
    Free, InputError, Observer, PairPotential, Particle, Scene, Simulation, Species, Steps, Vec2,
    init,
};
use indicatif::ProgressBar;

use rayon::prelude::*;

use std::time::Instant;

mod system;
use system::*;

#[derive(Parser, Debug)]
#[command(
    about = "The ion–electron model: gas, liquid and solid of two species (Problem 2.5)",
    allow_negative_numbers = true
)]
struct Args {
    /// Number of disks (half A, half B).
    #[arg(long, default_value = "1024")]
    n: DiskCount,
    /// Area density ρ_A = πNσ²/(4A).
    #[arg(long, default_value = "0.3")]
    density: AreaDensity,
    /// Temperatures k_BT/ε of the stages, in the order they run (comma separated): the default cools
    /// a hot gas; a list that heats again after cooling traces a hysteresis loop.
    #[arg(
        long,
        default_value = "2,1,0.6,0.4,0.3,0.25,0.2,0.15,0.1",
        value_delimiter = ','
    )]
    temperatures: Vec<f64>,
    /// Collisions per particle of relaxation at each stage.
    #[arg(long, default_value_t = 200)]
    relax: u64,
    /// Collisions per particle measured at each stage.
    #[arg(long, default_value_t = 400)]
    collisions: u64,
    /// Blocks per stage for the error bars.
    #[arg(long, default_value_t = 10)]
    blocks: usize,
    /// Also cool at ρ_A = 0.1, 0.2, 0.4, 0.5 for a phase map.
    #[arg(long)]
    map: bool,
    #[command(flatten)]
    common: Common,
}

fn check(args: &Args) -> Result<(), InputError> {
    if !(4..=100_000).contains(&args.n.get()) || !args.n.get().is_multiple_of(2) {
        return Err(InputError::range("n", args.n, "an even number 4 … 100000"));
    }
    if args.temperatures.is_empty() {
        return Err(InputError::range("temperatures", "none", "at least one"));
    }
    for &t in &args.temperatures {
        init::check_temperature(t).map_err(|_| InputError::range("temperatures", t, "each > 0"))?;
    }
    if !(2..=1000).contains(&args.blocks) {
        return Err(InputError::range("blocks", args.blocks, "2 … 1000"));
    }
    if args.collisions == 0 {
        return Err(InputError::range("collisions", 0, "≥ 1 per particle"));
    }
    Ok(())
}

impl Study for Args {
    const NAME: &'static str = "ion-electron";
    fn check(&self) -> Result<(), InputError> {
        check(self)
    }
    fn run(&self, driver: &Driver) -> RunResult {
        let args = self;
        let (n, plan) = if args.common.quick {
            (
                args.n.at_most(256),
                (args.relax.min(20), args.collisions.min(40)),
            )
        } else {
            (args.n, (args.relax, args.collisions))
        };
        exit_on_input_error(build(n, args.density.get(), args.common.seed).map(|_| ()));
        let densities: Vec<f64> = if args.map {
            vec![0.1, 0.2, args.density.get(), 0.4, 0.5]
        } else {
            vec![args.density.get()]
        };
        let clock = Instant::now();
        let stages = (densities.len() * args.temperatures.len()) as u64;
        let bar = driver.steps(stages, "stages");
        let runs: Vec<Vec<Stage>> = densities
            .par_iter()
            .map(|&rho| cool(args, rho, plan, n, &bar))
            .collect();
        bar.finish_and_clear();
        let wall = clock.elapsed().as_secs_f64();
        let main_run = runs
            .iter()
            .find(|r| r[0].density == args.density.get())
            .expect("the main density");
        let last = main_run.last().expect("at least one stage");

        let w = R_MAX / RDF_BINS as f64;
        let rows: Vec<Vec<f64>> = (0..RDF_BINS)
            .map(|k| {
                vec![
                    (k as f64 + 0.5) * w,
                    last.rdf[0][k],
                    last.rdf[1][k],
                    last.rdf[2][k],
                ]
            })
            .collect();
        write_csv(
            &args.common.out,
            "rdf.csv",
            &["r", "g_AA", "g_AB", "g_BB"],
            &rows,
        )?;
        let stage_rows: Vec<Vec<f64>> = runs.iter().flatten().map(Stage::row).collect();
        write_csv(&args.common.out, "stages.csv", &Stage::COLUMNS, &stage_rows)?;
        let rdf_chart = |s: &Stage| Chart {
            title: format!("k_BT/ε = {:.2} ({})", s.temperature, phase(s)),
            x_label: "r (σ)".into(),
            y_label: "g(r)".into(),
            series: ["g_AA", "g_AB", "g_BB"]
                .iter()
                .enumerate()
                .map(|(k, name)| {
                    Series::line(
                        *name,
                        (0..RDF_BINS)
                            .map(|b| ((b as f64 + 0.5) * w, s.rdf[k][b]))
                            .collect(),
                    )
                })
                .collect(),
        };
        let picks = [0, main_run.len() / 2, main_run.len() - 1];
        Panels {
            charts: picks.iter().map(|&k| rdf_chart(&main_run[k])).collect(),
            columns: 3,
        }
        .write(&args.common.out, "rdf")?;
        let snap = |s: &Stage| Chart {
            title: format!("k_BT/ε = {:.2}", s.temperature),
            x_label: "x (σ)".into(),
            y_label: "y (σ)".into(),
            series: ["A", "B"]
                .iter()
                .enumerate()
                .map(|(k, name)| {
                    Series::data(
                        *name,
                        s.snapshot
                            .iter()
                            .filter(|p| p.1 == k)
                            .map(|p| (p.0.x, p.0.y))
                            .collect(),
                        None,
                    )
                })
                .collect(),
        };
        Panels {
            charts: picks.iter().map(|&k| snap(&main_run[k])).collect(),
            columns: 3,
        }
        .write(&args.common.out, "snapshots")?;
        let against_t = |f: fn(&Stage) -> (f64, f64), label: &str| Chart {
            title: format!("{label} against temperature"),
            x_label: "k_BT/ε".into(),
            y_label: label.into(),
            series: runs
                .iter()
                .map(|r| {
                    Series::data(
                        format!("ρ_A = {}", r[0].density),
                        r.iter().map(|s| (s.temperature, f(s).0)).collect(),
                        Some(r.iter().map(|s| f(s).1).collect()),
                    )
                })
                .collect(),
        };
        Panels {
            charts: vec![
                against_t(|s| s.energy, "U/(Nε)"),
                against_t(|s| s.diffusion, "D (σ√(ε/m))"),
                against_t(|s| s.psi6, "⟨|ψ₆|⟩"),
            ],
            columns: 3,
        }
        .write(&args.common.out, "phases")?;

        // the phase map: every stage at (ρ_A, T), by its label
        Chart {
            title: "Phase map of the ion–electron model (labels from D and U/N)".into(),
            x_label: "area density ρ_A".into(),
            y_label: "k_BT/ε".into(),
            series: ["gas", "liquid", "solid"]
                .iter()
                .map(|&label| {
                    Series::data(
                        label,
                        runs.iter()
                            .flatten()
                            .filter(|s| phase(s) == label)
                            .map(|s| (s.density, s.temperature))
                            .collect(),
                        None,
                    )
                })
                .collect(),
        }
        .write(&args.common.out, "phase_map")?;

        let total: u64 = runs.iter().flatten().map(|s| s.collisions).sum();
        let mut summary = Summary::default();
        summary.input("n", n.get());
        summary.input("density", args.density.get());
        summary.input("temperatures", args.temperatures.clone());
        summary.input("relax_collisions_per_particle", plan.0);
        summary.input("collisions_per_particle", plan.1);
        summary.input("blocks", args.blocks);
        summary.input("map", args.map);
        summary.input("seed", args.common.seed);
        summary.input("quick", args.common.quick);
        summary.run("collisions", total);
        summary.run("wall_seconds", wall);
        summary.run("collisions_per_second", total as f64 / wall);
        let headline = |x: (f64, f64), what: &str| {
            let source = format!(
                "{what} at the coldest stage (k_BT/ε = {:.3}), ρ_A = {}; block errors",
                last.temperature, args.density
            );
            Headline::measured(x, None, &source)
        };
        summary.result(
            "potential_energy_per_particle",
            headline(last.energy, "time-averaged U/(Nε)"),
        );
        summary.result("diffusion", headline(last.diffusion, "MSD/(4t)"));
        summary.result("psi6", headline(last.psi6, "mean |ψ₆| of like neighbours"));
        summary.result(
            "psi4",
            headline(last.psi4, "mean |ψ₄| of unlike neighbours"),
        );
        let path = summary.write(&args.common.out)?;
        println!("ion–electron model, N = {n}: {total} collisions in {wall:.1} s");
        for s in runs.iter().flatten() {
            println!(
                "  ρ_A = {:.2}  T = {:.3}: U/N = {:+.4} ± {:.4}, D = {:.4} ± {:.4}, ψ₆ = {:.3} ± {:.3}, ψ₄ = {:.3}  {}  ({:.1} s)",
                s.density,
                s.temperature,
                s.energy.0,
                s.energy.1,
                s.diffusion.0,
                s.diffusion.1,
                s.psi6.0,
                s.psi6.1,
                s.psi4.0,
                phase(s),
                s.seconds
            );
        }
        println!("wrote {} and rdf.csv, stages.csv, plots", path.display());
        Ok(())
    }
}

fn main() {
    driver::main::<Args>()
}

#[cfg(test)]
mod tests {
    use super::*;
    use engine::{Disk, Walls};

    /// An alternating square lattice of spacing 0.9σ: four unlike neighbours at 0.9σ along the axes,
    /// four like ones at 1.27σ along the diagonals.
    fn square_ionic_crystal(side: usize) -> Simulation {
        let a = 0.9;
        let l = a * side as f64;
        let mut scene = Scene::new(l, l, Walls::periodic());
        with_two_kinds(&mut scene);
        let disks: Vec<Disk> = (0..side * side)
            .map(|k| {
                let (i, j) = (k % side, k / side);
                Disk {
                    r: Vec2::new((i as f64 + 0.5) * a, (j as f64 + 0.5) * a),
                    v: Vec2::new(0.1 * ((k % 7) as f64 - 3.0), 0.1 * ((k % 5) as f64 - 2.0)),
                    species: (i + j) % 2,
                }
            })
            .collect();
        Simulation::new(&scene, &disks, Free, 1).unwrap()
    }

    #[test]
    fn a_square_ionic_crystal_has_four_fold_unlike_order_and_no_six_fold_order() {
        let (_, psi6, psi4) = structure(&square_ionic_crystal(16));
        assert!((psi4 - 1.0).abs() < 1e-9, "ψ₄ = {psi4}");
        assert!(psi6 < 1e-9, "Ψ₆ = {psi6}");
    }

    #[test]
    fn the_gas_of_the_first_stage_has_neither_order() {
        let sim = exit_on_input_error(build(DiskCount::new(1024).unwrap(), 0.3, 1));
        let mut sim = sim;
        sim.run_collisions(20 * 1024, &mut ());
        let (_, psi6, psi4) = structure(&sim);
        // about 1/√(bonds) without order
        assert!(psi4 < 0.15 && psi6 < 0.15, "ψ₄ = {psi4}, Ψ₆ = {psi6}");
    }
}
