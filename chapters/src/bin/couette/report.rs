//! The report of one channel: the summary with its references, and Figs 13–16 with the other
//! profiles.
use super::*;

pub(crate) fn summarize(s: &mut Summary, a: &Analysis) {
    s.result(
        "gamma_theory",
        Headline::measured(
            a.gamma_theory,
            notes_gamma(&a.channel),
            "γ* from the measured P_xy/P_yy through eq 110 (§7(a)); reference: the notes' 0.0669 ± 0.0004 for N = 7680, v₀ = 1.4",
        ),
    );
    s.result(
        "gamma_bulk",
        Headline::measured(
            a.gamma_bulk,
            Some(a.gamma_theory.0),
            "γ = τ v_x' (eq 98) measured row by row and averaged over |y| < L/4; reference: γ* (eq 110)",
        ),
    );
    s.result(
        "gamma_bulk_ideal",
        Headline::measured(
            a.gamma_bulk_ideal,
            Some(a.gamma_theory.0),
            "as gamma_bulk, with τ (eq 83) at Boltzmann's pressure nT instead of the measured p; reference: γ*",
        ),
    );
    s.result(
        "xi",
        Headline::measured(
            a.xi,
            Some(grad::stress_ratio(a.gamma_bulk.0)),
            "P_xy/P_yy; reference: eq 110 at the measured bulk γ",
        ),
    );
    s.result(
        "xi_newton",
        Headline::measured(
            (-a.gamma_bulk.0, a.gamma_bulk.1),
            None,
            "Newton's linear law ξ = −γ (eq 117) at the measured bulk γ, for comparison with xi",
        ),
    );
    s.result(
        "Pxy",
        Headline::measured(
            a.p_xy,
            Some(-a.traction.0),
            "y-flux of x-momentum through the interior mesh lines (crossings + collisions); reference: minus the top wall's traction",
        ),
    );
    s.result(
        "Pyy",
        Headline::measured(
            a.p_yy,
            None,
            "y-flux of y-momentum through the interior mesh lines",
        ),
    );
    // rms relative departure of the interior rows from the mean, against the rms relative error
    // of a row: a spread no larger than the errors is uniform within them
    let spread = |rows: &Profile, mean: f64| {
        let interior = &rows[1..rows.len() - 1];
        let rms = |f: &dyn Fn(&(f64, f64)) -> f64| {
            (interior.iter().map(|r| f(r).powi(2)).sum::<f64>() / interior.len() as f64).sqrt()
        };
        (rms(&|r| r.0 / mean - 1.0), rms(&|r| r.1 / mean.abs()))
    };
    for (key, rows, mean, notes) in [
        ("Pxy_spread", &a.p_xy_rows, a.p_xy.0, "0.1 %"),
        ("Pyy_spread", &a.p_yy_rows, a.p_yy.0, "0.008 %"),
    ] {
        s.result(
            key,
            Headline::measured(
                spread(rows, mean),
                None,
                &format!(
                    "rms relative departure of the interior rows from the mean; stderr: the rms relative error of one row; the notes report about {notes} for N = 2539"
                ),
            ),
        );
    }
    if let (Some(p), Some(t_max)) = (a.theory, a.t_max) {
        s.result(
            "T_max",
            Headline::measured(
                t_max,
                Some(p.t_max),
                "T_max of eq 113 (corrected) fitted to T(y) over |y| < L/4, per block; reference: the fit to the pooled profile",
            ),
        );
        s.result(
            "K",
            Headline {
                value: p.k,
                stderr: None,
                reference: None,
                source: "eq 114 at γ* and P_yy".into(),
            },
        );
    }
    let m = a.t.len();
    s.result(
        "T_middle",
        Headline::measured(
            (a.t_middle(), 0.5 * (a.t[(m - 1) / 2].1 + a.t[m / 2].1)),
            a.theory.map(|p| p.t_max),
            "T of the middle row(s); reference: the fitted T_max",
        ),
    );
    if let Some(lambda) = a.wall_layer {
        s.result(
            "wall_layer_length",
            Headline {
                value: lambda,
                stderr: None,
                reference: Some(a.channel.mean_free_path()),
                source: "e-folding length of departures from the uniform strain in eqs 99–102 at γ*; reference: the mean free path".into(),
            },
        );
    }
    if let Some(d) = a.closed_form_deviation {
        s.result(
            "closed_form_deviation",
            Headline {
                value: d,
                stderr: None,
                reference: Some(0.0),
                source: "largest relative difference between eqs 99–102 integrated numerically and eqs 111, 113 (corrected), 115".into(),
            },
        );
    }
    s.result(
        "energy_balance",
        Headline::measured(
            a.energy_balance_bulk,
            Some(0.0),
            "mean of q_y + P_xy v_x over the bulk rows, over the largest bulk |q_y|: the exact energy balance makes it 0; block errors",
        ),
    );
}

