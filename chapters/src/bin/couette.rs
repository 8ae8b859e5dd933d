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

use chapters::checkpoint::{self, CheckpointError, Session};
use chapters::fields::write_profile;
use chapters::output::{Headline, Summary, read_summary, read_table, write_csv};
use chapters::plot::{Chart, Figure, Series};
use chapters::stationary::{
    MeshRun, Stage, check_schedule, collisions_in, over, thermal_relaxation_time,
};
use chapters::{exit_on_input_error, parse_args};
use clap::Parser;
use engine::Fields;
use engine::grad_couette::{self as grad, TemperatureProfile};
use engine::mesh::Block;
use engine::{Counters, Free, InputError, Scene, Simulation, Vec2, Wall, Walls, init, theory};
use rand::SeedableRng;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Parser, Debug)]
#[command(
    about = "Plane Couette flow of a dilute hard-disk gas against Grad's theory (notes §§6–7)",
    allow_negative_numbers = true
)]
struct Args {
    /// Number of disks; several, comma-separated, run each (the first is the main system).
    #[arg(long, value_delimiter = ',', default_value = "7680")]
    n: Vec<usize>,
    /// Area density ρ_A.
    #[arg(long, default_value_t = 0.01)]
    density: f64,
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
    /// Relaxation, in thermal relaxation times τ = L²/(π²κ) at T₀.
    #[arg(long, default_value_t = 20.0)]
    relax: f64,
    /// Measurement per initial condition, in τ.
    #[arg(long, default_value_t = 200.0)]
    measure: f64,
    /// Collisions measured per initial condition (overrides --measure).
    #[arg(long)]
    collisions: Option<u64>,
    /// Independent initial conditions per state (run in parallel).
    #[arg(long, default_value_t = 2)]
    runs: usize,
    /// Blocks per initial condition, for the error bars.
    #[arg(long, default_value_t = 20)]
    blocks: usize,
    /// Seed of the first initial condition (the others follow it).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Output folder.
    #[arg(long, default_value = "out/couette")]
    out: PathBuf,
    /// A reduced run that finishes in seconds.
    #[arg(long)]
    quick: bool,
    /// Merge the output folders of single runs into sweep.csv and the ξ(γ) chart instead of
    /// running (comma separated; the workflow in workflows/couette-sweep does this).
    #[arg(long, value_delimiter = ',', num_args = 1..)]
    merge: Vec<PathBuf>,
    #[command(flatten)]
    saving: checkpoint::Flags,
}

/// Temperature of the walls.
const T0: f64 = 1.0;

/// The notes' v₀ series (§6.1).
const SWEEP: [f64; 10] = [0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0];

/// One channel: N disks at area density ρ_A between walls at ±v₀.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
struct Channel {
    n: usize,
    density: f64,
    v0: f64,
    mesh: usize,
}

impl Channel {
    fn new(n: usize, density: f64, v0: f64, mesh: Option<usize>) -> Result<Self, InputError> {
        if !(16..=1_000_000).contains(&n) {
            return Err(InputError::range("n", n, "16 … 1000000"));
        }
        if !(density > 0.0 && density <= 0.1) {
            return Err(InputError::range(
                "density",
                density,
                "0 < ρ_A ≤ 0.1 (a dilute gas, where Grad's theory applies)",
            ));
        }
        if !(v0 > 0.0 && v0 <= 1000.0) {
            return Err(InputError::range("v0", v0, "0 < v₀ ≤ 1000"));
        }
        let mesh = mesh.unwrap_or(match n {
            7680 => 20,
            2539 => 23,
            _ => ((n as f64 / 19.2).sqrt().round() as usize).max(4),
        });
        if !(4..=200).contains(&mesh) {
            return Err(InputError::range("mesh", mesh, "4 … 200 cells per side"));
        }
        Ok(Channel {
            n,
            density,
            v0,
            mesh,
        })
    }
    fn side(&self) -> f64 {
        init::square_box_side(self.n, self.density, 1.0)
    }
    fn mean_free_path(&self) -> f64 {
        theory::mean_free_path(self.density, theory::chi_henderson(self.density), 1.0)
    }
    /// ε = (v₀/2)√(m/(ρ_A T₀ N)) (eq 108): the strain of a uniform shear without slip.
    fn epsilon(&self) -> f64 {
        0.5 * self.v0 / (self.density * T0 * self.n as f64).sqrt()
    }
    fn tau(&self) -> f64 {
        thermal_relaxation_time(self.side(), self.density, T0)
    }
    fn collisions_in(&self, time: f64) -> u64 {
        collisions_in(self.n, self.density, T0, time)
    }
    fn scene(&self) -> Scene {
        let wall = |velocity| Wall::MovingThermal {
            temperature: T0,
            velocity,
        };
        let l = self.side();
        let mut scene = Scene::new(
            l,
            l,
            Walls::new(
                Wall::Periodic,
                Wall::Periodic,
                wall(-self.v0),
                wall(self.v0),
            ),
        );
        // algorithm cells holding about one disk each, as in the thermal-slip scene
        let n = self.n as f64 / (l * l);
        scene.cell_side = Some((1.0 / n.sqrt()).max(1.0));
        scene
    }

