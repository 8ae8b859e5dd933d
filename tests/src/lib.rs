//! Shared set-ups for the cross-crate tests: the same initial state handed to the engine and to the
//! reference solutions.

use engine::{AreaDensity, Disk, DiskCount, Flight, Free, Scene, Simulation, Wall, Walls, init};
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;
use solutions::problem_1_4::HardDisks;

/// A seeded generator (named, so streams never change under us).
pub fn rng(seed: u64) -> Xoshiro256PlusPlus {
    Xoshiro256PlusPlus::seed_from_u64(seed)
}

/// Unit disks at area density `rho` in a square box, on a lattice (or at random when `random`), with
/// Maxwellian velocities at T = 1.
pub fn square_box_disks(
    n: usize,
    rho: f64,
    periodic: bool,
    random: bool,
    seed: u64,
) -> (f64, Vec<Disk>) {
    let walls = if periodic {
        Walls::periodic()
    } else {
        Walls::specular()
    };
    let placement = if random {
        init::Placement::Random
    } else {
        init::Placement::Triangular
    };
    let (scene, disks) = init::square_box_gas(
        DiskCount::new(n).expect("n ≥ 1"),
        AreaDensity::new(rho).expect("ρ_A"),
        walls,
        placement,
        1.0,
        &mut rng(seed),
    )
    .expect("placeable");
    (scene.lx, disks)
}

/// The engine on that state (CBT queue, free flight).
pub fn engine_for(l: f64, disks: &[Disk], periodic: bool) -> Simulation {
    let walls = if periodic {
        Walls::periodic()
    } else {
        Walls::specular()
    };
    Simulation::new(&Scene::new(l, l, walls), disks, Free, 7).expect("valid scene")
}

/// The O(N²) reference program on the same state.
pub fn solution_for(l: f64, disks: &[Disk], periodic: bool) -> HardDisks {
    let r = disks.iter().map(|d| [d.r.x, d.r.y]).collect();
    let v = disks.iter().map(|d| [d.v.x, d.v.y]).collect();
    HardDisks::new(r, v, l, 1.0, periodic)
}

/// 300 unit disks at random in a 40 × 40 box, periodic sideways, between a `bottom` and a `top` wall,
/// with Maxwellian velocities at temperature `t0`, under the law of flight `flight`.
pub fn gas_between_walls<F: Flight>(
    bottom: Wall,
    top: Wall,
    t0: f64,
    flight: F,
    seed: u64,
) -> Simulation<F> {
    let walls = Walls::new(Wall::Periodic, Wall::Periodic, bottom, top);
    gas_in(&Scene::new(40.0, 40.0, walls), t0, flight, seed)
}

/// 300 unit disks at random in the 40 × 40 box of `scene` (periodic sideways), with Maxwellian
/// velocities at temperature `t0`, under the law of flight `flight`.
pub fn gas_in<F: Flight>(scene: &Scene, t0: f64, flight: F, seed: u64) -> Simulation<F> {
    let (n, l) = (DiskCount::new(300).expect("n ≥ 1"), 40.0);
    let mut g = rng(seed);
    let r = init::positions(
        n,
        [l, l],
        [true, false],
        1.0,
        init::Placement::Random,
        &mut g,
    )
    .expect("placeable");
    let disks = init::disks_of_one_species(&r, 1.0, t0, &mut g);
    Simulation::new(scene, &disks, flight, seed).expect("valid scene")
}
