//! `maxwellization`: stochastic relaxation of N velocities to a Maxwellian (Problem 2.1).
//!
//! Pairs chosen at random collide with the hard-disk rule (random impact parameter, eq 51) or with
//! isotropic scattering. The program shows the speed and component distributions converging to
//! Maxwell's (snapshots), Boltzmann's H against collisions per particle with its equilibrium value,
//! and measures the relaxation rate of the fourth moment for both rules, over independent replicas run
//! in parallel, against the closed-form rates λ = 4/15 (hard disks) and 1/4 (isotropic).

use chapters::driver::{self, Common, Driver, RunResult, Study};
use chapters::exit_on_input_error;
use chapters::output::{Headline, Summary, write_csv};
use chapters::plot::{Chart, Figure, Panels, Series};
use clap::{Parser, ValueEnum};
use engine::InputError;
use engine::maxwellization::{Scattering, Start, Velocities, h_equilibrium};
use engine::stats::mean_stderr;
use rand::SeedableRng;

use std::time::Instant;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum RuleArg {
    HardDisk,
    Isotropic,
}

impl RuleArg {
    fn scattering(self) -> Scattering {
        match self {
            RuleArg::HardDisk => Scattering::HardDisk,
            RuleArg::Isotropic => Scattering::Isotropic,
        }
    }
}

/// How the colliding pairs are chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Pairs {
    /// Uniformly, whatever their relative speed (the notes' Problem: the moments close).
    Uniform,
    /// With a probability ∝ the relative speed |g|, by null collisions: the hard-disk gas of
    /// Boltzmann's equation.
    BySpeed,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum StartArg {
    /// Unit vectors in random directions.
    Ring,
    /// Uniform in a square.
    Square,
    /// Two opposed beams along x.
    Beams,
}

#[derive(Parser, Debug)]
#[command(
    about = "Stochastic Maxwellization of N velocities (Problem 2.1)",
    allow_negative_numbers = true
)]
struct Args {
    /// Number of velocity vectors.
    #[arg(long, default_value_t = 1_000_000)]
    n: usize,
    /// Collision rule of the snapshots and of the H function (both rules' rates are always measured).
    #[arg(long, value_enum, default_value_t = RuleArg::HardDisk)]
    rule: RuleArg,
    /// Shape of the initial distribution.
    #[arg(long, value_enum, default_value_t = StartArg::Ring)]
    start: StartArg,
    /// How the colliding pairs are chosen (the closed-form rates hold for uniform pairs).
    #[arg(long, value_enum, default_value_t = Pairs::Uniform)]
    pairs: Pairs,
    /// Length of each run, in collisions per particle.
    #[arg(long, default_value_t = 20.0)]
    collisions_per_particle: f64,
    /// Independent replicas per rule, for the error bars.
    #[arg(long, default_value_t = 6)]
    replicas: usize,
    #[command(flatten)]
    common: Common,
}

/// Measurement grid: every 0.1 collisions per particle.
const STEP: f64 = 0.1;
/// Collisions per particle at which distributions are kept.
const SNAPSHOTS: [f64; 6] = [0.0, 0.5, 1.0, 2.0, 4.0, 10.0];
const SPEED_BINS: usize = 60;
const SPEED_MAX: f64 = 4.5;

/// One replica's record.
struct Run {
    /// (τ, m₄ deviation 2m₂² − m₄ relative to its initial value, H, ⟨c_x² − c_y²⟩ relative to its
    /// initial value).
    series: Vec<(f64, f64, f64, f64)>,
    /// (τ, speed histogram density, component histogram density) at the snapshot times.
    snapshots: Vec<(f64, Vec<f64>, Vec<f64>)>,
    rate: f64,
    /// Relaxation rate of ⟨c_x² − c_y²⟩ (NaN when it starts at zero).
    anisotropy_rate: f64,
    collisions: u64,
    seconds: f64,
    m2: f64,
    drift: f64,
}

