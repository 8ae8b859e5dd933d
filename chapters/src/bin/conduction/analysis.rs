//! What a run's blocks give: the wall temperatures from the bulk profile, the heat flux, k_sim and
//! k_theo (eqs 87–88), ΔT*/ΔT against eq 89, and the relaxation time.
use super::*;

/// Least-squares parabola through (z, T) evaluated at `at`.
pub(crate) fn parabola_at(points: &[(f64, f64)], at: [f64; 2]) -> [f64; 2] {
    // normal equations in the centred variable u = z − z̄ (well conditioned)
    let zbar = points.iter().map(|p| p.0).sum::<f64>() / points.len() as f64;
    let mut s = [0.0; 5];
    let mut b = [0.0; 3];
    for &(z, t) in points {
        let u = z - zbar;
        let mut p = 1.0;
        for (k, sk) in s.iter_mut().enumerate() {
            *sk += p;
            if k < 3 {
                b[k] += p * t;
            }
            p *= u;
        }
    }
    let m = [[s[0], s[1], s[2]], [s[1], s[2], s[3]], [s[2], s[3], s[4]]];
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(m);
    let coef: Vec<f64> = (0..3)
        .map(|k| {
            let mut mk = m;
            for (row, bk) in mk.iter_mut().zip(b) {
                row[k] = bk;
            }
            det(mk) / d
        })
        .collect();
    at.map(|z| {
        let u = z - zbar;
        coef[0] + coef[1] * u + coef[2] * u * u
    })
}

/// The conduction measurements of one block.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Measures {
    pub(crate) q_bulk: f64,
    pub(crate) q_bottom: f64,
    pub(crate) q_top: f64,
    pub(crate) t_star: [f64; 2],
    pub(crate) k_sim: f64,
    pub(crate) k_theo: f64,
    pub(crate) ratio_bulk: f64,
    pub(crate) hits: [f64; 2],
}

// ANCHOR: measures
pub(crate) fn measures(b: &Block) -> Measures {
    let grid = b.grid;
    let m = grid.cells[1];
    let l = grid.size[1];
    let rows: Vec<_> = (0..m).map(|k| b.row(k)).collect();
    let z = |k: usize| grid.centre(1, k);
    // the energy through every interior mesh line (kinetic + collisional), per unit time and length
    let q_bulk = (1..m)
        .map(|k| b.line_flux(1, k).total_energy())
        .sum::<f64>()
        / (m - 1) as f64;
    let bottom = b.wall_flux(Side::Bottom);
    let top = b.wall_flux(Side::Top);
    // the fluid's temperature at the walls: the bulk profile (all rows but the two at the walls)
    // extrapolated to z = 0 and z = L
    let bulk: Vec<(f64, f64)> = (1..m - 1).map(|k| (z(k), rows[k].temperature)).collect();
    let t_star = parabola_at(&bulk, [0.0, l]);
    let k_sim = q_bulk * l / (t_star[0] - t_star[1]);
    let resist: Vec<f64> = rows
        .iter()
        .map(|f| 1.0 / theory::enskog_conductivity(f.area_density, f.temperature))
        .collect();
    let k_theo = m as f64 / resist.iter().sum::<f64>();
    // Fourier's law between the first and last bulk rows, with no extrapolation: q ∫dz/k = ΔT
    let h = grid.h(1);
    let integral = h * (resist[1..m - 1].iter().sum::<f64>() - 0.5 * (resist[1] + resist[m - 2]));
    let ratio_bulk = q_bulk * integral / (rows[1].temperature - rows[m - 2].temperature);
    Measures {
        q_bulk,
        q_bottom: bottom.energy,
        q_top: -top.energy,
        t_star,
        k_sim,
        k_theo,
        ratio_bulk,
        hits: [bottom.hits, top.hits],
    }
}

// ANCHOR_END: measures

/// Mean and standard error over blocks of a quantity.
pub(crate) fn stat(ms: &[Measures], f: impl Fn(&Measures) -> f64) -> (f64, f64) {
    let v: Vec<f64> = ms.iter().map(f).collect();
    let (m, s) = mean_stderr(&v);
    (m, s.unwrap_or(f64::NAN))
}

/// Everything a state's runs measured.
pub(crate) struct Outcome {
    pub(crate) state: State,
    pub(crate) blocks: Vec<Block>,
    pub(crate) measures: Vec<Measures>,
    pub(crate) runs: Vec<Run>,
}

