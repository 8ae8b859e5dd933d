//! Timer leaves of the queue: measurement, snapshot and stop events go off at their time, in order,
//! between the physical events, also across clock rebasing.

use cross_tests::{engine_for, square_box_disks};
use engine::{Outcome, Scene, Simulation, Walls};

#[test]
fn timers_go_off_at_their_times_in_order() {
    let (l, disks) = square_box_disks(100, 0.3, true, false, 2);
    let mut scene = Scene::new(l, l, Walls::periodic());
    scene.timers = 2;
    let mut sim: Simulation = Simulation::new(&scene, &disks, engine::Free, 1).unwrap();
    let e0 = sim.kinetic_energy();
    // far enough that the clocks are rebased many times on the way (every 16 N events)
    sim.set_timer(1, 50.0);
    sim.set_timer(0, 20.0);
    let mut fired = Vec::new();
    let mut last = 0.0;
    while fired.len() < 2 {
        let out = sim.step();
        assert!(sim.time() >= last, "time went backwards");
        last = sim.time();
        if let Outcome::Timer(k) = out {
            fired.push((k, sim.time()));
        }
    }
    assert_eq!(fired[0].0, 0);
    assert_eq!(fired[1].0, 1);
    assert!(
        (fired[0].1 - 20.0).abs() < 1e-12 && (fired[1].1 - 50.0).abs() < 1e-12,
        "{fired:?}"
    );
    assert!(
        sim.counters().collisions > 100 * 16,
        "rebasing was not exercised"
    );
    assert!((sim.kinetic_energy() - e0).abs() < 1e-12 * e0);
}

#[test]
fn a_run_without_timers_never_reports_one() {
    let (l, disks) = square_box_disks(50, 0.2, true, false, 3);
    let mut sim = engine_for(l, &disks, true);
    for _ in 0..10_000 {
        assert!(!matches!(sim.step(), Outcome::Timer(_)));
    }
}
