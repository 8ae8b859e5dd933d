//! Closed forms the measurements are compared with (notes §1.2 eqs 3–5, §2.2 eqs 28–30, Table 4).
//!
//! Units: σ = m = k_B = 1 unless passed explicitly; ρ_A is the area density of eq 2.

use std::f64::consts::PI;

/// Henderson's equation of state for hard disks, H(ρ_A) = Z = pA/(N k_B T) = (1 + ρ_A²/8)/(1 − ρ_A)² (eq 4).
///
/// ```
/// assert!((engine::theory::henderson_z(0.5) - 4.125).abs() < 1e-12);
/// ```
pub fn henderson_z(rho: f64) -> f64 {
    (1.0 + rho * rho / 8.0) / ((1.0 - rho) * (1.0 - rho))
}

/// Enskog's collision factor χ = g(σ⁺) = (H − 1)/(2ρ_A) from Henderson's H (eq 5):
/// (1 − 7ρ_A/16)/(1 − ρ_A)².
///
/// ```
/// use engine::theory::{chi_henderson, henderson_z};
/// let rho = 0.3;
/// assert!((chi_henderson(rho) - (henderson_z(rho) - 1.0) / (2.0 * rho)).abs() < 1e-12);
/// ```
pub fn chi_henderson(rho: f64) -> f64 {
    (1.0 - 7.0 * rho / 16.0) / ((1.0 - rho) * (1.0 - rho))
}

/// Thermal velocity v_th = ⟨|c|⟩ = √(π k_B T/(2m)) in 2D (Table 4).
pub fn thermal_velocity(t: f64, m: f64) -> f64 {
    (PI * t / (2.0 * m)).sqrt()
}

/// Mean free path of hard disks, ℓ = 1/(2√2 χ n σ) = π σ/(8√2 χ ρ_A) (Table 4).
pub fn mean_free_path(rho: f64, chi: f64, sigma: f64) -> f64 {
    PI * sigma / (8.0 * 2f64.sqrt() * chi * rho)
}

/// Enskog collision frequency per particle ν = v_th/ℓ = 2 χ n σ √(π k_B T/m) (eqs 28–29, Table 4).
pub fn collision_frequency(rho: f64, chi: f64, sigma: f64, t: f64, m: f64) -> f64 {
    thermal_velocity(t, m) / mean_free_path(rho, chi, sigma)
}

/// The exact equilibrium relation between pressure and collision rate for hard disks:
/// Z − 1 = (√π/4) ν σ √(m/(k_B T)).
///
/// Derivation (book, hard-disks chapter): the virial is Σ σ|Δp| over collisions; at equilibrium the
/// normal relative speed u at contact has the flux-weighted density ∝ u exp(−m u²/(4 k_B T)), whose mean
/// is √(π k_B T/m); with |Δp| = m u and N ν τ/2 collisions in a time τ, Z − 1 = virial/(2 N k_B T τ)
/// gives the relation, independent of χ.
pub fn z_from_collision_frequency(nu: f64, sigma: f64, t: f64, m: f64) -> f64 {
    1.0 + 0.25 * PI.sqrt() * nu * sigma * (m / t).sqrt()
}

/// The 2D Maxwell speed density f(c) = (m c/(k_B T)) exp(−m c²/(2 k_B T)) (eq 25 times 2πc).
///
/// ```
/// // normalised: ∫ f dc = 1
/// let dc = 1e-3;
/// let s: f64 = (0..20_000).map(|k| engine::theory::maxwell_speed_pdf((k as f64 + 0.5) * dc, 1.0, 1.0) * dc).sum();
/// assert!((s - 1.0).abs() < 1e-6);
/// ```
pub fn maxwell_speed_pdf(c: f64, t: f64, m: f64) -> f64 {
    m * c / t * (-m * c * c / (2.0 * t)).exp()
}

/// Probability that a 2D Maxwellian speed lies in [a, b): exp(−m a²/2T) − exp(−m b²/2T).
pub fn maxwell_speed_bin(a: f64, b: f64, t: f64, m: f64) -> f64 {
    (-m * a * a / (2.0 * t)).exp() - (-m * b * b / (2.0 * t)).exp()
}