    /// One initial condition: disks at random, Maxwellian at T₀ about the linear shear profile.
    fn run(&self, plan: Plan, seed: u64) -> MeshRun {
        let clock = Instant::now();
        let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
        let l = self.side();
        let r = exit_on_input_error(init::positions(
            self.n,
            [l, l],
            [true, false],
            1.0,
            init::Placement::Random,
            &mut rng,
        ));
        let mut disks = init::disks_of_one_species(&r, 1.0, T0, &mut rng);
        for d in &mut disks {
            d.v.x += self.v0 * (2.0 * d.r.y / l - 1.0);
        }
        let sim = exit_on_input_error(Simulation::new(&self.scene(), &disks, Free, seed));
        MeshRun::new(
            sim,
            plan.relax,
            self.mesh,
            plan.blocks,
            plan.per_block,
            clock.elapsed().as_secs_f64(),
        )
    }
}

/// How long a state runs, in collisions.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
struct Plan {
    relax: u64,
    blocks: usize,
    per_block: u64,
}

/// The whole computation: the channels, their plans, and the states finished so far. A checkpoint
/// saves it with the current state's runs.
#[derive(Serialize, Deserialize)]
struct Progress {
    channels: Vec<Channel>,
    sweep: bool,
    same_strain: bool,
    plans: Vec<Plan>,
    runs: usize,
    seed: u64,
    done: Vec<Stage>,
}

impl Progress {
    fn finish(
        mut self,
        session: &Session,
        mut pending: Option<Vec<MeshRun>>,
    ) -> Result<Self, CheckpointError> {
        while self.done.len() < self.channels.len() {
            let k = self.done.len();
            let (channel, plan) = (self.channels[k], self.plans[k]);
            let seed = self.seed + 1000 * k as u64;
            let runs = pending.take().unwrap_or_else(|| {
                (0..self.runs as u64)
                    .map(|r| channel.run(plan, seed + r))
                    .collect()
            });
            let runs = session.run(&self, runs)?;
            self.done.push(Stage::pool(&runs));
        }
        Ok(self)
    }
}

// ANCHOR: measurements
/// Height of mesh row `k` from the middle of the channel (the notes' origin).
fn height(b: &Block, k: usize) -> f64 {
    b.grid.centre(1, k) - 0.5 * b.grid.size[1]
}

/// One block reduced to what the analysis reads, computed once: the fields of every mesh row, the
/// momentum flux through every horizontal mesh line, and the uniform stresses.
struct Rows {
    /// Fields of each row, averaged along x.
    fields: Vec<Fields>,
    /// Row height h.
    h: f64,
    /// Momentum flux (P_xy, P_yy) through the row's bounding lines: crossings and collisions
    /// (eq 11), averaged over the interior ones (a wall line carries no collisions).
    lines: Vec<Vec2>,
    /// P_xy and P_yy: the same flux averaged over every interior line.
    stress: Vec2,
}

impl Rows {
    fn new(b: &Block) -> Self {
        let m = b.grid.cells[1];
        let flux: Vec<Vec2> = (0..=m)
            .map(|k| b.line_flux(1, k).total_momentum())
            .collect();
        let lines = (0..m)
            .map(|k| {
                let (lo, hi) = (k.max(1), (k + 1).min(m - 1));
                let sum = flux[lo..=hi].iter().fold(Vec2::ZERO, |s, &f| s + f);
                (1.0 / (hi - lo + 1) as f64) * sum
            })
            .collect();
        let sum = flux[1..m].iter().fold(Vec2::ZERO, |s, &f| s + f);
        Rows {
            fields: (0..m).map(|k| b.row(k)).collect(),
            h: b.grid.h(1),
            lines,
            stress: (1.0 / (m - 1) as f64) * sum,
        }
    }

    /// d f/dy at row `k`: central differences of the rows, one-sided at the walls.
    fn derivative(&self, k: usize, f: fn(&Fields) -> f64) -> f64 {
        let (lo, hi) = (k.saturating_sub(1), (k + 1).min(self.fields.len() - 1));
        (f(&self.fields[hi]) - f(&self.fields[lo])) / (self.h * (hi - lo) as f64)
    }

    /// The strain γ = τ v_x' of row `k` (eq 98), with Grad's τ (eq 83) at the row's temperature and
    /// pressure `p` (the measured tr P/2, as the notes do, or Boltzmann's nT).
    fn strain(&self, k: usize, p: fn(&Fields) -> f64) -> f64 {
        let f = &self.fields[k];
        grad::relaxation_time(p(f), f.temperature) * self.derivative(k, |f| f.velocity.x)
    }

    /// q_y + P_xy v_x of row `k`: the total energy flux across the channel, zero in a stationary
    /// state by symmetry (the exact energy balance).
    fn energy_flux(&self, k: usize) -> f64 {
        let f = &self.fields[k];
        f.heat_flux().y + self.stress.x * f.velocity.x
    }

    /// γ* of §7(a): the uniform strain whose stress ratio (eq 110) is the measured P_xy/P_yy (NaN
    /// beyond the range of eq 110).
    fn strain_from_stresses(&self) -> f64 {
        grad::strain_from_stress_ratio(self.stress.x / self.stress.y).unwrap_or(f64::NAN)
    }
}

/// The ideal-gas pressure nT of a row, which Boltzmann's and Grad's theory assume.
fn ideal_pressure(f: &Fields) -> f64 {
    f.number_density * f.temperature
}
// ANCHOR_END: measurements

/// A measured profile: per mesh row, mean and block standard error.
type Profile = Vec<(f64, f64)>;

