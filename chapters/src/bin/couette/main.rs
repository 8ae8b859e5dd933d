//! `couette`: plane Couette flow of a dilute gas of hard disks against Grad's theory (notes §§6–7,
//! eqs 97–117, Figs 13–16).
//!
//! The system of §6.1: an L × L box, periodic along x, between thermal non-slip walls at
//! y = ±L/2 sliding with ±v₀ at T₀ = 1 (engine [`Wall::MovingThermal`]), ρ_A = 0.01. The gas shears,
//! heats up in the middle and sends heat to the walls, with a heat flux along the flow as well. Each
//! state relaxes for `--relax` thermal relaxation times, then is measured on the observation mesh in
//! blocks, over `--runs` independent initial conditions in parallel (error bars from blocks).
//!
//! Measured against Grad's closed solution of §6.4 (engine::grad_couette) as the notes' §7 does:
//! the uniform stresses P_xy and P_yy give the strain γ* (eq 110) and K (eq 114); a least-squares fit
//! of eq 113 (corrected) to T(y) gives T_max; then T'(y), q_y (eq 115), q_x (eq 111) and p (eq 97)
//! are the theory's profiles beside the measured ones, and γ(y) = τ v_x' (eq 98) is measured row by
//! row. `--sweep` adds the notes' v₀ series 0.25 … 128 for the non-linear law ξ(γ) against Newton's.

use chapters::checkpoint;
use chapters::driver::{self, Common, Driver, RunResult, Study};
use chapters::exit_on_input_error;
use chapters::fields::write_profile;
use chapters::output::{Headline, Summary, read_summary, read_table, write_csv};
use chapters::plot::{Chart, Figure, Series};
use chapters::stationary::{
    Gas, MeshRun, MeshStages, Plan, Schedule, SquareGas, Stage, StagePlan, over, replicas,
};
use clap::Parser;
use engine::Fields;
use engine::grad_couette::{self as grad, TemperatureProfile};
use engine::mesh::Block;
use engine::{AreaDensity, DiskCount};
use engine::{Counters, Free, InputError, Scene, Simulation, Vec2, Wall, Walls, init};
use rand::SeedableRng;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;

mod analysis;
mod report;
mod sweep;
mod system;
use analysis::*;
use report::*;
use sweep::*;
use system::*;

#[derive(Parser, Debug)]
#[command(
    about = "Plane Couette flow of a dilute hard-disk gas against Grad's theory (notes §§6–7)",
    allow_negative_numbers = true
)]
struct Args {
    /// Number of disks; several, comma-separated, run each (the first is the main system).
    #[arg(long, value_delimiter = ',', default_value = "7680")]
    n: Vec<DiskCount>,
    /// Area density ρ_A.
    #[arg(long, default_value = "0.01")]
    density: AreaDensity,
    /// Speed of the walls, ±v₀ (in units of √(k_BT₀/m)).
    #[arg(long, default_value_t = 1.4)]
    v0: f64,
    /// Also run the notes' series v₀ = 0.25, 0.5, …, 128 (§6.1) at every N.
    #[arg(long)]
    sweep: bool,
    /// Run every N after the first at the ε (eq 108) of the first, v₀ scaled by √(N/N₁), as the
    /// notes compare their two systems "with about the same strain" (Figs 14, 16).
    #[arg(long)]
    same_strain: bool,
    /// Mesh cells per side [default: 20 for N = 7680, 23 for N = 2539 as in §7, else about 19 disks
    /// per cell].
    #[arg(long)]
    mesh: Option<usize>,
    #[command(flatten)]
    schedule: Schedule,
    /// Merge the output folders of single runs into sweep.csv and the ξ(γ) chart instead of
    /// running (comma separated; the workflow in workflows/couette-sweep does this).
    #[arg(long, value_delimiter = ',', num_args = 1..)]
    merge: Vec<PathBuf>,
    #[command(flatten)]
    common: Common,
    #[command(flatten)]
    saving: checkpoint::Flags,
}

