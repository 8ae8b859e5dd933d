//! `bench`: collisions per second of the engine against N, for each future-event-list queue, on the
//! same equilibrium scenes (periodic square box, triangular start, T = 1).
//!
//! The queues: the engine's default, the tournament tree with four children per node (`cbt4`), the
//! complete binary tree of the notes (`cbt`), a binary heap with lazy deletion, a calendar queue
//! (Paul 2007), and the linear scan (the obviously right reference, up to N = 3000). Beside them, the straightforward O(N²)
//! program of Problem 1.4 (at N = 100 only, timed from the lattice). All runs are sequential on one core, so
//! their ratios within one run are meaningful on a noisy machine.
//!
//! `--sweep` instead trades the two sizes of the data structures at N = 10⁴: the slots of each disk's
//! event list, and the side of the algorithm cells relative to the interaction range. `--soft`
//! measures speed against accuracy: the compressibility factor of hard disks from the engine, and from
//! velocity-Verlet dynamics of soft disks U = ε(σ/r)ⁿ for several n and time steps.

mod measure;
mod soft;
mod sweep;

use chapters::driver::{self, Common, Driver, RunResult, Study};
use chapters::exit_on_input_error;
use chapters::output::{Headline, Summary, write_csv};
use chapters::plot::{Chart, Figure, Panels, Series};
use clap::Parser;
use engine::{AreaDensity, DiskCount};
use engine::{Calendar, Cbt, Cbt4, InputError, LazyHeap, LinearScan};
use measure::{Point, measure, measure_solution};
use serde_json::Value;

use std::time::Instant;

#[derive(Parser, Debug)]
#[command(
    about = "Speed of the engine against N, for each event queue",
    allow_negative_numbers = true
)]
struct Args {
    /// Largest N (powers of ten from 100 up to it).
    #[arg(long, default_value_t = 100_000)]
    n_max: usize,
    /// Area densities (comma separated).
    #[arg(long, default_value = "0.05,0.3,0.6", value_delimiter = ',')]
    densities: Vec<AreaDensity>,
    /// Measured collisions per run: this many per disk, and at least 500 000.
    #[arg(long, default_value_t = 10)]
    collisions_per_disk: u64,
    /// Sweep list capacity and cell size at N = 10⁴ instead of scaling with N.
    #[arg(long)]
    sweep: bool,
    /// Speed against accuracy: the hard-disk pressure by event-driven dynamics and by time-stepped
    /// soft disks of several steepnesses and time steps.
    #[arg(long)]
    soft: bool,
    #[command(flatten)]
    common: Common,
}

/// The queues measured, by name in `scaling.csv`, with their legend labels.
const QUEUES: [(&str, &str); 6] = [
    ("cbt4", "cbt4 (default)"),
    ("cbt", "cbt (notes)"),
    ("heap", "heap"),
    ("calendar", "calendar"),
    ("scan", "scan"),
    ("o(n2)", "o(n2)"),
];

fn check(args: &Args) -> Result<(), InputError> {
    if !(100..=10_000_000).contains(&args.n_max) {
        return Err(InputError::range("n-max", args.n_max, "100 … 10000000"));
    }
    if args.densities.is_empty() {
        return Err(InputError::range("densities", "none", "at least one"));
    }
    if !(1..=10_000).contains(&args.collisions_per_disk) {
        return Err(InputError::range(
            "collisions-per-disk",
            args.collisions_per_disk,
            "1 … 10000",
        ));
    }
    Ok(())
}

