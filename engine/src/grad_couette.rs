//! Grad's solution of plane Couette flow of a dilute gas of hard disks (notes §§6.2–6.4, eqs 97–117).
//!
//! The channel: walls at y = ±L/2 sliding along x with ±v₀, the flow v = (v_x(y), 0) stationary and
//! invariant along x. Momentum balance (eq 73) makes P_xy and P_yy uniform; Grad's balance equations
//! for the pressure tensor and the heat flux (eqs 81–82 with d = 2) then reduce to four equations for
//! the strain γ = τ v_x' (eq 98), T, q_x and q_y (eqs 99–102), with Grad's relaxation time τ (eq 83).
//! [`integrate`] solves them numerically; the rest of the module is the closed solution of §6.4 for a
//! uniform strain, which the tests hold against that integration.
//!
//! Units σ = m = k_B = 1. Tensors follow P_ij = flux along i of j-momentum (symmetric here). With the
//! upper wall moving along +x, v_x' > 0, γ > 0 and P_xy < 0: ξ = P_xy/P_yy ≈ −γ.
//!
//! Corrections to the draft, derived in the book's Couette chapter and tested below:
//! - eq 113 reads √(2K)|y| = T s + T_max arctan s, s = √((T_max − T)/T), not √K y;
//! - the conductivity of eq 116 is k₀ = +4τP_yy/m (a conductivity is positive), and Newton's law
//!   (eq 117) is P_xy = −η v_x';
//! - in eq 82 the term (2/(d+2)) ∂_k v_r v_r is (2/(d+2)) (∂_k v_r) q_r (it must be a flux).

use std::f64::consts::PI;

/// Grad's relaxation time for hard disks, τ = (1/(2σp)) √(mT/π) (eq 83 with d = 2); τp is the
/// dilute-gas viscosity η of eq 41.
pub fn relaxation_time(p: f64, t: f64) -> f64 {
    (t / PI).sqrt() / (2.0 * p)
}

/// Δ = 16 + 120γ² − 63γ⁴ (§6.4).
pub fn discriminant(gamma: f64) -> f64 {
    let g2 = gamma * gamma;
    16.0 + 120.0 * g2 - 63.0 * g2 * g2
}

/// The largest uniform strain with a solution: K > 0 needs γ² < 1/3 (eq 114).
pub const GAMMA_LIMIT: f64 = 0.577_350_269_189_625_8;

/// ξ = P_xy/P_yy at a uniform strain γ (eq 110), in the form free of cancellation at small γ:
/// (4 + 3γ² − √Δ)/(3(4 − 3γ²)γ) = −8γ/(4 + 3γ² + √Δ) ≈ −γ + (9/4)γ³.
///
/// ```
/// use engine::grad_couette::stress_ratio;
/// let g: f64 = 0.3;
/// let d = 16.0 + 120.0 * g * g - 63.0 * g.powi(4);
/// let printed = (4.0 + 3.0 * g * g - d.sqrt()) / (3.0 * (4.0 - 3.0 * g * g) * g);
/// assert!((stress_ratio(g) - printed).abs() < 1e-15);
/// assert!((stress_ratio(1e-3) + 1e-3 - 2.25e-9).abs() < 1e-14);
/// ```
pub fn stress_ratio(gamma: f64) -> f64 {
    -8.0 * gamma / (4.0 + 3.0 * gamma * gamma + discriminant(gamma).sqrt())
}

/// The uniform strain γ whose stress ratio (eq 110) is `xi` (the notes' γ* of §7(a)), or `None` when
/// |ξ| ≥ 2/(3√3), beyond which no uniform strain below [`GAMMA_LIMIT`] has it. ξ(γ) falls
/// monotonically from 0 to −2/(3√3) over 0 ≤ γ < 1/√3, and is odd.
pub fn strain_from_stress_ratio(xi: f64) -> Option<f64> {
    if !xi.is_finite() || xi.abs() >= -stress_ratio(GAMMA_LIMIT) {
        return None;
    }
    let target = xi.abs();
    Some(-xi.signum() * bisect(0.0, GAMMA_LIMIT, |g| -stress_ratio(g) < target))
}