/// Mean and block standard error of `f` over the blocks.
fn over_rows(blocks: &[Rows], f: impl Fn(&Rows) -> f64) -> (f64, f64) {
    let values: Vec<f64> = blocks.iter().map(f).collect();
    let (m, e) = engine::stats::mean_stderr(&values);
    (m, e.unwrap_or(f64::NAN))
}

fn profile(blocks: &[Rows], f: impl Fn(&Rows, usize) -> f64) -> Profile {
    (0..blocks[0].fields.len())
        .map(|k| over_rows(blocks, |b| f(b, k)))
        .collect()
}

/// What a state measured and what Grad's theory says for it.
struct Analysis {
    channel: Channel,
    stage: Stage,
    y: Vec<f64>,
    gamma: Profile,
    t: Profile,
    dt: Profile,
    v_x: Profile,
    q_x: Profile,
    q_y: Profile,
    p: Profile,
    /// The exact energy balance q_y + P_xy v_x, zero at every height in a stationary state.
    energy_balance: Profile,
    /// Its mean over the bulk rows, over the largest bulk |q_y|.
    energy_balance_bulk: (f64, f64),
    p_xy_rows: Profile,
    p_yy_rows: Profile,
    p_xy: (f64, f64),
    p_yy: (f64, f64),
    xi: (f64, f64),
    gamma_theory: (f64, f64),
    gamma_bulk: (f64, f64),
    /// The same with τ at Boltzmann's pressure nT.
    gamma_bulk_ideal: (f64, f64),
    /// x-momentum the top wall gives the gas per unit time and length: −P_xy.
    traction: (f64, f64),
    /// T_max fitted with 1 … M/4 rows left out at each wall (§7(b)).
    t_max_fits: Vec<(usize, f64)>,
    /// The theory's profile (eq 113 corrected, T_max from the fit without the wall quarters).
    theory: Option<TemperatureProfile>,
    /// The same fit block by block: mean and standard error of T_max.
    t_max: Option<(f64, f64)>,
    /// The same fit with the draft's eq 113 (√K y).
    printed: Option<TemperatureProfile>,
    /// Grad's wall-layer length at γ* (engine::grad_couette::wall_layer_length).
    wall_layer: Option<f64>,
    /// Largest relative difference between eqs 99–102 integrated at γ*, T_max and the closed forms
    /// (T, q_x/γq_y, q_y) over the span the integration is good for.
    closed_form_deviation: Option<f64>,
}

/// Rows with `leave` rows left out at each wall, as (y, T, 1/stderr²) for the T_max fit, the
/// temperatures from `t` and the weights from the pooled errors `errors`.
fn fit_points(y: &[f64], t: &[f64], errors: &Profile, leave: usize) -> Vec<(f64, f64, f64)> {
    (leave..t.len() - leave)
        .map(|k| (y[k], t[k], 1.0 / errors[k].1.max(1e-12).powi(2)))
        .collect()
}

impl Analysis {
    fn new(channel: Channel, stage: Stage) -> Self {
        let blocks: Vec<Rows> = stage.blocks.iter().map(Rows::new).collect();
        let m = blocks[0].fields.len();
        let y: Vec<f64> = (0..m).map(|k| height(&stage.blocks[0], k)).collect();
        // the bulk: rows within the middle half of the channel, |y| < L/4, away from the walls
        let bulk: Vec<usize> = (0..m)
            .filter(|&k| y[k].abs() < 0.25 * channel.side())
            .collect();
        let row = |f: fn(&Fields) -> f64| profile(&blocks, move |b, k| f(&b.fields[k]));
        let bulk_strain = |p: fn(&Fields) -> f64| {
            over_rows(&blocks, |b| {
                bulk.iter().map(|&k| b.strain(k, p)).sum::<f64>() / bulk.len() as f64
            })
        };
        let p_xy = over_rows(&blocks, |b| b.stress.x);
        let p_yy = over_rows(&blocks, |b| b.stress.y);
        let gamma_theory = over_rows(&blocks, Rows::strain_from_stresses);
        let k = grad::profile_constant(gamma_theory.0, p_yy.0);
        let t = row(|f| f.temperature);
        let t_mean: Vec<f64> = t.iter().map(|x| x.0).collect();
        let fits: Vec<(usize, f64)> = (1..=m / 4)
            .map(|leave| {
                let fit = TemperatureProfile::fit(k, &fit_points(&y, &t_mean, &t, leave));
                (leave, fit.t_max)
            })
            .collect();
        let usable = k > 0.0 && gamma_theory.0.is_finite();
        let fit =
            |k: f64, t_rows: &[f64]| TemperatureProfile::fit(k, &fit_points(&y, t_rows, &t, m / 4));
        let theory = usable.then(|| fit(k, &t_mean));
        let printed = usable.then(|| fit(k / 2.0, &t_mean));
        let t_max = usable.then(|| {
            over_rows(&blocks, |b| {
                let t_block: Vec<f64> = b.fields.iter().map(|f| f.temperature).collect();
                fit(k, &t_block).t_max
            })
        });
        let wall_layer =
            theory.and_then(|p| grad::wall_layer_length(gamma_theory.0, p_yy.0, p.t_max));
        let closed_form_deviation = theory.zip(wall_layer).and_then(|(p, lambda)| {
            closed_form_deviation(
                gamma_theory.0,
                p_yy.0,
                p,
                (20.0 * lambda).min(0.5 * channel.side()),
            )
        });
        let q_scale = over_rows(&blocks, |b| {
            bulk.iter()
                .map(|&k| b.fields[k].heat_flux().y.abs())
                .fold(0.0, f64::max)
        })
        .0;
        let energy_balance_bulk = over_rows(&blocks, |b| {
            let sum: f64 = bulk.iter().map(|&k| b.energy_flux(k)).sum();
            sum / (bulk.len() as f64 * q_scale)
        });
        Analysis {
            channel,
            y,
            gamma: profile(&blocks, |b, k| b.strain(k, Fields::pressure)),
            dt: profile(&blocks, |b, k| b.derivative(k, |f| f.temperature)),
            v_x: row(|f| f.velocity.x),
            q_x: row(|f| f.heat_flux().x),
            q_y: row(|f| f.heat_flux().y),
            p: row(|f| f.pressure()),
            energy_balance: profile(&blocks, Rows::energy_flux),
            energy_balance_bulk,
            p_xy_rows: profile(&blocks, |b, k| b.lines[k].x),
            p_yy_rows: profile(&blocks, |b, k| b.lines[k].y),
            t,
            p_xy,
            p_yy,
            xi: over_rows(&blocks, |b| b.stress.x / b.stress.y),
            gamma_theory,
            gamma_bulk: bulk_strain(Fields::pressure),
            gamma_bulk_ideal: bulk_strain(ideal_pressure),
            traction: over(&stage.blocks, |b| b.wall_flux(engine::Side::Top).momentum.x),
            t_max_fits: fits,
            theory,
            t_max,
            printed,
            wall_layer,
            closed_form_deviation,
            stage,
        }
    }

