//! `two-balls`: two point masses on a vertical line under gravity (Problem 1.1).
//!
//! Ball 1 (below, mass 1) bounces elastically off the floor and off ball 2 (above, mass R). The
//! energy is normalised to E = 1 (with g = 1). At every floor hit of ball 1 the program records
//! (x₂, v₂), the Poincaré section. It lies under the parabola x₂ = 1/R − v₂²/2, drawn beside it.
//! Every run also integrates the same initial conditions with a fixed time step and contact detection
//! (explicit Euler and velocity Verlet, at several steps) and charts the section's energy error
//! against cost: exact events against time stepping.

use chapters::driver::{self, Common, Driver, RunResult, Study};
use chapters::exit_on_input_error;
use chapters::output::{Headline, Summary, write_csv};
use chapters::plot::{Chart, Figure, Panels, Series};
use clap::Parser;
use engine::InputError;
use engine::two_balls::{Event, Scheme, Stepped, TwoBalls, check_mass_ratio, parabola};
use rand::{RngExt, SeedableRng};
use rayon::prelude::*;

use std::time::Instant;

#[derive(Parser, Debug)]
#[command(
    about = "Two balls on a vertical line under gravity: the Poincaré section (Problem 1.1)",
    allow_negative_numbers = true
)]
struct Args {
    /// Mass ratio R = m₂/m₁.
    #[arg(long, default_value_t = 3.0)]
    r: f64,
    /// Number of initial conditions.
    #[arg(long, default_value_t = 12)]
    ics: usize,
    /// Floor hits recorded per initial condition.
    #[arg(long, default_value_t = 20_000)]
    hits: usize,
    /// Mass ratios of the multi-panel figure (comma separated; empty for none).
    #[arg(long, default_value = "0.5,1,3,9", value_delimiter = ',')]
    panels: Vec<f64>,
    /// Time steps of the fixed-step comparison (comma separated).
    #[arg(
        long,
        default_value = "0.1,0.03,0.01,0.003,0.001,0.0003",
        value_delimiter = ','
    )]
    steps: Vec<f64>,
    #[command(flatten)]
    common: Common,
}

/// `ics` initial conditions: ball 1 leaving the floor, (x₂, v₂) uniform under the parabola.
fn initial_conditions(r: f64, ics: usize, seed: u64) -> Vec<TwoBalls> {
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    let v_max = (2.0 / r).sqrt();
    let mut out = Vec::with_capacity(ics);
    while out.len() < ics {
        let v2 = v_max * (2.0 * rng.random::<f64>() - 1.0);
        let x2 = parabola(r, v2) * rng.random::<f64>();
        if let Ok(b) = TwoBalls::leaving_floor(r, x2, v2) {
            out.push(b);
        }
    }
    out
}

/// The section of each initial condition, and the largest |E − 1| seen at any hit.
fn sections(starts: &[TwoBalls], hits: usize) -> (Vec<Vec<(f64, f64)>>, f64) {
    let runs: Vec<(Vec<(f64, f64)>, f64)> = starts
        .par_iter()
        .map(|&b| {
            let mut b = b;
            let mut points = Vec::with_capacity(hits);
            let mut worst: f64 = 0.0;
            for _ in 0..hits {
                points.extend(b.section(1));
                worst = worst.max((b.energy() - 1.0).abs());
            }
            (points, worst)
        })
        .collect();
    let worst = runs.iter().map(|r| r.1).fold(0.0, f64::max);
    (runs.into_iter().map(|r| r.0).collect(), worst)
}

/// One method of the speed-vs-accuracy comparison: exact events (`scheme` None) or fixed steps.
struct Method {
    scheme: Option<(Scheme, f64)>,
    seconds_per_hit: f64,
    steps_per_hit: f64,
    energy_error_max: f64,
    energy_error_mean: f64,
    outside_fraction: f64,
}

impl Method {
    fn name(&self) -> String {
        match self.scheme {
            None => "event driven".into(),
            Some((s, dt)) => format!("{s:?} dt = {dt}"),
        }
    }
}

