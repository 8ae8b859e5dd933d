//! Conservation laws and the hard-core constraint over long runs (release profile).

use cross_tests::{engine_for, rng, square_box_disks};
use engine::{DiskCount, Gravity, Scene, Simulation, Walls, init};

#[test]
fn energy_and_momentum_conserved_to_round_off_over_a_million_collisions() {
    let (l, disks) = square_box_disks(1000, 0.3, true, false, 1);
    let mut sim = engine_for(l, &disks, true);
    let (e0, p0) = (sim.kinetic_energy(), sim.momentum());
    sim.run_collisions(1_000_000, &mut ());
    let de = (sim.kinetic_energy() - e0).abs() / e0;
    let dp = (sim.momentum() - p0).norm() / (2.0 * e0).sqrt();
    assert!(de < 1e-12, "relative energy drift {de:e}");
    assert!(dp < 1e-12, "momentum drift {dp:e} (in units of √(2E))");
}

#[test]
fn kinetic_plus_potential_energy_conserved_under_gravity() {
    let n = 400;
    let (lx, ly) = (30.0, 40.0);
    let mut g = rng(2);
    let r = init::positions(
        DiskCount::new(n).unwrap(),
        [lx, ly],
        [false, false],
        1.0,
        init::Placement::Triangular,
        &mut g,
    )
    .unwrap();
    let disks = init::disks_of_one_species(&r, 1.0, 1.0, &mut g);
    let mut sim = Simulation::<Gravity>::new(
        &Scene::new(lx, ly, Walls::specular()),
        &disks,
        Gravity { g: 0.5 },
        3,
    )
    .expect("valid scene");
    let e = |s: &Simulation<Gravity>| s.kinetic_energy() + s.potential_energy();
    let e0 = e(&sim);
    sim.run_collisions(1_000_000, &mut ());
    let de = (e(&sim) - e0).abs() / e0;
    assert!(de < 1e-10, "relative drift of K + U: {de:e}");
    assert!(sim.counters().wall_hits > 0);
    assert!(sim.min_contact_ratio() >= 1.0 - 1e-9);
}

#[test]
fn no_overlaps_after_a_million_collisions_at_density_0_7() {
    let (l, disks) = square_box_disks(2000, 0.7, true, false, 4);
    let mut sim = engine_for(l, &disks, true);
    sim.run_collisions(1_000_000, &mut ());
    let closest = sim.min_contact_ratio();
    assert!(closest >= 1.0 - 1e-9, "closest pair at {closest} σ");
}

#[test]
fn all_queues_give_bit_identical_runs() {
    let (l, disks) = square_box_disks(200, 0.4, true, false, 6);
    let scene = Scene::new(l, l, Walls::periodic());
    let mut a: Simulation = Simulation::new(&scene, &disks, engine::Free, 1).unwrap();
    let mut b: Simulation<engine::Free, engine::LinearScan> =
        Simulation::new(&scene, &disks, engine::Free, 1).unwrap();
    let mut c: Simulation<engine::Free, engine::LazyHeap> =
        Simulation::new(&scene, &disks, engine::Free, 1).unwrap();
    let mut d: Simulation<engine::Free, engine::Calendar> =
        Simulation::new(&scene, &disks, engine::Free, 1).unwrap();
    let mut e: Simulation<engine::Free, engine::Cbt> =
        Simulation::new(&scene, &disks, engine::Free, 1).unwrap();
    for _ in 0..50_000 {
        let step = a.step();
        assert_eq!(step, b.step());
        assert_eq!(step, c.step());
        assert_eq!(step, d.step());
        assert_eq!(step, e.step());
    }
    for t in [b.time(), c.time(), d.time(), e.time()] {
        assert_eq!(a.time().to_bits(), t.to_bits());
    }
    assert_eq!(a.fingerprint(), e.fingerprint());
}