    /// The temperature of the middle row(s).
    fn t_middle(&self) -> f64 {
        let m = self.t.len();
        0.5 * (self.t[(m - 1) / 2].0 + self.t[m / 2].0)
    }

    /// The theory's q_y (eq 115) at height y.
    fn q_y_theory(&self, p: &TemperatureProfile, y: f64) -> f64 {
        -grad::conductivity(self.gamma_theory.0, self.p_yy.0, p.temperature(y)) * p.slope(y)
    }

    /// A measured profile against y/L, with its error bars.
    fn measured(&self, label: &str, p: &Profile) -> Series {
        let l = self.channel.side();
        Series::data(
            label,
            self.y.iter().zip(p).map(|(y, v)| (y / l, v.0)).collect(),
            Some(p.iter().map(|v| v.1).collect()),
        )
    }

    /// A theory curve f(y) against y/L across the channel.
    fn across(&self, f: &dyn Fn(f64) -> f64) -> Vec<(f64, f64)> {
        let l = self.channel.side();
        (0..=200)
            .map(|i| {
                let y = -0.5 * l + l * i as f64 / 200.0;
                (y / l, f(y))
            })
            .collect()
    }

    /// The theory's q_x (eq 111 with eq 115) at height y.
    fn q_x_theory(&self, p: &TemperatureProfile, y: f64) -> f64 {
        let g = self.gamma_theory.0;
        grad::heat_flux_ratio(g) * g * self.q_y_theory(p, y)
    }
}

/// Integrates eqs 99–102 at the fitted state up to `span` and returns the largest relative
/// difference from the closed forms (eq 113 corrected for T, eq 111, eq 115).
fn closed_form_deviation(
    gamma: f64,
    p_yy: f64,
    profile: TemperatureProfile,
    span: f64,
) -> Option<f64> {
    let p_xy = grad::stress_ratio(gamma) * p_yy;
    let s = grad::integrate(p_xy, p_yy, gamma, profile.t_max, span, 4000)?;
    let worst = s[1..]
        .iter()
        .map(|c| {
            let t = (profile.temperature(c.y) / c.t - 1.0).abs();
            let ratio = (c.q_x / (gamma * c.q_y) / grad::heat_flux_ratio(gamma) - 1.0).abs();
            let q_y =
                -grad::conductivity(gamma, p_yy, profile.temperature(c.y)) * profile.slope(c.y);
            t.max(ratio).max((q_y / c.q_y - 1.0).abs())
        })
        .fold(0.0, f64::max);
    Some(worst)
}

fn plan_for(channel: &Channel, args: &Args) -> Plan {
    let tau = channel.tau();
    let (relax, measure) = if args.quick {
        (args.relax.min(2.0), args.measure.min(4.0))
    } else {
        (args.relax, args.measure)
    };
    let total = args
        .collisions
        .unwrap_or_else(|| channel.collisions_in(measure * tau));
    Plan {
        relax: channel.collisions_in(relax * tau),
        blocks: args.blocks,
        per_block: total.div_ceil(args.blocks as u64).max(1),
    }
}

/// The notes' γ* for N = 7680, v₀ = 1.4 (§7): 0.0669 ± 0.0004.
fn notes_gamma(c: &Channel) -> Option<f64> {
    (c.n == 7680 && (c.v0 - 1.4).abs() < 1e-12 && (c.density - 0.01).abs() < 1e-12)
        .then_some(0.0669)
}

