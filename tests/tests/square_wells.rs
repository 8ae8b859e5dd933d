//! Piecewise-constant potentials in the engine: square wells and penetrable wells conserve kinetic
//! plus potential energy to round-off, a pair without the radial energy to climb out bounces, and the
//! engine follows the straightforward program event for event.

use cross_tests::rng;
use engine::{
    AreaDensity, Disk, DiskCount, Free, PairPotential, Scene, Simulation, Species, Steps, Vec2,
    Walls, init,
};
use solutions::problem_2_5::{Pair, Wells};

/// `n` disks at area density `rho` in a periodic box (triangular lattice, T = `t`), with the scene's
/// pair potentials.
fn gas(
    n: usize,
    rho: f64,
    t: f64,
    potentials: Vec<PairPotential>,
    species: Vec<Species>,
) -> (Scene, Vec<Disk>) {
    let (mut scene, mut disks) = init::square_box_gas(
        DiskCount::new(n).unwrap(),
        AreaDensity::new(rho).unwrap(),
        Walls::periodic(),
        init::Placement::Triangular,
        t,
        &mut rng(4),
    )
    .unwrap();
    let kinds = species.len();
    for (k, d) in disks.iter_mut().enumerate() {
        d.species = k % kinds;
    }
    scene.species = species;
    scene.potentials = potentials;
    (scene, disks)
}

fn square_well_gas() -> Simulation {
    let well = PairPotential {
        species: [0, 0],
        steps: Steps::square_well(1.0, 1.5, 1.0),
    };
    let (scene, disks) = gas(400, 0.3, 1.0, vec![well], vec![Species::UNIT]);
    Simulation::new(&scene, &disks, Free, 1).unwrap()
}

#[test]
fn a_square_well_gas_conserves_kinetic_plus_potential_energy() {
    let mut sim = square_well_gas();
    let e = |s: &Simulation| s.kinetic_energy() + s.potential_energy();
    let e0 = e(&sim);
    let u0 = sim.well_energy();
    for k in 0..1_000_000 {
        sim.step();
        if k % 100_000 == 0 {
            assert_eq!(sim.well_energy(), sim.stepped_energy(), "after {k} events");
        }
    }
    let drift = (e(&sim) - e0).abs() / sim.kinetic_energy();
    assert!(drift < 1e-11, "relative drift of K + U: {drift:e}");
    // the running potential energy is the one the positions say, and it changed: bonds formed
    assert!((sim.well_energy() - sim.stepped_energy()).abs() < 1e-9);
    assert!(
        sim.well_energy() < u0 - 10.0,
        "U went from {u0} to {}",
        sim.well_energy()
    );
    assert!(sim.min_contact_ratio() > 1.0 - 1e-9);
}

#[test]
fn a_pair_without_the_radial_energy_to_escape_bounces_inside() {
    // two disks 1.2 apart inside a well of range 1.5 and depth 1, separating at relative speed 1:
    // ½μv² = 0.25 < 1, so they bounce off the rim, come together, and hit the core
    let well = PairPotential {
        species: [0, 0],
        steps: Steps::square_well(1.0, 1.5, 1.0),
    };
    let mut scene = Scene::new(10.0, 10.0, Walls::periodic());
    scene.potentials = vec![well];
    let disks = [
        Disk {
            r: Vec2::new(4.4, 5.0),
            v: Vec2::new(-0.5, 0.0),
            species: 0,
        },
        Disk {
            r: Vec2::new(5.6, 5.0),
            v: Vec2::new(0.5, 0.0),
            species: 0,
        },
    ];
    let mut sim: Simulation = Simulation::new(&scene, &disks, Free, 1).unwrap();
    assert_eq!(sim.well_energy(), -1.0);
    sim.step(); // the rim: bounce
    let (r0, v0) = sim.state(0);
    let (r1, v1) = sim.state(1);
    assert!(((r1 - r0).norm() - 1.5).abs() < 1e-12);
    assert!((v0.x - 0.5).abs() < 1e-12 && (v1.x + 0.5).abs() < 1e-12);
    assert_eq!(sim.well_energy(), -1.0);
    sim.step(); // the core
    let (r0, _) = sim.state(0);
    let (r1, _) = sim.state(1);
    assert!(((r1 - r0).norm() - 1.0).abs() < 1e-12);
    // fast enough, they leave: ½μv² = 0.25·9 > 1
    let disks = [
        Disk {
            r: Vec2::new(4.4, 5.0),
            v: Vec2::new(-1.5, 0.0),
            species: 0,
        },
        Disk {
            r: Vec2::new(5.6, 5.0),
            v: Vec2::new(1.5, 0.0),
            species: 0,
        },
    ];
    let mut sim: Simulation = Simulation::new(&scene, &disks, Free, 1).unwrap();
    sim.step();
    assert_eq!(sim.well_energy(), 0.0);
    let speed = sim.state(1).1.x;
    assert!((0.5 * 0.5 * (2.0 * speed).powi(2) - (0.5 * 0.5 * 9.0 - 1.0)).abs() < 1e-12);
}

#[test]
fn penetrable_wells_between_two_kinds_conserve_energy() {
    // the ion–electron model: A–A and B–B hard disks, A–B no core and −ε inside σ
    let ab = PairPotential {
        species: [0, 1],
        steps: Steps::penetrable_well(1.0, 1.0),
    };
    let species = vec![Species::UNIT, Species::UNIT];
    let (scene, disks) = gas(400, 0.3, 1.0, vec![ab], species);
    let mut sim: Simulation = Simulation::new(&scene, &disks, Free, 2).unwrap();
    let e0 = sim.kinetic_energy() + sim.potential_energy();
    for _ in 0..300_000 {
        sim.step();
    }
    let e1 = sim.kinetic_energy() + sim.potential_energy();
    assert!(
        (e1 - e0).abs() < 1e-11 * sim.kinetic_energy(),
        "{e0} → {e1}"
    );
    assert!((sim.well_energy() - sim.stepped_energy()).abs() < 1e-9);
    assert!(sim.well_energy() < 0.0, "A–B pairs overlap");
}

#[test]
fn the_engine_follows_the_straightforward_program() {
    let well = PairPotential {
        species: [0, 0],
        steps: Steps::square_well(1.0, 1.5, 1.0),
    };
    let (scene, disks) = gas(30, 0.2, 1.0, vec![well], vec![Species::UNIT]);
    let mut sim: Simulation = Simulation::new(&scene, &disks, Free, 1).unwrap();
    let pair = Pair {
        core: 1.0,
        range: 1.5,
        depth: 1.0,
    };
    let mut reference = Wells {
        r: disks.iter().map(|d| [d.r.x, d.r.y]).collect(),
        v: disks.iter().map(|d| [d.v.x, d.v.y]).collect(),
        kind: vec![0; disks.len()],
        l: scene.lx,
        pairs: [[pair; 2]; 2],
        t: 0.0,
    };
    let e0 = reference.energy();
    let mut events = 0;
    while events < 300 {
        match sim.step() {
            engine::Outcome::Collision(..) => {
                reference.step();
                events += 1;
                assert!(
                    (sim.time() - reference.t).abs() < 1e-9,
                    "event {events}: {} vs {}",
                    sim.time(),
                    reference.t
                );
            }
            engine::Outcome::Quiescent => panic!("nothing happens"),
            _ => {}
        }
    }
    assert!((reference.energy() - e0).abs() < 1e-9);
    assert!((sim.kinetic_energy() + sim.potential_energy() - e0).abs() < 1e-9);
}
