//! The hydrostatic Navier–Stokes column of the notes' §4.4: a gas of hard disks at rest between a hot
//! floor and a cold ceiling, under gravity, conducting heat. With no flow the balance equations reduce
//! to
//!
//! - momentum: dp/dz = −n m g;
//! - energy: dq/dz = 0 with Fourier's law q = −k(ρ_A, T) dT/dz (eqs 85, 91), k from Enskog (eq 67);
//! - Henderson's equation of state p = n H(ρ_A) k_B T (eqs 3–4);
//!
//! with the temperatures T(0) and T(L_Z) given (the fluid-side values T*_b, T*_t, past the wall jumps)
//! and the number of disks per unit width ∫ n dz = N/L_X. The profiles follow by shooting: for a trial
//! floor pressure, the heat flux q is found that brings T from T(0) to T(L_Z) (T(L_Z) falls as q
//! grows); the floor pressure is then adjusted until the column holds its disks (the content grows
//! with the floor pressure). Both searches are bisections on monotone functions, and the ODEs are
//! integrated by classical fourth-order Runge–Kutta. Units σ = m = k_B = 1.

use crate::error::InputError;
use crate::theory::{enskog_conductivity, henderson_z, henderson_z_slope};
use std::f64::consts::PI;

/// The column to solve.
#[derive(Clone, Copy, Debug)]
pub struct Column {
    /// Height L_Z.
    pub height: f64,
    /// Acceleration of gravity (along −z), ≥ 0.
    pub g: f64,
    /// Disks per unit width, N/L_X.
    pub disks_per_width: f64,
    /// Temperature at z = 0 (the fluid's, T*_b).
    pub t_bottom: f64,
    /// Temperature at z = L_Z (T*_t).
    pub t_top: f64,
}

/// The solution on equally spaced heights from 0 to L_Z.
#[derive(Clone, Debug)]
pub struct Profiles {
    /// Heights.
    pub z: Vec<f64>,
    /// Area density ρ_A(z).
    pub rho_a: Vec<f64>,
    /// Temperature T(z).
    pub t: Vec<f64>,
    /// Pressure p(z).
    pub p: Vec<f64>,
    /// The uniform heat flux q (upwards).
    pub q: f64,
}

/// Area density of the hard-disk fluid at pressure `p` and temperature `t`: the root of
/// ρ_A H(ρ_A) = π p/(4T), found by Newton's method from `guess` (the left side grows monotonically).
fn area_density(p: f64, t: f64, guess: f64) -> f64 {
    let target = PI * p / (4.0 * t);
    let mut rho = guess.clamp(1e-12, 0.99);
    for _ in 0..100 {
        let f = rho * henderson_z(rho) - target;
        let df = henderson_z(rho) + rho * henderson_z_slope(rho);
        let next = (rho - f / df).clamp(0.5 * rho, 0.5 * (rho + 1.0));
        if (next - rho).abs() <= 1e-15 * rho {
            return next;
        }
        rho = next;
    }
    rho
}

impl Column {
    fn check(&self) -> Result<(), InputError> {
        let positive = [
            ("height", self.height),
            ("disks per width", self.disks_per_width),
            ("t_bottom", self.t_bottom),
            ("t_top", self.t_top),
        ];
        for (name, x) in positive {
            if !(x > 0.0 && x.is_finite()) {
                return Err(InputError::range(name, x, "> 0 (finite)"));
            }
        }
        if !(self.g >= 0.0 && self.g.is_finite()) {
            return Err(InputError::range("g", self.g, "g ≥ 0 (finite)"));
        }
        // the column must fit below close packing at its densest
        let mean = PI / 4.0 * self.disks_per_width / self.height;
        if mean >= 0.8 {
            return Err(InputError::range(
                "mean area density",
                mean,
                "< 0.8 (a fluid)",
            ));
        }
        Ok(())
    }

