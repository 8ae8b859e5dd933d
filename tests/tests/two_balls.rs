//! Problem 1.1: the engine's two balls against the straightforward program, energy conservation, and
//! what time stepping does to the section.

use cross_tests::rng;
use engine::two_balls::{Scheme, Stepped, TwoBalls, parabola};
use rand::RngExt;

fn random_start(r: f64, seed: u64) -> TwoBalls {
    let mut g = rng(seed);
    let v2 = (2.0 / r).sqrt() * (2.0 * g.random::<f64>() - 1.0);
    let x2 = parabola(r, v2) * g.random::<f64>();
    TwoBalls::leaving_floor(r, x2, v2).unwrap()
}

#[test]
fn the_section_agrees_with_the_straightforward_program() {
    for (k, r) in [0.5, 1.0, 3.0, 9.0].into_iter().enumerate() {
        let mut balls = random_start(r, k as u64);
        let (x2, v2) = (balls.x[1], balls.v[1]);
        let ours = balls.section(40);
        let theirs = solutions::problem_1_1::section(r, x2, v2, 40);
        for (h, (a, b)) in ours.iter().zip(&theirs).enumerate() {
            // chaos amplifies round-off: compare while it is small
            let tol = 1e-12 * 3f64.powi(h as i32);
            assert!(
                (a.0 - b.0).abs() < tol.max(1e-10) && (a.1 - b.1).abs() < tol.max(1e-10),
                "R = {r}, hit {h}: {a:?} vs {b:?}"
            );
            if tol > 1e-4 {
                break;
            }
        }
    }
}

#[test]
fn energy_is_conserved_to_round_off_over_a_million_hits() {
    let mut balls = random_start(3.0, 7);
    let mut worst: f64 = 0.0;
    for _ in 0..1_000 {
        balls.section(1_000);
        worst = worst.max((balls.energy() - 1.0).abs());
    }
    assert!(worst < 1e-12, "|E − 1| reached {worst:e}");
    // and the section stays under its parabola
    for (x2, v2) in balls.section(10_000) {
        assert!(x2 <= parabola(3.0, v2) + 1e-12);
    }
}

/// Mean |E_section − 1| over `hits` floor hits with a fixed step.
fn section_error(scheme: Scheme, dt: f64, hits: usize) -> f64 {
    let mut s = Stepped::new(random_start(3.0, 3), dt, scheme).unwrap();
    let mut sum = 0.0;
    let mut seen = 0;
    while seen < hits {
        if s.step() {
            sum += (s.balls.section_energy() - 1.0).abs();
            seen += 1;
        }
    }
    sum / hits as f64
}

#[test]
fn fixed_steps_distort_the_section_verlet_by_order_dt_euler_much_more() {
    let coarse = section_error(Scheme::Verlet, 0.01, 2_000);
    let fine = section_error(Scheme::Verlet, 0.001, 2_000);
    let order = (coarse / fine).log10();
    assert!((0.7..1.3).contains(&order), "Verlet error order {order}");
    // explicit Euler gains ½g²dt² per step: the energy grows without bound
    assert!(section_error(Scheme::Euler, 0.001, 2_000) > 10.0 * fine);
}
