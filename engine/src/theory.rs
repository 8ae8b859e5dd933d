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

/// dH/dρ_A of Henderson's equation of state (eq 4): (ρ_A/4)/(1 − ρ_A)² + 2(1 + ρ_A²/8)/(1 − ρ_A)³.
pub fn henderson_z_slope(rho: f64) -> f64 {
    let u = 1.0 - rho;
    0.25 * rho / (u * u) + 2.0 * (1.0 + rho * rho / 8.0) / (u * u * u)
}

/// Enskog's thermal conductivity of hard disks (eq 67, Gass 1971), in units σ = m = k_B = 1:
/// k = (2.058/χ) √(T/π) [1 + (3/2)(2ρ_Aχ) + 0.8718 (2ρ_Aχ)²], with χ from Henderson (eq 5), so that
/// 2ρ_Aχ = H − 1.
///
/// ```
/// use engine::theory::enskog_conductivity;
/// // the dilute limit: 2.058 √(T/π); and k ∝ √T at any density (eq 85)
/// assert!((enskog_conductivity(1e-12, 1.0) - 2.058 / std::f64::consts::PI.sqrt()).abs() < 1e-9);
/// assert!((enskog_conductivity(0.2, 4.0) - 2.0 * enskog_conductivity(0.2, 1.0)).abs() < 1e-12);
/// ```
pub fn enskog_conductivity(rho: f64, t: f64) -> f64 {
    let chi = chi_henderson(rho);
    let y = 2.0 * rho * chi;
    2.058 / chi * (t / PI).sqrt() * (1.0 + 1.5 * y + 0.8718 * y * y)
}

/// Heat capacity per disk at constant pressure of the hard-disk fluid with Henderson's equation of
/// state, in units of k_B: c_p = c_v + T (∂p/∂T)²_n / (n² (∂p/∂n)_T) = 1 + H²/(H + ρ_A H′), with
/// c_v = d/2 = 1 (hard disks store no potential energy). It is 2 in the dilute limit.
///
/// ```
/// use engine::theory::{henderson_z, isobaric_heat_capacity};
/// // c_p = (∂h/∂T)_p with the enthalpy per disk h = T + p/n = (1 + H)T, at fixed p = nHT
/// let density_at = |target: f64| {
///     // ρ_A H(ρ_A) = π p/(4T) = target, by bisection
///     let (mut lo, mut hi) = (0.0, 0.9);
///     for _ in 0..200 {
///         let mid = 0.5 * (lo + hi);
///         if mid * henderson_z(mid) < target { lo = mid } else { hi = mid }
///     }
///     0.5 * (lo + hi)
/// };
/// let (rho, dt) = (0.3, 1e-5);
/// let target = rho * henderson_z(rho); // at T = 1
/// let h = |t: f64| (1.0 + henderson_z(density_at(target / t))) * t;
/// let cp = (h(1.0 + dt) - h(1.0 - dt)) / (2.0 * dt);
/// assert!((cp - isobaric_heat_capacity(rho)).abs() < 1e-6);
/// assert!((isobaric_heat_capacity(1e-9) - 2.0).abs() < 1e-6);
/// ```
pub fn isobaric_heat_capacity(rho: f64) -> f64 {
    let h = henderson_z(rho);
    1.0 + h * h / (h + rho * henderson_z_slope(rho))
}

/// Thermal diffusivity κ = k/(n c_p) of the hard-disk fluid (σ = m = k_B = 1), n = 4ρ_A/π: the
/// diffusion constant of temperature when the pressure stays uniform, as it does in a column
/// whose sound crossing time is shorter than its heat diffusion time.
pub fn thermal_diffusivity(rho: f64, t: f64) -> f64 {
    let n = 4.0 * rho / PI;
    enskog_conductivity(rho, t) / (n * isobaric_heat_capacity(rho))
}
