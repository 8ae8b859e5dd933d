//! `bench`: collisions per second of the engine against N, for each future-event-list queue, on the
//! same equilibrium scenes (periodic square box, triangular start, T = 1).
//!
//! The queues: the CBT of the notes (the default), a binary heap with lazy deletion, and the linear
//! scan (the obviously right reference, up to N = 3000). All runs are sequential on one core, so
//! their ratios within one run are meaningful on a noisy machine.

use chapters::output::{Headline, Summary, write_csv};
use chapters::plot::{Chart, Figure, Panels, Series};
use chapters::{exit_on_input_error, parse_args};
use clap::Parser;
use engine::{Cbt, EventQueue, Free, InputError, LazyHeap, LinearScan, Simulation, Walls, init};
use rand::SeedableRng;
use std::path::PathBuf;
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
    densities: Vec<f64>,
    /// Measured collisions per run: this many per disk, and at least 500 000.
    #[arg(long, default_value_t = 10)]
    collisions_per_disk: u64,
    /// Seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Output folder.
    #[arg(long, default_value = "out/bench")]
    out: PathBuf,
    /// A reduced run that finishes in seconds.
    #[arg(long)]
    quick: bool,
}

/// One measurement.
struct Point {
    queue: &'static str,
    n: usize,
    density: f64,
    rate: f64,
    bytes: f64,
    stale: f64,
    crossings: f64,
}

fn measure<Q: EventQueue>(
    queue: &'static str,
    n: usize,
    density: f64,
    collisions: u64,
    seed: u64,
) -> Result<Point, InputError> {
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    let (scene, disks) = init::square_box_gas(
        n,
        density,
        Walls::periodic(),
        init::Placement::Triangular,
        1.0,
        &mut rng,
    )?;
    let mut sim: Simulation<Free, Q> = Simulation::new(&scene, &disks, Free, seed)?;
    // relax: 10 collisions per disk melt the lattice
    sim.run_collisions(10 * n as u64, &mut ());
    let c0 = sim.counters();
    let clock = Instant::now();
    sim.run_collisions(collisions, &mut ());
    let seconds = clock.elapsed().as_secs_f64();
    let c = sim.counters() - c0;
    Ok(Point {
        queue,
        n,
        density,
        rate: c.collisions as f64 / seconds,
        bytes: sim.bytes_per_particle(),
        stale: c.stale as f64 / c.collisions as f64,
        crossings: c.crossings as f64 / c.collisions as f64,
    })
}

fn check(args: &Args) -> Result<(), InputError> {
    if !(100..=10_000_000).contains(&args.n_max) {
        return Err(InputError::range("n-max", args.n_max, "100 … 10000000"));
    }
    for &d in &args.densities {
        init::check_density(d)
            .map_err(|_| InputError::range("densities", d, "each 0 < ρ_A < 0.9069"))?;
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

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Args = parse_args();
    exit_on_input_error(check(&args));
    let (n_max, floor) = if args.quick {
        (args.n_max.min(10_000), 50_000)
    } else {
        (args.n_max, 500_000)
    };
    let sizes: Vec<usize> = (2..=7)
        .map(|k| 10usize.pow(k))
        .filter(|&n| n <= n_max)
        .collect();
    let clock = Instant::now();
    let mut points = Vec::new();
    for &density in &args.densities {
        for &n in &sizes {
            let collisions = (args.collisions_per_disk * n as u64).max(floor);
            let run = |p: Result<Point, InputError>| exit_on_input_error(p);
            points.push(run(measure::<Cbt>(
                "cbt", n, density, collisions, args.seed,
            )));
            points.push(run(measure::<LazyHeap>(
                "heap", n, density, collisions, args.seed,
            )));
            if n <= 3_000 {
                let scan = measure::<LinearScan>("scan", n, density, collisions / 10, args.seed);
                points.push(run(scan));
            }
            eprintln!("  ρ_A = {density}, N = {n} done");
        }
    }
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
            ]
        })
        .collect();
    chapters::output::ensure_dir(&args.out)?;
    let mut w = csv::Writer::from_path(args.out.join("scaling.csv"))?;
    w.write_record([
        "queue",
        "n",
        "density",
        "collisions_per_second",
        "bytes_per_particle",
        "stale_per_collision",
        "crossings_per_collision",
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
            series: ["cbt", "heap", "scan"]
                .iter()
                .map(|&q| {
                    Series::data(
                        q,
                        points
                            .iter()
                            .filter(|p| p.queue == q && p.density == d)
                            .map(|p| ((p.n as f64).log10(), p.rate / 1e6))
                            .collect(),
                        None,
                    )
                })
                .collect(),
        })
        .collect();
    Panels { charts, columns: 3 }.write(&args.out, "scaling")?;
    // ratios of heap to CBT at each (N, density), measured side by side
    let ratios: Vec<Vec<f64>> = points
        .iter()
        .filter(|p| p.queue == "cbt")
        .filter_map(|c| {
            points
                .iter()
                .find(|h| h.queue == "heap" && h.n == c.n && h.density == c.density)
                .map(|h| vec![c.n as f64, c.density, h.rate / c.rate])
        })
        .collect();
    write_csv(
        &args.out,
        "heap_over_cbt.csv",
        &["n", "density", "ratio"],
        &ratios,
    )?;

    let mut summary = Summary::default();
    summary.input("n_max", n_max);
    summary.input("densities", args.densities.clone());
    summary.input("collisions_per_disk", args.collisions_per_disk);
    summary.input("seed", args.seed);
    summary.input("quick", args.quick);
    summary.run("wall_seconds", wall);
    summary.run(
        "machine",
        "2-core Xeon (this project's CI machine), one core per run",
    );
    if let Some(p) = points
        .iter()
        .find(|p| p.queue == "cbt" && p.n == 10_000 && p.density == 0.3)
    {
        summary.result(
            "collisions_per_second_n1e4_rho0.3",
            Headline {
                value: p.rate,
                stderr: None,
                reference: Some(3e6),
                source: "CBT queue, one run; reference: the issue's target of 3 M/s".into(),
            },
        );
    }
    let path = summary.write(&args.out)?;
    println!("bench ({wall:.0} s):");
    for p in &points {
        println!(
            "  {:>4} N = {:>7} ρ_A = {:.2}: {:6.3} M/s, {:.0} bytes/disk, {:.2} stale and {:.2} crossings per collision",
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
        "wrote {} and scaling.csv, heap_over_cbt.csv, scaling.png",
        path.display()
    );
    Ok(())
}
