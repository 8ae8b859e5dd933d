//! `bench --soft`: speed against accuracy. The compressibility factor of hard disks from the engine,
//! and from velocity-Verlet dynamics of soft disks U = ε(σ/r)ⁿ for several n and time steps.

use crate::Args;
use chapters::exit_on_input_error;
use chapters::output::{Summary, table_json, write_csv};
use chapters::plot::{Chart, Figure, Panels, Series};
use engine::{AreaDensity, DiskCount};
use engine::{Free, Simulation, init};
use std::time::Instant;

/// The columns of `soft.csv` and of the runs in `summary.json` (steepness 0: the event-driven
/// reference).
const HEADER: [&str; 9] = [
    "density",
    "steepness",
    "dt",
    "Z",
    "Z_hard",
    "Z_hard_stderr",
    "energy_drift",
    "seconds_per_unit_time",
    "stable",
];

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
    n: DiskCount,
    density: AreaDensity,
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
        density: density.get(),
        steepness,
        dt,
        z: 1.0 + 0.5 * w / k,
        drift,
        seconds_per_time: seconds / (md.steps as f64 * dt),
        stable,
    }
}

pub fn soft(args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    let n = DiskCount::new(if args.common.quick { 400 } else { 1000 })?;
    let times = if args.common.quick {
        (1.0, 2.0)
    } else {
        (3.0, 15.0)
    };
    let steepness = [12, 24, 48, 96];
    let steps = [0.01, 0.005, 0.002, 0.001, 0.0005];
    let clock = Instant::now();
    let mut table = Vec::new();
    let mut charts = Vec::new();
    for &density in &args.densities {
        // the hard-disk reference from the engine: Z from the virial, error from blocks
        let (scene, disks) =
            exit_on_input_error(init::periodic_lattice_gas(n, density, args.common.seed));
        let mut sim: Simulation = exit_on_input_error(Simulation::new(&scene, &disks, Free, 1));
        sim.run_collisions(20 * n.get() as u64, &mut ());
        let (mut zs, clock, t0) = (Vec::new(), Instant::now(), sim.time());
        for _ in 0..20 {
            let (w0, tb) = (sim.virial(), sim.time());
            sim.run_collisions(
                if args.common.quick { 5 } else { 50 } * n.get() as u64,
                &mut (),
            );
            zs.push(1.0 + (sim.virial() - w0) / (2.0 * (sim.time() - tb) * sim.kinetic_energy()));
        }
        let edmd_cost = clock.elapsed().as_secs_f64() / (sim.time() - t0);
        let (z_ref, z_err) = engine::stats::mean_stderr(&zs);
        let z_err = z_err.unwrap_or(f64::NAN);
        let runs: Vec<SoftRun> = steepness
            .iter()
            .flat_map(|&s| steps.iter().map(move |&dt| (s, dt)))
            .map(|(s, dt)| soft_run(n, density, s, dt, times, args.common.seed))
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
            density.get(),
            0.0,
            0.0,
            z_ref,
            z_ref,
            z_err,
            0.0,
            edmd_cost,
            1.0,
        ]);
    }
    write_csv(&args.common.out, "soft.csv", &HEADER, &table)?;
    let columns = charts.len().min(3);
    Panels { charts, columns }.write(&args.common.out, "soft")?;
    let mut summary = Summary::default();
    summary.input("soft", true);
    summary.input("n", n);
    summary.input(
        "densities",
        args.densities.iter().map(|d| d.get()).collect::<Vec<f64>>(),
    );
    summary.input("seed", args.common.seed);
    summary.input("quick", args.common.quick);
    summary.run("wall_seconds", clock.elapsed().as_secs_f64());
    summary.run("runs", table_json(&HEADER, &table));
    let path = summary.write(&args.common.out)?;
    println!(
        "wrote {} and soft.csv, soft.png (steepness 0 rows are the event-driven reference)",
        path.display()
    );
    Ok(())
}