fn summarize(s: &mut Summary, a: &Analysis) {
    s.result(
        "gamma_theory",
        Headline::measured(
            a.gamma_theory,
            notes_gamma(&a.channel),
            "γ* from the measured P_xy/P_yy through eq 110 (§7(a)); reference: the notes' 0.0669 ± 0.0004 for N = 7680, v₀ = 1.4",
        ),
    );
    s.result(
        "gamma_bulk",
        Headline::measured(
            a.gamma_bulk,
            Some(a.gamma_theory.0),
            "γ = τ v_x' (eq 98) measured row by row and averaged over |y| < L/4; reference: γ* (eq 110)",
        ),
    );
    s.result(
        "gamma_bulk_ideal",
        Headline::measured(
            a.gamma_bulk_ideal,
            Some(a.gamma_theory.0),
            "as gamma_bulk, with τ (eq 83) at Boltzmann's pressure nT instead of the measured p; reference: γ*",
        ),
    );
    s.result(
        "xi",
        Headline::measured(
            a.xi,
            Some(grad::stress_ratio(a.gamma_bulk.0)),
            "P_xy/P_yy; reference: eq 110 at the measured bulk γ",
        ),
    );
    s.result(
        "xi_newton",
        Headline::measured(
            (-a.gamma_bulk.0, a.gamma_bulk.1),
            None,
            "Newton's linear law ξ = −γ (eq 117) at the measured bulk γ, for comparison with xi",
        ),
    );
    s.result(
        "Pxy",
        Headline::measured(
            a.p_xy,
            Some(-a.traction.0),
            "y-flux of x-momentum through the interior mesh lines (crossings + collisions); reference: minus the top wall's traction",
        ),
    );
    s.result(
        "Pyy",
        Headline::measured(
            a.p_yy,
            None,
            "y-flux of y-momentum through the interior mesh lines",
        ),
    );
    // rms relative departure of the interior rows from the mean, against the rms relative error
    // of a row: a spread no larger than the errors is uniform within them
    let spread = |rows: &Profile, mean: f64| {
        let interior = &rows[1..rows.len() - 1];
        let rms = |f: &dyn Fn(&(f64, f64)) -> f64| {
            (interior.iter().map(|r| f(r).powi(2)).sum::<f64>() / interior.len() as f64).sqrt()
        };
        (rms(&|r| r.0 / mean - 1.0), rms(&|r| r.1 / mean.abs()))
    };
    for (key, rows, mean, notes) in [
        ("Pxy_spread", &a.p_xy_rows, a.p_xy.0, "0.1 %"),
        ("Pyy_spread", &a.p_yy_rows, a.p_yy.0, "0.008 %"),
    ] {
        s.result(
            key,
            Headline::measured(
                spread(rows, mean),
                None,
                &format!(
                    "rms relative departure of the interior rows from the mean; stderr: the rms relative error of one row; the notes report about {notes} for N = 2539"
                ),
            ),
        );
    }
    if let (Some(p), Some(t_max)) = (a.theory, a.t_max) {
        s.result(
            "T_max",
            Headline::measured(
                t_max,
                Some(p.t_max),
                "T_max of eq 113 (corrected) fitted to T(y) over |y| < L/4, per block; reference: the fit to the pooled profile",
            ),
        );
        s.result(
            "K",
            Headline {
                value: p.k,
                stderr: None,
                reference: None,
                source: "eq 114 at γ* and P_yy".into(),
            },
        );
    }
    let m = a.t.len();
    s.result(
        "T_middle",
        Headline::measured(
            (a.t_middle(), 0.5 * (a.t[(m - 1) / 2].1 + a.t[m / 2].1)),
            a.theory.map(|p| p.t_max),
            "T of the middle row(s); reference: the fitted T_max",
        ),
    );
    if let Some(lambda) = a.wall_layer {
        s.result(
            "wall_layer_length",
            Headline {
                value: lambda,
                stderr: None,
                reference: Some(a.channel.mean_free_path()),
                source: "e-folding length of departures from the uniform strain in eqs 99–102 at γ*; reference: the mean free path".into(),
            },
        );
    }
    if let Some(d) = a.closed_form_deviation {
        s.result(
            "closed_form_deviation",
            Headline {
                value: d,
                stderr: None,
                reference: Some(0.0),
                source: "largest relative difference between eqs 99–102 integrated numerically and eqs 111, 113 (corrected), 115".into(),
            },
        );
    }
    s.result(
        "energy_balance",
        Headline::measured(
            a.energy_balance_bulk,
            Some(0.0),
            "mean of q_y + P_xy v_x over the bulk rows, over the largest bulk |q_y|: the exact energy balance makes it 0; block errors",
        ),
    );
}

/// Adds, for each of the `others` systems, its measured profile `pick` and its theory curve
/// `theory(system, T profile, y)`, against y/L.
fn overlay(
    series: &mut Vec<Series>,
    others: &[&Analysis],
    pick: fn(&Analysis) -> &Profile,
    theory: &dyn Fn(&Analysis, &TemperatureProfile, f64) -> f64,
) {
    for o in others {
        let c = o.channel;
        series.push(o.measured(&format!("measured, N = {}, v₀ = {:.3}", c.n, c.v0), pick(o)));
        if let Some(th) = o.theory {
            let curve = o.across(&|y| theory(o, &th, y));
            series.push(Series::line(format!("theory, N = {}", c.n), curve));
        }
    }
}

