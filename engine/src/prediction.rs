//! Event times in closed form: pure functions of the state, with numerically stable roots.
//!
//! Disk–disk (notes eq 19). With r = r_a − r_b, v = v_a − v_b and b = r·v, the disks meet iff b < 0 and
//! Δ = b² − v²(r² − σ²) > 0. The notes write the earlier root as −(b + √Δ)/v², which loses every digit
//! when the disks nearly touch (−b ≈ √Δ). Multiplying through by (−b + √Δ) gives the same root as
//! (r² − σ²)/(−b + √Δ), a sum of two positive terms in the denominator: no cancellation.
//!
//! Under uniform gravity both disks fall alike, so the relative motion, and [`pair_time`], stay linear;
//! only levels normal to g (floor, ceiling, horizontal cell boundaries) need the quadratic roots of
//! [`rise_time`] and [`fall_time`], again in cancellation-free form.

use crate::vec2::Vec2;

/// Time until two disks at separation `r` with relative velocity `v` come to contact distance `sigma`.
///
/// `None` if they never meet. A pair that overlaps by round-off while approaching collides at once
/// (`Some(0.0)`), so an overlap can never deepen.
///
/// ```
/// use engine::{prediction::pair_time, Vec2};
/// // head-on at distance 3, closing at speed 2, diameter 1: contact after (3 − 1)/2 = 1
/// let t = pair_time(Vec2::new(3.0, 0.0), Vec2::new(-2.0, 0.0), 1.0).unwrap();
/// assert!((t - 1.0).abs() < 1e-15);
/// assert_eq!(pair_time(Vec2::new(3.0, 0.0), Vec2::new(2.0, 0.0), 1.0), None); // receding
/// assert_eq!(pair_time(Vec2::new(3.0, 0.0), Vec2::new(0.0, 1.0), 1.0), None); // missing
/// ```
#[inline]
pub fn pair_time(r: Vec2, v: Vec2, sigma: f64) -> Option<f64> {
    let (t, meets) = contact_time(r, v, sigma);
    meets.then_some(t)
}

/// [`pair_time`] without branches, for the event loop: the time, and whether the disks meet at all
/// (the time means nothing when they do not).
///
/// Whether a pair approaches is a coin toss, so a branch on it is mispredicted half the time; the
/// square root and the division cost less than that, and the caller keeps or drops the result with
/// a conditional move.
#[inline]
pub fn contact_time(r: Vec2, v: Vec2, sigma: f64) -> (f64, bool) {
    let b = r.dot(v);
    let gap = r.norm2() - sigma * sigma;
    let delta = b * b - v.norm2() * gap;
    let t = (gap / (-b + delta.max(0.0).sqrt())).max(0.0);
    (t, (b < 0.0) & (delta > 0.0))
}

/// Time until two disks at separation `r` with relative velocity `v`, closer than `radius`, reach
/// the distance `radius` going apart (leaving a well).
///
/// The positive root of v²t² + 2bt + (r² − R²) = 0 with r² < R²: (−b + √Δ)/v², written as
/// (R² − r²)/(b + √Δ) when b > 0 so that no digits cancel. `None` if the pair is at rest. A pair that
/// round-off left just outside while receding leaves at once.
///
/// ```
/// use engine::{prediction::pair_exit_time, Vec2};
/// // at distance 1 receding at 1: reaches 1.5 after 0.5
/// let t = pair_exit_time(Vec2::new(1.0, 0.0), Vec2::new(1.0, 0.0), 1.5).unwrap();
/// assert!((t - 0.5).abs() < 1e-15);
/// ```
#[inline]
pub fn pair_exit_time(r: Vec2, v: Vec2, radius: f64) -> Option<f64> {
    let v2 = v.norm2();
    if v2 == 0.0 {
        return None;
    }
    let b = r.dot(v);
    let room = radius * radius - r.norm2();
    let delta = (b * b + v2 * room).max(0.0);
    let t = if b > 0.0 {
        room / (b + delta.sqrt())
    } else {
        (-b + delta.sqrt()) / v2
    };
    Some(t.max(0.0))
}