    /// Integrates from the floor with pressure `p0` and heat flux `q` over `steps` steps; returns the
    /// profiles, or `None` if the temperature falls to zero or the density to close packing.
    fn integrate(&self, p0: f64, q: f64, steps: usize) -> Option<Profiles> {
        let h = self.height / steps as f64;
        let mut rho = area_density(p0, self.t_bottom, 0.1);
        // d(T, p)/dz at (T, p), carrying the density as the next Newton guess
        let deriv = |t: f64, p: f64, rho: &mut f64| -> Option<(f64, f64)> {
            if !(t > 0.0 && p > 0.0) {
                return None;
            }
            *rho = area_density(p, t, *rho);
            if *rho > 0.9 {
                return None;
            }
            let n = 4.0 * *rho / PI;
            Some((-q / enskog_conductivity(*rho, t), -n * self.g))
        };
        let mut out = Profiles {
            z: Vec::with_capacity(steps + 1),
            rho_a: Vec::with_capacity(steps + 1),
            t: Vec::with_capacity(steps + 1),
            p: Vec::with_capacity(steps + 1),
            q,
        };
        let (mut t, mut p) = (self.t_bottom, p0);
        for k in 0..=steps {
            rho = area_density(p, t, rho);
            out.z.push(k as f64 * h);
            out.rho_a.push(rho);
            out.t.push(t);
            out.p.push(p);
            if k == steps {
                break;
            }
            let (a1, b1) = deriv(t, p, &mut rho)?;
            let (a2, b2) = deriv(t + 0.5 * h * a1, p + 0.5 * h * b1, &mut rho)?;
            let (a3, b3) = deriv(t + 0.5 * h * a2, p + 0.5 * h * b2, &mut rho)?;
            let (a4, b4) = deriv(t + h * a3, p + h * b3, &mut rho)?;
            t += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
            p += h / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4);
            if !(t > 0.0 && p > 0.0) {
                return None;
            }
        }
        Some(out)
    }

    /// For floor pressure `p0`, the profiles whose temperature reaches `t_top` at the ceiling.
    fn conducting(&self, p0: f64, steps: usize) -> Option<Profiles> {
        let top = |q: f64| self.integrate(p0, q, steps).map(|s| s.t[steps]);
        // bracket q: T(L_Z) falls as q grows (q < 0 when the ceiling is the hotter wall)
        let scale = enskog_conductivity(0.1, self.t_bottom.max(self.t_top)) / self.height;
        let (mut lo, mut hi) = (-scale, scale);
        let mut grow = 0;
        while top(lo).is_some_and(|t| t < self.t_top) {
            lo *= 2.0;
            grow += 1;
            if grow > 200 {
                return None;
            }
        }
        while top(hi).is_some_and(|t| t > self.t_top) {
            hi *= 2.0;
            grow += 1;
            if grow > 200 {
                return None;
            }
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            // a failed integration (T reached 0) means q is too large
            match top(mid) {
                Some(t) if t > self.t_top => lo = mid,
                _ => hi = mid,
            }
        }
        self.integrate(p0, 0.5 * (lo + hi), steps)
    }

    /// Disks per unit width held by profiles (trapezoidal rule).
    fn content(s: &Profiles) -> f64 {
        let h = s.z[1] - s.z[0];
        let n: Vec<f64> = s.rho_a.iter().map(|r| 4.0 * r / PI).collect();
        h * (n.iter().sum::<f64>() - 0.5 * (n[0] + n[n.len() - 1]))
    }

    /// Solves the column on `steps` + 1 equally spaced heights (`steps` ≥ 2).
    ///
    /// ```
    /// use engine::hydrostatics::Column;
    /// // no gravity, equal temperatures: a uniform gas at Henderson's pressure
    /// let c = Column { height: 50.0, g: 0.0, disks_per_width: 50.0 * 0.2 * 4.0 / std::f64::consts::PI,
    ///                  t_bottom: 1.0, t_top: 1.0 };
    /// let s = c.solve(100).unwrap();
    /// assert!(s.rho_a.iter().all(|r| (r - 0.2).abs() < 1e-9));
    /// assert!(s.q.abs() < 1e-9);
    /// ```
    pub fn solve(&self, steps: usize) -> Result<Profiles, InputError> {
        self.check()?;
        let steps = steps.max(2);
        let fail = || {
            InputError::Contradiction(
                "hydrostatics: no conducting column at rest holds these disks between these temperatures"
                    .into(),
            )
        };
        let held = |p0: f64| self.conducting(p0, steps).map(|s| Self::content(&s));
        let mean_t = 0.5 * (self.t_bottom + self.t_top);
        let n_mean = self.disks_per_width / self.height;
        let guess =
            n_mean * henderson_z(PI / 4.0 * n_mean) * mean_t + n_mean * self.g * 0.5 * self.height;
        let (mut lo, mut hi) = (0.5 * guess, 2.0 * guess);
        let mut grow = 0;
        // a column that cannot be integrated is one too dense somewhere: it counts as holding too much
        while held(lo).is_none_or(|m| m > self.disks_per_width) {
            lo *= 0.5;
            grow += 1;
            if grow > 100 {
                return Err(fail());
            }
        }
        while held(hi).is_some_and(|m| m < self.disks_per_width) {
            hi *= 1.5;
            grow += 1;
            if grow > 100 {
                return Err(fail());
            }
        }
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            match held(mid) {
                Some(m) if m < self.disks_per_width => lo = mid,
                _ => hi = mid,
            }
        }
        self.conducting(0.5 * (lo + hi), steps).ok_or_else(fail)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The conduction chapter's default column: N = 1521 at ρ̄_A = 0.2, Fr = 1.56, C_t = 0.5.
    fn column(fr: f64) -> Column {
        let l = (PI * 1521.0 / (4.0 * 0.2)).sqrt();
        Column {
            height: l,
            g: fr * 0.5 / l,
            disks_per_width: 1521.0 / l,
            t_bottom: 1.0,
            t_top: 0.5,
        }
    }

    #[test]
    fn the_solution_satisfies_the_balance_equations_and_holds_its_disks() {
        let c = column(1.56);
        let s = c.solve(2000).unwrap();
        assert!((Column::content(&s) / c.disks_per_width - 1.0).abs() < 1e-9);
        assert!((s.t[0] - 1.0).abs() < 1e-12 && (s.t[2000] - 0.5).abs() < 1e-9);
        let h = s.z[1] - s.z[0];
        for k in (1..2000).step_by(37) {
            let dt = (s.t[k + 1] - s.t[k - 1]) / (2.0 * h);
            let dp = (s.p[k + 1] - s.p[k - 1]) / (2.0 * h);
            let n = 4.0 * s.rho_a[k] / PI;
            // Fourier's law with Enskog's k carries the same q at every height, and the pressure
            // gradient holds up the weight; p is Henderson's
            assert!((-enskog_conductivity(s.rho_a[k], s.t[k]) * dt / s.q - 1.0).abs() < 1e-6);
            assert!((dp / (-n * c.g) - 1.0).abs() < 1e-6);
            assert!((s.p[k] / (n * henderson_z(s.rho_a[k]) * s.t[k]) - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn froude_number_near_henderson_keeps_the_density_nearly_flat() {
        // dp/dz = −ng with p = nHT and a uniform n needs T' = −g/H, so Fr = gL/ΔT ≈ H(ρ̄_A) (§4.3)
        let spread = |fr: f64| {
            let s = column(fr).solve(400).unwrap();
            let (lo, hi) = s
                .rho_a
                .iter()
                .fold((f64::INFINITY, 0.0f64), |a, &r| (a.0.min(r), a.1.max(r)));
            (hi - lo) / 0.2
        };
        let flat = spread(henderson_z(0.2));
        assert!(flat < 0.05, "{flat}");
        assert!(spread(0.0) > 3.0 * flat && spread(4.0) > 3.0 * flat);
    }

    #[test]
    fn an_overfull_column_is_an_error() {
        let mut c = column(1.0);
        c.disks_per_width *= 5.0;
        assert!(c.solve(100).is_err());
        c.disks_per_width = -1.0;
        assert!(c.solve(100).is_err());
    }
}
