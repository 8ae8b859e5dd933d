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
use chapters::driver::{self, Common, Driver, RunResult, Study};
use chapters::film;
use chapters::output::{Headline, Summary, write_csv};
use chapters::plot::{Chart, Figure, Series};
use clap::Parser;
use engine::stats::{self, mean_stderr};
use engine::{
    AreaDensity, Counters, DiskCount, Free, InputError, Observer, Particle, Simulation,
    SpeedHistogram, init, theory,
};

use serde::{Deserialize, Serialize};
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
    #[arg(long, default_value = "24000")]
    n: DiskCount,
    /// Area density ρ_A = πNσ²/(4L²) (eq 2), 0 < ρ_A < 0.9069.
    #[arg(long, default_value = "0.16")]
    density: AreaDensity,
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
    /// Measure the equation of state over ρ_A = 0.05 … 0.70.
    #[arg(long)]
    sweep: bool,
    #[command(flatten)]
    common: Common,
    #[command(flatten)]
    saving: checkpoint::Flags,
    #[command(flatten)]
    film: film::Flags,
}

impl Study for Args {
    const NAME: &'static str = "hard-disks";
    const FIXED_BY_CHECKPOINT: &'static [&'static str] =
        &["n", "density", "relax", "blocks", "seed", "quick"];
    const RESUME_ACCEPTS: &'static str = "--collisions (the new total), --out and --checkpoint";

    fn check(&self) -> Result<(), InputError> {
        if self.sweep && (self.saving.checkpoint.is_some() || self.saving.resume.is_some()) {
            return Err(InputError::Contradiction(
                "checkpoint/resume: a --sweep runs many states at once; checkpoint single runs"
                    .into(),
            ));
        }
        if self.sweep && self.film.animate.is_some() {
            return Err(InputError::Contradiction(
                "animate: a --sweep runs many states at once; film a single run".into(),
            ));
        }
        self.film.check()?;
        Params::from(self).map(|_| ())
    }
    fn run(&self, driver: &Driver) -> RunResult {
        let p = Params::from(self)?;
        // The output helpers create `--out` on their first write, after the run: a refused input
        // leaves nothing behind.
        if self.sweep {
            sweep(self, driver, p)
        } else {
            single(self, driver, p)
        }
    }
}

fn main() {
    driver::main::<Args>()
}
