//! Every closed-form event time against brute force: the first root found by scanning the motion on
//! a fine grid of times and bisecting the first sign change. Random configurations, plus the grazing
//! and touching ones where closed forms go wrong.

use engine::prediction::{fall_time, linear_exit_time, pair_exit_time, pair_time, rise_time};
use engine::{Steps, Vec2};
use proptest::prelude::*;

/// The first t in (0, t_max] where `f` changes sign from its sign just after 0, by scanning
/// `samples` points and bisecting; `None` if it never does.
fn first_root(f: impl Fn(f64) -> f64, t_max: f64, samples: usize) -> Option<f64> {
    let dt = t_max / samples as f64;
    let start = f(1e-300_f64.max(dt * 1e-9));
    let mut a = 0.0;
    for k in 1..=samples {
        let b = k as f64 * dt;
        if f(b) * start < 0.0 || f(b) == 0.0 {
            let (mut lo, mut hi) = (a, b);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if f(mid) * start > 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return Some(0.5 * (lo + hi));
        }
        a = b;
    }
    None
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + b.abs())
}

fn vec2() -> impl Strategy<Value = Vec2> {
    (-3.0f64..3.0, -3.0f64..3.0).prop_map(|(x, y)| Vec2::new(x, y))
}

/// Squared miss distance of the straight relative motion, and the time of closest approach.
fn closest(r: Vec2, v: Vec2) -> (f64, f64) {
    let t = (-r.dot(v) / v.norm2()).max(0.0);
    ((r + t * v).norm2(), t)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn pair_time_is_the_first_contact_of_the_straight_motion(
        dir in 0.0f64..std::f64::consts::TAU, dist in 1.0001f64..8.0, v in vec2(), sigma in 0.5f64..2.0,
    ) {
        prop_assume!(v.norm() > 1e-3);
        let r = dist * sigma * Vec2::new(dir.cos(), dir.sin());
        let (miss2, t_close) = closest(r, v);
        // too near a tangent for a grid to resolve: the grazing test below covers it
        prop_assume!((miss2 / (sigma * sigma) - 1.0).abs() > 1e-4);
        let f = |t: f64| (r + t * v).norm2() - sigma * sigma;
        let scan = first_root(f, 2.0 * t_close + 1.0, 20_000);
        match (pair_time(r, v, sigma), scan) {
            (None, None) => {}
            (Some(t), Some(s)) => prop_assert!(close(t, s), "{t} vs scan {s}"),
            (a, b) => prop_assert!(false, "closed form {a:?}, scan {b:?}"),
        }
    }

    #[test]
    fn grazing_pairs_meet_exactly_when_the_miss_distance_is_below_contact(
        dir in 0.0f64..std::f64::consts::TAU, dist in 1.5f64..8.0, speed in 0.1f64..3.0,
        exponent in -9.0f64..-2.0, inside in any::<bool>(),
    ) {
        // aim so that the miss distance is σ(1 ± 10^exponent)
        let sigma = 1.0;
        let delta = 10f64.powf(exponent) * if inside { -1.0 } else { 1.0 };
        let b = sigma * (1.0 + delta);
        let (s, c) = dir.sin_cos();
        let r = dist * Vec2::new(c, s);
        let along = -(1.0 / dist) * r; // unit vector towards the other disk
        let perp = Vec2::new(-along.y, along.x);
        let sin_a = b / dist;
        let v = speed * ((1.0 - sin_a * sin_a).sqrt() * along + sin_a * perp);
        let t = pair_time(r, v, sigma);
        prop_assert_eq!(t.is_some(), inside, "miss distance σ(1 + {:e}): {:?}", delta, t);
        if let Some(t) = t {
            let gap = (r + t * v).norm() - sigma;
            prop_assert!(gap.abs() < 1e-9, "at the contact time the gap is {gap:e}");
        }
    }

    #[test]
    fn touching_pairs_collide_at_once_when_approaching_and_never_when_receding(
        dir in 0.0f64..std::f64::consts::TAU, v in vec2(), squeeze in 0.0f64..1e-12,
    ) {
        let r = (1.0 - squeeze) * Vec2::new(dir.cos(), dir.sin());
        prop_assume!(r.dot(v).abs() > 1e-6);
        let t = pair_time(r, v, 1.0);
        if r.dot(v) < 0.0 {
            prop_assert!(t.is_some_and(|t| t.abs() < 1e-12), "{t:?}");
        } else {
            prop_assert_eq!(t, None);
        }
    }

    #[test]
    fn pair_exit_time_is_where_the_motion_leaves_the_radius(
        dir in 0.0f64..std::f64::consts::TAU, frac in 0.0f64..0.999, v in vec2(), radius in 0.5f64..3.0,
    ) {
        prop_assume!(v.norm() > 1e-3);
        let r = frac * radius * Vec2::new(dir.cos(), dir.sin());
        let f = |t: f64| (r + t * v).norm2() - radius * radius;
        let scan = first_root(f, 4.0 * radius / v.norm() + 1.0, 20_000).expect("a straight line leaves any disk");
        let t = pair_exit_time(r, v, radius).expect("moving");
        prop_assert!(close(t, scan), "{t} vs scan {scan}");
    }

    #[test]
    fn linear_exit_is_through_the_side_the_motion_reaches(
        lo in -5.0f64..0.0, width in 0.01f64..5.0, frac in 0.0f64..1.0, v in -3.0f64..3.0,
    ) {
        prop_assume!(v.abs() > 1e-6);
        let hi = lo + width;
        let x = lo + frac * width;
        let (t, upper) = linear_exit_time(x, v, lo, hi).expect("moving");
        prop_assert_eq!(upper, v > 0.0);
        let side = if upper { hi } else { lo };
        prop_assert!(close(t, (side - x) / v), "{t}");
    }

    #[test]
    fn rising_and_falling_under_gravity_match_the_scanned_parabola(
        d in 0.0f64..5.0, v in -4.0f64..4.0, g in 0.05f64..5.0,
    ) {
        let height = |t: f64| v * t - 0.5 * g * t * t;
        let t_end = 2.0 * (v.abs() + (v * v + 2.0 * g * (d + 1.0)).sqrt()) / g;
        if d > 0.0 {
            // rising to a level d above: the first time height(t) = d
            let apex = v * v / (2.0 * g);
            prop_assume!(v <= 0.0 || (apex - d).abs() > 1e-6 * d.max(1e-3));
            let scan = first_root(|t| height(t) - d, t_end, 20_000);
            match (rise_time(d, v, g), scan) {
                (None, None) => {}
                (Some(t), Some(s)) => prop_assert!(close(t, s), "rise {t} vs {s}"),
                (a, b) => prop_assert!(false, "rise: closed form {a:?}, scan {b:?}"),
            }
        }
        // falling to a level d below (d = 0: the level just left), the positive root
        let t = fall_time(d, v, g);
        let scan = first_root(|t| height(t) + d + if d == 0.0 { 1e-300 } else { 0.0 }, t_end, 20_000);
        let scan = if d == 0.0 { Some(if v > 0.0 { 2.0 * v / g } else { 0.0 }) } else { scan };
        prop_assert!(close(t, scan.expect("a body always falls back")), "fall {t} vs {scan:?}");
    }

    #[test]
    fn steps_name_the_first_radius_the_pair_reaches(
        dir in 0.0f64..std::f64::consts::TAU, dist in 0.0f64..3.0, v in vec2(),
        alpha in 1.1f64..2.0, core in any::<bool>(),
    ) {
        prop_assume!(v.norm() > 1e-3);
        let steps = if core { Steps::square_well(1.0, alpha, 1.0) } else { Steps::penetrable_well(alpha, 1.0) };
        let dist = if core { 1.0 + 1e-6 + dist } else { dist };
        let r = dist * Vec2::new(dir.cos(), dir.sin());
        let radii: Vec<f64> = steps.core.into_iter().chain(steps.shells.iter().map(|s| s.outer)).collect();
        // keep away from tangents and from sitting on a step
        let (miss2, _) = closest(r, v);
        prop_assume!(radii.iter().all(|&a| (miss2.sqrt() - a).abs() > 1e-4 && (dist - a).abs() > 1e-4));
        let t_end = 4.0 * (dist + alpha) / v.norm() + 1.0;
        let scan = radii
            .iter()
            .filter_map(|&a| first_root(|t| (r + t * v).norm2() - a * a, t_end, 20_000))
            .fold(None, |m: Option<f64>, t| Some(m.map_or(t, |m| m.min(t))));
        match (steps.next_time(r, v), scan) {
            (None, None) => {}
            (Some(t), Some(s)) => prop_assert!(close(t, s), "{t} vs scan {s}"),
            (a, b) => prop_assert!(false, "closed form {a:?}, scan {b:?}"),
        }
    }
}
