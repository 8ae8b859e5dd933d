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

use chapters::output::{Headline, Summary, write_csv};
use chapters::plot::{Chart, Figure, Panels, Series};
use chapters::{exit_on_input_error, parse_args};
use clap::Parser;
use engine::{
    Calendar, Cbt, Cbt4, EventQueue, Free, InputError, LazyHeap, LinearScan, Simulation, init,
};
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
    /// Sweep list capacity and cell size at N = 10⁴ instead of scaling with N.
    #[arg(long)]
    sweep: bool,
    /// Speed against accuracy: the hard-disk pressure by event-driven dynamics and by time-stepped
    /// soft disks of several steepnesses and time steps.
    #[arg(long)]
    soft: bool,
    /// A reduced run that finishes in seconds.
    #[arg(long)]
    quick: bool,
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

/// One measurement.
struct Point {
    queue: &'static str,
    n: usize,
    density: f64,
    rate: f64,
    bytes: f64,
    stale: f64,
    crossings: f64,
    overflows: f64,
    /// Sides of the algorithm cells along x and y, in units of σ: the grid's, which may be coarser
    /// than asked for, and not square (the cap on the number of cells halves one axis at a time).
    cell: [f64; 2],
}

fn measure<Q: EventQueue>(
    queue: &'static str,
    n: usize,
    density: f64,
    collisions: u64,
    seed: u64,
) -> Result<Point, InputError> {
    measure_tuned::<Q>(queue, n, density, collisions, seed, |_| {})
}