/// The point in [lo, hi] where `below` turns from true to false, by bisection to the last bit.
fn bisect(mut lo: f64, mut hi: f64, below: impl Fn(f64) -> bool) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if below(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// q_x/(γ q_y) at a uniform strain (eq 111): −18(2 − γ²)/(4 − 3γ² + √Δ), → −9/2 as γ → 0. Heat
/// flows along the channel, where there is no temperature gradient.
pub fn heat_flux_ratio(gamma: f64) -> f64 {
    let g2 = gamma * gamma;
    -18.0 * (2.0 - g2) / (4.0 - 3.0 * g2 + discriminant(gamma).sqrt())
}

/// The hydrostatic pressure p = P_yy − (3/2)γ P_xy (eq 97), uniform when γ is.
pub fn pressure(gamma: f64, p_yy: f64) -> f64 {
    p_yy * (1.0 - 1.5 * gamma * stress_ratio(gamma))
}

/// The constant K of T T'' + T'²/2 + K = 0 (eqs 112, 114) at a uniform strain γ and P_yy:
/// K = (81γ⁴ − 264γ² + 16 + (15γ² + 4)√Δ)/(9γ⁴ − 24γ² + 16) · πσ²γ²P_yy²/2.
pub fn profile_constant(gamma: f64, p_yy: f64) -> f64 {
    let g2 = gamma * gamma;
    let d = discriminant(gamma).sqrt();
    (81.0 * g2 * g2 - 264.0 * g2 + 16.0 + (15.0 * g2 + 4.0) * d)
        / (9.0 * g2 * g2 - 24.0 * g2 + 16.0)
        * PI
        * g2
        * p_yy
        * p_yy
        / 2.0
}

/// The strain-dependent conductivity of the Fourier-like law q_y = −k_γ T' (eq 115) at temperature
/// `t`: k_γ = 4τP_yy (1 − ¾γξ)/(1 − 3γ²), with τ at the pressure of eq 97. At γ = 0 it is
/// k₀ = 4τp = (2/σ)√(T/π), the dilute-gas conductivity (eqs 116, 42 with d = 2).
///
/// ```
/// use engine::grad_couette::conductivity;
/// let k0 = conductivity(0.0, 0.02, 1.7);
/// assert!((k0 - 2.0 * (1.7 / std::f64::consts::PI).sqrt()).abs() < 1e-12);
/// ```
pub fn conductivity(gamma: f64, p_yy: f64, t: f64) -> f64 {
    let xi = stress_ratio(gamma);
    let tau = relaxation_time(pressure(gamma, p_yy), t);
    4.0 * tau * p_yy * (1.0 - 0.75 * gamma * xi) / (1.0 - 3.0 * gamma * gamma)
}

/// The temperature profile of a uniform strain: the solution of T T'' + T'²/2 + K = 0 (eq 112) with
/// T(0) = T_max and T'(0) = 0. Its first integral is T'² = 2K(T_max − T)/T, and a second integration
/// gives √(2K)|y| = T s + T_max arctan s with s = √((T_max − T)/T): eq 113 with √(2K) for the
/// draft's √K.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TemperatureProfile {
    /// Temperature in the middle of the channel.
    pub t_max: f64,
    /// K of eq 112 (> 0).
    pub k: f64,
}

impl TemperatureProfile {
    /// |y| at which the temperature has fallen to `t` (0 < t ≤ T_max), eq 113 corrected.
    pub fn distance(&self, t: f64) -> f64 {
        let s = ((self.t_max - t).max(0.0) / t).sqrt();
        (t * s + self.t_max * s.atan()) / (2.0 * self.k).sqrt()
    }

    /// T(y), inverting [`Self::distance`] by bisection (it falls monotonically with T).
    pub fn temperature(&self, y: f64) -> f64 {
        let y = y.abs();
        bisect(0.0, self.t_max, |t| self.distance(t) > y)
    }

    /// T'(y) = −sign(y) √(2K(T_max − T)/T).
    pub fn slope(&self, y: f64) -> f64 {
        let t = self.temperature(y);
        -y.signum() * (2.0 * self.k * (self.t_max - t).max(0.0) / t).sqrt()
    }

