//! What the blocks give: the row profiles, the strain γ, the stresses and heat fluxes, and their
//! comparison with Grad's solution (eqs 97–117).
use super::*;

// ANCHOR: measurements
/// Height of mesh row `k` from the middle of the channel (the notes' origin).
pub(crate) fn height(b: &Block, k: usize) -> f64 {
    b.grid.centre(1, k) - 0.5 * b.grid.size[1]
}

/// One block reduced to what the analysis reads, computed once: the fields of every mesh row, the
/// momentum flux through every horizontal mesh line, and the uniform stresses.
pub(crate) struct Rows {
    /// Fields of each row, averaged along x.
    pub(crate) fields: Vec<Fields>,
    /// Row height h.
    pub(crate) h: f64,
    /// Momentum flux (P_xy, P_yy) through the row's bounding lines: crossings and collisions
    /// (eq 11), averaged over the interior ones (a wall line carries no collisions).
    pub(crate) lines: Vec<Vec2>,
    /// P_xy and P_yy: the same flux averaged over every interior line.
    pub(crate) stress: Vec2,
}

impl Rows {
    pub(crate) fn new(b: &Block) -> Self {
        let m = b.grid.cells[1];
        let flux: Vec<Vec2> = (0..=m)
            .map(|k| b.line_flux(1, k).total_momentum())
            .collect();
        let lines = (0..m)
            .map(|k| {
                let (lo, hi) = (k.max(1), (k + 1).min(m - 1));
                let sum = flux[lo..=hi].iter().fold(Vec2::ZERO, |s, &f| s + f);
                (1.0 / (hi - lo + 1) as f64) * sum
            })
            .collect();
        let sum = flux[1..m].iter().fold(Vec2::ZERO, |s, &f| s + f);
        Rows {
            fields: (0..m).map(|k| b.row(k)).collect(),
            h: b.grid.h(1),
            lines,
            stress: (1.0 / (m - 1) as f64) * sum,
        }
    }

    /// d f/dy at row `k`: central differences of the rows, one-sided at the walls.
    pub(crate) fn derivative(&self, k: usize, f: fn(&Fields) -> f64) -> f64 {
        let (lo, hi) = (k.saturating_sub(1), (k + 1).min(self.fields.len() - 1));
        (f(&self.fields[hi]) - f(&self.fields[lo])) / (self.h * (hi - lo) as f64)
    }

    /// The strain γ = τ v_x' of row `k` (eq 98), with Grad's τ (eq 83) at the row's temperature and
    /// pressure `p` (the measured tr P/2, as the notes do, or Boltzmann's nT).
    pub(crate) fn strain(&self, k: usize, p: fn(&Fields) -> f64) -> f64 {
        let f = &self.fields[k];
        grad::relaxation_time(p(f), f.temperature) * self.derivative(k, |f| f.velocity.x)
    }

    /// q_y + P_xy v_x of row `k`: the total energy flux across the channel, zero in a stationary
    /// state by symmetry (the exact energy balance).
    pub(crate) fn energy_flux(&self, k: usize) -> f64 {
        let f = &self.fields[k];
        f.heat_flux().y + self.stress.x * f.velocity.x
    }

    /// γ* of §7(a): the uniform strain whose stress ratio (eq 110) is the measured P_xy/P_yy (NaN
    /// beyond the range of eq 110).
    pub(crate) fn strain_from_stresses(&self) -> f64 {
        grad::strain_from_stress_ratio(self.stress.x / self.stress.y).unwrap_or(f64::NAN)
    }
}

/// The ideal-gas pressure nT of a row, which Boltzmann's and Grad's theory assume.
pub(crate) fn ideal_pressure(f: &Fields) -> f64 {
    f.number_density * f.temperature
}
// ANCHOR_END: measurements

/// A measured profile: per mesh row, mean and block standard error.
pub(crate) type Profile = Vec<(f64, f64)>;

/// Mean and block standard error of `f` over the blocks.
pub(crate) fn over_rows(blocks: &[Rows], f: impl Fn(&Rows) -> f64) -> (f64, f64) {
    let values: Vec<f64> = blocks.iter().map(f).collect();
    let (m, e) = engine::stats::mean_stderr(&values);
    (m, e.unwrap_or(f64::NAN))
}

pub(crate) fn profile(blocks: &[Rows], f: impl Fn(&Rows, usize) -> f64) -> Profile {
    (0..blocks[0].fields.len())
        .map(|k| over_rows(blocks, |b| f(b, k)))
        .collect()
}

