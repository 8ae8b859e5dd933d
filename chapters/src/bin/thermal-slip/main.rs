//! `thermal-slip`: a dilute gas slips along walls that carry a temperature gradient (notes §2.4, §2.7,
//! eq 58, Table 5, Fig. 7 left).
//!
//! A square box of side L = √(N/n) (n = N/L² the number density of Table 5, n = 4ρ_A/π), thermal
//! non-slip floor at T_b = 1 and ceiling at T_t, no gravity. Two stages, as in the notes:
//!
//! - **(A)** periodic sides: the gas settles into the one-dimensional conduction profile T(z);
//! - **(B)** the sides become thermal non-slip walls at that T(z) (engine [`Wall::ProfiledNonSlip`],
//!   interpolated between the rows of (A)), and the gas flows: along the side walls towards the hot
//!   floor, back up through the middle.
//!
//! (B) measures on a mesh whose cells are about a mean free path ℓ wide the velocity v_z of the gas in
//! the columns next to the side walls, and the heat flux q and pressure p of the bulk, against
//! v_z = −q/(8p) (eq 58). Both stages run several independent initial conditions in parallel;
//! error bars are from blocks. `--table5` runs both systems of Table 5.

use chapters::checkpoint;
use chapters::driver::{self, Common, Driver, RunResult, Study};
use chapters::exit_on_input_error;
use chapters::fields::{FieldMap, cell_means, write_cells, write_profile};
use chapters::output::{Headline, Summary, write_csv};
use chapters::plot::{Chart, Figure, Series};
use chapters::stationary::{
    Gas, MeshRun, MeshStages, Schedule, SquareGas, Stage, StagePlan, over, replicas,
};
use clap::Parser;
use engine::mesh::Block;
use engine::{
    AreaDensity, Counters, DiskCount, Free, InputError, Scene, Simulation, Vec2, Wall, Walls, init,
};
use rand::SeedableRng;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::path::Path;
use std::time::Instant;

mod report;
mod system;
use report::*;
use system::*;

#[derive(Parser, Debug)]
#[command(
    about = "Thermal slip of a dilute gas along walls with a temperature gradient (notes §2.7, Table 5). \
             Each stage relaxes for --relax; --measure and --collisions are those of stage (B), and \
             (A) measures a fifth of them",
    allow_negative_numbers = true
)]
struct Args {
    /// Number of disks.
    #[arg(long, default_value = "1444")]
    n: DiskCount,
    /// Area density ρ_A = πNσ²/(4L²) [default: π/4 × 0.05, Table 5's n = N/L² = 0.05].
    #[arg(long)]
    density: Option<AreaDensity>,
    /// Temperature of the ceiling, in units of the floor's (0 < T_t/T_b < 1).
    #[arg(long, default_value_t = 0.1)]
    t_top: f64,
    /// Mesh cells per side [default: L/ℓ rounded, cells about a mean free path wide].
    #[arg(long)]
    mesh: Option<usize>,
    // each stage relaxes for --relax; --measure and --collisions are those of (B), and (A)
    // measures a fifth of them (the about text says so)
    #[command(flatten)]
    schedule: Schedule,
    /// The side walls of stage (B): thermal non-slip walls carrying the profile of (A) (the notes'
    /// experiment), or specular walls, which carry no temperature gradient.
    #[arg(long, value_enum, default_value_t = SideWalls::Profiled)]
    sides: SideWalls,
    /// Run both systems of Table 5 (N = 1444, n = 0.05 and N = 8100, n = 0.01).
    #[arg(long)]
    table5: bool,
    #[command(flatten)]
    common: Common,
    #[command(flatten)]
    saving: checkpoint::Flags,
}

impl Study for Args {
    const NAME: &'static str = "thermal-slip";
    const FIXED_BY_CHECKPOINT: &'static [&'static str] = &[
        "n", "density", "t_top", "sides", "mesh", "table5", "Schedule",
    ];
    const DEFAULTS: &'static [(&'static str, &'static str)] = &[
        ("relax", "10"),
        ("measure", "100"),
        ("runs", "2"),
        ("blocks", "20"),
    ];
    fn check(&self) -> Result<(), InputError> {
        self.schedule.check(2)
    }
    fn run(&self, driver: &Driver) -> RunResult {
        study(self, driver)
    }
}