fn histograms(v: &Velocities) -> (Vec<f64>, Vec<f64>) {
    let w = SPEED_MAX / SPEED_BINS as f64;
    let (mut speeds, mut comps) = (vec![0.0; SPEED_BINS], vec![0.0; SPEED_BINS]);
    for c in &v.c {
        if let Some(b) = speeds.get_mut((c.norm() / w) as usize) {
            *b += 1.0;
        }
        let k = ((c.x + SPEED_MAX) / (2.0 * w)).floor();
        if k >= 0.0
            && let Some(b) = comps.get_mut(k as usize)
        {
            *b += 1.0;
        }
    }
    let n = v.c.len() as f64;
    (
        speeds.iter().map(|b| b / (n * w)).collect(),
        comps.iter().map(|b| b / (n * 2.0 * w)).collect(),
    )
}

/// Least-squares slope of ln y against x.
fn log_slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |(a, b), &(x, y)| (a + x, b + y.ln()));
    let (mx, my) = (sx / n, sy / n);
    let (num, den) = points.iter().fold((0.0, 0.0), |(a, b), &(x, y)| {
        (a + (x - mx) * (y.ln() - my), b + (x - mx) * (x - mx))
    });
    num / den
}

/// The least-squares rate of a relative deviation's decay, where it lies between 90 % and 10 % of
/// its start: clear of the first transient and of the noise floor.
fn decay_rate(points: impl Iterator<Item = (f64, f64)>) -> f64 {
    let window: Vec<(f64, f64)> = points
        .filter(|&(t, d)| t > 0.0 && d < 0.9 && d > 0.1)
        .collect();
    -log_slope(&window)
}

fn run(
    n: usize,
    start: Start,
    how: (Scattering, Pairs),
    tau_max: f64,
    seed: u64,
    keep: bool,
) -> Run {
    let (rule, pairs) = how;
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    let mut v = Velocities::new(n, start, &mut rng).expect("a checked size");
    let (_, e0) = v.totals();
    let (m2, m4) = v.moments();
    let dev0 = 2.0 * m2 * m2 - m4;
    let a0 = v.anisotropy();
    let h_width = 0.01 * m2;
    let per_step = (STEP * n as f64 / 2.0).round() as u64;
    let steps = (tau_max / STEP).round() as usize;
    let mut series = vec![(0.0, 1.0, v.h_function(4000, h_width), 1.0)];
    let mut snapshots = Vec::new();
    let mut busy = 0.0;
    for k in 0..=steps {
        let tau = v.collisions_per_particle();
        if keep && SNAPSHOTS.iter().any(|&s| (s - tau).abs() < 0.5 * STEP) {
            let (s, c) = histograms(&v);
            snapshots.push((tau, s, c));
        }
        if k == steps {
            break;
        }
        let t0 = Instant::now();
        match pairs {
            Pairs::Uniform => v.collide(per_step, rule, &mut rng),
            Pairs::BySpeed => v.collide_by_speed(per_step, rule, &mut rng),
        }
        busy += t0.elapsed().as_secs_f64();
        let (m2, m4) = v.moments();
        let h = if keep {
            v.h_function(4000, h_width)
        } else {
            f64::NAN
        };
        let a = v.anisotropy() / a0;
        series.push((
            v.collisions_per_particle(),
            (2.0 * m2 * m2 - m4) / dev0,
            h,
            a,
        ));
    }
    let (_, e1) = v.totals();
    Run {
        rate: decay_rate(series.iter().map(|&(t, d, _, _)| (t, d))),
        // only a start with unequal second moments (the beams) has an anisotropy to relax
        anisotropy_rate: if a0.abs() > 0.1 {
            decay_rate(series.iter().map(|&(t, _, _, a)| (t, a)))
        } else {
            f64::NAN
        },
        series,
        snapshots,
        collisions: v.collisions,
        seconds: busy,
        m2,
        drift: (e1 - e0).abs() / e0,
    }
}

