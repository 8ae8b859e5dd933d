//! The fingerprint of a run ([`engine::Simulation::fingerprint`]): a hash of every disk's final
//! position and velocity bits, the virial and the clock, after a number of collisions from the
//! lattice start of the `speed` example.
//!
//! `cargo run --release -p engine --example fingerprint -- N RHO COLLISIONS`
//!
//! An optimisation of the engine that leaves the dynamics alone leaves this number unchanged:
//! `10000 0.3 3000000` gives `8ab58b5158e8a589`, from any queue, storage order or build of the engine.
use engine::{AreaDensity, DiskCount, Free, Simulation, init};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |k: usize, what: &str| -> f64 {
        args.get(k).and_then(|s| s.parse().ok()).unwrap_or_else(|| {
            eprintln!("error: {what} (usage: fingerprint N RHO COLLISIONS)");
            std::process::exit(2)
        })
    };
    let (n, rho, collisions) = (
        arg(1, "N: a number of disks") as usize,
        arg(2, "RHO: an area density"),
        arg(3, "COLLISIONS: a number of collisions") as u64,
    );
    let (scene, disks) = AreaDensity::new(rho)
        .and_then(|rho| init::periodic_lattice_gas(DiskCount::new(n)?, rho, 1))
        .unwrap_or_else(|e| {
            eprintln!("error: {e}");
            std::process::exit(2)
        });
    let mut sim: Simulation = Simulation::new(&scene, &disks, Free, 1).expect("a valid scene");
    let clock = std::time::Instant::now();
    sim.run_collisions(collisions, &mut ());
    let seconds = clock.elapsed().as_secs_f64();
    let c = sim.counters();
    println!(
        "{:016x}  ({} collisions, {} crossings, {} stale, {} overflows; {:.3} M collisions/s)",
        sim.fingerprint(),
        c.collisions,
        c.crossings,
        c.stale,
        c.overflows,
        collisions as f64 / seconds / 1e6
    );
}