fn main() {
    driver::main::<Args>()
}

/// Both stages of every system, analysed and reported.
fn study(args: &Args, driver: &Driver) -> RunResult {
    let (progress, wall) = driver.run_stages(|| new_progress(args))?;
    let mut stages = progress.done.into_iter();
    let outcomes: Vec<(Outcome, Plan)> = progress
        .states
        .systems
        .iter()
        .zip(&progress.states.plans)
        .map(|(&s, &plan)| {
            let (a, b) = (stages.next().expect("[A]"), stages.next().expect("[B]"));
            (Outcome::new(s, a, b), plan)
        })
        .collect();
    let mut summary = driver.summary();
    let first = &outcomes[0].0.system;
    summary.input("n", first.n);
    summary.input("density", first.density.get());
    summary.input("number_density", first.number_density());
    summary.input("t_bottom", T_BOTTOM);
    summary.input("t_top", args.t_top);
    summary.input("sides", format!("{:?}", args.sides).to_lowercase());
    summary.input("mesh", first.mesh);
    summary.input("relax_tau", args.schedule.relax);
    summary.input("measure_tau", args.schedule.measure);
    summary.input("runs", args.schedule.runs);
    summary.input("blocks", args.schedule.blocks);
    summary.input("table5", args.table5);
    let total = outcomes
        .iter()
        .flat_map(|(o, _)| [o.a.counters, o.b.counters])
        .fold(Counters::default(), |a, c| a + c);
    let cpu: f64 = outcomes
        .iter()
        .map(|(o, _)| o.a.seconds + o.b.seconds)
        .sum();
    summary.cost(total, cpu);
    summary.run("wall_seconds", wall);
    summary.run(
        "note",
        "counts and seconds cover both stages, relaxation included, of every system and initial condition; rates per core",
    );
    let mut table = Vec::new();
    println!("thermal slip, T_t/T_b = {}:", args.t_top);
    for (k, (o, plan)) in outcomes.iter().enumerate() {
        // the first system writes into the output folder, the second into a folder of its own
        let dir = if k == 0 {
            driver.out().to_path_buf()
        } else {
            driver.out().join(format!("n{}", o.system.n))
        };
        write_system(o, &dir)?;
        summarize(&mut summary, o, if k == 0 { "" } else { "_8100" });
        summary.run(
            &format!("collisions_per_block_B_n{}", o.system.n),
            plan.per_block_b,
        );
        summary.run(&format!("tau_n{}", o.system.n), o.system.tau());
        let ell = o.system.mean_free_path();
        table.push(vec![
            o.system.n.get() as f64,
            o.system.number_density(),
            args.t_top,
            ell,
            o.system.side(),
            o.v_slip.0,
            o.v_slip.1,
            o.q_over_8p.0,
            o.q_over_8p.1,
            o.p.0,
            o.q.0,
        ]);
        println!(
            "  N = {:5}, n = {:.3}, ℓ = {:.1}, L = {:.0}, {} × {} mesh: v_z = {:+.4} ± {:.4} against −q/(8p) = {:+.4} ± {:.4} (p = {:.5}, q = {:.5}); notes: {}",
            o.system.n,
            o.system.number_density(),
            ell,
            o.system.side(),
            o.system.mesh,
            o.system.mesh,
            o.v_slip.0,
            o.v_slip.1,
            -o.q_over_8p.0,
            o.q_over_8p.1,
            o.p.0,
            o.q.0,
            notes_row(o.system.n).map_or("—".into(), |r| format!(
                "|v_z| = {}, |q/8p| = {}",
                r.0, r.1
            ))
        );
    }
    write_csv(
        driver.out(),
        "table5.csv",
        &[
            "n",
            "number_density",
            "t_top",
            "mean_free_path",
            "l",
            "v_z",
            "v_z_stderr",
            "q_over_8p",
            "q_over_8p_stderr",
            "p",
            "q",
        ],
        &table,
    )?;
    let path = summary.write(driver.out())?;
    println!(
        "{} collisions in {:.1} s; wrote {} and profile.csv, table5.csv, plots",
        total.collisions,
        wall,
        path.display()
    );
    Ok(())
}