fn validate(args: &Args) -> Result<(usize, f64, usize), InputError> {
    let (n, tau, replicas) = if args.common.quick {
        (
            args.n.min(100_000),
            args.collisions_per_particle.min(12.0),
            args.replicas.min(4),
        )
    } else {
        (args.n, args.collisions_per_particle, args.replicas)
    };
    if !(1000..=100_000_000).contains(&n) {
        return Err(InputError::range("n", n, "1000 … 100000000"));
    }
    if !(10.0..=10_000.0).contains(&tau) {
        return Err(InputError::range(
            "collisions-per-particle",
            tau,
            "10 … 10000 (the fit needs the deviation to fall below 10 %)",
        ));
    }
    if !(2..=1000).contains(&replicas) {
        return Err(InputError::range("replicas", replicas, "2 … 1000"));
    }
    Ok((n, tau, replicas))
}

fn maxwell_speed(c: f64) -> f64 {
    // 2D, k_B T/m = 1
    c * (-0.5 * c * c).exp()
}

fn gaussian(c: f64) -> f64 {
    (-0.5 * c * c).exp() / std::f64::consts::TAU.sqrt()
}

impl Study for Args {
    const NAME: &'static str = "maxwellization";
    fn run(&self, driver: &Driver) -> RunResult {
        let args = self;
        let (n, tau_max, replicas) = exit_on_input_error(validate(args));
        let start = match args.start {
            StartArg::Ring => Start::Ring,
            StartArg::Square => Start::Square,
            StartArg::Beams => Start::Beams,
        };
        let chosen = args.rule.scattering();
        let rules = [Scattering::HardDisk, Scattering::Isotropic];
        let jobs: Vec<(usize, usize)> = (0..rules.len())
            .flat_map(|r| (0..replicas).map(move |k| (r, k)))
            .collect();
        let clock = Instant::now();
        let runs: Vec<((usize, usize), Run)> = driver.sweep(&jobs, "runs", |&(r, k)| {
            let seed = driver
                .seed()
                .wrapping_mul(1000)
                .wrapping_add((r * replicas + k) as u64);
            let keep = rules[r] == chosen && k == 0;
            let how = (rules[r], args.pairs);
            ((r, k), run(n, start, how, tau_max, seed, keep))
        });
        let wall = clock.elapsed().as_secs_f64();
        let of_rule = |r: usize| {
            runs.iter()
                .filter(move |((rr, _), _)| *rr == r)
                .map(|(_, x)| x)
        };

        // the fourth moment, per rule: mean and stderr over replicas at each τ
        let grid: Vec<f64> = of_rule(0)
            .next()
            .unwrap()
            .series
            .iter()
            .map(|s| s.0)
            .collect();
        let mut rows = Vec::new();
        let mut rates = Vec::new();
        for (i, &tau) in grid.iter().enumerate() {
            let mut row = vec![tau];
            for (r, rule) in rules.iter().enumerate() {
                let values: Vec<f64> = of_rule(r).map(|x| x.series[i].1).collect();
                let (m, s) = mean_stderr(&values);
                row.extend([
                    m,
                    s.unwrap_or(f64::NAN),
                    (-rule.fourth_moment_rate() * tau).exp(),
                ]);
            }
            rows.push(row);
        }
        for (r, rule) in rules.iter().enumerate() {
            let values: Vec<f64> = of_rule(r).map(|x| x.rate).collect();
            let (m, s) = mean_stderr(&values);
            rates.push((*rule, m, s.unwrap_or(f64::NAN)));
        }
        write_csv(
            &args.common.out,
            "moments.csv",
            &[
                "collisions_per_particle",
                "hard_disk",
                "hard_disk_stderr",
                "hard_disk_theory",
                "isotropic",
                "isotropic_stderr",
                "isotropic_theory",
            ],
            &rows,
        )?;
        let log = |x: f64| x.max(1e-12).log10();
        let mut series = Vec::new();
        for (r, name) in ["hard disk", "isotropic"].iter().enumerate() {
            series.push(Series::line(
                format!("{name}: exp(−λτ), λ = {:.4}", rules[r].fourth_moment_rate()),
                rows.iter()
                    .map(|row| (row[0], log(row[3 + 3 * r])))
                    .collect(),
            ));
            series.push(Series::data(
                format!("{name}: measured, {replicas} replicas"),
                rows.iter()
                    .step_by(5)
                    .filter(|row| row[1 + 3 * r] > 0.0)
                    .map(|row| (row[0], log(row[1 + 3 * r])))
                    .collect(),
                None,
            ));
        }
        Chart {
            title: format!("Relaxation of the fourth moment, N = {n}"),
            x_label: "collisions per particle τ".into(),
            y_label: "log₁₀ [(2m₂² − m₄)/(2m₂² − m₄)₀]".into(),
            series,
        }
        .write(&args.common.out, "moments")?;

        // H and the snapshots, from the first replica of the chosen rule
        let r_chosen = rules.iter().position(|&r| r == chosen).unwrap();
        let first = runs
            .iter()
            .find(|((r, k), _)| *r == r_chosen && *k == 0)
            .map(|(_, x)| x)
            .unwrap();
        let h_eq = h_equilibrium(first.m2);
        let h_rows: Vec<Vec<f64>> = first
            .series
            .iter()
            .map(|&(t, _, h, _)| vec![t, h, h_eq])
            .collect();
        write_csv(
            &args.common.out,
            "H.csv",
            &["collisions_per_particle", "H", "H_equilibrium"],
            &h_rows,
        )?;
        Chart {
            title: format!("Boltzmann's H, {:?} rule, N = {n}", chosen),
            x_label: "collisions per particle".into(),
            y_label: "H = ∫ f ln f d²c".into(),
            series: vec![
                Series::line(
                    "equilibrium −ln(π⟨c²⟩) − 1",
                    h_rows.iter().map(|r| (r[0], r[2])).collect(),
                ),
                Series::data(
                    "histogram estimate",
                    h_rows.iter().skip(1).map(|r| (r[0], r[1])).collect(),
                    None,
                ),
            ],
        }
        .write(&args.common.out, "H")?;
        let w = SPEED_MAX / SPEED_BINS as f64;
        let mut speed_rows = Vec::new();
        let mut comp_rows = Vec::new();
        for (tau, s, c) in &first.snapshots {
            for k in 0..SPEED_BINS {
                let speed = (k as f64 + 0.5) * w;
                speed_rows.push(vec![*tau, speed, s[k], maxwell_speed(speed)]);
                let cx = -SPEED_MAX + (k as f64 + 0.5) * 2.0 * w;
                comp_rows.push(vec![*tau, cx, c[k], gaussian(cx)]);
            }
        }
        write_csv(
            &args.common.out,
            "speeds.csv",
            &["collisions_per_particle", "speed", "density", "maxwell"],
            &speed_rows,
        )?;
        write_csv(
            &args.common.out,
            "components.csv",
            &["collisions_per_particle", "c_x", "density", "gaussian"],
            &comp_rows,
        )?;
        let panel = |rows: &[Vec<f64>], theory: &str, x: &str, title: &str| {
            let mut series = vec![Series::line(
                theory,
                rows.iter()
                    .filter(|r| r[0] == first.snapshots[0].0)
                    .map(|r| (r[1], r[3]))
                    .collect(),
            )];
            for (tau, _, _) in first.snapshots.iter().skip(1) {
                series.push(Series::data(
                    format!("τ = {tau:.1}"),
                    rows.iter()
                        .filter(|r| r[0] == *tau)
                        .map(|r| (r[1], r[2]))
                        .collect(),
                    None,
                ));
            }
            Chart {
                title: title.into(),
                x_label: x.into(),
                y_label: "probability density".into(),
                series,
            }
        };
        Panels {
            charts: vec![
                panel(
                    &speed_rows,
                    "Maxwell, 2D",
                    "speed |c| (√(k_B T/m))",
                    "Speeds",
                ),
                panel(&comp_rows, "Gaussian", "c_x (√(k_B T/m))", "One component"),
            ],
            columns: 2,
        }
        .write(&args.common.out, "distributions")?;

        let total: u64 = runs.iter().map(|(_, x)| x.collisions).sum();
        let busy: f64 = runs.iter().map(|(_, x)| x.seconds).sum();
        let drift = runs.iter().map(|(_, x)| x.drift).fold(0.0, f64::max);
        let mut summary = Summary::default();
        summary.input("n", n);
        summary.input("rule", format!("{:?}", args.rule));
        summary.input("start", format!("{:?}", args.start));
        summary.input("pairs", format!("{:?}", args.pairs));
        summary.input("collisions_per_particle", tau_max);
        summary.input("replicas", replicas);
        summary.input("seed", args.common.seed);
        summary.input("quick", args.common.quick);
        summary.run("collisions", total);
        summary.run("wall_seconds", wall);
        summary.run("collisions_per_second_per_core", total as f64 / busy);
        summary.run("energy_drift_max", drift);
        for &(rule, m, s) in &rates {
            let key = match rule {
                Scattering::HardDisk => "fourth_moment_rate_hard_disk",
                Scattering::Isotropic => "fourth_moment_rate_isotropic",
            };
            let source = format!(
                "slope of ln(2m₂² − m₄) against collisions per particle, {replicas} replicas; \
             reference: λ = (1 − ⟨cos 2ψ⟩)/4 for pairs chosen uniformly (book, maxwellization)"
            );
            let uniform = args.pairs == Pairs::Uniform;
            let theory = uniform.then(|| rule.fourth_moment_rate());
            let h = || Headline::measured((m, s), theory, &source);
            summary.result(key, h());
            if rule == chosen {
                summary.result("fourth_moment_rate", h());
            }
            let r = rules.iter().position(|&x| x == rule).unwrap();
            let values: Vec<f64> = of_rule(r).map(|x| x.anisotropy_rate).collect();
            if values.iter().all(|a| a.is_finite()) {
                let (a, e) = mean_stderr(&values);
                let e = e.unwrap_or(f64::NAN);
                let theory = uniform.then(|| rule.anisotropy_rate());
                summary.result(
                    &key.replace("fourth_moment", "anisotropy"),
                    Headline::measured(
                        (a, e),
                        theory,
                        "slope of ln⟨c_x² − c_y²⟩ against collisions per particle; reference: \
                     (1 − ⟨cos 2ψ⟩)/2 for pairs chosen uniformly",
                    ),
                );
                println!(
                    "  {rule:?}: anisotropy ⟨c_x² − c_y²⟩ rate {a:.4} ± {e:.4} (uniform pairs: {:.4})",
                    rule.anisotropy_rate()
                );
            }
        }
        let h_final = first.series.last().unwrap().2;
        summary.result(
            "H_final",
            Headline {
                value: h_final,
                stderr: None,
                reference: Some(h_eq),
                source:
                    "histogram estimate of H at the end of the run; reference: the Maxwellian's \
                     −ln(π⟨c²⟩) − 1"
                        .into(),
            },
        );
        let path = summary.write(&args.common.out)?;
        println!(
            "maxwellization, N = {n}: {total} collisions, {:.1} M/s per core, energy drift {drift:.1e}",
            total as f64 / busy / 1e6
        );
        for (rule, m, s) in &rates {
            println!(
                "  {rule:?}: fourth-moment rate {m:.4} ± {s:.4} per collision per particle (uniform pairs: {:.4})",
                rule.fourth_moment_rate()
            );
        }
        println!("  H at the end {h_final:.4} (equilibrium {h_eq:.4})");
        println!(
            "wrote {} and moments.csv, H.csv, speeds.csv, plots",
            path.display()
        );
        Ok(())
    }
}

fn main() {
    driver::main::<Args>()
}
