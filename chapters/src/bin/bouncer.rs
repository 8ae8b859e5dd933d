//! `bouncer`: a ball on a vibrating floor z = A cos ωt with restitution η (Problem 1.3).
//!
//! For each G = Aω²/g of a sweep (in parallel), many initial conditions are run through a transient.
//! The take-off velocities v' of the bounces that follow (in units of g/ω) are kept if the ball is
//! still bouncing, and form the bifurcation diagram. The exact model (impacts found on the moving
//! floor, chattering and sticking resolved) is compared with the high-bounce approximation (floor
//! fixed at its rest position, only its velocity kept): the two diagrams side by side, their distance
//! per G, and their costs.

use chapters::driver::{self, Common, Driver, RunResult, Study};
use chapters::exit_on_input_error;
use chapters::output::{Headline, Summary, write_csv};
use chapters::plot::{Chart, Figure, Panels, Series};
use clap::Parser;
use engine::InputError;
use engine::bouncer::{Bouncer, HighBounce, Next, check};
use rand::{RngExt, SeedableRng};
use rayon::prelude::*;
use std::f64::consts::{PI, TAU};

use std::time::Instant;

#[derive(Parser, Debug)]
#[command(
    about = "A ball on a vibrating floor: the bifurcation diagram (Problem 1.3)",
    allow_negative_numbers = true
)]
struct Args {
    /// Restitution coefficient η, 0 < η < 1.
    #[arg(long, default_value_t = 0.6)]
    eta: f64,
    /// Smallest G = Aω²/g of the sweep.
    #[arg(long, default_value_t = 0.5)]
    g_min: f64,
    /// Largest G of the sweep.
    #[arg(long, default_value_t = 4.0)]
    g_max: f64,
    /// Number of G values.
    #[arg(long, default_value_t = 400)]
    g_steps: usize,
    /// Initial conditions per G.
    #[arg(long, default_value_t = 24)]
    ics: usize,
    /// Bounces discarded as transient.
    #[arg(long, default_value_t = 1000)]
    transient: usize,
    /// Bounces kept per initial condition after the transient.
    #[arg(long, default_value_t = 40)]
    keep: usize,
    /// Relative speed (units of g/ω) below which a bounce starts the ball sticking to the floor,
    /// 10⁻¹⁵ … 10⁻³: the end of a chattering sequence, summed in closed form.
    #[arg(long, default_value_t = engine::bouncer::STICK_SPEED)]
    stick: f64,
    #[command(flatten)]
    common: Common,
}

/// Validated run size.
#[derive(Clone, Copy, Debug)]
struct Plan {
    eta: f64,
    g_min: f64,
    g_max: f64,
    g_steps: usize,
    ics: usize,
    transient: usize,
    keep: usize,
    stick: f64,
    seed: u64,
}

impl Plan {
    fn from(args: &Args) -> Result<Self, InputError> {
        check(args.g_min, args.eta)?;
        check(args.g_max, args.eta)?;
        if args.g_max <= args.g_min {
            return Err(InputError::range(
                "g-max",
                args.g_max,
                format!("g-max > g-min = {}", args.g_min),
            ));
        }
        let (g_steps, ics, transient) = if args.common.quick {
            (
                args.g_steps.min(40),
                args.ics.min(6),
                args.transient.min(300),
            )
        } else {
            (args.g_steps, args.ics, args.transient)
        };
        if !(2..=100_000).contains(&g_steps) {
            return Err(InputError::range("g-steps", g_steps, "2 … 100000"));
        }
        if !(1..=10_000).contains(&ics) {
            return Err(InputError::range("ics", ics, "1 … 10000"));
        }
        if !(1..=1_000_000).contains(&args.keep) || transient > 100_000_000 {
            return Err(InputError::range(
                "keep",
                args.keep,
                "1 … 1000000 (and transient ≤ 10⁸)",
            ));
        }
        if !(1e-15..=1e-3).contains(&args.stick) {
            return Err(InputError::range("stick", args.stick, "10⁻¹⁵ … 10⁻³"));
        }
        Ok(Plan {
            eta: args.eta,
            g_min: args.g_min,
            g_max: args.g_max,
            g_steps,
            ics,
            transient,
            keep: args.keep,
            stick: args.stick,
            seed: args.common.seed,
        })
    }

    fn g(&self, k: usize) -> f64 {
        self.g_min + (self.g_max - self.g_min) * k as f64 / (self.g_steps - 1) as f64
    }
}

/// What one G gave, for one model.
#[derive(Clone, Debug, Default)]
struct Column {
    v_out: Vec<f64>,
    bounces: u64,
    sticks: u64,
    resting: usize,
    evaluations: u64,
}

