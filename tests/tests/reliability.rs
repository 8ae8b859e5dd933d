//! Long runs and extreme states. The engine must be trusted for 10⁹ collisions:
//! clocks rebased so that no digits are lost, energy and momentum kept to round-off, no overlaps, no
//! stalls, no event in the past, near close packing as in the dilute gas.

use cross_tests::{engine_for, square_box_disks};
use engine::{Outcome, Simulation};

/// Runs `collisions` collisions checking, event by event, that time never goes back and that events
/// keep happening; returns the relative energy drift and the momentum drift in units of √(2E).
fn soak(sim: &mut Simulation, collisions: u64) -> (f64, f64) {
    let (e0, p0) = (sim.kinetic_energy(), sim.momentum());
    let target = sim.counters().collisions + collisions;
    let mut last = sim.time();
    let mut chunk_start = (sim.counters().collisions, sim.time());
    while sim.counters().collisions < target {
        let outcome = sim.step();
        assert!(
            !matches!(outcome, Outcome::Quiescent),
            "the gas stopped at t = {last}"
        );
        let now = sim.time();
        assert!(now >= last, "time went back from {last} to {now}");
        last = now;
        // every 10⁵ collisions the clock must have moved on: no stall at a fixed time
        if sim.counters().collisions - chunk_start.0 >= 100_000 {
            assert!(now > chunk_start.1, "10⁵ collisions at t = {now}: stalled");
            chunk_start = (sim.counters().collisions, now);
        }
    }
    let de = (sim.kinetic_energy() - e0).abs() / e0;
    let dp = (sim.momentum() - p0).norm() / (2.0 * e0).sqrt();
    (de, dp)
}

fn assert_healthy(sim: &Simulation, label: &str) {
    let closest = sim.min_contact_ratio();
    assert!(
        closest >= 1.0 - 1e-10,
        "{label}: closest pair at {closest} σ"
    );
    assert!(
        sim.closest_contact() >= 1.0 - 1e-10,
        "{label}: a collision at {} σ",
        sim.closest_contact()
    );
    assert_eq!(sim.counters().overlapped, 0, "{label}: round-off overlaps");
}

#[test]
fn ten_million_collisions_at_density_0_3_keep_energy_momentum_and_the_hard_core() {
    let (l, disks) = square_box_disks(1000, 0.3, true, false, 11);
    let mut sim = engine_for(l, &disks, true);
    let (de, dp) = soak(&mut sim, 10_000_000);
    assert!(de < 1e-10, "relative energy drift {de:e}");
    assert!(dp < 1e-10, "momentum drift {dp:e}");
    assert_healthy(&sim, "ρ_A = 0.3");
    // 10⁷ collisions of 1000 disks: the clocks were rebased many times (every 16N events)
    assert!(sim.time() > 1000.0);
}

#[test]
#[ignore = "a billion collisions, about 10 minutes on one core: cargo test --release -p cross-tests --test reliability -- --ignored (README; numbers in the book's engine chapter)"]
fn a_billion_collisions_at_density_0_3_keep_energy_momentum_and_the_hard_core() {
    let (l, disks) = square_box_disks(1000, 0.3, true, false, 12);
    let mut sim = engine_for(l, &disks, true);
    let clock = std::time::Instant::now();
    let (de, dp) = soak(&mut sim, 1_000_000_000);
    println!(
        "10⁹ collisions, N = 1000, ρ_A = 0.3: relative energy drift {de:.2e}, momentum drift {dp:.2e}, closest pair {:.15} σ, closest collision {:.15} σ, simulated time {:.6e}, {:.0} s",
        sim.min_contact_ratio(),
        sim.closest_contact(),
        sim.time(),
        clock.elapsed().as_secs_f64()
    );
    assert!(de < 1e-10, "relative energy drift {de:e}");
    assert!(dp < 1e-10, "momentum drift {dp:e}");
    assert_healthy(&sim, "ρ_A = 0.3, 10⁹");
}

fn dense(n: usize, rho: f64, seed: u64) {
    let (l, disks) = square_box_disks(n, rho, true, false, seed);
    let mut sim = engine_for(l, &disks, true);
    let (de, _) = soak(&mut sim, 10_000_000);
    assert!(de < 1e-10, "ρ_A = {rho}: relative energy drift {de:e}");
    assert_healthy(&sim, &format!("ρ_A = {rho}"));
}

#[test]
fn the_solid_at_density_0_85_runs_ten_million_collisions_cleanly() {
    dense(1000, 0.85, 13);
}

#[test]
fn near_close_packing_at_density_0_89_runs_ten_million_collisions_cleanly() {
    // 26 columns × 30 rows: a triangular lattice that fills a square box (30/26 ≈ 2/√3)
    dense(780, 0.89, 14);
}