/// Runs each start to `hits` floor hits with `scheme` and measures the section energy error
/// (|½v₁² + ½Rv₂² + Rx₂ − 1| at each recorded hit) and the cost.
fn compare(
    starts: &[TwoBalls],
    hits: usize,
    scheme: Option<(Scheme, f64)>,
) -> Result<Method, InputError> {
    let r = starts[0].r;
    let clock = Instant::now();
    let (mut steps, mut worst, mut sum, mut outside) = (0u64, 0f64, 0f64, 0usize);
    for &b in starts {
        let mut recorded = Vec::with_capacity(hits);
        match scheme {
            None => {
                let mut b = b;
                while recorded.len() < hits {
                    steps += 1;
                    if b.step() == Event::Floor {
                        recorded.push(b);
                    }
                }
            }
            Some((scheme, dt)) => {
                let mut s = Stepped::new(b, dt, scheme)?;
                while recorded.len() < hits {
                    if s.step() {
                        recorded.push(s.balls);
                    }
                }
                steps += s.steps;
            }
        }
        for b in &recorded {
            let err = (b.section_energy() - 1.0).abs();
            worst = worst.max(err);
            sum += err;
            if b.x[1] > parabola(r, b.v[1]) + 1e-12 {
                outside += 1;
            }
        }
    }
    let seconds = clock.elapsed().as_secs_f64();
    let count = (starts.len() * hits) as f64;
    Ok(Method {
        scheme,
        seconds_per_hit: seconds / count,
        steps_per_hit: steps as f64 / count,
        energy_error_max: worst,
        energy_error_mean: sum / count,
        outside_fraction: outside as f64 / count,
    })
}

fn section_chart(r: f64, sections: &[Vec<(f64, f64)>], title: String) -> Chart {
    let v_max = (2.0 / r).sqrt();
    let bound: Vec<(f64, f64)> = (0..=200)
        .map(|k| {
            let v = v_max * (2.0 * k as f64 / 200.0 - 1.0);
            (v, parabola(r, v))
        })
        .collect();
    let mut series = vec![Series::line("x₂ = 1/R − v₂²/2", bound)];
    series.extend(
        sections
            .iter()
            .map(|s| Series::dots("", s.iter().map(|&(x, v)| (v, x)).collect())),
    );
    Chart {
        title,
        x_label: "v₂ (units √(E/m₁))".into(),
        y_label: "x₂ at floor hits of ball 1 (units E/(m₁g))".into(),
        series,
    }
}

fn validate(args: &Args) -> Result<(usize, usize), InputError> {
    check_mass_ratio(args.r)?;
    for &r in &args.panels {
        check_mass_ratio(r).map_err(|_| InputError::range("panels", r, "each 1e-6 ≤ R ≤ 1e6"))?;
    }
    for &dt in &args.steps {
        if !(dt > 0.0 && dt <= 0.5) {
            return Err(InputError::range("steps", dt, "each 0 < dt ≤ 0.5"));
        }
    }
    let (ics, hits) = if args.common.quick {
        (args.ics.min(4), args.hits.min(300))
    } else {
        (args.ics, args.hits)
    };
    if !(1..=10_000).contains(&ics) {
        return Err(InputError::range("ics", ics, "1 … 10000"));
    }
    if !(10..=100_000_000).contains(&hits) {
        return Err(InputError::range("hits", hits, "10 … 100000000"));
    }
    Ok((ics, hits))
}

