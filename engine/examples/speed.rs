//! Collisions per second of the engine on one core: N disks at area density ρ_A in a periodic box,
//! relaxed for 20 collisions per disk, then timed over 5·10⁶ collisions.
//!
//! `cargo run --release -p engine --example speed -- N RHO [M]` (defaults 10000 0.3). With `M`, the
//! timed run also feeds an M × M observation mesh, to show what measuring costs. The book's speed
//! chapter compares engines with it, step by step (`book/speed-pairs.sh` runs two builds at once);
//! the `bench` binary compares the event queues.
use engine::{AreaDensity, DiskCount, Free, Mesh, Simulation, init};

/// Argument `k`, if given; one that does not parse is an error, exit code 2.
fn arg<T: std::str::FromStr>(args: &[String], k: usize, what: &str) -> Option<T> {
    args.get(k).map(|s| {
        s.parse().unwrap_or_else(|_| {
            eprintln!("error: {what}, got {s} (usage: speed [N] [RHO] [M])");
            std::process::exit(2)
        })
    })
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = arg(&args, 1, "N: a number of disks (a positive integer)").unwrap_or(10_000);
    let rho: f64 = arg(&args, 2, "RHO: an area density (a number)").unwrap_or(0.3);
    let mesh: Option<usize> = arg(&args, 3, "M: mesh cells per side (a positive integer)");
    let (scene, disks) = AreaDensity::new(rho)
        .and_then(|rho| init::periodic_lattice_gas(DiskCount::new(n)?, rho, 1))
        .unwrap_or_else(|e| {
            eprintln!("error: {e}");
            std::process::exit(2)
        });
    let mut sim: Simulation = Simulation::new(&scene, &disks, Free, 1).expect("valid");
    sim.run_collisions(20 * n as u64, &mut ());
    let (c0, e0) = (sim.counters(), sim.kinetic_energy());
    let start = std::time::Instant::now();
    match mesh {
        None => sim.run_collisions(5_000_000, &mut ()),
        Some(m) => {
            let mut mesh = Mesh::new([m, m], &mut sim).unwrap_or_else(|e| {
                eprintln!("error: {e}");
                std::process::exit(2)
            });
            sim.run_collisions(5_000_000, &mut mesh);
            mesh.close_block(&mut sim);
        }
    }
    let seconds = start.elapsed().as_secs_f64();
    let c = sim.counters();
    let per = |x: u64, y: u64| (x - y) as f64 / (c.collisions - c0.collisions) as f64;
    println!(
        "N = {n}, rho_A = {rho}, mesh {mesh:?}: {:.3} M collisions/s; per collision {:.2} crossings, {:.2} stale; \
         energy drift {:.1e}; closest pair {:.12} sigma; {:.0} bytes/disk",
        (c.collisions - c0.collisions) as f64 / seconds / 1e6,
        per(c.crossings, c0.crossings),
        per(c.stale, c0.stale),
        (sim.kinetic_energy() - e0).abs() / e0,
        sim.min_contact_ratio(),
        sim.bytes_per_particle()
    );
}