impl Study for Args {
    const NAME: &'static str = "bench";
    fn check(&self) -> Result<(), InputError> {
        check(self)
    }
    fn run(&self, driver: &Driver) -> RunResult {
        let args = self;
        if args.sweep {
            return sweep::sweep(args);
        }
        if args.soft {
            return soft::soft(args);
        }
        let (n_max, floor) = if args.common.quick {
            (args.n_max.min(10_000), 50_000)
        } else {
            (args.n_max, 500_000)
        };
        let sizes = (2..=7)
            .map(|k| 10usize.pow(k))
            .filter(|&n| n <= n_max)
            .map(DiskCount::new)
            .collect::<Result<Vec<_>, _>>()?;
        let clock = Instant::now();
        let mut points = Vec::new();
        let bar = driver.steps(
            (args.densities.len() * sizes.len()) as u64,
            "sizes and densities",
        );
        for &density in &args.densities {
            for &n in &sizes {
                let collisions = (args.collisions_per_disk * n.get() as u64).max(floor);
                let run = |p: Result<Point, InputError>| exit_on_input_error(p);
                points.push(run(measure::<Cbt4>(
                    "cbt4",
                    n,
                    density,
                    collisions,
                    args.common.seed,
                )));
                points.push(run(measure::<Cbt>(
                    "cbt",
                    n,
                    density,
                    collisions,
                    args.common.seed,
                )));
                points.push(run(measure::<LazyHeap>(
                    "heap",
                    n,
                    density,
                    collisions,
                    args.common.seed,
                )));
                let calendar =
                    measure::<Calendar>("calendar", n, density, collisions, args.common.seed);
                points.push(run(calendar));
                if n.get() <= 3_000 {
                    let scan = measure::<LinearScan>(
                        "scan",
                        n,
                        density,
                        collisions / 10,
                        args.common.seed,
                    );
                    points.push(run(scan));
                }
                // the O(N²) program is bearable at N = 100 only (it checks 9 images of every pair)
                if n.get() <= 100 {
                    points.push(run(measure_solution(
                        n,
                        density,
                        5 * n.get() as u64,
                        args.common.seed,
                    )));
                }
                bar.inc(1);
            }
        }
        bar.finish_and_clear();
        let wall = clock.elapsed().as_secs_f64();
        let rows: Vec<Vec<String>> = points
            .iter()
            .map(|p| {
                vec![
                    p.queue.to_string(),
                    p.n.to_string(),
                    p.density.to_string(),
                    p.rate.to_string(),
                    p.bytes.to_string(),
                    p.stale.to_string(),
                    p.crossings.to_string(),
                    p.cell[0].to_string(),
                    p.cell[1].to_string(),
                ]
            })
            .collect();
        chapters::output::ensure_dir(&args.common.out)?;
        let mut w = csv::Writer::from_path(args.common.out.join("scaling.csv"))?;
        w.write_record([
            "queue",
            "n",
            "density",
            "collisions_per_second",
            "bytes_per_particle",
            "stale_per_collision",
            "crossings_per_collision",
            "cell_x",
            "cell_y",
        ])?;
        for r in &rows {
            w.write_record(r)?;
        }
        w.flush()?;
        let charts = args
            .densities
            .iter()
            .map(|&d| Chart {
                title: format!("ρ_A = {d}"),
                x_label: "log₁₀ N".into(),
                y_label: "million collisions per second".into(),
                series: QUEUES
                    .iter()
                    .map(|&(q, label)| {
                        Series::data(
                            label,
                            points
                                .iter()
                                .filter(|p| p.queue == q && p.density == d.get())
                                .map(|p| ((p.n as f64).log10(), p.rate / 1e6))
                                .collect(),
                            None,
                        )
                    })
                    .collect(),
            })
            .collect();
        Panels { charts, columns: 3 }.write(&args.common.out, "scaling")?;
        // each queue's rate over the default's at each (N, density), measured side by side
        let others = ["cbt", "heap", "calendar"];
        let ratios: Vec<Vec<f64>> = points
            .iter()
            .filter(|p| p.queue == "cbt4")
            .map(|d| {
                let mut row = vec![d.n as f64, d.density];
                for q in others {
                    let other = points
                        .iter()
                        .find(|o| o.queue == q && o.n == d.n && o.density == d.density);
                    row.push(other.map_or(f64::NAN, |o| o.rate / d.rate));
                }
                row
            })
            .collect();
        write_csv(
            &args.common.out,
            "over_cbt4.csv",
            &["n", "density", "cbt", "heap", "calendar"],
            &ratios,
        )?;

        let mut summary = Summary::default();
        summary.input("n_max", n_max);
        summary.input(
            "densities",
            args.densities.iter().map(|d| d.get()).collect::<Vec<f64>>(),
        );
        summary.input("collisions_per_disk", args.collisions_per_disk);
        summary.input("seed", args.common.seed);
        summary.input("quick", args.common.quick);
        summary.run("wall_seconds", wall);
        summary.run("cores_per_run", 1);
        summary.run(
            "points",
            Value::Array(points.iter().map(Point::to_json).collect()),
        );
        if let Some(p) = points
            .iter()
            .find(|p| p.queue == "cbt4" && p.n == 10_000 && p.density == 0.3)
        {
            summary.result(
            "collisions_per_second_n1e4_rho0.3",
            Headline {
                value: p.rate,
                stderr: None,
                reference: Some(3e6),
                source:
                    "default queue (cbt4), one run; reference: 3 M/s, the speed this engine aims at"
                        .into(),
            },
        );
        }
        // the cost per collision of the largest run of the default queue against that at N = 10³, over
        // the growth of log N (1 or less: the cost grows no faster than log N)
        let cbt = points
            .iter()
            .filter(|p| p.queue == "cbt4" && p.density == 0.3);
        if let (Some(small), Some(big)) =
            (cbt.clone().find(|p| p.n == 1_000), cbt.max_by_key(|p| p.n))
            && big.n > 1_000
        {
            let cost = small.rate / big.rate;
            let log = (big.n as f64).ln() / 1000f64.ln();
            summary.run("cost_growth_over_log_n_growth_rho0.3", cost / log);
        }
        let path = summary.write(&args.common.out)?;
        println!("bench ({wall:.0} s):");
        for p in &points {
            println!(
                "  {:>8} N = {:>7} ρ_A = {:.2}: {:6.3} M/s, {:.0} bytes/disk, {:.2} stale and {:.2} crossings per collision",
                p.queue,
                p.n,
                p.density,
                p.rate / 1e6,
                p.bytes,
                p.stale,
                p.crossings
            );
        }
        println!(
            "wrote {} and scaling.csv, over_cbt4.csv, scaling.png",
            path.display()
        );
        Ok(())
    }
}

fn main() {
    driver::main::<Args>()
}
