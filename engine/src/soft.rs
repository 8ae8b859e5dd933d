//! Time-stepped molecular dynamics of steep soft disks: the method event-driven dynamics is compared
//! with (the `bench` binary). Unit disks interact through U(r) = ε[(σ/r)ⁿ − (σ/r_c)ⁿ] for r < r_c, with
//! r_c = 100^{1/n} σ (where U has fallen to ε/100), in a periodic box. They are integrated by velocity
//! Verlet with a cell list rebuilt at every step.
//!
//! As n → ∞ the soft disks become hard disks, but the force's stiffness grows like n: the time step
//! that keeps Verlet stable and accurate shrinks like 1/n, so the cost of approaching the hard-disk
//! limit grows without bound. Event-driven dynamics treats the hard core exactly at no such cost.

use crate::error::InputError;
use crate::vec2::Vec2;

/// The soft-disk system.
#[derive(Clone, Debug)]
pub struct SoftDisks {
    /// Positions, in [0, L)².
    pub r: Vec<Vec2>,
    /// Velocities.
    pub v: Vec<Vec2>,
    force: Vec<Vec2>,
    /// Box side.
    pub l: f64,
    /// Steepness n.
    pub n: i32,
    /// Energy scale ε (in units of k_B T₀).
    pub eps: f64,
    rc: f64,
    /// Σ r·F over pairs at the present positions (the virial).
    pub virial: f64,
    /// Potential energy at the present positions.
    pub potential: f64,
    /// Steps taken.
    pub steps: u64,
}

impl SoftDisks {
    /// Unit-mass disks of diameter 1 at positions `r` with velocities `v` in a periodic box of side
    /// `l`, with steepness `n` and energy scale `eps`.
    pub fn new(r: Vec<Vec2>, v: Vec<Vec2>, l: f64, n: i32, eps: f64) -> Result<Self, InputError> {
        if !(6..=1000).contains(&n) {
            return Err(InputError::range("steepness", n, "6 … 1000"));
        }
        let rc = 100f64.powf(1.0 / n as f64);
        if l < 3.0 * rc {
            return Err(InputError::range(
                "box side",
                l,
                format!("≥ 3 r_c = {}", 3.0 * rc),
            ));
        }
        let count = r.len();
        let mut s = SoftDisks {
            r,
            v,
            force: vec![Vec2::ZERO; count],
            l,
            n,
            eps,
            rc,
            virial: 0.0,
            potential: 0.0,
            steps: 0,
        };
        s.compute_forces();
        Ok(s)
    }

    /// Forces, potential energy and virial from the present positions, with a cell list.
    fn compute_forces(&mut self) {
        let m = (self.l / self.rc).floor() as usize;
        let side = self.l / m as f64;
        let mut head = vec![usize::MAX; m * m];
        let mut next = vec![usize::MAX; self.r.len()];
        for (i, p) in self.r.iter().enumerate() {
            let c = ((p.x / side) as usize).min(m - 1) + m * ((p.y / side) as usize).min(m - 1);
            next[i] = head[c];
            head[c] = i;
        }
        for f in &mut self.force {
            *f = Vec2::ZERO;
        }
        let (rc2, n, eps, l) = (self.rc * self.rc, self.n, self.eps, self.l);
        let shift = (1.0 / rc2).powi(n / 2) * if n % 2 == 0 { 1.0 } else { 1.0 / self.rc };
        let (mut virial, mut potential) = (0.0, 0.0);
        for cy in 0..m {
            for cx in 0..m {
                let mut i = head[cx + m * cy];
                while i != usize::MAX {
                    // half of the neighbourhood, so that each pair is seen once
                    for (dx, dy) in [(0i64, 0i64), (1, 0), (1, 1), (0, 1), (-1, 1)] {
                        let nx = (cx as i64 + dx).rem_euclid(m as i64) as usize;
                        let ny = (cy as i64 + dy).rem_euclid(m as i64) as usize;
                        let mut j = if (dx, dy) == (0, 0) {
                            next[i]
                        } else {
                            head[nx + m * ny]
                        };
                        while j != usize::MAX {
                            let mut d = self.r[i] - self.r[j];
                            d.x -= l * (d.x / l).round();
                            d.y -= l * (d.y / l).round();
                            let r2 = d.norm2();
                            if r2 < rc2 {
                                let inv = 1.0 / r2;
                                let sn =
                                    inv.powi(n / 2) * if n % 2 == 0 { 1.0 } else { inv.sqrt() };
                                potential += eps * (sn - shift);
                                // F = n ε σⁿ / r^{n+1} r̂ = n ε sⁿ / r² · d
                                let f = (n as f64 * eps * sn * inv) * d;
                                self.force[i] += f;
                                self.force[j] -= f;
                                virial += d.dot(f);
                            }
                            j = next[j];
                        }
                    }
                    i = next[i];
                }
            }
        }
        self.virial = virial;
        self.potential = potential;
    }

    /// One velocity-Verlet step of length `dt`.
    pub fn step(&mut self, dt: f64) {
        let l = self.l;
        for ((r, v), f) in self.r.iter_mut().zip(&mut self.v).zip(&self.force) {
            *v += (0.5 * dt) * *f;
            *r += dt * *v;
            r.x = r.x.rem_euclid(l);
            r.y = r.y.rem_euclid(l);
        }
        self.compute_forces();
        for (v, f) in self.v.iter_mut().zip(&self.force) {
            *v += (0.5 * dt) * *f;
        }
        self.steps += 1;
    }

    /// Kinetic energy.
    pub fn kinetic_energy(&self) -> f64 {
        0.5 * self.v.iter().map(|v| v.norm2()).sum::<f64>()
    }

    /// Kinetic plus potential energy.
    pub fn energy(&self) -> f64 {
        self.kinetic_energy() + self.potential
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_disks_repel_along_their_line_with_the_power_law_force() {
        let r = vec![Vec2::new(5.0, 5.0), Vec2::new(6.05, 5.0)];
        let s = SoftDisks::new(r, vec![Vec2::ZERO; 2], 10.0, 24, 1.0).unwrap();
        let expected = 24.0 / 1.05f64.powi(25);
        assert!((s.force[0].x + expected).abs() < 1e-12 && s.force[0].y == 0.0);
        assert!((s.force[1].x - expected).abs() < 1e-12);
        assert!((s.virial - 1.05 * expected).abs() < 1e-12);
    }

    /// Largest |E − E₀| over a head-on bounce of two disks, with step `dt`.
    fn bounce_error(dt: f64) -> f64 {
        let r = vec![Vec2::new(5.0, 5.0), Vec2::new(6.2, 5.0)];
        let v = vec![Vec2::new(0.5, 0.0), Vec2::new(-0.5, 0.0)];
        let mut s = SoftDisks::new(r, v, 10.0, 12, 1.0).unwrap();
        let e0 = s.energy();
        let mut worst: f64 = 0.0;
        for _ in 0..(2.0 / dt) as usize {
            s.step(dt);
            worst = worst.max((s.energy() - e0).abs());
        }
        worst / e0
    }

    #[test]
    fn the_energy_error_of_verlet_falls_with_the_step() {
        let (coarse, fine) = (bounce_error(1e-3), bounce_error(1e-4));
        assert!(fine < 1e-3 && coarse > 10.0 * fine, "{coarse:e} → {fine:e}");
    }
}