    /// The T_max that fits the profile to measured temperatures `(y, T, weight)` by weighted least
    /// squares, at fixed K (the notes' §7(b)): golden-section search over T_max between the
    /// hottest measured temperature and twice it.
    pub fn fit(k: f64, points: &[(f64, f64, f64)]) -> TemperatureProfile {
        let hottest = points.iter().map(|p| p.1).fold(0.0, f64::max);
        let cost = |t_max: f64| {
            let p = TemperatureProfile { t_max, k };
            points
                .iter()
                .map(|&(y, t, w)| w * (t - p.temperature(y)).powi(2))
                .sum::<f64>()
        };
        let r = 0.5 * (5f64.sqrt() - 1.0);
        let (mut a, mut b) = (0.5 * hottest, 2.0 * hottest);
        let (mut c, mut d) = (b - r * (b - a), a + r * (b - a));
        let (mut fc, mut fd) = (cost(c), cost(d));
        for _ in 0..100 {
            if b - a < 1e-12 * b {
                break;
            }
            if fc < fd {
                (b, d, fd) = (d, c, fc);
                c = b - r * (b - a);
                fc = cost(c);
            } else {
                (a, c, fc) = (c, d, fd);
                d = a + r * (b - a);
                fd = cost(d);
            }
        }
        TemperatureProfile {
            t_max: 0.5 * (a + b),
            k,
        }
    }
}

/// One point of a numerical solution of eqs 99–102.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChannelState {
    /// Height from the middle of the channel.
    pub y: f64,
    /// Strain γ = τ v_x'.
    pub gamma: f64,
    /// Temperature.
    pub t: f64,
    /// Heat flux along the channel.
    pub q_x: f64,
    /// Heat flux across the channel.
    pub q_y: f64,
}

/// d(γ, T, q_x, q_y)/dy from eqs 99–102 at uniform P_xy, P_yy, with τ of eq 83 at the pressure of
/// eq 97, solved for the derivatives:
/// - q_y' = −γP_xy/τ (102), q_x' = −2(P_xy + γP_yy)/τ (99),
/// - T' = −(q_x + 3γq_y)/(6τP_xy) (100),
/// - γ' = −(γq_x + q_y + τ(4P_yy + 3γP_xy)T')/(3τP_xyT) (101).
fn derivatives(s: [f64; 4], p_xy: f64, p_yy: f64) -> Option<[f64; 4]> {
    let [gamma, t, q_x, q_y] = s;
    let p = p_yy - 1.5 * gamma * p_xy;
    if !(t > 0.0 && p > 0.0) {
        return None;
    }
    let tau = relaxation_time(p, t);
    let dt = -(q_x + 3.0 * gamma * q_y) / (6.0 * tau * p_xy);
    let dgamma = -(gamma * q_x + q_y + tau * (4.0 * p_yy + 3.0 * gamma * p_xy) * dt)
        / (3.0 * tau * p_xy * t);
    Some([
        dgamma,
        dt,
        -2.0 * (p_xy + gamma * p_yy) / tau,
        -gamma * p_xy / tau,
    ])
}

/// Integrates eqs 99–102 from the middle of the channel, where the symmetry of the flow gives
/// q_x = q_y = 0 (eqs 104–105), hence T' = γ' = 0, with T = `t_max` and γ = `gamma0`, up to
/// `half_width` in `steps` classical Runge–Kutta steps. `None` if T or the pressure reaches zero.
/// Nothing in it assumes a uniform strain: with P_xy/P_yy = ξ(γ₀) of eq 110 the strain it returns
/// stays γ₀, and with any other ratio it does not. As an initial value problem the uniform solution
/// is unstable: any departure, round-off included, grows as exp(y/λ) ([`wall_layer_length`]), so
/// an integration is good to about 10⁻¹⁶ e^{y/λ}; the channel's solution is a boundary value problem.
pub fn integrate(
    p_xy: f64,
    p_yy: f64,
    gamma0: f64,
    t_max: f64,
    half_width: f64,
    steps: usize,
) -> Option<Vec<ChannelState>> {
    let h = half_width / steps as f64;
    let mut s = [gamma0, t_max, 0.0, 0.0];
    let mut out = Vec::with_capacity(steps + 1);
    for i in 0..=steps {
        out.push(ChannelState {
            y: i as f64 * h,
            gamma: s[0],
            t: s[1],
            q_x: s[2],
            q_y: s[3],
        });
        if i < steps {
            s = rk4_step(s, h, p_xy, p_yy)?;
        }
    }
    Some(out)
}