/// The initial conditions at G: take-off phases and velocities, the same for both models.
fn starts(plan: &Plan, k: usize) -> Vec<(f64, f64)> {
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(plan.seed ^ (k as u64) << 20);
    let g = plan.g(k);
    (0..plan.ics)
        .map(|_| {
            let phase = TAU * rng.random::<f64>();
            // faster than the floor, up to the period-2 scale
            let v = (-g * phase.sin()).max(0.0) + 0.1 + 2.0 * PI * rng.random::<f64>();
            (phase, v)
        })
        .collect()
}

fn exact_column(plan: &Plan, k: usize) -> Column {
    let g = plan.g(k);
    let mut col = Column::default();
    for (phase, v) in starts(plan, k) {
        let mut ball = Bouncer::new(g, plan.eta, phase, v).expect("a checked start");
        ball.stick_speed = plan.stick;
        let mut seen = 0;
        let mut resting = false;
        while seen < plan.transient + plan.keep {
            match ball.step() {
                Next::Bounce { v_out, .. } => {
                    seen += 1;
                    col.bounces += 1;
                    if seen > plan.transient {
                        col.v_out.push(v_out);
                    }
                }
                Next::Sticks { .. } => col.sticks += 1,
                Next::StuckForever => {
                    resting = true;
                    break;
                }
            }
        }
        col.resting += resting as usize;
        col.evaluations += ball.evaluations;
    }
    col
}

fn approximate_column(plan: &Plan, k: usize) -> Column {
    let g = plan.g(k);
    let mut col = Column::default();
    for (phase, v) in starts(plan, k) {
        let mut ball = HighBounce::new(g, plan.eta, phase, v).expect("a checked start");
        for seen in 1..=plan.transient + plan.keep {
            match ball.step() {
                Some(v_out) => {
                    col.bounces += 1;
                    if seen > plan.transient {
                        col.v_out.push(v_out);
                    }
                }
                None => {
                    col.resting += 1;
                    break;
                }
            }
        }
    }
    col
}

/// 1-Wasserstein distance between two samples (mean distance between matched quantiles); NaN when
/// either is empty.
fn distance(a: &[f64], b: &[f64]) -> f64 {
    if a.is_empty() || b.is_empty() {
        return f64::NAN;
    }
    let sorted = |x: &[f64]| {
        let mut x = x.to_vec();
        x.sort_by(f64::total_cmp);
        x
    };
    let (a, b) = (sorted(a), sorted(b));
    let m = 200;
    (0..m)
        .map(|q| {
            let pick = |x: &[f64]| x[((q as f64 + 0.5) / m as f64 * x.len() as f64) as usize];
            (pick(&a) - pick(&b)).abs()
        })
        .sum::<f64>()
        / m as f64
}

fn diagram(title: &str, plan: &Plan, columns: &[Column]) -> Chart {
    let points: Vec<(f64, f64)> = columns
        .iter()
        .enumerate()
        .flat_map(|(k, c)| c.v_out.iter().map(move |&v| (plan.g(k), v)))
        .collect();
    let fixed: Vec<(f64, f64)> = (0..plan.g_steps)
        .map(|k| plan.g(k))
        .filter(|&g| g >= PI * (1.0 - plan.eta) / (1.0 + plan.eta))
        .map(|g| (g, PI))
        .collect();
    Chart {
        title: title.into(),
        x_label: "G = Aω²/g".into(),
        y_label: "take-off velocity v' (units g/ω)".into(),
        series: vec![
            Series::line("period-1 fixed point v' = π", fixed),
            Series::dots("", points),
        ],
    }
}

