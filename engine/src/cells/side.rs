//! The default side of the algorithm cells: the range in dense gases, and in dilute ones the side at
//! which a cost model of crossings against candidates is least.
use super::{Cells, SIDE_MARGIN};

/// What one cell crossing costs, in predictions of a candidate pair: the ratio of the two costs in
/// a least-squares fit of the time per collision to the crossings and candidates of the cell-side
/// rows of `bench --sweep` at ρ_A = 0.05, N = 10⁴ (the speed chapter's exercise 4 refits it).
const CROSSING_OVER_CANDIDATE: f64 = 5.6;

/// Below this multiple of the interaction range the cost model's optimum is too shallow to be worth
/// a different grid (at ρ_A = 0.16, where the optimum is 1.28 σ, square cells of 1.15 σ to 1.5 σ
/// measured within −2 % to +4 % of the capped grid of 2 σ × σ).
const DILUTE_FACTOR: f64 = 1.5;

/// Enskog's mean free path of disks of diameter `range` at area density `rho_a`,
/// ℓ = πσ/(8√2 χ ρ_A) with Henderson's χ = (1 − 7ρ_A/16)/(1 − ρ_A)² (Table 4, eq 5). The cost
/// model keeps its own copy of the formula so that the simulator does not depend on the continuum
/// theory beside it; a test holds the two to the same bits.
pub(super) fn free_path(rho_a: f64, range: f64) -> f64 {
    let chi = (1.0 - 7.0 * rho_a / 16.0) / ((1.0 - rho_a) * (1.0 - rho_a));
    std::f64::consts::PI * range / (8.0 * 2f64.sqrt() * chi * rho_a)
}

/// The cell side D that makes a collision cheapest in a gas of `number_density` disks per unit area, with
/// the interaction range `range` taken as their hard-disk diameter.
///
/// Per collision a disk crosses X = (8/π) ℓ/D cell sides (two free paths of Enskog's mean free path
/// ℓ, eq 29 and Table 4 with χ from eq 5, each crossing (4/π) ℓ/D sides on average), and the engine
/// predicts against 18 n D² + 3 X n D² candidates (both partners against nine cells, each crossing
/// against three new ones). With a crossing worth r candidates, the cost r X + 18 n D² + 3 X n D²
/// is least where 36 n D³ + 3 n X_ℓ D² = r X_ℓ, with X_ℓ = (8/π) ℓ.
pub(super) fn cost_model_side(number_density: f64, range: f64) -> f64 {
    let n = number_density;
    let rho_a = std::f64::consts::FRAC_PI_4 * n * range * range;
    let x_l = 8.0 / std::f64::consts::PI * free_path(rho_a, range);
    let r = CROSSING_OVER_CANDIDATE;
    let excess = |d: f64| 36.0 * n * d * d * d + 3.0 * n * x_l * d * d - r * x_l;
    // the left side grows with D: bisect between 0 and the root of its first term alone
    let (mut lo, mut hi) = (0.0, (r * x_l / (36.0 * n)).cbrt());
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        if excess(mid) > 0.0 {
            hi = mid
        } else {
            lo = mid
        }
    }
    hi
}

impl Cells {
    /// The default cell side for `n` disks in an `l[0] × l[1]` box with interaction range `range`.
    ///
    /// Cells of the range are the smallest the method allows (§1.3), and the fastest in dense
    /// gases. In a dilute gas they make a disk cross many cells per free path, and the side of the
    /// cost model (`cost_model_side`, above) is used instead where it is at least 1.5 times the range
    /// (ρ_A below about 0.13 for hard disks): 2.85 σ at ρ_A = 0.05 (at N = 10⁴, `bench --sweep`
    /// finds it faster than every other side it tries), 1.8 σ at 0.1. Along a periodic axis the side stays within a third
    /// of the box. Any side from the range up gives the same dynamics in kind; only the round-off,
    /// and the speed, differ.
    pub fn default_side(l: [f64; 2], periodic: [bool; 2], range: f64, n: usize) -> f64 {
        let area = l[0] * l[1];
        let number_density = n as f64 / area;
        if !(range > 0.0 && area > 0.0 && n > 0)
            || std::f64::consts::FRAC_PI_4 * number_density * range * range >= 1.0
        {
            return range;
        }
        let best = (0..2)
            .filter(|&a| periodic[a])
            .fold(cost_model_side(number_density, range), |d, a| {
                d.min(l[a] / (3.0 * (1.0 + 2.0 * SIDE_MARGIN)))
            });
        if best >= DILUTE_FACTOR * range {
            best
        } else {
            range
        }
    }
}
