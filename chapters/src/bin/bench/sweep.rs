//! `bench --sweep`: the two sizes of the data structures at N = 10⁴, the slots of each disk's event
//! list and the side of the algorithm cells, traded against speed and memory.

use crate::Args;
use crate::measure::measure_tuned;
use chapters::exit_on_input_error;
use chapters::output::{Summary, table_json, write_csv};
use chapters::plot::{Chart, Figure, Panels, Series};
use engine::{Cbt4, DiskCount};
use std::time::Instant;

/// The columns of `sweep.csv` and of the points in `summary.json`: `parameter` 0 varies the list
/// slots, 1 the requested cell side, 2 is the default grid.
const HEADER: [&str; 10] = [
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
];

/// The sweep: list capacity (with the default cells) and cell side (with 12 slots), and the
/// default grid itself (`parameter` 0, 1 and 2 in `sweep.csv`).
pub fn sweep(args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    let n = DiskCount::new(if args.common.quick { 2_000 } else { 10_000 })?;
    let collisions = if args.common.quick {
        100_000
    } else {
        2_000_000
    };
    let capacities = [3usize, 4, 6, 8, 12, 16, 24];
    // requested sides; in a dilute gas the cap of 4N cells makes some grids coarser (at ρ_A = 0.05
    // and N = 10⁴, σ and 2σ both give 2σ × 2σ, 1.5σ gives 3σ × 1.5σ); the default grid
    // (`engine::cells::Cells::default_side`) is measured too
    let factors = [1.0, 1.25, 1.5, 2.0, 3.0, 4.0];
    let clock = Instant::now();
    let mut rows = Vec::new();
    for &density in &args.densities {
        for &cap in &capacities {
            let p = measure_tuned::<Cbt4>("cbt4", n, density, collisions, args.common.seed, |s| {
                s.list_capacity = cap
            });
            let p = exit_on_input_error(p);
            rows.push((0.0, cap as f64, p));
        }
        for &f in &factors {
            let p = measure_tuned::<Cbt4>("cbt4", n, density, collisions, args.common.seed, |s| {
                s.cell_side = Some(f)
            });
            let p = exit_on_input_error(p);
            rows.push((1.0, f, p));
        }
        let p = measure_tuned::<Cbt4>("cbt4", n, density, collisions, args.common.seed, |_| {});
        rows.push((2.0, 0.0, exit_on_input_error(p)));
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
    write_csv(&args.common.out, "sweep.csv", &HEADER, &table)?;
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
            .map(|&d| Series::data(format!("ρ_A = {d}"), points(kind, Some(d.get())), None))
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
    .write(&args.common.out, "sweep")?;
    let mut summary = Summary::default();
    summary.input("sweep", true);
    summary.input("n", n);
    summary.input(
        "densities",
        args.densities.iter().map(|d| d.get()).collect::<Vec<f64>>(),
    );
    summary.input("collisions", collisions);
    summary.input("seed", args.common.seed);
    summary.input("quick", args.common.quick);
    summary.run("wall_seconds", clock.elapsed().as_secs_f64());
    summary.run("points", table_json(&HEADER, &table));
    let path = summary.write(&args.common.out)?;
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