impl Study for Args {
    const NAME: &'static str = "bouncer";
    fn run(&self, driver: &Driver) -> RunResult {
        let args = self;
        let plan = exit_on_input_error(Plan::from(args));
        let clock = Instant::now();
        let bar = driver.steps(2 * plan.g_steps as u64, "columns of G");
        let exact: Vec<Column> = (0..plan.g_steps)
            .into_par_iter()
            .map(|k| {
                let c = exact_column(&plan, k);
                bar.inc(1);
                c
            })
            .collect();
        let exact_seconds = clock.elapsed().as_secs_f64();
        let clock = Instant::now();
        let approx: Vec<Column> = (0..plan.g_steps)
            .into_par_iter()
            .map(|k| {
                let c = approximate_column(&plan, k);
                bar.inc(1);
                c
            })
            .collect();
        bar.finish_and_clear();
        let approx_seconds = clock.elapsed().as_secs_f64();

        let rows = |cols: &[Column]| -> Vec<Vec<f64>> {
            cols.iter()
                .enumerate()
                .flat_map(|(k, c)| c.v_out.iter().map(move |&v| vec![plan.g(k), v]))
                .collect()
        };
        write_csv(
            &args.common.out,
            "bifurcation.csv",
            &["G", "v_out"],
            &rows(&exact),
        )?;
        write_csv(
            &args.common.out,
            "bifurcation_high_bounce.csv",
            &["G", "v_out"],
            &rows(&approx),
        )?;
        let per_g: Vec<Vec<f64>> = (0..plan.g_steps)
            .map(|k| {
                vec![
                    plan.g(k),
                    distance(&exact[k].v_out, &approx[k].v_out),
                    exact[k].resting as f64 / plan.ics as f64,
                    approx[k].resting as f64 / plan.ics as f64,
                    exact[k].sticks as f64,
                ]
            })
            .collect();
        write_csv(
            &args.common.out,
            "comparison.csv",
            &[
                "G",
                "distance",
                "resting_fraction_exact",
                "resting_fraction_high_bounce",
                "sticks_exact",
            ],
            &per_g,
        )?;
        let title = |model: &str| format!("{model}, η = {}", plan.eta);
        Panels {
            charts: vec![
                diagram(&title("Exact floor motion"), &plan, &exact),
                diagram(&title("High-bounce approximation"), &plan, &approx),
            ],
            columns: 2,
        }
        .write(&args.common.out, "bifurcation")?;
        Chart {
            title: "Exact model against the high-bounce approximation".into(),
            x_label: "G = Aω²/g".into(),
            y_label: "distance between the v' distributions (g/ω)".into(),
            series: vec![Series::data(
                "1-Wasserstein distance per G",
                per_g
                    .iter()
                    .filter(|r| r[1].is_finite())
                    .map(|r| (r[0], r[1]))
                    .collect(),
                None,
            )],
        }
        .write(&args.common.out, "comparison")?;

        // the period-1 orbit: v' = π for every G where it is stable; measured as the kept bounces
        // within 10⁻⁶ of π
        let near_pi: Vec<f64> = exact
            .iter()
            .flat_map(|c| c.v_out.iter().copied())
            .filter(|v| (v - PI).abs() < 1e-6)
            .collect();
        let period_one = near_pi
            .iter()
            .map(|v| (v - PI).abs())
            .fold(f64::NAN, f64::max);
        let total = |cols: &[Column], f: fn(&Column) -> u64| cols.iter().map(f).sum::<u64>();
        let (eb, ab) = (total(&exact, |c| c.bounces), total(&approx, |c| c.bounces));
        let mean_distance = {
            let d: Vec<f64> = per_g
                .iter()
                .map(|r| r[1])
                .filter(|d| d.is_finite())
                .collect();
            d.iter().sum::<f64>() / d.len().max(1) as f64
        };
        let mut summary = Summary::default();
        summary.input("eta", plan.eta);
        summary.input("g_min", plan.g_min);
        summary.input("g_max", plan.g_max);
        summary.input("g_steps", plan.g_steps);
        summary.input("ics", plan.ics);
        summary.input("transient", plan.transient);
        summary.input("keep", plan.keep);
        summary.input("stick", plan.stick);
        summary.input("seed", plan.seed);
        summary.input("quick", args.common.quick);
        summary.run("bounces_exact", eb);
        summary.run("sticks_exact", total(&exact, |c| c.sticks));
        summary.run("root_evaluations_exact", total(&exact, |c| c.evaluations));
        summary.run("wall_seconds_exact", exact_seconds);
        summary.run("bounces_per_second_exact", eb as f64 / exact_seconds);
        summary.run("bounces_high_bounce", ab);
        summary.run("wall_seconds_high_bounce", approx_seconds);
        summary.run("bounces_per_second_high_bounce", ab as f64 / approx_seconds);
        summary.result(
            "period_one_error",
            Headline {
                value: period_one,
                stderr: None,
                reference: Some(0.0),
                source: format!(
                    "largest |v' − π| over the {} kept bounces on the period-1 orbit; closed form \
                 v' = πg/ω, which exists for G ≥ π(1 − η)/(1 + η)",
                    near_pi.len()
                ),
            },
        );
        summary.result(
            "diagram_distance",
            Headline {
                value: mean_distance,
                stderr: None,
                reference: Some(0.0),
                source: "mean over G of the 1-Wasserstein distance between the exact and the \
                     high-bounce v' distributions (g/ω)"
                    .into(),
            },
        );
        let path = summary.write(&args.common.out)?;
        println!(
            "bouncer, η = {}: exact model {eb} bounces in {exact_seconds:.2} s ({:.2} M/s, {:.1} \
         evaluations per bounce); high bounce {ab} in {approx_seconds:.2} s ({:.2} M/s)",
            plan.eta,
            eb as f64 / exact_seconds / 1e6,
            total(&exact, |c| c.evaluations) as f64 / eb.max(1) as f64,
            ab as f64 / approx_seconds / 1e6
        );
        println!(
            "  period-1 bounces: {} within 1e-6 of π, largest error {period_one:.1e}; mean distance \
         between the diagrams {mean_distance:.3} g/ω",
            near_pi.len()
        );
        println!(
            "wrote {} and bifurcation.csv, comparison.csv, plots",
            path.display()
        );
        Ok(())
    }
}

fn main() {
    driver::main::<Args>()
}
