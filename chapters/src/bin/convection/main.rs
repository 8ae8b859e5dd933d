//! `convection`: Rayleigh–Bénard convection of hard disks (notes §5, Fig. 12, eq 96).
//!
//! N unit disks in a square box at area density ρ_A, gravity g along −z, thermal slip floor at T_b = 1
//! and ceiling at T_t, specular sides: every wall is stress-free, the setting of the Oberbeck–
//! Boussinesq value Ra_c = 8π⁴ ≈ 779 for one roll in a square box. The controls are Fr = gL/ΔT
//! (eq 94) and Ra = (ΔT/T)² (N Fr/λ) J(n) (eq 95), J from Enskog's transport coefficients and
//! Henderson's equation of state ([`j_factor`]); they fix ΔT and g.
//!
//! The order parameter is the circulation of the velocity field about the centre of the box,
//! C = (2π/N) Σ (r − r_c) × v: the circulation ∮v·dl of the circle through each disk, averaged over
//! the disks. It is sampled about once per collision per disk and averaged over cycles. The default
//! run shows a convective and a marginal case (Fig. 12: time series and histograms, and the fields of
//! the roll); `--onset` sweeps Ra at fixed Fr with three initial conditions per point, classifies each
//! run by the notes' sign-change rule and fits C² against Ra for Ra_c (eq 96).

use chapters::checkpoint::{self, Resumable};
use chapters::driver::{self, Common, Driver, RunResult, Study};
use chapters::exit_on_input_error;
use chapters::fields::{FieldMap, cell_means, write_cells};
use chapters::output::{Headline, Summary, read_summary, write_csv};
use chapters::plot::{Chart, Figure, Panels, Series};
use chapters::stationary::{Gas, SquareGas, measure_block};
use clap::Parser;
use engine::mesh::{Block, Mesh};
use engine::stats::{line_fit, mean_stderr};
use engine::{AreaDensity, DiskCount};
use engine::{Gravity, InputError, Scene, Simulation, Vec2, Wall, Walls, init, theory};
use rand::SeedableRng;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::time::Instant;

mod figure12;
mod map;
mod onset;
mod system;
use figure12::*;
use map::*;
use onset::*;
use system::*;

/// Rayleigh–Bénard convection of hard disks: circulation, Fig. 12, and the onset Ra_c (notes §5)
#[derive(Parser, Debug)]
#[command(allow_negative_numbers = true)]
struct Args {
    #[command(flatten)]
    gas: Gas,
    /// Rayleigh numbers of the runs (eq 95), comma separated [default: 1700 and 1250, a convective
    /// and a marginal case for Fig. 12].
    #[arg(long, value_delimiter = ',')]
    ra: Vec<f64>,
    /// Froude number Fr = gL/ΔT (eq 94).
    #[arg(long, default_value_t = 1.0)]
    fr: f64,
    /// The side walls: specular (stress-free, the notes' §5), or thermal non-slip walls carrying
    /// the conduction profile, T falling linearly from T_b at the floor to T_t at the ceiling
    /// (rigid, conducting sides).
    #[arg(long, value_enum, default_value_t = Sides::Specular)]
    sides: Sides,
    /// Sweep Ra at this Fr for the onset of convection (eq 96) instead of the Fig. 12 runs.
    #[arg(long)]
    onset: bool,
    /// Classify the (Ra, Fr) plane (Ra 300 … 2400, Fr 0.5 … 1.7, two initial conditions each).
    #[arg(long, conflicts_with = "onset")]
    map: bool,
    /// Merge the output folders of single runs into the (Ra, Fr) map instead of running
    /// (comma separated; the workflow in workflows/convection-map does this); with --onset, the
    /// onset study from such runs at one Fr.
    #[arg(long, value_delimiter = ',', num_args = 1..)]
    merge: Vec<PathBuf>,
    /// Collisions of relaxation per run [default: 10 000 000; 500 000 with --quick].
    #[arg(long)]
    relax: Option<u64>,
    /// Collisions measured per run [default: 51 200 000 for Fig. 12 (400 cycles), 10 000 000 per
    /// onset run].
    #[arg(long)]
    collisions: Option<u64>,
    /// Collisions per cycle of the circulation's time series (the notes' 256 000).
    #[arg(long, default_value_t = 128_000)]
    cycle: u64,
    /// Initial conditions per Ra with --onset.
    #[arg(long, default_value_t = 3)]
    runs: usize,
    #[command(flatten)]
    common: Common,
    #[command(flatten)]
    saving: checkpoint::Flags,
}

impl Args {
    /// The state the flags describe (a reduced N with --quick), at the first Ra.
    fn base(&self) -> State {
        State {
            gas: self.gas.reduced(&self.common, 400),
            ra: self.ra.first().copied().unwrap_or(default_ras(self)[0]),
            fr: self.fr,
            sides: self.sides,
        }
    }
}

