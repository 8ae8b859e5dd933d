//! The engine (cells, CBT, per-disk lists, lazy clocks) against the O(N²) program of Problem 1.4.

use cross_tests::{engine_for, solution_for, square_box_disks};
use engine::stats::mean_stderr;
use engine::{Outcome, Side, Simulation};
use solutions::problem_1_4::{HardDisks, Kind};

/// The next physical event of the engine: (time, disks involved in ascending order, wall axis).
fn engine_next(sim: &mut Simulation) -> (f64, (usize, usize), Option<usize>) {
    loop {
        match sim.step() {
            Outcome::Collision(i, j) => return (sim.time(), (i.min(j), i.max(j)), None),
            Outcome::Wall(i, side) => return (sim.time(), (i, i), Some(side.axis())),
            Outcome::Crossing(_) => continue,
            other => panic!("unexpected {other:?}"),
        }
    }
}

fn solution_next(sol: &mut HardDisks) -> (f64, (usize, usize), Option<usize>) {
    match sol.step().expect("an event") {
        Kind::Pair(a, b) => (sol.t, (a, b), None),
        Kind::Wall(a, axis) => (sol.t, (a, a), Some(axis)),
    }
}

#[test]
fn next_event_is_the_one_the_full_scan_finds_on_random_states() {
    for seed in 0..60 {
        let periodic = seed % 2 == 0;
        let (l, disks) = square_box_disks(40, 0.2, periodic, true, seed);
        let mut sim = engine_for(l, &disks, periodic);
        let mut sol = solution_for(l, &disks, periodic);
        let (te, pe, we) = engine_next(&mut sim);
        let (ts, ps, ws) = solution_next(&mut sol);
        assert_eq!((pe, we), (ps, ws), "seed {seed}: different next event");
        assert!(
            (te - ts).abs() < 1e-12 * ts.max(1.0),
            "seed {seed}: times {te} vs {ts}"
        );
    }
}

/// Same initial state, same sequence of events until chaos amplifies round-off: at least `events`.
fn same_sequence(periodic: bool, events: usize) {
    let (l, disks) = square_box_disks(50, 0.3, periodic, false, 11);
    let mut sim = engine_for(l, &disks, periodic);
    let mut sol = solution_for(l, &disks, periodic);
    for k in 0..events {
        let (te, pe, we) = engine_next(&mut sim);
        let (ts, ps, ws) = solution_next(&mut sol);
        assert_eq!(
            (pe, we),
            (ps, ws),
            "event {k}: engine {pe:?} {we:?}, solution {ps:?} {ws:?}"
        );
        assert!((te - ts).abs() < 1e-9, "event {k}: times {te} vs {ts}");
    }
}

#[test]
fn same_event_sequence_as_the_solution_in_a_specular_box() {
    same_sequence(false, 300);
}

#[test]
fn same_event_sequence_as_the_solution_in_a_periodic_box() {
    // The time difference grows from 1e-16 to 1e-9 over ≈ 290 events (chaos); 250 stay within 1e-9.
    same_sequence(true, 250);
}

/// Z = pA/(NT) per block of `per_block` collisions, and ν = 2 collisions/(N τ) per block.
fn blocks<F: FnMut() -> (u64, f64, f64)>(
    mut run_block: F,
    blocks: usize,
    n: f64,
) -> (Vec<f64>, Vec<f64>) {
    let (mut z, mut nu) = (Vec::new(), Vec::new());
    for _ in 0..blocks {
        let (collisions, virial, tau) = run_block();
        z.push(1.0 + virial / (2.0 * n * tau)); // T = 1 exactly (kinetic energy N T is conserved)
        nu.push(2.0 * collisions as f64 / (n * tau));
    }
    (z, nu)
}

#[test]
fn same_pressure_and_collision_rate_as_the_solution_after_trajectories_part() {
    let (n, per_block, count) = (50usize, 4_000u64, 12);
    let (l, disks) = square_box_disks(n, 0.3, true, false, 5);
    let mut sim = engine_for(l, &disks, true);
    let mut sol = solution_for(l, &disks, true);
    let (ze, nue) = blocks(
        || {
            let (c0, v0, t0) = (sim.counters().collisions, sim.virial(), sim.time());
            sim.run_collisions(per_block, &mut ());
            (
                sim.counters().collisions - c0,
                sim.virial() - v0,
                sim.time() - t0,
            )
        },
        count,
        n as f64,
    );
    let (zs, nus) = blocks(
        || {
            let (c0, v0, t0) = (sol.collisions, sol.virial, sol.t);
            while sol.collisions < c0 + per_block {
                sol.step();
            }
            (sol.collisions - c0, sol.virial - v0, sol.t - t0)
        },
        count,
        n as f64,
    );
    for (name, e, s) in [("Z", &ze, &zs), ("nu", &nue, &nus)] {
        let (me, se) = mean_stderr(e);
        let (ms, ss) = mean_stderr(s);
        let err = (se.unwrap().powi(2) + ss.unwrap().powi(2)).sqrt();
        assert!(
            (me - ms).abs() < 4.0 * err,
            "{name}: engine {me} ± {se:?}, solution {ms} ± {ss:?}"
        );
    }
}

#[test]
fn wall_hits_in_the_specular_box_are_seen_on_the_right_sides() {
    let (l, disks) = square_box_disks(30, 0.2, false, true, 3);
    let mut sim = engine_for(l, &disks, false);
    sim.run_collisions(2_000, &mut ());
    let tally = sim.wall_tally();
    for side in Side::ALL {
        let t = tally[side as usize];
        assert!(t.hits > 0, "{side:?} never hit");
        assert!(
            t.energy.abs() < 1e-9,
            "a specular wall exchanged energy {}",
            t.energy
        );
        let normal = t.momentum.get(side.axis());
        assert!(
            if side.is_upper() {
                normal < 0.0
            } else {
                normal > 0.0
            },
            "{side:?} pushed outwards"
        );
    }
}
