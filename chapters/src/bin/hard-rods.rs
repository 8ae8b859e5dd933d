//! `hard-rods`: N hard rods of length a on [0, L] with specular ends (Problem 1.2), and with `--points`
//! the random-angle point particles of Problem 2.4.
//!
//! Rods: exact time averages of the density of rod centres in bins of L/100, and of the pair density
//! at distance r up to 4a, against the exact finite-N equilibrium results (order statistics of the
//! Tonks map); the force on the ends against the exact p = N k_B T/(L − N a).
//!
//! Points: started with every speed equal (kurtosis 1), relaxed for 100 collisions per particle, then
//! the time-weighted velocity distribution, its moments and kurtosis for a range of N, against the
//! Maxwellian (kurtosis 3) and against the uniform distribution on the energy sphere
//! (kurtosis 3N/(N + 2)).

use chapters::driver::{self, Common, Driver, RunResult, Study};
use chapters::exit_on_input_error;
use chapters::output::{Headline, Summary, write_csv};
use chapters::plot::{Chart, Figure, Series};
use clap::Parser;
use engine::InputError;
use engine::rods::{Line, LineAverages, Rule, exact_density, exact_pair_density};
use engine::stats::mean_stderr;
use indicatif::ProgressBar;
use rayon::prelude::*;

use std::time::Instant;

#[derive(Parser, Debug)]
#[command(
    about = "Hard rods in a box (Problem 1.2) and random-angle points (Problem 2.4)",
    allow_negative_numbers = true
)]
struct Args {
    /// Number of rods.
    #[arg(long, default_value_t = 20)]
    n: usize,
    /// Packing fraction N a/L, 0 ≤ N a/L < 1 (a = 1).
    #[arg(long, default_value_t = 0.75)]
    packing: f64,
    /// Mass of every second rod, the others having mass 1 (rods only). With R ≠ 1 the collisions no
    /// longer exchange the velocities, yet the equilibrium positions are the same.
    #[arg(long, default_value_t = 1.0)]
    mass_ratio: f64,
    /// Collisions in the measured run (per size with --points) [default: 20 000 000; with --points,
    /// 4 000 N per size; --quick: a tenth of that].
    #[arg(long)]
    collisions: Option<u64>,
    /// Blocks for the error bars.
    #[arg(long, default_value_t = 20)]
    blocks: usize,
    /// Problem 2.4: point particles with the random-angle rule.
    #[arg(long)]
    points: bool,
    /// With --points: draw the angle with a density ∝ |v₁' − v₂'| (the collision flux out balances
    /// the flux in) instead of uniformly.
    #[arg(long, requires = "points")]
    weighted: bool,
    /// Sizes N of the --points study (comma separated).
    #[arg(
        long,
        default_value = "2,3,5,10,30,100,300,1000,3000",
        value_delimiter = ','
    )]
    sizes: Vec<usize>,
    #[command(flatten)]
    common: Common,
}

const DENSITY_BINS: usize = 100;
const PAIR_BINS: usize = 80;
const VELOCITY_BINS: usize = 60;
const V_MAX: f64 = 4.0;

/// Runs `line` for `collisions` collisions in `blocks` blocks; one set of averages per block.
fn measure(
    line: &mut Line,
    collisions: u64,
    blocks: usize,
    pair_range: f64,
    bar: &ProgressBar,
) -> Vec<LineAverages> {
    let per_block = collisions / blocks as u64;
    (0..blocks)
        .map(|_| {
            let mut avg = LineAverages::begin(
                line,
                DENSITY_BINS,
                pair_range,
                if pair_range > 0.0 { PAIR_BINS } else { 0 },
                V_MAX,
                VELOCITY_BINS,
            );
            let target = line.collisions + per_block;
            while line.collisions < target {
                line.step(&mut avg);
            }
            line.finish(&mut avg);
            bar.inc(per_block);
            avg
        })
        .collect()
}