impl Study for Args {
    const NAME: &'static str = "convection";
    const FIXED_BY_CHECKPOINT: &'static [&'static str] = &[
        "n",
        "density",
        "ra",
        "fr",
        "sides",
        "onset",
        "relax",
        "collisions",
        "cycle",
        "runs",
        "seed",
        "quick",
    ];
    const DEFAULTS: &'static [(&'static str, &'static str)] = &[("n", "1600"), ("density", "0.25")];
    fn check(&self) -> Result<(), InputError> {
        if !self.merge.is_empty() {
            return Ok(());
        }
        self.base().check()?;
        if !(1_000..=100_000_000).contains(&self.cycle) {
            return Err(InputError::range(
                "cycle",
                self.cycle,
                "1000 … 10⁸ collisions",
            ));
        }
        if !(1..=64).contains(&self.runs) {
            return Err(InputError::range("runs", self.runs, "1 … 64"));
        }
        if self.collisions.is_some_and(|c| c < 4 * self.cycle) {
            return Err(InputError::range(
                "collisions",
                self.collisions.unwrap_or(0),
                format!("≥ 4 cycles = {}", 4 * self.cycle),
            ));
        }
        Ok(())
    }
    fn run(&self, driver: &Driver) -> RunResult {
        if !self.merge.is_empty() {
            return merge(&self.merge, self);
        }
        let (context, runs) = match driver.resumed::<Context, Run>() {
            Some(saved) => saved,
            None => {
                let context = new_context(self, self.base())?;
                let runs = context.runs(driver.seed());
                let b = context.base;
                if !self.onset && !self.map {
                    println!(
                        "convection, N = {}, ρ_A = {}, Fr = {}: J = {:.4}, relaxation τ = {:.0}",
                        b.gas.n,
                        b.gas.density,
                        b.fr,
                        j_factor(b.gas.density.get()),
                        b.tau()
                    );
                }
                (context, runs)
            }
        };
        let clock = Instant::now();
        let runs = driver.advance(&context, runs)?;
        let wall = clock.elapsed().as_secs_f64();
        match context.mode {
            Mode::Onset => onset(&context, &runs, self, wall),
            Mode::Map => map(&context, &runs, self, wall),
            Mode::Fig12 => figure12(&runs, self),
        }
    }
}

fn main() {
    driver::main::<Args>()
}

/// Which study a set of runs belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
enum Mode {
    /// The Fig. 12 runs.
    Fig12,
    /// Ra sweep at one Fr (eq 96).
    Onset,
    /// The (Ra, Fr) plane, each point classified.
    Map,
}

/// What a set of runs is: saved with them in a checkpoint.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Context {
    base: State,
    plan: Plan,
    ras: Vec<f64>,
    frs: Vec<f64>,
    runs_per_ra: usize,
    mode: Mode,
}

impl Context {
    /// The states the runs visit: every (Ra, Fr) pair that the box can hold (ΔT < 0.95 T_b).
    fn states(&self) -> Vec<State> {
        self.frs
            .iter()
            .flat_map(|&fr| {
                self.ras.iter().map(move |&ra| State {
                    ra,
                    fr,
                    ..self.base
                })
            })
            .filter(|s| s.check().is_ok())
            .collect()
    }
    /// The runs, each state with its initial conditions (seeds `seed`, `seed` + 1, …).
    fn runs(&self, seed: u64) -> Vec<Run> {
        self.states()
            .into_iter()
            .flat_map(|s| {
                (0..self.runs_per_ra as u64).map(move |k| Run::new(s, self.plan, seed + k))
            })
            .collect()
    }
}

fn new_context(args: &Args, base: State) -> Result<Context, InputError> {
    let mode = if args.map {
        Mode::Map
    } else if args.onset {
        Mode::Onset
    } else {
        Mode::Fig12
    };
    let (ras, frs, runs_per_ra, relax, measured) = match mode {
        Mode::Onset => (
            onset_ras(args),
            vec![base.fr],
            args.runs,
            10_000_000,
            10_000_000,
        ),
        // the plane of §5.1: Ra 300 … 2400 and Fr 0.5 … 1.7, shorter runs
        Mode::Map if args.common.quick => {
            (vec![150.0, 450.0], vec![0.7, 1.3], 2, 500_000, 1_000_000)
        }
        Mode::Map => (
            (1..=8).map(|k| 300.0 * k as f64).collect(),
            vec![0.5, 0.8, 1.1, 1.4, 1.7],
            2,
            5_000_000,
            5_000_000,
        ),
        Mode::Fig12 if args.ra.is_empty() => {
            (default_ras(args), vec![base.fr], 1, 10_000_000, 51_200_000)
        }
        Mode::Fig12 => (args.ra.clone(), vec![base.fr], 1, 10_000_000, 51_200_000),
    };
    if mode != Mode::Map {
        for &ra in &ras {
            State { ra, ..base }.check()?;
        }
    }
    let quick = if args.common.quick {
        (500_000, 1_000_000)
    } else {
        (relax, measured)
    };
    Ok(Context {
        base,
        plan: Plan {
            relax: args.relax.unwrap_or(quick.0),
            collisions: args.collisions.unwrap_or(quick.1),
            cycle: args.cycle,
            mesh: mode == Mode::Fig12,
        },
        ras,
        frs,
        runs_per_ra,
        mode,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_onset_fit_finds_the_knee_of_a_hockey_stick() {
        // C² = 3 + 0.02 (Ra − 700) above 700, with ±2 % wiggles
        let points: Vec<(f64, f64, f64)> = (0..30)
            .map(|k| {
                let ra = 300.0 + 50.0 * k as f64;
                let y = 3.0 + 0.02 * (ra - 700.0).max(0.0);
                (ra, y * (1.0 + 0.02 * (k as f64 * 1.7).sin()), 0.05 * y)
            })
            .collect();
        let (rc, err, a, b) = onset_fit(&points);
        assert!((rc - 700.0).abs() < 25.0 && err < 60.0, "{rc} ± {err}");
        assert!((a - 0.02).abs() < 0.002 && (b - 3.0).abs() < 0.2, "{a} {b}");
    }

    #[test]
    fn j_is_the_dilute_gas_value_at_low_density() {
        // ideal gas: α = 1/T, c_p = 2, η₀ = 0.511/√π, k₀ = 2.058/√π, so J = 2n π/(0.511 × 2.058)
        let rho = 1e-6;
        let n = 4.0 * rho / PI;
        let dilute = 2.0 * n * PI / (0.511 * 2.058);
        assert!((j_factor(rho) / dilute - 1.0).abs() < 1e-4);
    }
}
