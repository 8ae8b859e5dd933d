//! The engine's dynamics, pinned to the last bit: the fingerprint of a reference run. The book's
//! figures are reproducible bit for bit because of this; a change of the engine that alters the
//! dynamics (even by round-off) must change this number on purpose, and say so.

use engine::{AreaDensity, DiskCount, Free, Simulation, init};

#[test]
fn the_reference_run_ends_in_the_same_bits() {
    // 2000 disks at ρ_A = 0.3 from the lattice, 4·10⁵ collisions: about 30 clock rebases, each
    // renumbering the storage (as `cargo run --release -p engine --example fingerprint -- 2000 0.3 400000`)
    let (scene, disks) = init::periodic_lattice_gas(
        DiskCount::new(2000).unwrap(),
        AreaDensity::new(0.3).unwrap(),
        1,
    )
    .expect("placeable");
    let mut sim: Simulation = Simulation::new(&scene, &disks, Free, 1).expect("valid");
    sim.run_collisions(400_000, &mut ());
    assert_eq!(
        sim.fingerprint(),
        0x85b7_73ed_58ac_eaea,
        "the dynamics changed: if on purpose, update this number and the book's claims of \
         bit-for-bit reproducibility"
    );
}

#[test]
fn a_run_whose_lists_overflow_ends_in_the_same_bits() {
    // lists of three slots at ρ_A = 0.6: about half the collisions overflow a list, so the
    // horizon and the re-predictions of `EventLists` are pinned as well
    let (mut scene, disks) = init::periodic_lattice_gas(
        DiskCount::new(1000).unwrap(),
        AreaDensity::new(0.6).unwrap(),
        2,
    )
    .expect("placeable");
    scene.list_capacity = 3;
    let mut sim: Simulation = Simulation::new(&scene, &disks, Free, 2).expect("valid");
    sim.run_collisions(100_000, &mut ());
    assert!(sim.counters().overflows > 10_000, "{:?}", sim.counters());
    assert_eq!(
        sim.fingerprint(),
        0xed95_3e28_812b_00c0,
        "the dynamics with overflowing lists changed"
    );
}

#[test]
fn a_dilute_run_on_the_wider_default_grid_ends_in_the_same_bits() {
    // 2000 disks at ρ_A = 0.05: the default grid is the cost model's (cells of 2.85σ, not the 2σ of
    // the cap on the number of cells), where most events are crossings
    let (scene, disks) = init::periodic_lattice_gas(
        DiskCount::new(2000).unwrap(),
        AreaDensity::new(0.05).unwrap(),
        3,
    )
    .expect("placeable");
    let mut sim: Simulation = Simulation::new(&scene, &disks, Free, 3).expect("valid");
    let d = sim.cells().d;
    assert!(d[0] == d[1] && (2.7..3.0).contains(&d[0]), "cells of {d:?}");
    sim.run_collisions(100_000, &mut ());
    let c = sim.counters();
    assert!(c.crossings > 4 * c.collisions, "{c:?}");
    assert_eq!(
        sim.fingerprint(),
        0x9585_1351_e780_512a,
        "the dynamics of a dilute gas (or its default grid) changed"
    );
}