/// Mean and standard error over blocks of each bin of `f(block)`.
fn binned(blocks: &[LineAverages], f: impl Fn(&LineAverages) -> Vec<f64>) -> Vec<(f64, f64)> {
    let per: Vec<Vec<f64>> = blocks.iter().map(f).collect();
    (0..per[0].len())
        .map(|k| {
            let values: Vec<f64> = per.iter().map(|b| b[k]).collect();
            let (m, s) = mean_stderr(&values);
            (m, s.unwrap_or(f64::NAN))
        })
        .collect()
}

/// χ² per degree of freedom of measured bins against exact values, over bins with a positive error.
/// Errors are floored at 10⁻⁹: rods in contact sit a round-off below r = a, which puts 10⁻¹⁵ of
/// density, with an error bar smaller still, into bins where the exact density is zero.
fn chi2_per_dof(measured: &[(f64, f64)], exact: &[f64]) -> f64 {
    let terms: Vec<f64> = measured
        .iter()
        .zip(exact)
        .filter(|((_, s), _)| *s > 0.0)
        .map(|((m, s), e)| ((m - e) / s.max(1e-9)).powi(2))
        .collect();
    terms.iter().sum::<f64>() / terms.len().max(1) as f64
}

fn check(args: &Args) -> Result<(), InputError> {
    if !(2..=10_000).contains(&args.blocks) {
        return Err(InputError::range("blocks", args.blocks, "2 … 10000"));
    }
    if args.points {
        for &n in &args.sizes {
            if !(2..=100_000).contains(&n) {
                return Err(InputError::range("sizes", n, "each 2 … 100000"));
            }
        }
    } else {
        if !(1..=100_000).contains(&args.n) {
            return Err(InputError::range("n", args.n, "1 … 100000"));
        }
        if !(args.mass_ratio >= 0.01 && args.mass_ratio <= 100.0) {
            return Err(InputError::range(
                "mass-ratio",
                args.mass_ratio,
                "0.01 … 100",
            ));
        }
        if !(args.packing >= 0.0 && args.packing < 1.0) {
            return Err(InputError::range("packing", args.packing, "0 ≤ N a/L < 1"));
        }
    }
    if let Some(c) = args.collisions
        && c < 100 * args.blocks as u64
    {
        return Err(InputError::range(
            "collisions",
            c,
            format!("≥ 100 × blocks = {}", 100 * args.blocks),
        ));
    }
    Ok(())
}