impl Study for Args {
    const NAME: &'static str = "couette";
    const FIXED_BY_CHECKPOINT: &'static [&'static str] = &[
        "n",
        "density",
        "v0",
        "sweep",
        "same_strain",
        "mesh",
        "Schedule",
    ];
    const DEFAULTS: &'static [(&'static str, &'static str)] = &[
        ("relax", "20"),
        ("measure", "200"),
        ("runs", "2"),
        ("blocks", "20"),
    ];
    fn check(&self) -> Result<(), InputError> {
        if !self.merge.is_empty() {
            return Ok(());
        }
        if self.n.is_empty() || self.n.len() > 8 {
            return Err(InputError::range("n", self.n.len(), "1 … 8 values"));
        }
        self.schedule.check(2)
    }
    fn run(&self, driver: &Driver) -> RunResult {
        if self.merge.is_empty() {
            study(self, driver)
        } else {
            merge(&self.merge, driver.out())
        }
    }
}

fn main() {
    driver::main::<Args>()
}

/// The states, each over its initial conditions, analysed and reported.
fn study(args: &Args, driver: &Driver) -> RunResult {
    let (progress, wall) = driver.run_stages(|| new_progress(args))?;
    let plans = progress.states.plans.clone();
    let analyses: Vec<Analysis> = progress
        .states
        .channels
        .iter()
        .zip(progress.done)
        .map(|(&c, stage)| Analysis::new(c, stage))
        .collect();
    let main = &analyses[0];
    let c = main.channel;
    let mut summary = driver.summary();
    summary.input("n", c.n);
    summary.input(
        "all_n",
        progress
            .states
            .channels
            .iter()
            .map(|c| c.n)
            .collect::<Vec<_>>(),
    );
    summary.input("density", c.density.get());
    summary.input("v0", c.v0);
    summary.input("t0", T0);
    summary.input("sweep", progress.states.sweep);
    summary.input("same_strain", progress.states.same_strain);
    summary.input("mesh", c.mesh);
    summary.input("relax_tau", args.schedule.relax);
    summary.input("measure_tau", args.schedule.measure);
    summary.input("runs", progress.runs);
    summary.input("blocks", plans[0].blocks);
    summary.input("seed", progress.seed);
    summary.input("side", c.side());
    summary.input("mean_free_path", c.mean_free_path());
    summary.input("epsilon", c.epsilon());
    let total = analyses
        .iter()
        .fold(Counters::default(), |s, a| s + a.stage.counters);
    let cpu: f64 = analyses.iter().map(|a| a.stage.seconds).sum();
    summary.cost(total, cpu);
    summary.run("wall_seconds", wall);
    summary.run("state_collisions", main.stage.counters.collisions);
    summary.run("collisions_per_block", plans[0].per_block);
    summary.run("relaxation_collisions", plans[0].relax);
    summary.run("tau", c.tau());
    summary.run(
        "note",
        "counts and seconds cover every state and initial condition, relaxation included; rates per core",
    );
    summarize(&mut summary, main);
    for (k, a) in analyses.iter().enumerate() {
        let dir = if k == 0 {
            driver.out().to_path_buf()
        } else {
            driver
                .out()
                .join(format!("n{}-v0-{}", a.channel.n, a.channel.v0))
        };
        // the other systems at this state's wall speed, or at its strain with --same-strain
        let others: Vec<&Analysis> = analyses
            .iter()
            .filter(|o| o.channel.n != a.channel.n)
            .filter(|o| {
                o.channel.v0 == a.channel.v0
                    || (o.channel.epsilon() / a.channel.epsilon() - 1.0).abs() < 1e-9
            })
            .collect();
        write_state(a, &others, &dir)?;
        println!(
            "N = {:5}, v₀ = {:6}: ε = {:.4}, γ* = {:.5} ± {:.5} (eq 110), bulk γ = {:.5} ± {:.5}, ξ = {:.5} ± {:.5}, P_xy = {:.4e}, P_yy = {:.4e}, T_max = {}",
            a.channel.n,
            a.channel.v0,
            a.channel.epsilon(),
            a.gamma_theory.0,
            a.gamma_theory.1,
            a.gamma_bulk.0,
            a.gamma_bulk.1,
            a.xi.0,
            a.xi.1,
            a.p_xy.0,
            a.p_yy.0,
            a.theory
                .map_or("— (beyond eq 110)".into(), |p| format!("{:.4}", p.t_max)),
        );
    }
    if analyses.len() > 1 {
        write_sweep(analyses.iter().map(sweep_row).collect(), driver.out())?;
    }
    let path = summary.write(driver.out())?;
    println!(
        "{} collisions in {:.1} s ({:.2e} per CPU second); wrote {} and profiles.csv, plots",
        total.collisions,
        wall,
        total.collisions as f64 / cpu,
        path.display()
    );
    Ok(())
}