/// As [`measure`], with the scene adjusted by `tune` (cell side, list capacity).
fn measure_tuned<Q: EventQueue>(
    queue: &'static str,
    n: usize,
    density: f64,
    collisions: u64,
    seed: u64,
    tune: impl Fn(&mut engine::Scene),
) -> Result<Point, InputError> {
    let (mut scene, disks) = init::periodic_lattice_gas(n, density, seed)?;
    tune(&mut scene);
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
        overflows: c.overflows as f64 / c.collisions as f64,
        rate: c.collisions as f64 / seconds,
        bytes: sim.bytes_per_particle(),
        stale: c.stale as f64 / c.collisions as f64,
        crossings: c.crossings as f64 / c.collisions as f64,
        cell: sim.cells().d,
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

/// The straightforward O(N²) program of Problem 1.4 (`solutions::problem_1_4`) on the same scene,
/// timed from the lattice (it is too slow to relax first).
fn measure_solution(
    n: usize,
    density: f64,
    collisions: u64,
    seed: u64,
) -> Result<Point, InputError> {
    let (scene, disks) = init::periodic_lattice_gas(n, density, seed)?;
    let r = disks.iter().map(|d| [d.r.x, d.r.y]).collect();
    let v = disks.iter().map(|d| [d.v.x, d.v.y]).collect();
    let mut sys = solutions::problem_1_4::HardDisks::new(r, v, scene.lx, 1.0, true);
    let clock = Instant::now();
    while sys.collisions < collisions {
        sys.step();
    }
    Ok(Point {
        queue: "o(n2)",
        n,
        density,
        rate: collisions as f64 / clock.elapsed().as_secs_f64(),
        bytes: 32.0,
        stale: 0.0,
        crossings: 0.0,
        overflows: 0.0,
        cell: [f64::NAN; 2],
    })
}

/// The sweep: list capacity (with the default cells) and cell side (with 12 slots), and the
/// default grid itself (`parameter` 0, 1 and 2 in `sweep.csv`).
fn sweep(args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    let n = if args.quick { 2_000 } else { 10_000 };
    let collisions = if args.quick { 100_000 } else { 2_000_000 };
    let capacities = [3usize, 4, 6, 8, 12, 16, 24];
    // requested sides; in a dilute gas the cap of 4N cells makes some grids coarser (at ρ_A = 0.05
    // and N = 10⁴, σ and 2σ both give 2σ × 2σ, 1.5σ gives 3σ × 1.5σ); the default grid
    // (`engine::cells::Cells::default_side`) is measured too
    let factors = [1.0, 1.25, 1.5, 2.0, 3.0, 4.0];
    let mut rows = Vec::new();
    for &density in &args.densities {
        for &cap in &capacities {
            let p = measure_tuned::<Cbt4>("cbt4", n, density, collisions, args.seed, |s| {
                s.list_capacity = cap
            });
            let p = exit_on_input_error(p);
            rows.push((0.0, cap as f64, p));
        }
        for &f in &factors {
            let p = measure_tuned::<Cbt4>("cbt4", n, density, collisions, args.seed, |s| {
                s.cell_side = Some(f)
            });
            let p = exit_on_input_error(p);
            rows.push((1.0, f, p));
        }
        let p = measure_tuned::<Cbt4>("cbt4", n, density, collisions, args.seed, |_| {});
        rows.push((2.0, 0.0, exit_on_input_error(p)));
        eprintln!("  ρ_A = {density} done");
    }
    let table: Vec<Vec<f64>> = rows
        .iter()
        .map(|(kind, value, p)| {
            vec![
                *kind,
                *value,
                p.cell[0],
                p.cell[1],
                p.density,
                p.rate,
                p.bytes,
                p.overflows,
                p.stale,
                p.crossings,
            ]
        })
        .collect();
    write_csv(
        &args.out,
        "sweep.csv",
        &[
            "parameter",
            "value",
            "cell_x",
            "cell_y",
            "density",
            "collisions_per_second",
            "bytes_per_particle",
            "overflows_per_collision",
            "stale_per_collision",
            "crossings_per_collision",
        ],
        &table,
    )?;
    // a panel's points: the slots, or the cells as built by the square root of their area, in order
    let points = |kind: f64, density: Option<f64>| {
        let mut points: Vec<(f64, f64)> = rows
            .iter()
            .filter(|(k, _, p)| *k == kind && density.is_none_or(|d| p.density == d))
            .map(|(_, v, p)| {
                let x = if kind == 0.0 {
                    *v
                } else {
                    (p.cell[0] * p.cell[1]).sqrt()
                };
                (x, p.rate / 1e6)
            })
            .collect();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        points
    };
    let panel = |kind: f64, title: &str, x: &str| {
        let mut series: Vec<Series> = args
            .densities
            .iter()
            .map(|&d| Series::data(format!("ρ_A = {d}"), points(kind, Some(d)), None))
            .collect();
        if kind == 1.0 {
            series.push(Series::data("default grid", points(2.0, None), None));
        }
        Chart {
            title: title.into(),
            x_label: x.into(),
            y_label: "million collisions per second".into(),
            series,
        }
    };
    Panels {
        charts: vec![
            panel(0.0, &format!("Event-list slots per disk, N = {n}"), "slots"),
            panel(
                1.0,
                &format!("Cell side, N = {n}"),
                "√(cell area) / σ (cells as built: at most 4N)",
            ),
        ],
        columns: 2,
    }
    .write(&args.out, "sweep")?;
    let mut summary = Summary::default();
    summary.input("sweep", true);
    summary.input("n", n);
    summary.input("densities", args.densities.clone());
    summary.input("collisions", collisions);
    summary.input("seed", args.seed);
    summary.input("quick", args.quick);
    let path = summary.write(&args.out)?;
    println!("bench --sweep, N = {n}:");
    for (kind, value, p) in &rows {
        let what = match *kind {
            0.0 => format!("slots = {value}"),
            1.0 => format!("cell side = {value}"),
            _ => "default grid".into(),
        };
        println!(
            "  ρ_A = {:.2} {what} (cells of {:.2}σ × {:.2}σ): {:.3} M/s, {:.0} bytes/disk, {:.1e} overflows per collision",
            p.density,
            p.cell[0],
            p.cell[1],
            p.rate / 1e6,
            p.bytes,
            p.overflows
        );
    }
    println!("wrote {} and sweep.csv, sweep.png", path.display());
    Ok(())
}

/// One soft-disk run: Z, energy drift, cost per unit of simulated time, and whether it stayed stable.
struct SoftRun {
    density: f64,
    steepness: i32,
    dt: f64,
    z: f64,
    drift: f64,
    seconds_per_time: f64,
    stable: bool,
}

fn soft_run(
    n: usize,
    density: f64,
    steepness: i32,
    dt: f64,
    times: (f64, f64),
    seed: u64,
) -> SoftRun {
    let (scene, disks) = exit_on_input_error(init::periodic_lattice_gas(n, density, seed));
    let r = disks.iter().map(|d| d.r).collect();
    let v = disks.iter().map(|d| d.v).collect();
    let mut md = exit_on_input_error(engine::soft::SoftDisks::new(r, v, scene.lx, steepness, 1.0));
    let (relax, measure) = ((times.0 / dt) as u64, (times.1 / dt) as u64);
    let e0 = md.energy();
    let mut stable = true;
    let clock = Instant::now();
    let (mut w, mut k, mut drift) = (0.0, 0.0, 0.0f64);
    for step in 0..relax + measure {
        md.step(dt);
        let e = md.energy();
        drift = drift.max((e - e0).abs() / e0.abs());
        if !e.is_finite() || drift > 0.5 {
            stable = false;
            break;
        }
        if step >= relax {
            w += md.virial;
            k += md.kinetic_energy();
        }
    }
    let seconds = clock.elapsed().as_secs_f64();
    // pA = N k_B T + W/2 in 2D, with N k_B T = K
    SoftRun {
        density,
        steepness,
        dt,
        z: 1.0 + 0.5 * w / k,
        drift,
        seconds_per_time: seconds / (md.steps as f64 * dt),
        stable,
    }
}

fn soft(args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    let n = if args.quick { 400 } else { 1000 };
    let times = if args.quick { (1.0, 2.0) } else { (3.0, 15.0) };
    let steepness = [12, 24, 48, 96];
    let steps = [0.01, 0.005, 0.002, 0.001, 0.0005];
    let mut table = Vec::new();
    let mut charts = Vec::new();
    for &density in &args.densities {
        // the hard-disk reference from the engine: Z from the virial, error from blocks
        let (scene, disks) = exit_on_input_error(init::periodic_lattice_gas(n, density, args.seed));
        let mut sim: Simulation = exit_on_input_error(Simulation::new(&scene, &disks, Free, 1));
        sim.run_collisions(20 * n as u64, &mut ());
        let (mut zs, clock, t0) = (Vec::new(), Instant::now(), sim.time());
        for _ in 0..20 {
            let (w0, tb) = (sim.virial(), sim.time());
            sim.run_collisions(if args.quick { 5 } else { 50 } * n as u64, &mut ());
            zs.push(1.0 + (sim.virial() - w0) / (2.0 * (sim.time() - tb) * sim.kinetic_energy()));
        }
        let edmd_cost = clock.elapsed().as_secs_f64() / (sim.time() - t0);
        let (z_ref, z_err) = engine::stats::mean_stderr(&zs);
        let z_err = z_err.unwrap_or(f64::NAN);
        let runs: Vec<SoftRun> = steepness
            .iter()
            .flat_map(|&s| steps.iter().map(move |&dt| (s, dt)))
            .map(|(s, dt)| soft_run(n, density, s, dt, times, args.seed))
            .collect();
        let log = |x: f64| x.max(1e-12).log10();
        let mut series: Vec<Series> = steepness
            .iter()
            .map(|&s| {
                Series::data(
                    format!("soft disks n = {s}, dt = 0.01 … 0.0005"),
                    runs.iter()
                        .filter(|r| r.steepness == s && r.stable)
                        .map(|r| (log(r.seconds_per_time), log((r.z - z_ref).abs() / z_ref)))
                        .collect(),
                    None,
                )
            })
            .collect();
        series.push(Series::data(
            "unstable (energy blew up), drawn at 100 %",
            runs.iter()
                .filter(|r| !r.stable)
                .map(|r| (log(r.seconds_per_time), 0.0))
                .collect(),
            None,
        ));
        series.push(Series::data(
            "event-driven hard disks (its error bar)",
            vec![(log(edmd_cost), log(z_err / z_ref))],
            None,
        ));
        charts.push(Chart {
            title: format!("ρ_A = {density}: pressure error against cost, N = {n}"),
            x_label: "log₁₀ CPU seconds per unit of simulated time".into(),
            y_label: "log₁₀ |Z − Z_hard| / Z_hard".into(),
            series,
        });
        println!(
            "ρ_A = {density}: event driven Z = {z_ref:.4} ± {z_err:.4}, {edmd_cost:.2e} s per unit time"
        );
        for r in &runs {
            println!(
                "  n = {:3} dt = {:.4}: Z = {:.4} ({:+.1} %), drift {:.1e}, {:.2e} s per unit time{}",
                r.steepness,
                r.dt,
                r.z,
                100.0 * (r.z / z_ref - 1.0),
                r.drift,
                r.seconds_per_time,
                if r.stable { "" } else { "  UNSTABLE" }
            );
            table.push(vec![
                r.density,
                r.steepness as f64,
                r.dt,
                r.z,
                z_ref,
                z_err,
                r.drift,
                r.seconds_per_time,
                r.stable as u8 as f64,
            ]);
        }
        table.push(vec![
            density, 0.0, 0.0, z_ref, z_ref, z_err, 0.0, edmd_cost, 1.0,
        ]);
    }
    write_csv(
        &args.out,
        "soft.csv",
        &[
            "density",
            "steepness",
            "dt",
            "Z",
            "Z_hard",
            "Z_hard_stderr",
            "energy_drift",
            "seconds_per_unit_time",
            "stable",
        ],
        &table,
    )?;
    let columns = charts.len().min(3);
    Panels { charts, columns }.write(&args.out, "soft")?;
    let mut summary = Summary::default();
    summary.input("soft", true);
    summary.input("n", n);
    summary.input("densities", args.densities.clone());
    summary.input("seed", args.seed);
    summary.input("quick", args.quick);
    let path = summary.write(&args.out)?;
    println!(
        "wrote {} and soft.csv, soft.png (steepness 0 rows are the event-driven reference)",
        path.display()
    );
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Args = parse_args();
    exit_on_input_error(check(&args));
    if args.sweep {
        return sweep(&args);
    }
    if args.soft {
        return soft(&args);
    }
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
            points.push(run(measure::<Cbt4>(
                "cbt4", n, density, collisions, args.seed,
            )));
            points.push(run(measure::<Cbt>(
                "cbt", n, density, collisions, args.seed,
            )));
            points.push(run(measure::<LazyHeap>(
                "heap", n, density, collisions, args.seed,
            )));
            let calendar = measure::<Calendar>("calendar", n, density, collisions, args.seed);
            points.push(run(calendar));
            if n <= 3_000 {
                let scan = measure::<LinearScan>("scan", n, density, collisions / 10, args.seed);
                points.push(run(scan));
            }
            // the O(N²) program is bearable at N = 100 only (it checks 9 images of every pair)
            if n <= 100 {
                points.push(run(measure_solution(n, density, 5 * n as u64, args.seed)));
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
                p.cell[0].to_string(),
                p.cell[1].to_string(),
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
        &args.out,
        "over_cbt4.csv",
        &["n", "density", "cbt", "heap", "calendar"],
        &ratios,
    )?;

    let mut summary = Summary::default();
    summary.input("n_max", n_max);
    summary.input("densities", args.densities.clone());
    summary.input("collisions_per_disk", args.collisions_per_disk);
    summary.input("seed", args.seed);
    summary.input("quick", args.quick);
    summary.run("wall_seconds", wall);
    summary.run("cores_per_run", 1);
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
                source: "default queue (cbt4), one run; reference: the issue's target of 3 M/s"
                    .into(),
            },
        );
    }
    // the cost per collision of the largest run of the default queue against that at N = 10³, over
    // the growth of log N (1 or less: the cost grows no faster than log N)
    let cbt = points
        .iter()
        .filter(|p| p.queue == "cbt4" && p.density == 0.3);
    if let (Some(small), Some(big)) = (cbt.clone().find(|p| p.n == 1_000), cbt.max_by_key(|p| p.n))
        && big.n > 1_000
    {
        let cost = small.rate / big.rate;
        let log = (big.n as f64).ln() / 1000f64.ln();
        summary.run("cost_growth_over_log_n_growth_rho0.3", cost / log);
    }
    let path = summary.write(&args.out)?;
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