fn charts(
    a: &Analysis,
    others: &[&Analysis],
    dir: &Path,
) -> Result<(), Box<dyn std::error::Error>> {
    let c = &a.channel;
    let l = c.side();
    let title = |what: &str| format!("{what} (N = {}, ρ_A = {}, v₀ = {})", c.n, c.density, c.v0);
    let data = |label: &str, p: &Profile| a.measured(label, p);
    let across = |f: &dyn Fn(f64) -> f64| a.across(f);
    // Fig. 13: γ(y) against γ*
    let g = a.gamma_theory.0;
    Chart {
        title: title("Fig. 13: strain γ = τ v_x'"),
        x_label: "y/L".into(),
        y_label: "γ".into(),
        series: vec![
            data("measured, eq 98", &a.gamma),
            Series::line(
                format!("γ* = {g:.4} from P_xy/P_yy, eq 110"),
                vec![(-0.5, g), (0.5, g)],
            ),
            Series::line(
                format!("ε = {:.4}, eq 108", c.epsilon()),
                vec![(-0.5, c.epsilon()), (0.5, c.epsilon())],
            ),
        ],
    }
    .write(dir, "gamma")?;
    if let (Some(p), Some(pr)) = (a.theory, a.printed) {
        // Fig. 14: T' against eq 113, for every N at this v₀
        let mut series = vec![data(&format!("measured, N = {}", c.n), &a.dt)];
        series.push(Series::line(
            "eqs 112–114 (eq 113 corrected)",
            across(&|y| p.slope(y)),
        ));
        series.push(Series::line(
            "eq 113 as printed (√K y)",
            across(&|y| pr.slope(y)),
        ));
        overlay(&mut series, others, |o| &o.dt, &|_, p, y| p.slope(y));
        Chart {
            title: title("Fig. 14: temperature gradient T'"),
            x_label: "y/L".into(),
            y_label: "T' (k_BT₀/σ)".into(),
            series,
        }
        .write(dir, "temperature_gradient")?;
        Chart {
            title: title("Temperature"),
            x_label: "y/L".into(),
            y_label: "k_BT/k_BT₀".into(),
            series: vec![
                data("measured", &a.t),
                Series::line(
                    format!("eq 113 corrected, T_max = {:.4}", p.t_max),
                    across(&|y| p.temperature(y)),
                ),
                Series::line(
                    format!("eq 113 as printed, T_max = {:.4}", pr.t_max),
                    across(&|y| pr.temperature(y)),
                ),
            ],
        }
        .write(dir, "temperature")?;
        // Fig. 15: q_y against eq 115
        Chart {
            title: title("Fig. 15: heat flux across the channel q_y"),
            x_label: "y/L".into(),
            y_label: "q_y (k_BT₀ √(k_BT₀/m)/σ)".into(),
            series: vec![
                data("measured", &a.q_y),
                Series::line("eq 115", across(&|y| a.q_y_theory(&p, y))),
                Series::line(
                    "−P_xy v_x (exact energy balance)",
                    a.y.iter()
                        .zip(&a.v_x)
                        .map(|(y, v)| (y / l, -a.p_xy.0 * v.0))
                        .collect(),
                ),
            ],
        }
        .write(dir, "heat_flux_y")?;
        // Fig. 16: q_x against eq 111
        let mut series = vec![
            data(&format!("measured, N = {}", c.n), &a.q_x),
            Series::line("eq 111 with eq 115", across(&|y| a.q_x_theory(&p, y))),
        ];
        overlay(&mut series, others, |o| &o.q_x, &|o, p, y| {
            o.q_x_theory(p, y)
        });
        Chart {
            title: title("Fig. 16: heat flux along the channel q_x"),
            x_label: "y/L".into(),
            y_label: "q_x (k_BT₀ √(k_BT₀/m)/σ)".into(),
            series,
        }
        .write(dir, "heat_flux_x")?;
    }
    let p97 = grad::pressure(g, a.p_yy.0);
    Chart {
        title: title("Pressure and the uniform stresses"),
        x_label: "y/L".into(),
        y_label: "pressure (k_BT₀/σ²)".into(),
        series: vec![
            data("p = tr P/2", &a.p),
            Series::line(
                format!("eq 97 at γ*: {p97:.6}"),
                vec![(-0.5, p97), (0.5, p97)],
            ),
            data(
                "eq 97 with the local γ(y)",
                &a.gamma
                    .iter()
                    .map(|gm| {
                        (
                            a.p_yy.0 - 1.5 * gm.0 * a.p_xy.0,
                            1.5 * gm.1 * a.p_xy.0.abs(),
                        )
                    })
                    .collect(),
            ),
            data("P_yy", &a.p_yy_rows),
        ],
    }
    .write(dir, "pressure")?;
    Chart {
        title: title("Flow velocity"),
        x_label: "y/L".into(),
        y_label: "v_x (√(k_BT₀/m))".into(),
        series: vec![
            data("measured", &a.v_x),
            Series::line("walls ±v₀", vec![(-0.5, -c.v0), (0.5, c.v0)]),
        ],
    }
    .write(dir, "velocity")?;
    Ok(())
}