/// Adds, for each of the `others` systems, its measured profile `pick` and its theory curve
/// `theory(system, T profile, y)`, against y/L.
pub(crate) fn overlay(
    series: &mut Vec<Series>,
    others: &[&Analysis],
    pick: fn(&Analysis) -> &Profile,
    theory: &dyn Fn(&Analysis, &TemperatureProfile, f64) -> f64,
) {
    for o in others {
        let c = o.channel;
        series.push(o.measured(&format!("measured, N = {}, v₀ = {:.3}", c.n, c.v0), pick(o)));
        if let Some(th) = o.theory {
            let curve = o.across(&|y| theory(o, &th, y));
            series.push(Series::line(format!("theory, N = {}", c.n), curve));
        }
    }
}

pub(crate) fn charts(
    a: &Analysis,
    others: &[&Analysis],
    dir: &Path,
) -> Result<(), Box<dyn std::error::Error>> {
    let c = &a.channel;
    let l = c.side();
    let title = |what: &str| format!("{what} (N = {}, ρ_A = {}, v₀ = {})", c.n, c.density, c.v0);
    let data = |label: &str, p: &Profile| a.measured(label, p);
    let across = |f: &dyn Fn(f64) -> f64| a.across(f);
    // Fig. 13: γ(y) against γ*
    let g = a.gamma_theory.0;
    Chart {
        title: title("Fig. 13: strain γ = τ v_x'"),
        x_label: "y/L".into(),
        y_label: "γ".into(),
        series: vec![
            data("measured, eq 98", &a.gamma),
            Series::line(
                format!("γ* = {g:.4} from P_xy/P_yy, eq 110"),
                vec![(-0.5, g), (0.5, g)],
            ),
            Series::line(
                format!("ε = {:.4}, eq 108", c.epsilon()),
                vec![(-0.5, c.epsilon()), (0.5, c.epsilon())],
            ),
        ],
    }
    .write(dir, "gamma")?;
    if let (Some(p), Some(pr)) = (a.theory, a.printed) {
        // Fig. 14: T' against eq 113, for every N at this v₀
        let mut series = vec![data(&format!("measured, N = {}", c.n), &a.dt)];
        series.push(Series::line(
            "eqs 112–114 (eq 113 corrected)",
            across(&|y| p.slope(y)),
        ));
        series.push(Series::line(
            "eq 113 as printed (√K y)",
            across(&|y| pr.slope(y)),
        ));
        overlay(&mut series, others, |o| &o.dt, &|_, p, y| p.slope(y));
        Chart {
            title: title("Fig. 14: temperature gradient T'"),
            x_label: "y/L".into(),
            y_label: "T' (k_BT₀/σ)".into(),
            series,
        }
        .write(dir, "temperature_gradient")?;
        Chart {
            title: title("Temperature"),
            x_label: "y/L".into(),
            y_label: "k_BT/k_BT₀".into(),
            series: vec![
                data("measured", &a.t),
                Series::line(
                    format!("eq 113 corrected, T_max = {:.4}", p.t_max),
                    across(&|y| p.temperature(y)),
                ),
                Series::line(
                    format!("eq 113 as printed, T_max = {:.4}", pr.t_max),
                    across(&|y| pr.temperature(y)),
                ),
            ],
        }
        .write(dir, "temperature")?;
        // Fig. 15: q_y against eq 115
        Chart {
            title: title("Fig. 15: heat flux across the channel q_y"),
            x_label: "y/L".into(),
            y_label: "q_y (k_BT₀ √(k_BT₀/m)/σ)".into(),
            series: vec![
                data("measured", &a.q_y),
                Series::line("eq 115", across(&|y| a.q_y_theory(&p, y))),
                Series::line(
                    "−P_xy v_x (exact energy balance)",
                    a.y.iter()
                        .zip(&a.v_x)
                        .map(|(y, v)| (y / l, -a.p_xy.0 * v.0))
                        .collect(),
                ),
            ],
        }
        .write(dir, "heat_flux_y")?;
        // Fig. 16: q_x against eq 111
        let mut series = vec![
            data(&format!("measured, N = {}", c.n), &a.q_x),
            Series::line("eq 111 with eq 115", across(&|y| a.q_x_theory(&p, y))),
        ];
        overlay(&mut series, others, |o| &o.q_x, &|o, p, y| {
            o.q_x_theory(p, y)
        });
        Chart {
            title: title("Fig. 16: heat flux along the channel q_x"),
            x_label: "y/L".into(),
            y_label: "q_x (k_BT₀ √(k_BT₀/m)/σ)".into(),
            series,
        }
        .write(dir, "heat_flux_x")?;
    }
    let p97 = grad::pressure(g, a.p_yy.0);
    Chart {
        title: title("Pressure and the uniform stresses"),
        x_label: "y/L".into(),
        y_label: "pressure (k_BT₀/σ²)".into(),
        series: vec![
            data("p = tr P/2", &a.p),
            Series::line(
                format!("eq 97 at γ*: {p97:.6}"),
                vec![(-0.5, p97), (0.5, p97)],
            ),
            data(
                "eq 97 with the local γ(y)",
                &a.gamma
                    .iter()
                    .map(|gm| {
                        (
                            a.p_yy.0 - 1.5 * gm.0 * a.p_xy.0,
                            1.5 * gm.1 * a.p_xy.0.abs(),
                        )
                    })
                    .collect(),
            ),
            data("P_yy", &a.p_yy_rows),
        ],
    }
    .write(dir, "pressure")?;
    Chart {
        title: title("Flow velocity"),
        x_label: "y/L".into(),
        y_label: "v_x (√(k_BT₀/m))".into(),
        series: vec![
            data("measured", &a.v_x),
            Series::line("walls ±v₀", vec![(-0.5, -c.v0), (0.5, c.v0)]),
        ],
    }
    .write(dir, "velocity")?;
    Ok(())
}