/// Time for a coordinate at `x` moving with constant speed `v` to leave the interval [`lo`, `hi`].
///
/// Returns the time and whether the exit is through `hi`. `None` when `v == 0`. A coordinate that round-off
/// left slightly outside the interval, moving outward, exits at once.
///
/// ```
/// use engine::prediction::linear_exit_time;
/// assert_eq!(linear_exit_time(0.25, 0.5, 0.0, 1.0), Some((1.5, true)));
/// assert_eq!(linear_exit_time(0.25, -0.5, 0.0, 1.0), Some((0.5, false)));
/// ```
#[inline]
pub fn linear_exit_time(x: f64, v: f64, lo: f64, hi: f64) -> Option<(f64, bool)> {
    // The side ahead is reached later than the side behind (at a positive time, the other at a
    // negative one): the later of the two times is the exit, exactly (level − x)/v for the level
    // ahead, with no select on the sign of v. That sign is a coin toss, and a select of two floats
    // compiles to a branch on x86-64, even as `select_unpredictable` or as a select of their bits;
    // the larger of two floats is one instruction.
    let (to_hi, to_lo) = ((hi - x) / v, (lo - x) / v);
    let later = if to_hi > to_lo { to_hi } else { to_lo };
    (v != 0.0).then(|| (later.max(0.0), v > 0.0))
}

/// Time to rise a height `d > 0` with upward speed `v` under gravity `g > 0`, if that height is reached.
///
/// The earlier root of ½g t² − v t + d = 0, written as 2d/(v + √(v² − 2gd)).
///
/// ```
/// use engine::prediction::rise_time;
/// // v = 2, g = 2: the apex is at height 1, reached at t = 1
/// assert!((rise_time(0.75, 2.0, 2.0).unwrap() - 0.5).abs() < 1e-15);
/// assert_eq!(rise_time(1.5, 2.0, 2.0), None);
/// ```
#[inline]
pub fn rise_time(d: f64, v: f64, g: f64) -> Option<f64> {
    if v <= 0.0 {
        return None;
    }
    let disc = v * v - 2.0 * g * d;
    if disc < 0.0 {
        return None;
    }
    Some((2.0 * d / (v + disc.sqrt())).max(0.0))
}

/// Time to descend to a level a depth `d ≥ 0` below, starting with vertical speed `v` (any sign) under
/// gravity `g > 0`.
///
/// The positive root of ½g t² − v t − d = 0. For v > 0 it is (v + s)/g with s = √(v² + 2gd); for v ≤ 0
/// the same root is 2d/(s − v), free of cancellation. A body sitting on the level (d = 0) and moving up
/// returns after 2v/g: the root t = 0 of the level it just left is never taken.
///
/// ```
/// use engine::prediction::fall_time;
/// assert!((fall_time(0.0, 1.0, 2.0) - 1.0).abs() < 1e-15); // up and back in 2v/g
/// assert!((fall_time(1.0, 0.0, 2.0) - 1.0).abs() < 1e-15); // from rest, d = ½ g t²
/// ```
#[inline]
pub fn fall_time(d: f64, v: f64, g: f64) -> f64 {
    let d = d.max(0.0);
    let s = (v * v + 2.0 * g * d).sqrt();
    if v > 0.0 {
        (v + s) / g
    } else {
        2.0 * d / (s - v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// The later of the two sides' times is, to the bit, the time to the side ahead (the
        /// formula written with a select), also for a coordinate that round-off left just outside.
        #[test]
        fn the_exit_is_the_side_ahead_to_the_bit(
            lo in -1e3f64..1e3,
            width in 1e-3f64..1e2,
            at in -1e-9f64..(1.0 + 1e-9),
            v in prop_oneof![-1e3f64..-1e-6, 1e-6f64..1e3],
        ) {
            let hi = lo + width;
            let x = lo + at * width;
            let level = if v > 0.0 { hi } else { lo };
            let expected = (((level - x) / v).max(0.0), v > 0.0);
            let (t, upper) = linear_exit_time(x, v, lo, hi).expect("a moving coordinate exits");
            prop_assert_eq!((t.to_bits(), upper), (expected.0.to_bits(), expected.1));
        }
    }

    #[test]
    fn a_coordinate_at_rest_never_exits() {
        assert_eq!(linear_exit_time(0.5, 0.0, 0.0, 1.0), None);
        assert_eq!(linear_exit_time(1.0, -0.0, 0.0, 1.0), None);
    }
}
