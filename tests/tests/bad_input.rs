//! Every error path returns its error, naming the parameter (no panics on user input).

use cross_tests::square_box_disks;
use engine::{
    AreaDensity, Disk, DiskCount, Free, Gravity, InputError, Scene, Simulation, Vec2, Wall, Walls,
    init,
};

fn message(e: InputError) -> String {
    e.to_string()
}

#[test]
fn density_above_close_packing_is_refused() {
    let e = AreaDensity::new(0.95).unwrap_err();
    assert!(message(e).contains("density"));
    assert!(AreaDensity::new(0.0).is_err());
    assert!(AreaDensity::new(f64::NAN).is_err());
}

#[test]
fn density_the_lattice_cannot_hold_in_this_box_is_refused() {
    // 0.90 is below close packing but a square box of 100 disks cannot hold it
    let l = init::square_box_side(
        DiskCount::new(100).unwrap(),
        AreaDensity::new(0.90).unwrap(),
        1.0,
    );
    let e = init::positions(
        DiskCount::new(100).unwrap(),
        [l, l],
        [true, true],
        1.0,
        init::Placement::Triangular,
        &mut cross_tests::rng(1),
    );
    assert!(message(e.unwrap_err()).contains("density"));
    let l = init::square_box_side(
        DiskCount::new(100).unwrap(),
        AreaDensity::new(0.6).unwrap(),
        1.0,
    );
    let e = init::positions(
        DiskCount::new(100).unwrap(),
        [l, l],
        [true, true],
        1.0,
        init::Placement::Random,
        &mut cross_tests::rng(1),
    );
    assert!(message(e.unwrap_err()).contains("random placement"));
}

#[test]
fn zero_disks_is_refused() {
    let e = Simulation::<Free>::new(&Scene::new(10.0, 10.0, Walls::periodic()), &[], Free, 1)
        .unwrap_err();
    assert!(message(e).starts_with("n = 0"));
}

#[test]
fn non_positive_temperature_is_refused() {
    assert!(message(init::check_temperature(0.0).unwrap_err()).contains("temperature"));
    assert!(init::check_temperature(-1.0).is_err());
    let walls = Walls::new(
        Wall::Periodic,
        Wall::Periodic,
        Wall::ThermalSlip { temperature: -1.0 },
        Wall::Specular,
    );
    let (l, disks) = square_box_disks(20, 0.1, false, true, 1);
    let e = Simulation::<Free>::new(&Scene::new(l, l, walls), &disks, Free, 1).unwrap_err();
    assert!(message(e).contains("wall temperature"));
}

#[test]
fn one_periodic_side_is_refused() {
    let walls = Walls::new(
        Wall::Periodic,
        Wall::Specular,
        Wall::Specular,
        Wall::Specular,
    );
    let (l, disks) = square_box_disks(20, 0.1, false, true, 1);
    let e = Simulation::<Free>::new(&Scene::new(l, l, walls), &disks, Free, 1).unwrap_err();
    assert!(message(e).contains("periodic"));
}

#[test]
fn gravity_with_periodic_floor_is_refused() {
    let (l, disks) = square_box_disks(20, 0.1, true, true, 1);
    let e = Simulation::<Gravity>::new(
        &Scene::new(l, l, Walls::periodic()),
        &disks,
        Gravity { g: 1.0 },
        1,
    )
    .unwrap_err();
    assert!(message(e).contains("gravity"));
}

#[test]
fn overlapping_or_misplaced_disks_are_refused() {
    let scene = Scene::new(10.0, 10.0, Walls::specular());
    let d = |x: f64, y: f64| Disk {
        r: Vec2::new(x, y),
        v: Vec2::new(1.0, 0.0),
        species: 0,
    };
    let e = Simulation::<Free>::new(&scene, &[d(5.0, 5.0), d(5.5, 5.0)], Free, 1).unwrap_err();
    assert!(message(e).contains("overlapping"));
    let e = Simulation::<Free>::new(&scene, &[d(0.2, 5.0)], Free, 1).unwrap_err();
    assert!(message(e).contains("position"));
    let e = Simulation::<Free>::new(
        &Scene::new(2.0, 2.0, Walls::periodic()),
        &[d(1.0, 1.0)],
        Free,
        1,
    )
    .unwrap_err();
    assert!(message(e).contains("box width"));
}

#[test]
fn impossible_pair_potentials_are_refused() {
    let (l, disks) = square_box_disks(50, 0.2, true, false, 3);
    let try_with = |potentials: Vec<engine::PairPotential>| {
        let mut scene = Scene::new(l, l, Walls::periodic());
        scene.potentials = potentials;
        Simulation::<Free>::new(&scene, &disks, Free, 1)
            .map(|_| ())
            .unwrap_err()
    };
    let well = |alpha: f64| engine::PairPotential {
        species: [0, 0],
        steps: engine::Steps::square_well(1.0, alpha, 1.0),
    };
    // a well that ends inside the core
    assert!(message(try_with(vec![well(0.8)])).contains("well range"));
    // the same pair twice
    assert!(message(try_with(vec![well(1.5), well(1.6)])).contains("twice"));
    // a species that does not exist
    let mut other = well(1.5);
    other.species = [0, 3];
    assert!(message(try_with(vec![other])).contains("species"));
    // an infinite depth
    let deep = engine::PairPotential {
        species: [0, 0],
        steps: engine::Steps::square_well(1.0, 1.5, f64::INFINITY),
    };
    assert!(message(try_with(vec![deep])).contains("depth"));
}

#[test]
fn cells_smaller_than_the_range_and_impossible_list_lengths_are_refused() {
    let (l, disks) = square_box_disks(50, 0.2, true, false, 3);
    let build = |tune: &dyn Fn(&mut Scene)| {
        let mut scene = Scene::new(l, l, Walls::periodic());
        tune(&mut scene);
        Simulation::<Free>::new(&scene, &disks, Free, 1).map(|_| ())
    };
    assert!(message(build(&|s| s.cell_side = Some(0.5)).unwrap_err()).contains("cell side"));
    assert!(message(build(&|s| s.list_capacity = 0).unwrap_err()).contains("list capacity"));
    assert!(message(build(&|s| s.list_capacity = 300).unwrap_err()).contains("list capacity"));
    assert!(build(&|s| s.cell_side = Some(2.0)).is_ok());
}

#[test]
fn missing_impossible_or_misplaced_wall_profiles_are_refused() {
    let (l, disks) = square_box_disks(50, 0.2, false, false, 3);
    let p = Wall::ProfiledNonSlip;
    let build = |walls: Walls, tune: &dyn Fn(&mut Scene)| {
        let mut scene = Scene::new(l, l, walls);
        tune(&mut scene);
        Simulation::<Free>::new(&scene, &disks, Free, 1).map(|_| ())
    };
    let sides = Walls::new(p, p, Wall::Specular, Wall::Specular);
    let missing = build(sides, &|_| {}).unwrap_err();
    assert!(message(missing).contains("wall temperature profile"));
    let negative = build(sides, &|s| {
        s.profiles[0] = vec![1.0, -0.5];
        s.profiles[1] = vec![1.0];
    });
    assert!(message(negative.unwrap_err()).contains("T > 0"));
    let misplaced = build(Walls::specular(), &|s| s.profiles[2] = vec![1.0]);
    assert!(message(misplaced.unwrap_err()).contains("not ProfiledNonSlip"));
    let fine = build(sides, &|s| {
        s.profiles[0] = vec![1.0, 0.5];
        s.profiles[1] = vec![0.7];
    });
    assert!(fine.is_ok());
}