fn rods(args: &Args, driver: &Driver) -> RunResult {
    let (n, a) = (args.n, 1.0);
    let l = if args.packing > 0.0 {
        n as f64 * a / args.packing
    } else {
        n as f64
    };
    let a = if args.packing > 0.0 { a } else { 0.0 };
    let collisions = args.collisions.unwrap_or(if args.common.quick {
        2_000_000
    } else {
        20_000_000
    });
    let mut line = exit_on_input_error(Line::new(n, a, l, Rule::Elastic, 1.0, args.common.seed));
    let masses: Vec<f64> = (0..n)
        .map(|i| if i % 2 == 1 { args.mass_ratio } else { 1.0 })
        .collect();
    exit_on_input_error(line.set_masses(&masses));
    let pair_range = 4.0 * a;
    let energies_before = line.sorted_energies();
    let clock = Instant::now();
    let bar = driver.collisions(collisions);
    let blocks = measure(&mut line, collisions, args.blocks, pair_range, &bar);
    bar.finish_and_clear();
    let seconds = clock.elapsed().as_secs_f64();
    // equal masses pass their velocities on and the ends reverse them, so the set of energies
    // never changes
    let energy_change = line
        .sorted_energies()
        .iter()
        .zip(&energies_before)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);

    let w = l / DENSITY_BINS as f64;
    let density = binned(&blocks, |b| {
        b.density.iter().map(|t| t / (b.time * w)).collect()
    });
    let exact = exact_density(n, a, l, DENSITY_BINS);
    let rows: Vec<Vec<f64>> = (0..DENSITY_BINS)
        .map(|k| vec![(k as f64 + 0.5) * w, density[k].0, density[k].1, exact[k]])
        .collect();
    write_csv(
        &args.common.out,
        "density.csv",
        &["x", "density", "stderr", "exact"],
        &rows,
    )?;
    let density_chi2 = chi2_per_dof(&density, &exact);
    let density_dev = density
        .iter()
        .zip(&exact)
        .map(|((m, _), e)| (m - e).abs())
        .fold(0.0, f64::max);
    Chart {
        title: format!("Density of rod centres, N = {n}, N a/L = {}", args.packing),
        x_label: "x (units of a)".into(),
        y_label: "n(x) (rods per unit length)".into(),
        series: vec![
            Series::line(
                "exact (order statistics)",
                rows.iter().map(|r| (r[0], r[3])).collect(),
            ),
            Series::data(
                "time average",
                rows.iter().map(|r| (r[0], r[1])).collect(),
                Some(rows.iter().map(|r| r[2]).collect()),
            ),
        ],
    }
    .write(&args.common.out, "density")?;

    let mut pair_chi2 = f64::NAN;
    if pair_range > 0.0 {
        let wr = pair_range / PAIR_BINS as f64;
        let pair = binned(&blocks, |b| {
            b.pair
                .iter()
                .map(|t| t / (b.time * n as f64 * wr))
                .collect()
        });
        let exact = exact_pair_density(n, a, l, pair_range, PAIR_BINS);
        let rows: Vec<Vec<f64>> = (0..PAIR_BINS)
            .map(|k| vec![(k as f64 + 0.5) * wr, pair[k].0, pair[k].1, exact[k]])
            .collect();
        write_csv(
            &args.common.out,
            "pair.csv",
            &["r", "density", "stderr", "exact"],
            &rows,
        )?;
        pair_chi2 = chi2_per_dof(&pair, &exact);
        Chart {
            title: format!("Density at distance r from a rod, N = {n}"),
            x_label: "r (units of a)".into(),
            y_label: "ρ₂(r) (rods per unit length)".into(),
            series: vec![
                Series::line("exact", rows.iter().map(|r| (r[0], r[3])).collect()),
                Series::data(
                    "time average",
                    rows.iter().map(|r| (r[0], r[1])).collect(),
                    Some(rows.iter().map(|r| r[2]).collect()),
                ),
            ],
        }
        .write(&args.common.out, "pair")?;
    }

    let pressures: Vec<f64> = blocks.iter().map(|b| b.pressure()).collect();
    let (p, ps) = mean_stderr(&pressures);
    let p_exact = 2.0 * line.kinetic_energy() / (l - n as f64 * a);
    let mut summary = Summary::default();
    summary.input("n", n);
    summary.input("packing", args.packing);
    summary.input("mass_ratio", args.mass_ratio);
    summary.input("a", a);
    summary.input("l", l);
    summary.input("collisions", collisions);
    summary.input("blocks", args.blocks);
    summary.input("seed", args.common.seed);
    summary.input("quick", args.common.quick);
    summary.input("points", false);
    summary.run("collisions", line.collisions);
    summary.run("simulated_time", line.t);
    summary.run("wall_seconds", seconds);
    summary.run("collisions_per_second", line.collisions as f64 / seconds);
    summary.result(
        "pressure",
        Headline {
            value: p,
            stderr: ps,
            reference: Some(p_exact),
            source: "force on each end, from the impulses; reference: the exact p = 2K/(L − N a) \
                     = N k_B T/(L − N a) of the Tonks gas"
                .into(),
        },
    );
    summary.result(
        "energy_set_change",
        Headline {
            value: energy_change,
            stderr: None,
            reference: Some(0.0),
            source:
                "largest change of the rods' sorted kinetic energies over the run: 0 (round-off) \
                     when equal masses exchange velocities, of order k_B T once the masses differ"
                    .into(),
        },
    );
    summary.result(
        "density_chi2_per_dof",
        Headline {
            value: density_chi2,
            stderr: None,
            reference: Some(1.0),
            source: "measured density bins against the exact finite-N result, block errors".into(),
        },
    );
    summary.result(
        "density_max_deviation",
        Headline {
            value: density_dev,
            stderr: None,
            reference: Some(0.0),
            source: "largest |measured − exact| over the L/100 bins (rods per unit length)".into(),
        },
    );
    summary.result(
        "pair_chi2_per_dof",
        Headline {
            value: pair_chi2,
            stderr: None,
            reference: Some(1.0),
            source: "measured pair density bins against the exact result, block errors".into(),
        },
    );
    let path = summary.write(&args.common.out)?;
    println!(
        "hard rods, N = {n}, N a/L = {}: {} collisions in {seconds:.1} s ({:.2} M/s)",
        args.packing,
        line.collisions,
        line.collisions as f64 / seconds / 1e6
    );
    println!(
        "  p = {p:.6} ± {:.6} (exact {p_exact:.6}); density χ²/dof = {density_chi2:.2}, max \
         deviation {density_dev:.2e}; pair χ²/dof = {pair_chi2:.2}",
        ps.unwrap_or(f64::NAN)
    );
    println!(
        "  the rods' sorted kinetic energies changed by up to {energy_change:.3e} (mass ratio {})",
        args.mass_ratio
    );
    println!("wrote {} and density.csv, pair.csv, plots", path.display());
    Ok(())
}