impl Study for Args {
    const NAME: &'static str = "two-balls";
    fn run(&self, _: &Driver) -> RunResult {
        let args = self;
        let (ics, hits) = exit_on_input_error(validate(args));
        let clock = Instant::now();
        let starts = initial_conditions(args.r, ics, args.common.seed);
        let (main_sections, worst) = sections(&starts, hits);
        let seconds = clock.elapsed().as_secs_f64();

        let rows: Vec<Vec<f64>> = main_sections
            .iter()
            .enumerate()
            .flat_map(|(ic, s)| s.iter().map(move |&(x, v)| vec![ic as f64, x, v]))
            .collect();
        write_csv(&args.common.out, "section.csv", &["ic", "x2", "v2"], &rows)?;
        section_chart(
            args.r,
            &main_sections,
            format!("Poincaré section, R = {}, {ics} initial conditions", args.r),
        )
        .write(&args.common.out, "section")?;

        if !args.panels.is_empty() {
            let charts = args
                .panels
                .iter()
                .map(|&r| {
                    let (s, _) = sections(&initial_conditions(r, ics, args.common.seed), hits);
                    section_chart(r, &s, format!("R = {r}"))
                })
                .collect();
            Panels { charts, columns: 2 }.write(&args.common.out, "sections")?;
        }

        // speed against accuracy, on a few of the same initial conditions
        let compared = &starts[..starts.len().min(4)];
        let compare_hits = hits.min(2000);
        let mut methods = vec![exit_on_input_error(compare(compared, compare_hits, None))];
        for scheme in [Scheme::Euler, Scheme::Verlet] {
            for &dt in &args.steps {
                let m = compare(compared, compare_hits, Some((scheme, dt)));
                methods.push(exit_on_input_error(m));
            }
        }
        let rows: Vec<Vec<f64>> = methods
            .iter()
            .map(|m| {
                let (scheme, dt) = match m.scheme {
                    None => (0.0, 0.0),
                    Some((Scheme::Euler, dt)) => (1.0, dt),
                    Some((Scheme::Verlet, dt)) => (2.0, dt),
                };
                vec![
                    scheme,
                    dt,
                    m.seconds_per_hit,
                    m.steps_per_hit,
                    m.energy_error_max,
                    m.energy_error_mean,
                    m.outside_fraction,
                ]
            })
            .collect();
        write_csv(
            &args.common.out,
            "tradeoff.csv",
            &[
                "method",
                "dt",
                "seconds_per_hit",
                "steps_per_hit",
                "energy_error_max",
                "energy_error_mean",
                "outside_fraction",
            ],
            &rows,
        )?;
        let log = |x: f64| x.max(1e-17).log10();
        let curve = |scheme: Scheme| -> Vec<(f64, f64)> {
            methods
                .iter()
                .filter(|m| m.scheme.is_some_and(|(s, _)| s == scheme))
                .map(|m| (log(m.steps_per_hit), log(m.energy_error_mean)))
                .collect()
        };
        Chart {
            title: "Section energy error against cost".into(),
            x_label: "log₁₀ (events or steps per floor hit)".into(),
            y_label: "log₁₀ mean |E_section − 1|".into(),
            series: vec![
                Series::data(
                    "explicit Euler, one point per dt",
                    curve(Scheme::Euler),
                    None,
                ),
                Series::data(
                    "velocity Verlet, one point per dt",
                    curve(Scheme::Verlet),
                    None,
                ),
                Series::data(
                    "event driven (exact flights)",
                    vec![(
                        log(methods[0].steps_per_hit),
                        log(methods[0].energy_error_mean),
                    )],
                    None,
                ),
            ],
        }
        .write(&args.common.out, "tradeoff")?;

        let mut summary = Summary::default();
        summary.input("r", args.r);
        summary.input("ics", ics);
        summary.input("hits", hits);
        summary.input("panels", args.panels.clone());
        summary.input("steps", args.steps.clone());
        summary.input("seed", args.common.seed);
        summary.input("quick", args.common.quick);
        let floor_hits = (ics * hits) as u64;
        summary.run("floor_hits", floor_hits);
        summary.run("wall_seconds", seconds);
        summary.run("hits_per_second", floor_hits as f64 / seconds);
        summary.result(
            "energy_error_max",
            Headline {
                value: worst,
                stderr: None,
                reference: Some(0.0),
                source: "largest |E − 1| over all floor hits; exact flights conserve E = 1".into(),
            },
        );
        for m in &methods[1..] {
            let Some((scheme, dt)) = m.scheme else {
                continue;
            };
            summary.result(
            &format!("{scheme:?}_energy_error_mean_dt_{dt}").to_lowercase(),
            Headline {
                value: m.energy_error_mean,
                stderr: None,
                reference: Some(methods[0].energy_error_mean),
                source: format!(
                    "{scheme:?} with fixed step dt = {dt}: {:.0} steps per hit, max {:.2e}, {:.1} % \
                     of the points above the parabola; reference: the event-driven run on the same \
                     initial conditions",
                    m.steps_per_hit,
                    m.energy_error_max,
                    100.0 * m.outside_fraction
                ),
            },
        );
            // the cost is a fact of the run, not a result: it changes from one run to the next
            summary.run(
                &format!("{scheme:?}_seconds_per_hit_dt_{dt}").to_lowercase(),
                m.seconds_per_hit,
            );
        }
        let path = summary.write(&args.common.out)?;
        println!(
            "two balls, R = {}: {floor_hits} floor hits in {seconds:.2} s; max |E − 1| = {worst:.1e}",
            args.r
        );
        for m in &methods {
            println!(
                "  {:<22} {:8.1} steps/hit, {:.2e} s/hit, mean |E_section − 1| = {:.2e}, {:5.1} % above the parabola",
                m.name(),
                m.steps_per_hit,
                m.seconds_per_hit,
                m.energy_error_mean,
                100.0 * m.outside_fraction
            );
        }
        println!(
            "wrote {} and section.csv, tradeoff.csv, plots",
            path.display()
        );
        Ok(())
    }
}

fn main() {
    driver::main::<Args>()
}