/// The length over which Grad's equations forget a disturbance of the uniform solution: a strain
/// that departs from γ at one height grows as exp(y/λ) on the way towards a wall, that is, read from
/// a wall inwards, every departure the wall forces decays over λ (the wall layer of Grad's theory).
/// Measured by integrating eqs 99–102 twice from the middle, with γ₀ and with γ₀(1 + 10⁻⁹), and
/// fitting the growth of their difference between 10⁻⁷ and 10⁻³ of γ₀. `None` where it does not
/// grow that far before the temperature fails.
pub fn wall_layer_length(gamma: f64, p_yy: f64, t_max: f64) -> Option<f64> {
    let p_xy = stress_ratio(gamma) * p_yy;
    // steps of 1/400 of the mean free time's flight, τ√T at the middle
    let h = relaxation_time(pressure(gamma, p_yy), t_max) * t_max.sqrt() / 400.0;
    let mut a = [gamma, t_max, 0.0, 0.0];
    let mut b = [gamma * (1.0 + 1e-9), t_max, 0.0, 0.0];
    let mut first: Option<(f64, f64)> = None;
    for i in 1..=400_000 {
        a = rk4_step(a, h, p_xy, p_yy)?;
        b = rk4_step(b, h, p_xy, p_yy)?;
        let d = ((b[0] - a[0]) / gamma).abs();
        let y = i as f64 * h;
        match first {
            None if d > 1e-7 => first = Some((y, d)),
            Some((y1, d1)) if d > 1e-3 => return Some((y - y1) / (d / d1).ln()),
            _ => {}
        }
    }
    None
}

