//! Any scene either runs or is refused with an error, never a panic. Random,
//! often absurd, parameters go through the same path a user's flags do: the initial state from
//! `engine::init`, then `Simulation::new`, then events.

use cross_tests::rng;
use engine::{
    AreaDensity, DiskCount, Free, Gravity, PairPotential, Scene, Simulation, Species, Steps, Wall,
    Walls, init,
};
use std::sync::atomic::{AtomicUsize, Ordering};

static RAN: AtomicUsize = AtomicUsize::new(0);
static REFUSED: AtomicUsize = AtomicUsize::new(0);
use proptest::prelude::*;

/// Mostly a sensible value, sometimes anything.
fn mostly(good: std::ops::Range<f64>, any: std::ops::Range<f64>) -> impl Strategy<Value = f64> {
    prop_oneof![19 => good, 1 => any]
}

fn solid_wall() -> impl Strategy<Value = Wall> {
    let t = || mostly(0.1..3.0, -1.0..3.0);
    prop_oneof![
        Just(Wall::Specular),
        t().prop_map(|t| Wall::ThermalSlip { temperature: t }),
        t().prop_map(|t| Wall::ThermalNonSlip { temperature: t }),
        (t(), -2.0f64..2.0).prop_map(|(t, v)| Wall::MovingThermal {
            temperature: t,
            velocity: v
        }),
        Just(Wall::ProfiledNonSlip),
    ]
}

/// The two sides of one axis: mostly both periodic or both solid, sometimes a contradiction.
fn axis() -> impl Strategy<Value = (Wall, Wall)> {
    prop_oneof![
        3 => Just((Wall::Periodic, Wall::Periodic)),
        6 => (solid_wall(), solid_wall()),
        1 => (prop_oneof![Just(Wall::Periodic), solid_wall()], prop_oneof![Just(Wall::Periodic), solid_wall()]),
    ]
}

#[derive(Debug, Clone)]
struct Params {
    n: usize,
    density: f64,
    temperature: f64,
    walls: [Wall; 4],
    profile: Vec<f64>,
    g: f64,
    sigma: f64,
    mass: f64,
    well: Option<(f64, f64)>,
    cell_side: Option<f64>,
    list_capacity: usize,
    random: bool,
}

fn params() -> impl Strategy<Value = Params> {
    (
        (0usize..60, mostly(0.01..0.45, -0.1..0.95), mostly(0.1..3.0, -0.5..0.1)),
        (axis(), axis()),
        prop_oneof![9 => prop::collection::vec(0.1f64..2.0, 1..4), 1 => prop::collection::vec(-0.5f64..2.0, 0..4)],
        prop_oneof![Just(0.0), mostly(0.01..3.0, -1.0..0.0)],
        (prop_oneof![18 => Just(1.0), 2 => -0.5f64..2.0], mostly(0.2..3.0, -0.5..0.2)),
        prop::option::of((mostly(1.1..3.0, 0.5..1.1), -1.0f64..2.0)),
        (
            prop::option::of(mostly(2.0..6.0, -1.0..2.0)),
            prop_oneof![9 => 1usize..40, 1 => 0usize..300],
            any::<bool>(),
        ),
    )
        .prop_map(
            |((n, density, temperature), ((l, r), (b, t)), profile, g, (sigma, mass), well, (cell_side, list_capacity, random))| Params {
                n,
                density,
                temperature,
                walls: [l, r, b, t],
                profile,
                g,
                sigma,
                mass,
                well,
                cell_side,
                list_capacity,
                random,
            },
        )
}

fn try_run(p: &Params) -> Result<f64, engine::InputError> {
    let walls = Walls(p.walls);
    let placement = if p.random {
        init::Placement::Random
    } else {
        init::Placement::Triangular
    };
    let (mut scene, disks): (Scene, _) = init::square_box_gas(
        DiskCount::new(p.n)?,
        AreaDensity::new(p.density)?,
        walls,
        placement,
        p.temperature,
        &mut rng(1),
    )?;
    for (k, w) in p.walls.iter().enumerate() {
        if *w == Wall::ProfiledNonSlip {
            scene.profiles[k] = p.profile.clone();
        }
    }
    scene.species = vec![Species {
        mass: p.mass,
        sigma: p.sigma,
    }];
    if let Some((range, depth)) = p.well {
        scene.potentials = vec![PairPotential {
            species: [0, 0],
            steps: Steps::square_well(p.sigma, range, depth),
        }];
    }
    scene.cell_side = p.cell_side;
    scene.list_capacity = p.list_capacity;
    let energy = if p.g == 0.0 {
        let mut sim: Simulation<Free> = Simulation::new(&scene, &disks, Free, 2)?;
        // events, not collisions: a lone disk never collides
        for _ in 0..2000 {
            sim.step();
        }
        sim.kinetic_energy()
    } else {
        let mut sim: Simulation<Gravity> = Simulation::new(&scene, &disks, Gravity { g: p.g }, 2)?;
        for _ in 0..2000 {
            sim.step();
        }
        sim.kinetic_energy() + sim.potential_energy()
    };
    Ok(energy)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    fn any_scene_runs_or_is_refused_with_a_named_parameter(p in params()) {
        match try_run(&p) {
            Ok(e) => {
                RAN.fetch_add(1, Ordering::Relaxed);
                prop_assert!(e.is_finite(), "{p:?} ran into a non-finite energy");
            }
            Err(e) => {
                REFUSED.fetch_add(1, Ordering::Relaxed);
                let msg = e.to_string();
                prop_assert!(!msg.is_empty() && !msg.contains('\n'), "{msg}");
            }
        }
    }
}

#[test]
fn any_scene_runs_or_is_refused_and_the_fuzz_sees_both() {
    any_scene_runs_or_is_refused_with_a_named_parameter();
    // the strategy must exercise both outcomes, or the property says little (proptest runs 300
    // cases)

    let (ran, refused) = (RAN.load(Ordering::Relaxed), REFUSED.load(Ordering::Relaxed));
    assert!(ran >= 100 && refused >= 60, "ran {ran}, refused {refused}");
}
