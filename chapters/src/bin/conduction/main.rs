//! `conduction`: heat conduction across a gas of hard disks at rest under gravity (notes §4, Figs 8–11).
//!
//! N unit disks in a square box of side L = √(πN/(4ρ̄_A)); thermal slip floor at T_b = 1 and ceiling at
//! T_t = T_b − ΔT (C_t = ΔT/T_b, eq 86); specular sides; gravity g = Fr ΔT/L along −z (Fr of eq 94;
//! Fr ≈ H(ρ̄_A) keeps the density nearly flat). The gas starts at rest at T_b, relaxes, and is measured on
//! an M × M observation mesh in blocks, over several independent initial conditions run in parallel:
//!
//! - the row profiles of ρ_A, T, p and the equation-of-state ratio p/(n H T) (Fig. 8), beside the
//!   hydrostatic Navier–Stokes profiles of §4.4 ([`engine::hydrostatics`]);
//! - the heat flux through the bulk (every interior mesh line) and through both walls;
//! - the fluid temperatures T*_b, T*_t at the walls (the bulk profile extrapolated), ΔT*/ΔT against the
//!   notes' 0.85 and against the wall-jump estimate of eq 89 (corrected, see the book);
//! - k_sim = q L/ΔT* (eq 87) against k_theo, Enskog's k (eq 67) over the rows in series (eq 88).
//!
//! Times are in units of the slowest thermal relaxation time τ = L²/(π²κ), κ = k/(n c_p) (the book
//! derives it and resolves the notes' footnote); the relaxation curve measures it. `--sweep` runs the
//! studies of Figs 9–11 (ratio against C_t*, ρ̄_A and N).

use chapters::checkpoint::{self, Resumable};
use chapters::driver::{self, Common, Driver, RunResult, Study};
use chapters::exit_on_input_error;
use chapters::fields::{FieldMap, cell_means, write_cells, write_profile};
use chapters::film;
use chapters::output::{Headline, Summary, read_table, write_csv};
use chapters::plot::{Chart, Figure, Panels, Series};
use chapters::stationary::{Gas, Plan, Schedule, SquareGas, measure_block, over, replicas};
use clap::{Parser, ValueEnum};
use engine::hydrostatics::{Column, Profiles};
use engine::mesh::{Block, Mesh};
use engine::stats::{line_fit, mean_stderr};
use engine::{AreaDensity, DiskCount};
use engine::{
    Counters, Flight, Free, Gravity, InputError, Scene, Side, Simulation, Vec2, Wall, Walls,
};
use engine::{init, theory};
use rand::SeedableRng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::time::Instant;

mod analysis;
mod report;
mod study;
mod sweep;
mod system;
use analysis::*;
use report::*;
use study::*;
use sweep::*;
use system::*;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Sweep {
    /// k_sim/k_theo against C_t* (Fig. 9).
    Ct,
    /// Against the mean density, with Fr = H(ρ̄_A) (Fig. 10).
    Density,
    /// Against the number of disks (Fig. 11).
    N,
}

/// Heat conduction in a gas of hard disks under gravity: Figs 8–11 of the notes (§4)
#[derive(Parser, Debug)]
#[command(allow_negative_numbers = true)]
struct Args {
    #[command(flatten)]
    gas: Gas,
    /// Froude number Fr = m g L_Z/(k_B ΔT) (eq 94); 0 turns gravity off.
    #[arg(long, default_value_t = 1.56)]
    fr: f64,
    /// Reduced temperature difference C_t = ΔT/T_b (eq 86), 0 < C_t < 1.
    #[arg(long, default_value_t = 0.5)]
    ct: f64,
    /// The floor and the ceiling: thermal slip walls (the notes' §4), or non-slip ones, which
    /// thermalise the tangential velocity too.
    #[arg(long, value_enum, default_value_t = Floors::Slip)]
    walls: Floors,
    /// Observation mesh cells per side.
    #[arg(long, default_value_t = 15)]
    mesh: usize,
    // with --resume, --collisions may extend the measurement to a new total per initial condition
    #[command(flatten)]
    schedule: Schedule,
    /// Read --fr as Fr* = m g L_Z/(k_B ΔT*), on the bulk temperature difference (the notes' Figs 9–10):
    /// a short pilot run measures ΔT*/ΔT and sets g. The density sweep always holds Fr* = H(ρ̄_A).
    #[arg(long)]
    fr_star: bool,
    #[command(flatten)]
    saving: checkpoint::Flags,
    #[command(flatten)]
    film: film::Flags,
    /// A study of the conductivity ratio instead of one state.
    #[arg(long, value_enum)]
    sweep: Option<Sweep>,
    /// The values the sweep visits (comma separated) [default: C_t 0.1 … 0.9; ρ̄_A 0.1 … 0.5;
    /// N 100, 300, 900, 1521, 2500].
    #[arg(long, value_delimiter = ',')]
    values: Vec<f64>,
    /// With --sweep: merge the output folders of sweeps (each a sweep.csv, for example one-value
    /// sweeps run by workflows/conduction-series) into one table and chart instead of running.
    #[arg(long, value_delimiter = ',', num_args = 1..)]
    merge: Vec<PathBuf>,
    #[command(flatten)]
    common: Common,
}