fn write_state(
    a: &Analysis,
    others: &[&Analysis],
    dir: &Path,
) -> Result<(), Box<dyn std::error::Error>> {
    let m = a.y.len();
    let theory = |k: usize| -> [f64; 4] {
        a.theory.map_or([f64::NAN; 4], |p| {
            let y = a.y[k];
            let qy = a.q_y_theory(&p, y);
            [p.temperature(y), p.slope(y), qy, a.q_x_theory(&p, y)]
        })
    };
    let rows: Vec<Vec<f64>> = (0..m)
        .map(|k| {
            let th = theory(k);
            let mut r = vec![a.y[k]];
            for p in [&a.gamma, &a.t, &a.v_x, &a.q_x, &a.q_y, &a.p] {
                r.push(p[k].0);
            }
            for p in [&a.gamma, &a.t, &a.v_x, &a.q_x, &a.q_y, &a.p, &a.dt] {
                r.push(p[k].1);
            }
            r.push(a.dt[k].0);
            r.extend(th);
            r.push(a.p_xy_rows[k].0);
            r.push(a.p_yy_rows[k].0);
            r.push(a.energy_balance[k].0);
            r.push(a.energy_balance[k].1);
            r
        })
        .collect();
    write_csv(
        dir,
        "profiles.csv",
        &[
            "y",
            "gamma",
            "T",
            "v_x",
            "q_x",
            "q_y",
            "p",
            "gamma_stderr",
            "T_stderr",
            "v_x_stderr",
            "q_x_stderr",
            "q_y_stderr",
            "p_stderr",
            "dT_stderr",
            "dT",
            "T_theory",
            "dT_theory",
            "q_y_theory",
            "q_x_theory",
            "P_xy",
            "P_yy",
            "energy_balance",
            "energy_balance_stderr",
        ],
        &rows,
    )?;
    write_csv(
        dir,
        "t_max_fits.csv",
        &["rows_left_out", "T_max"],
        &a.t_max_fits
            .iter()
            .map(|&(k, t)| vec![k as f64, t])
            .collect::<Vec<_>>(),
    )?;
    write_profile(dir, "rows.csv", 1, &a.stage.blocks)?;
    charts(a, others, dir)
}

/// The columns of `sweep.csv`, one row per state.
const SWEEP_COLUMNS: [&str; 16] = [
    "n",
    "v0",
    "epsilon",
    "gamma_bulk",
    "gamma_bulk_stderr",
    "gamma_theory",
    "gamma_theory_stderr",
    "xi",
    "xi_stderr",
    "Pxy",
    "Pyy",
    "T_max",
    "T_middle",
    "collisions",
    "gamma_bulk_ideal",
    "gamma_bulk_ideal_stderr",
];

/// A state's row of `sweep.csv`.
fn sweep_row(a: &Analysis) -> Vec<f64> {
    vec![
        a.channel.n as f64,
        a.channel.v0,
        a.channel.epsilon(),
        a.gamma_bulk.0,
        a.gamma_bulk.1,
        a.gamma_theory.0,
        a.gamma_theory.1,
        a.xi.0,
        a.xi.1,
        a.p_xy.0,
        a.p_yy.0,
        a.theory.map_or(f64::NAN, |p| p.t_max),
        a.t_middle(),
        a.stage.counters.collisions as f64,
        a.gamma_bulk_ideal.0,
        a.gamma_bulk_ideal.1,
    ]
}

/// The same row read back from the `summary.json` of a single run, as `--merge` does.
fn sweep_row_from_summary(s: &serde_json::Value) -> Option<Vec<f64>> {
    let r = &s["results"];
    let value = |k: &str| r[k]["value"].as_f64().unwrap_or(f64::NAN);
    let stderr = |k: &str| r[k]["stderr"].as_f64().unwrap_or(f64::NAN);
    let input = |k: &str| s["inputs"][k].as_f64();
    Some(vec![
        input("n")?,
        input("v0")?,
        input("epsilon")?,
        value("gamma_bulk"),
        stderr("gamma_bulk"),
        value("gamma_theory"),
        stderr("gamma_theory"),
        value("xi"),
        stderr("xi"),
        value("Pxy"),
        value("Pyy"),
        // the fit to the pooled profile is the reference of T_max
        r["T_max"]["reference"].as_f64().unwrap_or(f64::NAN),
        value("T_middle"),
        s["run"]["state_collisions"].as_f64()?,
        value("gamma_bulk_ideal"),
        stderr("gamma_bulk_ideal"),
    ])
}

/// The sweep's table, rows sorted by (N, v₀), and the chart of the non-linear stress law against
/// Newton's.
fn write_sweep(mut rows: Vec<Vec<f64>>, dir: &Path) -> Result<(), Box<dyn std::error::Error>> {
    rows.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    write_csv(dir, "sweep.csv", &SWEEP_COLUMNS, &rows)?;
    // ξ against Newton's −γ: the ratio −ξ/γ is 1 for Newton and falls as eq 110 says
    let top = 1.1 * rows.iter().map(|r| r[3]).fold(0.0, f64::max);
    let curve = (1..=200)
        .map(|i| top * i as f64 / 200.0)
        .filter(|&g| g < grad::GAMMA_LIMIT)
        .map(|g| (g, -grad::stress_ratio(g) / g))
        .collect();
    let mut series = vec![
        Series::line("eq 110 (Grad, uniform strain)", curve),
        Series::line("Newton: ξ = −γ (eq 117)", vec![(0.0, 1.0), (top, 1.0)]),
    ];
    let mut ns: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    ns.dedup();
    for n in ns {
        let of: Vec<&Vec<f64>> = rows.iter().filter(|r| r[0] == n).collect();
        for (label, g) in [("τ at the measured p", 3), ("τ at nT", 14)] {
            series.push(Series::data(
                format!("measured, N = {n}, {label}"),
                of.iter().map(|r| (r[g], -r[7] / r[g])).collect(),
                Some(of.iter().map(|r| r[8] / r[g]).collect()),
            ));
        }
    }
    Chart {
        title: "Stress ratio against Newton's law, v₀ = 0.25 … 128".into(),
        x_label: "bulk strain γ = τ v_x'".into(),
        y_label: "−ξ/γ = −P_xy/(γ P_yy)".into(),
        series,
    }
    .write(dir, "xi_vs_gamma")?;
    Ok(())
}

