//! Problem 2.4's random-angle rule without space: N velocities, pairs chosen with probability
//! proportional to |v₁ − v₂| (null-collision sampling, so equal numbers of attempts are equal times),
//! each collision a random reflection v₁' = v₂ cos θ + v₁ sin θ, v₂' = v₁ cos θ − v₂ sin θ. Prints the
//! time-weighted kurtosis ⟨v⁴⟩/⟨v²⟩² of the stationary state, to set beside the line of points of the
//! `hard-rods --points` study: both show whether the rule leads to a Maxwellian (kurtosis 3).
//!
//! `cargo run --release -p engine --example random_angle_mean_field -- [N] [ATTEMPTS]` (defaults
//! 20000 and 4·10⁸).
use rand::{RngExt, SeedableRng};

fn main() {
    let args: Vec<u64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("positive integers"))
        .collect();
    let n = *args.first().unwrap_or(&20_000) as usize;
    let attempts = *args.get(1).unwrap_or(&400_000_000);
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(3);
    // every speed equal at the start (kurtosis 1), T = 1. The rate bound of the null-collision
    // method: at T = 1, |v₁ − v₂| > 12 has a probability of order 10⁻¹⁷ per pair.
    let mut v: Vec<f64> = (0..n)
        .map(|k| if k % 2 == 0 { 1.0 } else { -1.0 })
        .collect();
    let bound = 12.0;
    let (mut m2, mut m4, mut samples) = (0.0, 0.0, 0u64);
    for attempt in 0..attempts {
        let (i, j) = (rng.random_range(0..n), rng.random_range(0..n));
        if i != j && rng.random::<f64>() * bound < (v[i] - v[j]).abs() {
            let (s, c) = (std::f64::consts::TAU * rng.random::<f64>()).sin_cos();
            (v[i], v[j]) = (v[j] * c + v[i] * s, v[i] * c - v[j] * s);
        }
        // after a quarter of the run, look every attempts/60 attempts
        if attempt > attempts / 4 && attempt % (attempts / 60).max(1) == 0 {
            for &x in &v {
                m2 += x * x;
                m4 += x * x * x * x;
            }
            samples += n as u64;
        }
    }
    let (m2, m4) = (m2 / samples as f64, m4 / samples as f64);
    println!(
        "N = {n}, {attempts} attempts: kurtosis {:.4} (Maxwell 3)",
        m4 / (m2 * m2)
    );
}
