use engine::*;
use rand::SeedableRng;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).map_or(10_000, |s| s.parse().unwrap());
    let rho: f64 = args.get(2).map_or(0.3, |s| s.parse().unwrap());
    let l = init::square_box_side(n, rho, 1.0);
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(1);
    let r = init::positions(n, [l, l], [true, true], 1.0, init::Placement::Triangular, &mut rng).unwrap();
    let disks = init::disks_of_one_species(&r, 1.0, 1.0, &mut rng);
    let mut sim: Simulation = Simulation::new(&Scene::new(l, l, Walls::periodic()), &disks, Free, 1).unwrap();
    sim.run_collisions(20 * n as u64, &mut ());
    let c0 = sim.counters();
    let t = std::time::Instant::now();
    sim.run_collisions(5_000_000, &mut ());
    let dt = t.elapsed().as_secs_f64();
    let c = sim.counters();
    println!("n={n} rho={rho} {:.3} Mcoll/s; per coll: crossings {:.2} stale {:.2} walls {}; E={:.12} minratio={:.12} bytes/p={:.0}",
        (c.collisions - c0.collisions) as f64 / dt / 1e6,
        (c.crossings - c0.crossings) as f64 / (c.collisions - c0.collisions) as f64,
        (c.stale - c0.stale) as f64 / (c.collisions - c0.collisions) as f64, c.wall_hits,
        sim.kinetic_energy() / n as f64, sim.min_contact_ratio(), sim.bytes_per_particle());
}