/// What one size of the --points study measured.
struct Size {
    n: usize,
    kurtosis: (f64, f64),
    velocity: Vec<(f64, f64)>,
    temperature: f64,
    collisions: u64,
    seconds: f64,
}

fn points(args: &Args, driver: &Driver) -> RunResult {
    let per_particle = if args.common.quick { 400 } else { 20_000 };
    let planned = |n: usize| args.collisions.unwrap_or(per_particle * n as u64) + 100 * n as u64;
    let total = args.sizes.iter().map(|&n| planned(n)).sum();
    let bar = driver.collisions(total);
    let sizes: Vec<Size> = args
        .sizes
        .par_iter()
        .map(|&n| {
            let collisions = args.collisions.unwrap_or(per_particle * n as u64);
            let mut line = exit_on_input_error(Line::new(
                n,
                0.0,
                n as f64,
                if args.weighted {
                    Rule::FluxWeighted
                } else {
                    Rule::RandomAngle
                },
                1.0,
                args.common.seed,
            ));
            // start far from Maxwell: every speed equal (kurtosis 1), momentum zero
            let equal: Vec<f64> = (0..n)
                .map(|k| if k % 2 == 0 { 1.0 } else { -1.0 })
                .collect();
            line.set_velocities(&equal);
            let clock = Instant::now();
            measure(&mut line, 100 * n as u64, 2, 0.0, &bar);
            let blocks = measure(&mut line, collisions, args.blocks, 0.0, &bar);
            let seconds = clock.elapsed().as_secs_f64();
            let kurt: Vec<f64> = blocks.iter().map(|b| b.kurtosis()).collect();
            let (k, ks) = mean_stderr(&kurt);
            let wv = 2.0 * V_MAX / VELOCITY_BINS as f64;
            let velocity = binned(&blocks, |b| {
                let total = b.moments[0];
                b.velocity.iter().map(|t| t / (total * wv)).collect()
            });
            Size {
                n,
                kurtosis: (k, ks.unwrap_or(f64::NAN)),
                velocity,
                temperature: 2.0 * line.kinetic_energy() / n as f64,
                collisions: line.collisions,
                seconds,
            }
        })
        .collect();
    bar.finish_and_clear();
    let wv = 2.0 * V_MAX / VELOCITY_BINS as f64;
    let mut rows = Vec::new();
    for s in &sizes {
        for (k, &(d, e)) in s.velocity.iter().enumerate() {
            let v = -V_MAX + (k as f64 + 0.5) * wv;
            let maxwell = (-v * v / (2.0 * s.temperature)).exp()
                / (std::f64::consts::TAU * s.temperature).sqrt();
            rows.push(vec![s.n as f64, v, d, e, maxwell]);
        }
    }
    write_csv(
        &args.common.out,
        "velocity.csv",
        &["n", "v", "density", "stderr", "maxwell"],
        &rows,
    )?;
    let krows: Vec<Vec<f64>> = sizes
        .iter()
        .map(|s| {
            let n = s.n as f64;
            vec![n, s.kurtosis.0, s.kurtosis.1, 3.0, 3.0 * n / (n + 2.0)]
        })
        .collect();
    write_csv(
        &args.common.out,
        "kurtosis.csv",
        &["n", "kurtosis", "stderr", "maxwell", "energy_sphere"],
        &krows,
    )?;
    let largest = sizes.iter().max_by_key(|s| s.n).expect("at least one size");
    let mut series = vec![Series::line(
        "Maxwell at the same T",
        rows.iter()
            .filter(|r| r[0] == largest.n as f64)
            .map(|r| (r[1], r[4]))
            .collect(),
    )];
    for s in sizes
        .iter()
        .filter(|s| s.n == largest.n || s.n == sizes[0].n)
    {
        series.push(Series::data(
            format!("N = {}", s.n),
            rows.iter()
                .filter(|r| r[0] == s.n as f64)
                .map(|r| (r[1], r[2]))
                .collect(),
            Some(
                rows.iter()
                    .filter(|r| r[0] == s.n as f64)
                    .map(|r| r[3])
                    .collect(),
            ),
        ));
    }
    Chart {
        title: "Velocity distribution of random-angle points (Problem 2.4)".into(),
        x_label: "v (units √(k_B T/m))".into(),
        y_label: "f(v), time weighted".into(),
        series,
    }
    .write(&args.common.out, "velocity")?;
    let logn = |n: f64| n.log10();
    // against the energy sphere, where the differences are visible at large N
    Chart {
        title: "Kurtosis ⟨v⁴⟩/⟨v²⟩² minus its energy-sphere value 3N/(N+2)".into(),
        x_label: "log₁₀ N".into(),
        y_label: "κ − 3N/(N+2)".into(),
        series: vec![
            Series::line(
                "Maxwell: 3 − 3N/(N+2) = 6/(N+2)",
                krows.iter().map(|r| (logn(r[0]), 3.0 - r[4])).collect(),
            ),
            Series::line(
                "uniform on the energy sphere: 0",
                krows.iter().map(|r| (logn(r[0]), 0.0)).collect(),
            ),
            Series::data(
                "measured",
                krows.iter().map(|r| (logn(r[0]), r[1] - r[4])).collect(),
                Some(krows.iter().map(|r| r[2]).collect()),
            ),
        ],
    }
    .write(&args.common.out, "kurtosis")?;

    let mut summary = Summary::default();
    summary.input("points", true);
    summary.input("weighted", args.weighted);
    summary.input("sizes", args.sizes.clone());
    summary.input("blocks", args.blocks);
    summary.input("seed", args.common.seed);
    summary.input("quick", args.common.quick);
    let total: u64 = sizes.iter().map(|s| s.collisions).sum();
    let seconds: f64 = sizes.iter().map(|s| s.seconds).sum();
    summary.run("collisions", total);
    summary.run("cpu_seconds", seconds);
    summary.run("collisions_per_second", total as f64 / seconds);
    let n = largest.n as f64;
    summary.result(
        "kurtosis",
        Headline::measured(
            largest.kurtosis,
            Some(3.0 * n / (n + 2.0)),
            &format!(
                "N = {}, time-weighted velocity distribution; reference: uniform on the energy \
                 sphere, 3N/(N + 2) (3 for a Maxwellian)",
                largest.n
            ),
        ),
    );
    let path = summary.write(&args.common.out)?;
    println!("random-angle points (Problem 2.4): kurtosis ⟨v⁴⟩/⟨v²⟩²");
    for s in &sizes {
        let n = s.n as f64;
        println!(
            "  N = {:4}: {:.4} ± {:.4}   (energy sphere {:.4}, Maxwell 3)   {} collisions in {:.1} s",
            s.n,
            s.kurtosis.0,
            s.kurtosis.1,
            3.0 * n / (n + 2.0),
            s.collisions,
            s.seconds
        );
    }
    println!(
        "wrote {} and velocity.csv, kurtosis.csv, plots",
        path.display()
    );
    Ok(())
}

impl Study for Args {
    const NAME: &'static str = "hard-rods";
    fn check(&self) -> Result<(), InputError> {
        check(self)
    }
    fn run(&self, driver: &Driver) -> RunResult {
        let args = self;
        if args.points {
            points(args, driver)
        } else {
            rods(args, driver)
        }
    }
}

fn main() {
    driver::main::<Args>()
}