fn check(args: &Args, state: &State) -> Result<(), InputError> {
    state.check()?;
    if !(4..=200).contains(&args.mesh) {
        return Err(InputError::range(
            "mesh",
            args.mesh,
            "4 … 200 cells per side",
        ));
    }
    // flow χ² needs B > 3 blocks (its mean at rest is (B − 1)/(B − 3))
    args.schedule.check(4)?;
    // the mesh must leave at least a disk's width per row
    if state.side() / (args.mesh as f64) < 1.0 {
        return Err(InputError::range(
            "mesh",
            args.mesh,
            format!("≤ {} cells per side for this box", state.side().floor()),
        ));
    }
    Ok(())
}

impl Args {
    /// The state the flags describe (a reduced N with --quick).
    fn base(&self) -> State {
        State {
            gas: self.gas.reduced(&self.common, 400),
            fr: self.fr,
            ct: self.ct,
            walls: self.walls,
        }
    }
}

impl Study for Args {
    const NAME: &'static str = "conduction";
    const FIXED_BY_CHECKPOINT: &'static [&'static str] = &[
        "n", "density", "fr", "ct", "walls", "mesh", "relax", "measure", "runs", "blocks",
        "fr_star",
    ];
    const DEFAULTS: &'static [(&'static str, &'static str)] = &[
        ("n", "1521"),
        ("density", "0.2"),
        ("relax", "10"),
        ("measure", "30"),
        ("runs", "4"),
        ("blocks", "10"),
    ];
    const RESUME_ACCEPTS: &'static str = "--collisions, --out and --checkpoint";
    fn check(&self) -> Result<(), InputError> {
        if self.sweep.is_some()
            && (self.saving.checkpoint.is_some() || self.saving.resume.is_some())
        {
            return Err(InputError::Contradiction(
                "checkpoint/resume: a --sweep runs many states; checkpoint single states".into(),
            ));
        }
        if self.sweep.is_some() && self.film.animate.is_some() {
            return Err(InputError::Contradiction(
                "animate: a --sweep runs many states at once; film a single state".into(),
            ));
        }
        self.film.check()?;
        check(self, &self.base())
    }
    fn run(&self, driver: &Driver) -> RunResult {
        if !self.merge.is_empty() {
            let sweep = self.sweep.ok_or_else(|| {
                InputError::Contradiction(
                    "--merge needs --sweep ct|density|n, the series the folders hold".into(),
                )
            })?;
            return merge(sweep, &self.merge, driver.out());
        }
        match self.sweep {
            None => {
                let (o, plan) = checkpointed_study(self.base(), self, driver)?;
                write_state(&o, plan, self, driver)
            }
            Some(sweep) => sweep_study(sweep, self, driver),
        }
    }
}

fn main() {
    driver::main::<Args>()
}

/// The states of a sweep, each over its initial conditions, in parallel.
fn sweep_study(sweep: Sweep, args: &Args, driver: &Driver) -> RunResult {
    let mut states = sweep_states(sweep, args.base(), &args.values)?;
    if driver.quick() {
        for s in &mut states {
            s.gas.n = s.gas.n.at_most(400);
        }
    }
    for s in &states {
        check(args, s)?;
    }
    let fr_star = args.fr_star || sweep == Sweep::Density;
    let outcomes = driver.sweep(&states, "states", |&s| {
        let s = if fr_star {
            with_fr_star(s, args, driver.seed())
        } else {
            s
        };
        study(s, plan_for(&s, args), args, driver.seed())
    });
    write_sweep(sweep, &outcomes, args, driver, plan_for(&states[0], args))
}