fn rk4_step(s: [f64; 4], h: f64, p_xy: f64, p_yy: f64) -> Option<[f64; 4]> {
    let shift = |k: [f64; 4], f: f64| std::array::from_fn(|i| s[i] + f * k[i]);
    let k1 = derivatives(s, p_xy, p_yy)?;
    let k2 = derivatives(shift(k1, 0.5 * h), p_xy, p_yy)?;
    let k3 = derivatives(shift(k2, 0.5 * h), p_xy, p_yy)?;
    let k4 = derivatives(shift(k3, h), p_xy, p_yy)?;
    Some(std::array::from_fn(|i| {
        s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The N = 7680, v₀ = 1.4 channel of §7: ρ_A = 0.01, P_yy ≈ nT ≈ 0.0135, T_max ≈ 1.2.
    const P_YY: f64 = 0.0135;
    const T_MAX: f64 = 1.2;

    /// The integration from the middle at a uniform strain, as far as it stays good to about 10⁻⁹
    /// (20 wall-layer lengths) and the temperature above half its maximum.
    fn uniform(gamma: f64) -> Vec<ChannelState> {
        let lambda = wall_layer_length(gamma, P_YY, T_MAX).unwrap();
        let k = profile_constant(gamma, P_YY);
        let half_width =
            (20.0 * lambda).min(TemperatureProfile { t_max: T_MAX, k }.distance(0.5 * T_MAX));
        let steps = (half_width / (0.01 * lambda)).ceil() as usize;
        integrate(
            stress_ratio(gamma) * P_YY,
            P_YY,
            gamma,
            T_MAX,
            half_width,
            steps,
        )
        .unwrap()
    }

    #[test]
    fn departures_from_the_uniform_strain_grow_over_a_few_mean_free_paths() {
        let ell = std::f64::consts::PI / (8.0 * 2f64.sqrt() * 0.01); // ρ_A = 0.01
        for gamma in [0.01, 0.0669, 0.2, 0.4] {
            let lambda = wall_layer_length(gamma, P_YY, T_MAX).unwrap();
            println!("γ = {gamma}: λ = {lambda:.2} = {:.3} ℓ", lambda / ell);
            assert!(lambda > 0.0 && lambda < 3.0 * ell, "{gamma}: {lambda}");
        }
    }

    fn s_end(s: &[ChannelState]) -> f64 {
        s.last().unwrap().y
    }

    #[test]
    fn eq_110_is_the_condition_for_a_uniform_strain() {
        for gamma in [0.01, 0.0669, 0.2, 0.4, 0.55] {
            let s = uniform(gamma);
            let drift = s
                .iter()
                .map(|c| (c.gamma / gamma - 1.0).abs())
                .fold(0.0, f64::max);
            assert!(drift < 1e-9, "γ = {gamma}: drift {drift}");
            // the temperature has fallen by the end, so the test spans a real profile
            assert!(s.last().unwrap().t < (1.0 - 5e-4) * T_MAX);
        }
        // a stress ratio 1 % off eq 110 makes the strain vary across the channel
        let gamma = 0.2;
        let (half_width, steps) = (s_end(&uniform(gamma)), 4000);
        let off = integrate(
            1.01 * stress_ratio(gamma) * P_YY,
            P_YY,
            gamma,
            T_MAX,
            half_width,
            steps,
        );
        let drift = off
            .unwrap()
            .iter()
            .map(|c| (c.gamma / gamma - 1.0).abs())
            .fold(0.0, f64::max);
        assert!(drift > 1e-3, "{drift}");
    }

    #[test]
    fn eq_111_and_eq_115_give_the_integrated_heat_fluxes() {
        for gamma in [0.0669, 0.3, 0.5] {
            let s = uniform(gamma);
            let h = s[1].y - s[0].y;
            for k in (1..s.len() - 1).step_by(s.len() / 17) {
                let c = s[k];
                assert!((c.q_x / (gamma * c.q_y) / heat_flux_ratio(gamma) - 1.0).abs() < 1e-7);
                let dt = (s[k + 1].t - s[k - 1].t) / (2.0 * h);
                let fourier = -conductivity(gamma, P_YY, c.t) * dt;
                assert!(
                    (fourier / c.q_y - 1.0).abs() < 1e-6,
                    "γ = {gamma}, y = {}",
                    c.y
                );
            }
        }
    }

    #[test]
    fn the_temperature_obeys_eq_112_with_eq_114_and_the_corrected_eq_113() {
        for gamma in [0.0669, 0.3, 0.5] {
            let s = uniform(gamma);
            let h = s[1].y - s[0].y;
            let k = profile_constant(gamma, P_YY);
            let closed = TemperatureProfile { t_max: T_MAX, k };
            let printed = TemperatureProfile {
                t_max: T_MAX,
                k: k / 2.0,
            }; // √K y as in the draft: the profile of K/2
            let mut printed_error = 0.0f64;
            for i in (1..s.len() - 1).step_by(s.len() / 17) {
                let (tm, t, tp) = (s[i - 1].t, s[i].t, s[i + 1].t);
                let (d1, d2) = ((tp - tm) / (2.0 * h), (tp - 2.0 * t + tm) / (h * h));
                assert!(((t * d2 + 0.5 * d1 * d1) / -k - 1.0).abs() < 1e-5, "eq 112");
                assert!((closed.temperature(s[i].y) - t).abs() < 1e-9 * t, "eq 113");
                assert!((closed.slope(s[i].y) / d1 - 1.0).abs() < 1e-6);
                printed_error = printed_error.max((printed.temperature(s[i].y) - t).abs());
            }
            assert!(printed_error > 1e-3, "the draft's √K is not the solution");
        }
    }

    #[test]
    fn small_strains_give_newton_and_fourier() {
        // eq 117 with its sign: P_xy = −τp v_x' = −η v_x', and eq 116: k₀ = 4τp = (2/σ)√(T/π)
        let (gamma, p_yy, t) = (1e-4, 0.0135, 1.3);
        let xi = stress_ratio(gamma);
        assert!((xi / -gamma - 1.0).abs() < 1e-7);
        assert!((xi + gamma - 2.25 * gamma.powi(3)).abs() < 1e-15);
        assert!((heat_flux_ratio(gamma) + 4.5).abs() < 1e-7);
        let k0 = 2.0 * (t / PI).sqrt();
        assert!((conductivity(gamma, p_yy, t) / k0 - 1.0).abs() < 1e-7);
        // K → πσ²γ²P_yy² as γ → 0
        assert!((profile_constant(gamma, p_yy) / (PI * (gamma * p_yy).powi(2)) - 1.0).abs() < 1e-7);
    }

    #[test]
    fn the_strain_comes_back_from_its_stress_ratio() {
        for gamma in [-0.5, -0.0669, 1e-6, 0.0669, 0.3, 0.57] {
            let back = strain_from_stress_ratio(stress_ratio(gamma)).unwrap();
            assert!(
                (back - gamma).abs() < 1e-12 * (1.0 + gamma.abs()),
                "{gamma}: {back}"
            );
        }
        assert_eq!(strain_from_stress_ratio(-0.39), None);
        assert_eq!(strain_from_stress_ratio(f64::NAN), None);
        assert!(profile_constant(0.5, 1.0) > 0.0 && profile_constant(0.6, 1.0) < 0.0);
    }

    #[test]
    fn the_fit_finds_the_t_max_of_a_profile() {
        let truth = TemperatureProfile {
            t_max: 1.37,
            k: 2e-5,
        };
        let points: Vec<(f64, f64, f64)> = (-9..=9)
            .map(|i| {
                let y = 20.0 * i as f64;
                (y, truth.temperature(y), 1.0)
            })
            .collect();
        let fit = TemperatureProfile::fit(truth.k, &points);
        assert!((fit.t_max - 1.37).abs() < 1e-9, "{fit:?}");
    }
}