/// What a state measured and what Grad's theory says for it.
pub(crate) struct Analysis {
    pub(crate) channel: Channel,
    pub(crate) stage: Stage,
    pub(crate) y: Vec<f64>,
    pub(crate) gamma: Profile,
    pub(crate) t: Profile,
    pub(crate) dt: Profile,
    pub(crate) v_x: Profile,
    pub(crate) q_x: Profile,
    pub(crate) q_y: Profile,
    pub(crate) p: Profile,
    /// The exact energy balance q_y + P_xy v_x, zero at every height in a stationary state.
    pub(crate) energy_balance: Profile,
    /// Its mean over the bulk rows, over the largest bulk |q_y|.
    pub(crate) energy_balance_bulk: (f64, f64),
    pub(crate) p_xy_rows: Profile,
    pub(crate) p_yy_rows: Profile,
    pub(crate) p_xy: (f64, f64),
    pub(crate) p_yy: (f64, f64),
    pub(crate) xi: (f64, f64),
    pub(crate) gamma_theory: (f64, f64),
    pub(crate) gamma_bulk: (f64, f64),
    /// The same with τ at Boltzmann's pressure nT.
    pub(crate) gamma_bulk_ideal: (f64, f64),
    /// x-momentum the top wall gives the gas per unit time and length: −P_xy.
    pub(crate) traction: (f64, f64),
    /// T_max fitted with 1 … M/4 rows left out at each wall (§7(b)).
    pub(crate) t_max_fits: Vec<(usize, f64)>,
    /// The theory's profile (eq 113 corrected, T_max from the fit without the wall quarters).
    pub(crate) theory: Option<TemperatureProfile>,
    /// The same fit block by block: mean and standard error of T_max.
    pub(crate) t_max: Option<(f64, f64)>,
    /// The same fit with the draft's eq 113 (√K y).
    pub(crate) printed: Option<TemperatureProfile>,
    /// Grad's wall-layer length at γ* (engine::grad_couette::wall_layer_length).
    pub(crate) wall_layer: Option<f64>,
    /// Largest relative difference between eqs 99–102 integrated at γ*, T_max and the closed forms
    /// (T, q_x/γq_y, q_y) over the span the integration is good for.
    pub(crate) closed_form_deviation: Option<f64>,
}

/// Rows with `leave` rows left out at each wall, as (y, T, 1/stderr²) for the T_max fit, the
/// temperatures from `t` and the weights from the pooled errors `errors`.
pub(crate) fn fit_points(
    y: &[f64],
    t: &[f64],
    errors: &Profile,
    leave: usize,
) -> Vec<(f64, f64, f64)> {
    (leave..t.len() - leave)
        .map(|k| (y[k], t[k], 1.0 / errors[k].1.max(1e-12).powi(2)))
        .collect()
}

impl Analysis {
    pub(crate) fn new(channel: Channel, stage: Stage) -> Self {
        let blocks: Vec<Rows> = stage.blocks.iter().map(Rows::new).collect();
        let m = blocks[0].fields.len();
        let y: Vec<f64> = (0..m).map(|k| height(&stage.blocks[0], k)).collect();
        // the bulk: rows within the middle half of the channel, |y| < L/4, away from the walls
        let bulk: Vec<usize> = (0..m)
            .filter(|&k| y[k].abs() < 0.25 * channel.side())
            .collect();
        let row = |f: fn(&Fields) -> f64| profile(&blocks, move |b, k| f(&b.fields[k]));
        let bulk_strain = |p: fn(&Fields) -> f64| {
            over_rows(&blocks, |b| {
                bulk.iter().map(|&k| b.strain(k, p)).sum::<f64>() / bulk.len() as f64
            })
        };
        let p_xy = over_rows(&blocks, |b| b.stress.x);
        let p_yy = over_rows(&blocks, |b| b.stress.y);
        let gamma_theory = over_rows(&blocks, Rows::strain_from_stresses);
        let k = grad::profile_constant(gamma_theory.0, p_yy.0);
        let t = row(|f| f.temperature);
        let t_mean: Vec<f64> = t.iter().map(|x| x.0).collect();
        let fits: Vec<(usize, f64)> = (1..=m / 4)
            .map(|leave| {
                let fit = TemperatureProfile::fit(k, &fit_points(&y, &t_mean, &t, leave));
                (leave, fit.t_max)
            })
            .collect();
        let usable = k > 0.0 && gamma_theory.0.is_finite();
        let fit =
            |k: f64, t_rows: &[f64]| TemperatureProfile::fit(k, &fit_points(&y, t_rows, &t, m / 4));
        let theory = usable.then(|| fit(k, &t_mean));
        let printed = usable.then(|| fit(k / 2.0, &t_mean));
        let t_max = usable.then(|| {
            over_rows(&blocks, |b| {
                let t_block: Vec<f64> = b.fields.iter().map(|f| f.temperature).collect();
                fit(k, &t_block).t_max
            })
        });
        let wall_layer =
            theory.and_then(|p| grad::wall_layer_length(gamma_theory.0, p_yy.0, p.t_max));
        let closed_form_deviation = theory.zip(wall_layer).and_then(|(p, lambda)| {
            closed_form_deviation(
                gamma_theory.0,
                p_yy.0,
                p,
                (20.0 * lambda).min(0.5 * channel.side()),
            )
        });
        let q_scale = over_rows(&blocks, |b| {
            bulk.iter()
                .map(|&k| b.fields[k].heat_flux().y.abs())
                .fold(0.0, f64::max)
        })
        .0;
        let energy_balance_bulk = over_rows(&blocks, |b| {
            let sum: f64 = bulk.iter().map(|&k| b.energy_flux(k)).sum();
            sum / (bulk.len() as f64 * q_scale)
        });
        Analysis {
            channel,
            y,
            gamma: profile(&blocks, |b, k| b.strain(k, Fields::pressure)),
            dt: profile(&blocks, |b, k| b.derivative(k, |f| f.temperature)),
            v_x: row(|f| f.velocity.x),
            q_x: row(|f| f.heat_flux().x),
            q_y: row(|f| f.heat_flux().y),
            p: row(|f| f.pressure()),
            energy_balance: profile(&blocks, Rows::energy_flux),
            energy_balance_bulk,
            p_xy_rows: profile(&blocks, |b, k| b.lines[k].x),
            p_yy_rows: profile(&blocks, |b, k| b.lines[k].y),
            t,
            p_xy,
            p_yy,
            xi: over_rows(&blocks, |b| b.stress.x / b.stress.y),
            gamma_theory,
            gamma_bulk: bulk_strain(Fields::pressure),
            gamma_bulk_ideal: bulk_strain(ideal_pressure),
            traction: over(&stage.blocks, |b| b.wall_flux(engine::Side::Top).momentum.x),
            t_max_fits: fits,
            theory,
            t_max,
            printed,
            wall_layer,
            closed_form_deviation,
            stage,
        }
    }

