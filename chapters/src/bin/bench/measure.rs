//! One timed run of the engine on an equilibrium scene, and of the O(N²) program of Problem 1.4.

use engine::AreaDensity;
use engine::{DiskCount, EventQueue, Free, InputError, Simulation, init};
use serde_json::{Value, json};
use std::time::Instant;

/// One measurement.
pub struct Point {
    pub queue: &'static str,
    pub n: usize,
    pub density: f64,
    pub rate: f64,
    pub bytes: f64,
    pub stale: f64,
    pub crossings: f64,
    pub overflows: f64,
    /// Sides of the algorithm cells along x and y, in units of σ: the grid's, which may be coarser
    /// than asked for, and not square (the cap on the number of cells halves one axis at a time).
    pub cell: [f64; 2],
}

pub fn measure<Q: EventQueue>(
    queue: &'static str,
    n: DiskCount,
    density: AreaDensity,
    collisions: u64,
    seed: u64,
) -> Result<Point, InputError> {
    measure_tuned::<Q>(queue, n, density, collisions, seed, |_| {})
}

/// As [`measure`], with the scene adjusted by `tune` (cell side, list capacity).
pub fn measure_tuned<Q: EventQueue>(
    queue: &'static str,
    n: DiskCount,
    density: AreaDensity,
    collisions: u64,
    seed: u64,
    tune: impl Fn(&mut engine::Scene),
) -> Result<Point, InputError> {
    let (mut scene, disks) = init::periodic_lattice_gas(n, density, seed)?;
    tune(&mut scene);
    let mut sim: Simulation<Free, Q> = Simulation::new(&scene, &disks, Free, seed)?;
    // relax: 10 collisions per disk melt the lattice
    sim.run_collisions(10 * n.get() as u64, &mut ());
    let c0 = sim.counters();
    let clock = Instant::now();
    sim.run_collisions(collisions, &mut ());
    let seconds = clock.elapsed().as_secs_f64();
    let c = sim.counters() - c0;
    Ok(Point {
        queue,
        n: n.get(),
        density: density.get(),
        overflows: c.overflows as f64 / c.collisions as f64,
        rate: c.collisions as f64 / seconds,
        bytes: sim.bytes_per_particle(),
        stale: c.stale as f64 / c.collisions as f64,
        crossings: c.crossings as f64 / c.collisions as f64,
        cell: sim.cells().d,
    })
}

impl Point {
    /// The point as `summary.json` records it (NaN as null), the source of the book's speed tables.
    pub fn to_json(&self) -> Value {
        let num = |x: f64| if x.is_finite() { json!(x) } else { Value::Null };
        json!({
            "queue": self.queue,
            "n": self.n,
            "density": self.density,
            "collisions_per_second": num(self.rate),
            "bytes_per_particle": num(self.bytes),
            "stale_per_collision": num(self.stale),
            "crossings_per_collision": num(self.crossings),
            "overflows_per_collision": num(self.overflows),
            "cell_x": num(self.cell[0]),
            "cell_y": num(self.cell[1]),
        })
    }
}

/// The straightforward O(N²) program of Problem 1.4 (`solutions::problem_1_4`) on the same scene,
/// timed from the lattice (it is too slow to relax first).
pub fn measure_solution(
    n: DiskCount,
    density: AreaDensity,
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
        n: n.get(),
        density: density.get(),
        rate: collisions as f64 / clock.elapsed().as_secs_f64(),
        bytes: 32.0,
        stale: 0.0,
        crossings: 0.0,
        overflows: 0.0,
        cell: [f64::NAN; 2],
    })
}