pub(crate) fn write_state(
    a: &Analysis,
    others: &[&Analysis],
    dir: &Path,
) -> Result<(), Box<dyn std::error::Error>> {
    let m = a.y.len();
    let theory = |k: usize| -> [f64; 4] {
        a.theory.map_or([f64::NAN; 4], |p| {
            let y = a.y[k];
            let qy = a.q_y_theory(&p, y);
            [p.temperature(y), p.slope(y), qy, a.q_x_theory(&p, y)]
        })
    };
    let rows: Vec<Vec<f64>> = (0..m)
        .map(|k| {
            let th = theory(k);
            let mut r = vec![a.y[k]];
            for p in [&a.gamma, &a.t, &a.v_x, &a.q_x, &a.q_y, &a.p] {
                r.push(p[k].0);
            }
            for p in [&a.gamma, &a.t, &a.v_x, &a.q_x, &a.q_y, &a.p, &a.dt] {
                r.push(p[k].1);
            }
            r.push(a.dt[k].0);
            r.extend(th);
            r.push(a.p_xy_rows[k].0);
            r.push(a.p_yy_rows[k].0);
            r.push(a.energy_balance[k].0);
            r.push(a.energy_balance[k].1);
            r
        })
        .collect();
    write_csv(
        dir,
        "profiles.csv",
        &[
            "y",
            "gamma",
            "T",
            "v_x",
            "q_x",
            "q_y",
            "p",
            "gamma_stderr",
            "T_stderr",
            "v_x_stderr",
            "q_x_stderr",
            "q_y_stderr",
            "p_stderr",
            "dT_stderr",
            "dT",
            "T_theory",
            "dT_theory",
            "q_y_theory",
            "q_x_theory",
            "P_xy",
            "P_yy",
            "energy_balance",
            "energy_balance_stderr",
        ],
        &rows,
    )?;
    write_csv(
        dir,
        "t_max_fits.csv",
        &["rows_left_out", "T_max"],
        &a.t_max_fits
            .iter()
            .map(|&(k, t)| vec![k as f64, t])
            .collect::<Vec<_>>(),
    )?;
    write_profile(dir, "rows.csv", 1, &a.stage.blocks)?;
    charts(a, others, dir)
}
