//! The engine's dynamics, pinned to the last bit: the fingerprint of a reference run. The book's
//! figures are reproducible bit for bit because of this; a change of the engine that alters the
//! dynamics (even by round-off) must change this number on purpose, and say so.

use engine::{Free, Simulation, init};

#[test]
fn the_reference_run_ends_in_the_same_bits() {
    // 2000 disks at ρ_A = 0.3 from the lattice, 4·10⁵ collisions: about 30 clock rebases, each
    // renumbering the storage (as `cargo run --release -p engine --example fingerprint -- 2000 0.3 400000`)
    let (scene, disks) = init::periodic_lattice_gas(2000, 0.3, 1).expect("placeable");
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
    let (mut scene, disks) = init::periodic_lattice_gas(1000, 0.6, 2).expect("placeable");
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
