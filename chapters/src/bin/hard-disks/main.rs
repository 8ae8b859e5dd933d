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

mod report;
mod system;
use report::*;
use system::*;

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
