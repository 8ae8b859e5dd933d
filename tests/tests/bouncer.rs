//! Problem 1.3: the bouncer finds every impact (against a fine scan), survives chattering and
//! sticking, and lands on the period-1 orbit of its closed form.

use engine::bouncer::{Bouncer, HighBounce, Next};
use rand::RngExt;
use solutions::problem_1_3;
use std::f64::consts::{PI, TAU};

#[test]
fn no_impact_is_missed_on_random_cases() {
    let mut g = cross_tests::rng(11);
    for case in 0..300 {
        let a = 0.2 + 4.0 * g.random::<f64>();
        let phase = TAU * g.random::<f64>();
        let v = (-a * phase.sin()).max(0.0) + 0.01 + 6.0 * g.random::<f64>();
        let mut ball = Bouncer::new(a, 0.6, phase, v).unwrap();
        let Next::Bounce { t, .. } = ball.step() else {
            continue;
        };
        // the straightforward scan, from the same take-off at time phase (ω = 1)
        let scan = problem_1_3::next_impact(a, phase, a * phase.cos(), v, 1e-3, 100.0)
            .expect("an impact within 100 periods")
            - phase;
        assert!(
            t <= scan + 1e-9,
            "case {case}: engine {t} later than the scan {scan}"
        );
        if (t - scan).abs() > 1e-9 {
            // the scan stepped over a graze: a finer scan finds the engine's impact
            let fine = problem_1_3::next_impact(a, phase, a * phase.cos(), v, 1e-6, 100.0).unwrap()
                - phase;
            assert!(
                (t - fine).abs() < 1e-8,
                "case {case}: {t} vs fine scan {fine}"
            );
        }
    }
}

/// Runs `events` events of a ball at G = `a`, checking at 16 points of every flight that the ball is
/// above the floor; returns the number of times it stuck and whether it came to rest for ever.
fn run_checking_height(a: f64, phase: f64, v: f64, events: usize) -> (usize, bool) {
    let mut ball = Bouncer::new(a, 0.6, phase, v).unwrap();
    let mut sticks = 0;
    for _ in 0..events {
        let before = ball;
        let next = ball.step();
        match next {
            Next::StuckForever => return (sticks, true),
            Next::Sticks { .. } => sticks += 1,
            Next::Bounce { t, .. } if !before.stuck => {
                let flight = t - before.t0;
                for k in 1..16 {
                    let h = before.height(flight * k as f64 / 16.0);
                    assert!(h > -1e-9, "ball {h} below the floor");
                }
            }
            Next::Bounce { .. } => {}
        }
    }
    (sticks, false)
}

#[test]
fn below_g_one_a_chattering_ball_comes_to_rest_and_the_run_ends() {
    let (sticks, rest) = run_checking_height(0.5, 1.0, 1.0, 10_000);
    assert!(rest, "the ball should rest for ever at G = 0.5");
    assert_eq!(sticks, 1);
}

#[test]
fn above_g_one_the_ball_sticks_leaves_and_never_sinks() {
    // a low start at G = 1.2 chatters, sticks, rides the floor, and is thrown again
    let (sticks, rest) = run_checking_height(1.2, 3.0, 0.05, 20_000);
    assert!(!rest);
    assert!(sticks > 0, "expected sticking events");
}

#[test]
fn the_period_one_orbit_has_the_closed_form_take_off_velocity() {
    let eta = 0.6;
    for a in [0.9, 1.0, 1.1] {
        let mut ball = Bouncer::new(a, eta, 0.3, 2.0).unwrap();
        let mut last = (0.0, 0.0);
        for _ in 0..2_000 {
            if let Next::Bounce { v_out, .. } = ball.step() {
                last = (v_out, ball.phi0);
            }
        }
        // v' = πg/ω, with the floor velocity −A sin φ = v'(1 − η)/(1 + η)
        assert!((last.0 - PI).abs() < 1e-10, "G = {a}: v' = {}", last.0);
        let floor = -a * last.1.sin();
        assert!((floor - PI * (1.0 - eta) / (1.0 + eta)).abs() < 1e-9);
        let mut approx = HighBounce::new(a, eta, last.1, last.0).unwrap();
        assert!((approx.step().unwrap() - PI).abs() < 1e-9);
    }
}

#[test]
fn the_straightforward_program_follows_the_same_bounces() {
    let (a, eta) = (1.0, 0.6);
    let (phase, v) = (0.3, 2.0);
    let mut ball = Bouncer::new(a, eta, phase, v).unwrap();
    let ours: Vec<f64> = (0..30)
        .filter_map(|_| match ball.step() {
            Next::Bounce { v_out, .. } => Some(v_out),
            _ => None,
        })
        .collect();
    let theirs = problem_1_3::bounces(a, eta, phase, v, 30, 1e-3, 1e-9);
    for (k, (x, y)) in ours.iter().zip(&theirs).enumerate() {
        assert!((x - y).abs() < 1e-7, "bounce {k}: {x} vs {y}");
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(200))]

    /// Inelastic impacts never stall the bouncer: whatever the amplitude,
    /// restitution and start, time keeps moving, every event is finite, and a ball that chatters
    /// down either sticks (and leaves again when A > 1) or rests for ever (A ≤ 1), in finitely many
    /// events.
    #[test]
    fn the_bouncer_never_stalls(
        a in 0.05f64..8.0, eta in 0.0f64..1.0, phase in 0.0f64..TAU, v in 0.0f64..5.0,
    ) {
        let Ok(mut ball) = Bouncer::new(a, eta, phase, v) else { return Ok(()) };
        let mut last = ball.t0;
        let mut since = (0usize, last);
        for k in 0..20_000 {
            match ball.step() {
                Next::StuckForever => {
                    proptest::prop_assert!(a <= 1.0, "A = {a} > 1 rests for ever");
                    return Ok(());
                }
                Next::Bounce { t, v_out } => {
                    proptest::prop_assert!(t.is_finite() && v_out.is_finite());
                    proptest::prop_assert!(t >= last, "time went back: {last} → {t}");
                    last = t;
                }
                Next::Sticks { t } => {
                    proptest::prop_assert!(t.is_finite() && t >= last);
                    last = t;
                }
            }
            // a thousand events must cover some time: chattering converges, it does not freeze
            if k - since.0 == 1000 {
                proptest::prop_assert!(last > since.1, "stalled at t = {last}");
                since = (k, last);
            }
        }
    }
}