fn check(args: &Args) -> Result<(), InputError> {
    if args.n.is_empty() || args.n.len() > 8 {
        return Err(InputError::range("n", args.n.len(), "1 … 8 values"));
    }
    check_schedule(
        args.runs,
        args.blocks,
        args.relax,
        args.measure,
        args.collisions,
    )
}

const PROGRAM: &str = "couette";

/// Flags that describe the runs, which a resumed computation takes from its checkpoint.
const FIXED_BY_CHECKPOINT: [&str; 13] = [
    "n",
    "density",
    "v0",
    "sweep",
    "same_strain",
    "mesh",
    "relax",
    "measure",
    "collisions",
    "runs",
    "blocks",
    "seed",
    "quick",
];

fn new_progress(args: &Args) -> Progress {
    let mut v0s = vec![args.v0];
    if args.sweep {
        v0s.extend(SWEEP.iter().filter(|&&v| v != args.v0));
    }
    let mut channels = Vec::new();
    for &n in &args.n {
        // ε (eq 108) goes as v₀/√N
        let scale = if args.same_strain {
            (n as f64 / args.n[0] as f64).sqrt()
        } else {
            1.0
        };
        for &v0 in &v0s {
            channels.push(exit_on_input_error(Channel::new(
                n,
                args.density,
                scale * v0,
                args.mesh,
            )));
        }
    }
    Progress {
        plans: channels.iter().map(|c| plan_for(c, args)).collect(),
        channels,
        sweep: args.sweep,
        same_strain: args.same_strain,
        runs: args.runs,
        seed: args.seed,
        done: Vec::new(),
    }
}

/// `--merge`: the sweep from the output folders of single runs (`--n N --v0 V --seed S`), as a
/// workflow on many machines produces them (workflows/couette-sweep), or of whole sweeps (a folder
/// with a `sweep.csv` contributes its rows), so that series at several N go into one table.
fn merge(dirs: &[PathBuf], out: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for dir in dirs {
        if let Some(table) = read_table(dir, "sweep.csv") {
            rows.extend(exit_on_input_error(table));
            continue;
        }
        let s = exit_on_input_error(read_summary(dir));
        rows.push(exit_on_input_error(sweep_row_from_summary(&s).ok_or_else(
            || InputError::range("merge", dir.display(), "a couette summary"),
        )));
    }
    let count = rows.len();
    write_sweep(rows, out)?;
    let mut summary = Summary::default();
    summary.input("merged_states", count);
    summary.input("merged_folders", dirs.len());
    summary.run(
        "note",
        "merged from single runs; their costs are in their own summaries",
    );
    let path = summary.write(out)?;
    println!(
        "merged {count} states from {} folders; wrote {} and sweep.csv, xi_vs_gamma.png",
        dirs.len(),
        path.display()
    );
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Args = parse_args();
    if !args.merge.is_empty() {
        return merge(&args.merge, &args.out);
    }
    exit_on_input_error(check(&args));
    let (session, saved) =
        args.saving
            .start::<Args, Progress, MeshRun>(PROGRAM, &args.out, &FIXED_BY_CHECKPOINT);
    let (progress, pending) = match saved {
        Some((p, runs)) => (p, Some(runs)),
        None => (new_progress(&args), None),
    };
    let clock = Instant::now();
    let progress = exit_on_input_error(progress.finish(&session, pending));
    let wall = clock.elapsed().as_secs_f64();
    let plans = progress.plans.clone();
    let analyses: Vec<Analysis> = progress
        .channels
        .iter()
        .zip(progress.done)
        .map(|(&c, stage)| Analysis::new(c, stage))
        .collect();
    let main = &analyses[0];
    let c = main.channel;
    let mut summary = Summary::default();
    summary.input("n", c.n);
    summary.input(
        "all_n",
        progress.channels.iter().map(|c| c.n).collect::<Vec<_>>(),
    );
    summary.input("density", c.density);
    summary.input("v0", c.v0);
    summary.input("t0", T0);
    summary.input("sweep", progress.sweep);
    summary.input("same_strain", progress.same_strain);
    summary.input("mesh", c.mesh);
    summary.input("relax_tau", args.relax);
    summary.input("measure_tau", args.measure);
    summary.input("runs", progress.runs);
    summary.input("blocks", plans[0].blocks);
    summary.input("seed", progress.seed);
    summary.input("quick", args.quick);
    summary.input("side", c.side());
    summary.input("mean_free_path", c.mean_free_path());
    summary.input("epsilon", c.epsilon());
    let total = analyses
        .iter()
        .fold(Counters::default(), |s, a| s + a.stage.counters);
    let cpu: f64 = analyses.iter().map(|a| a.stage.seconds).sum();
    summary.run("collisions", total.collisions);
    summary.run("wall_hits", total.wall_hits);
    summary.run("cell_crossings", total.crossings);
    summary.run("wall_seconds", wall);
    summary.run("cpu_seconds", cpu);
    summary.run("collisions_per_second", total.collisions as f64 / cpu);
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
            args.out.clone()
        } else {
            args.out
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
        write_sweep(analyses.iter().map(sweep_row).collect(), &args.out)?;
    }
    let path = summary.write(&args.out)?;
    println!(
        "{} collisions in {:.1} s ({:.2e} per CPU second); wrote {} and profiles.csv, plots",
        total.collisions,
        wall,
        total.collisions as f64 / cpu,
        path.display()
    );
    Ok(())
}