    /// The temperature of the middle row(s).
    pub(crate) fn t_middle(&self) -> f64 {
        let m = self.t.len();
        0.5 * (self.t[(m - 1) / 2].0 + self.t[m / 2].0)
    }

    /// The theory's q_y (eq 115) at height y.
    pub(crate) fn q_y_theory(&self, p: &TemperatureProfile, y: f64) -> f64 {
        -grad::conductivity(self.gamma_theory.0, self.p_yy.0, p.temperature(y)) * p.slope(y)
    }

    /// A measured profile against y/L, with its error bars.
    pub(crate) fn measured(&self, label: &str, p: &Profile) -> Series {
        let l = self.channel.side();
        Series::data(
            label,
            self.y.iter().zip(p).map(|(y, v)| (y / l, v.0)).collect(),
            Some(p.iter().map(|v| v.1).collect()),
        )
    }

    /// A theory curve f(y) against y/L across the channel.
    pub(crate) fn across(&self, f: &dyn Fn(f64) -> f64) -> Vec<(f64, f64)> {
        let l = self.channel.side();
        (0..=200)
            .map(|i| {
                let y = -0.5 * l + l * i as f64 / 200.0;
                (y / l, f(y))
            })
            .collect()
    }

    /// The theory's q_x (eq 111 with eq 115) at height y.
    pub(crate) fn q_x_theory(&self, p: &TemperatureProfile, y: f64) -> f64 {
        let g = self.gamma_theory.0;
        grad::heat_flux_ratio(g) * g * self.q_y_theory(p, y)
    }
}

/// Integrates eqs 99–102 at the fitted state up to `span` and returns the largest relative
/// difference from the closed forms (eq 113 corrected for T, eq 111, eq 115).
pub(crate) fn closed_form_deviation(
    gamma: f64,
    p_yy: f64,
    profile: TemperatureProfile,
    span: f64,
) -> Option<f64> {
    let p_xy = grad::stress_ratio(gamma) * p_yy;
    let s = grad::integrate(p_xy, p_yy, gamma, profile.t_max, span, 4000)?;
    let worst = s[1..]
        .iter()
        .map(|c| {
            let t = (profile.temperature(c.y) / c.t - 1.0).abs();
            let ratio = (c.q_x / (gamma * c.q_y) / grad::heat_flux_ratio(gamma) - 1.0).abs();
            let q_y =
                -grad::conductivity(gamma, p_yy, profile.temperature(c.y)) * profile.slope(c.y);
            t.max(ratio).max((q_y / c.q_y - 1.0).abs())
        })
        .fold(0.0, f64::max);
    Some(worst)
}