impl Outcome {
    pub(crate) fn new(state: State, runs: Vec<Run>) -> Self {
        let blocks: Vec<Block> = runs.iter().flat_map(|r| r.blocks.clone()).collect();
        let measures = blocks.iter().map(measures).collect();
        Outcome {
            state,
            blocks,
            measures,
            runs,
        }
    }
    pub(crate) fn get(&self, f: impl Fn(&Measures) -> f64) -> (f64, f64) {
        stat(&self.measures, f)
    }
    pub(crate) fn k_ratio(&self) -> (f64, f64) {
        self.get(|m| m.k_sim / m.k_theo)
    }
    pub(crate) fn dt_ratio(&self) -> (f64, f64) {
        let dt = self.state.delta_t();
        self.get(|m| (m.t_star[0] - m.t_star[1]) / dt)
    }
    pub(crate) fn ct_star(&self) -> (f64, f64) {
        self.get(|m| (m.t_star[0] - m.t_star[1]) / m.t_star[0])
    }
    pub(crate) fn fr_star(&self) -> (f64, f64) {
        let gl = self.state.g() * self.state.side();
        self.get(|m| gl / (m.t_star[0] - m.t_star[1]))
    }
    /// ΔT*/ΔT from the wall jumps (eq 89 as corrected in the book): a hit of a slip wall exchanges
    /// k_B(T_wall − T_in) on average (normal motion only, flux-weighted; a non-slip wall 3/2 of it),
    /// and the fluid at the wall, half arriving at T_in and half leaving at T_wall, is at
    /// T* ≈ (T_in + T_wall)/2; so T_b − T*_b = q/(2xΓ_b), T*_t − T_t = q/(2xΓ_t), and
    /// ΔT*/ΔT = 1/(1 + ε) with ε = (1/Γ_b + 1/Γ_t) k_sim/(2x k_B L), Γ the hits per unit time and
    /// length, x = 1 for slip walls and 3/2 for non-slip ones.
    pub(crate) fn dt_ratio_jumps(&self) -> (f64, f64) {
        let (l, x) = (self.state.side(), self.state.exchange_per_hit());
        self.get(|m| 1.0 / (1.0 + (1.0 / m.hits[0] + 1.0 / m.hits[1]) * m.k_sim / (2.0 * x * l)))
    }
    /// How far the mean flow stands out of the noise: per initial condition, the mean over cells of
    /// (v_x/s_x)² + (v_y/s_y)² over 2, with s the blocks' standard errors; ≈ 1 at rest, much larger
    /// with a convection roll. The mean over initial conditions (rolls of either sense do not cancel).
    pub(crate) fn flow_chi2(&self) -> f64 {
        let per_run = |blocks: &[Block]| {
            let [mx, my] = blocks[0].grid.cells;
            let mut sum = 0.0;
            for iy in 0..my {
                for ix in 0..mx {
                    for axis in 0..2 {
                        let (v, e) = over(blocks, |b| b.cell(ix, iy).velocity.get(axis));
                        sum += (v / e).powi(2);
                    }
                }
            }
            sum / (2 * mx * my) as f64
        };
        self.runs.iter().map(|r| per_run(&r.blocks)).sum::<f64>() / self.runs.len() as f64
    }
    /// What [`Self::flow_chi2`] is for a gas at rest: the mean of Student's t² with B − 1 degrees
    /// of freedom, (B − 1)/(B − 3), for B blocks per initial condition.
    pub(crate) fn flow_chi2_at_rest(&self) -> f64 {
        engine::stats::block_chi2_expected(self.runs[0].blocks.len(), 1).0
    }
    pub(crate) fn collisions(&self) -> u64 {
        self.runs.iter().map(|r| r.counters.collisions).sum()
    }
    pub(crate) fn seconds(&self) -> f64 {
        self.runs.iter().map(|r| r.seconds).sum()
    }
    /// The Navier–Stokes column between the measured fluid temperatures T*_b, T*_t, as row averages.
    /// The walls' own layers (a few σ thick) are outside hydrodynamics, so the column is given the
    /// disk content that makes it hold, in the bulk rows (all but the first and last), what the
    /// measured bulk rows hold (`bulk_content`, disks per unit width); a few rescalings of the total
    /// content converge on it.
    pub(crate) fn navier_stokes(
        &self,
        bulk_content: f64,
    ) -> Result<(Profiles, Vec<[f64; 3]>), InputError> {
        let m = self.blocks[0].grid.cells[1];
        let l = self.state.side();
        let h = l / m as f64;
        let (tb, _) = self.get(|m| m.t_star[0]);
        let (tt, _) = self.get(|m| m.t_star[1]);
        let per_row = 40;
        let mut column = Column {
            height: l,
            g: self.state.g(),
            disks_per_width: self.state.gas.n.get() as f64 / l,
            t_bottom: tb,
            t_top: tt,
        };
        let mut solution = column.solve(m * per_row)?;
        // row averages by the trapezoidal rule over each row's points
        let rows_of = |s: &Profiles| -> Vec<[f64; 3]> {
            (0..m)
                .map(|k| {
                    let pts = k * per_row..=(k + 1) * per_row;
                    let avg = |v: &[f64]| {
                        let sum: f64 = pts.clone().map(|i| v[i]).sum();
                        (sum - 0.5 * (v[k * per_row] + v[(k + 1) * per_row])) / per_row as f64
                    };
                    [avg(&s.rho_a), avg(&s.t), avg(&s.p)]
                })
                .collect()
        };
        for _ in 0..6 {
            let held: f64 = rows_of(&solution)[1..m - 1]
                .iter()
                .map(|r| 4.0 / PI * r[0] * h)
                .sum();
            column.disks_per_width *= bulk_content / held;
            solution = column.solve(m * per_row)?;
        }
        let rows = rows_of(&solution);
        Ok((solution, rows))
    }
}

/// Fits E(t) = E∞ + A e^{−rate·t} to the relaxation curve: E∞ is the mean of the last third; the rate
/// comes from a straight-line fit of ln|E − E∞| from t = 0.3 (past the fast modes) until the deviation
/// first falls below five times the scatter of the last third.
pub(crate) fn relaxation_time(curve: &[Vec<f64>]) -> Option<(f64, f64, f64)> {
    let tail = &curve[2 * curve.len() / 3..];
    let (e_inf, _) = mean_stderr(&tail.iter().map(|r| r[1]).collect::<Vec<_>>());
    let scatter =
        (tail.iter().map(|r| (r[1] - e_inf).powi(2)).sum::<f64>() / tail.len() as f64).sqrt();
    let pts: Vec<(f64, f64, f64)> = curve
        .iter()
        .filter(|r| r[0] >= 0.3)
        .take_while(|r| (r[1] - e_inf).abs() > 5.0 * scatter)
        .map(|r| (r[0], (r[1] - e_inf).abs().ln(), 1.0))
        .collect();
    if pts.len() < 5 {
        return None;
    }
    let line = line_fit(&pts);
    let sign = (curve[0][1] - e_inf).signum();
    Some((-line.slope, e_inf, sign * line.intercept.exp()))
}
