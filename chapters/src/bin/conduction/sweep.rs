//! The sweeps of Figs 9–11 (the ratio against C_t*, ρ̄_A and N): their table, their merge from
//! partial runs, and their figures.
use super::*;

/// The columns of `sweep.csv`, one row per state.
pub(crate) const SWEEP_COLUMNS: [&str; 22] = [
    "n",
    "density",
    "fr",
    "ct",
    "ct_star",
    "ct_star_stderr",
    "fr_star",
    "fr_star_stderr",
    "dT_ratio",
    "dT_ratio_stderr",
    "k_sim",
    "k_sim_stderr",
    "k_theo",
    "k_theo_stderr",
    "k_ratio",
    "k_ratio_stderr",
    "k_ratio_bulk",
    "k_ratio_bulk_stderr",
    "collisions",
    "cpu_seconds",
    "flow_chi2",
    "flow_chi2_at_rest",
];

/// A state's row of `sweep.csv`.
pub(crate) fn sweep_row(o: &Outcome) -> Vec<f64> {
    let (kr, dtr, cts, frs) = (o.k_ratio(), o.dt_ratio(), o.ct_star(), o.fr_star());
    let (ks, kt, rb) = (
        o.get(|m| m.k_sim),
        o.get(|m| m.k_theo),
        o.get(|m| m.ratio_bulk),
    );
    vec![
        o.state.gas.n.get() as f64,
        o.state.gas.density.get(),
        o.state.fr,
        o.state.ct,
        cts.0,
        cts.1,
        frs.0,
        frs.1,
        dtr.0,
        dtr.1,
        ks.0,
        ks.1,
        kt.0,
        kt.1,
        kr.0,
        kr.1,
        rb.0,
        rb.1,
        o.collisions() as f64,
        o.seconds(),
        o.flow_chi2(),
        o.flow_chi2_at_rest(),
    ]
}

pub(crate) fn write_sweep(
    sweep: Sweep,
    outcomes: &[Outcome],
    args: &Args,
    driver: &Driver,
    plan0: Plan,
) -> RunResult {
    let dir = driver.out();
    let mut rows: Vec<Vec<f64>> = outcomes.iter().map(sweep_row).collect();
    let k_ratio = write_sweep_table(sweep, &mut rows, dir)?;
    let mut summary = driver.summary();
    inputs(&mut summary, args, &outcomes[0].state, plan0);
    summary.input("sweep", format!("{sweep:?}").to_lowercase());
    summary.input(
        "values",
        rows.iter()
            .map(|r| r[[3, 1, 0][sweep as usize]])
            .collect::<Vec<f64>>(),
    );
    let refs: Vec<&Outcome> = outcomes.iter().collect();
    run_facts(&mut summary, &refs);
    summary.result("k_ratio", k_ratio);
    driver.write_summary(&summary)?;
    println!(
        "conduction sweep over {}:",
        format!("{sweep:?}").to_lowercase()
    );
    for r in &rows {
        println!(
            "  N = {:5}  ρ̄_A = {:.2}  Fr = {:.3}  C_t = {:.2}: C_t* = {:.3}, ΔT*/ΔT = {:.4} ± {:.4}, k_sim/k_theo = {:.4} ± {:.4} (bulk {:.4} ± {:.4}), flow χ² = {:.2}{}  [{:.0} s]",
            r[0],
            r[1],
            r[2],
            r[3],
            r[4],
            r[8],
            r[9],
            r[14],
            r[15],
            r[16],
            r[17],
            r[20],
            if convects(r) { " (convects)" } else { "" },
            r[19]
        );
    }
    println!("wrote {}", dir.join("sweep.csv").display());
    Ok(())
}

/// Whether a state's mean flow shows convection: flow χ² above twice its value at rest.
pub(crate) fn convects(row: &[f64]) -> bool {
    row[20] > 2.0 * row[21]
}

/// `--merge` with `--sweep`: the table and chart of sweeps run apart (workflows/conduction-series).
pub(crate) fn merge(
    sweep: Sweep,
    dirs: &[PathBuf],
    out: &Path,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for dir in dirs {
        let refuse = |what: String| InputError::range("merge", dir.display(), what);
        let table = read_table(dir, "sweep.csv").unwrap_or_else(|| {
            Err(refuse(
                "a conduction sweep's folder, with a sweep.csv".into(),
            ))
        });
        for row in table? {
            if row.len() != SWEEP_COLUMNS.len() {
                return Err(Box::new(refuse(format!(
                    "a sweep.csv of {} columns",
                    SWEEP_COLUMNS.len()
                ))));
            }
            rows.push(row);
        }
    }
    let k_ratio = write_sweep_table(sweep, &mut rows, out)?;
    let mut summary = Summary::default();
    summary.input("sweep", format!("{sweep:?}").to_lowercase());
    summary.input("merged_states", rows.len());
    summary.input("merged_folders", dirs.len());
    summary.result("k_ratio", k_ratio);
    summary.run(
        "note",
        "merged from sweeps run apart; their costs are in their own summaries",
    );
    let path = summary.write(out)?;
    println!(
        "merged {} states from {} folders; wrote {} and sweep.csv",
        rows.len(),
        dirs.len(),
        path.display()
    );
    Ok(())
}

/// Writes `sweep.csv` (rows sorted along the sweep) and the sweep's chart into `dir`, and returns
/// the sweep's headline: the weighted mean ratio over the states without convection.
pub(crate) fn write_sweep_table(
    sweep: Sweep,
    rows: &mut [Vec<f64>],
    dir: &Path,
) -> Result<Headline, Box<dyn std::error::Error>> {
    let along = [3, 1, 0][sweep as usize];
    rows.sort_by(|a, b| a[along].total_cmp(&b[along]));
    write_csv(dir, "sweep.csv", &SWEEP_COLUMNS, rows)?;
    let (x, x_label, name) = match sweep {
        Sweep::Ct => (4, "C_t* = ΔT*/T*_b", "ratio_vs_ct"),
        Sweep::Density => (1, "ρ̄_A", "ratio_vs_density"),
        Sweep::N => (0, "N", "ratio_vs_n"),
    };
    // states whose mean flow shows convection are drawn apart and left out of the headline
    let convects: Vec<bool> = rows.iter().map(|r| convects(r)).collect();
    let pick = |conv: bool| {
        rows.iter()
            .zip(&convects)
            .filter(move |(_, c)| **c == conv)
            .map(|(r, _)| r)
    };
    let pts = |col: usize| pick(false).map(|r| (r[x], r[col])).collect::<Vec<_>>();
    let errs = |col: usize| Some(pick(false).map(|r| r[col]).collect::<Vec<_>>());
    let span = (
        rows.iter().map(|r| r[x]).fold(f64::INFINITY, f64::min),
        rows.iter().map(|r| r[x]).fold(f64::NEG_INFINITY, f64::max),
    );
    let mut series = vec![
        Series::data("k_sim/k_theo (ΔT*, eq 87/88)", pts(14), errs(15)),
        Series::data("bulk rows, no extrapolation", pts(16), errs(17)),
        Series::line("1 (Enskog)", vec![(span.0, 1.0), (span.1, 1.0)]),
    ];
    if convects.iter().any(|&c| c) {
        series.push(Series::data(
            "convecting (flow χ² > 2× at rest)",
            pick(true).map(|r| (r[x], r[14])).collect(),
            Some(pick(true).map(|r| r[15]).collect()),
        ));
    }
    if sweep != Sweep::Density {
        series.push(Series::line(
            "notes: 1.044 (N = 1521, ρ̄_A = 0.2)",
            vec![(span.0, 1.044), (span.1, 1.044)],
        ));
    } else {
        series.push(Series::data(
            "Mareschal & Krebs (ρ̄_A = 0.55, notes Fig. 10)",
            vec![(0.55, 0.93)],
            None,
        ));
    }
    let mut charts = vec![Chart {
        title: "Conductivity: simulation over Enskog".into(),
        x_label: x_label.into(),
        y_label: "k_sim/k_theo".into(),
        series,
    }];
    if sweep == Sweep::Ct {
        charts.push(Chart {
            title: "Conductivities (Fig. 9)".into(),
            x_label: x_label.into(),
            y_label: "k (k_B/σ √(k_BT_b/m))".into(),
            series: vec![
                Series::data("k_sim", pts(10), errs(11)),
                Series::data("k_theo", pts(12), errs(13)),
            ],
        });
    }
    let columns = charts.len();
    Panels { charts, columns }.write(dir, name)?;
    // the headline of a sweep: the mean ratio over its conducting points (weights 1/stderr²),
    // leaving out the states whose mean flow shows convection
    let (w, wx) =
        convects
            .iter()
            .zip(rows.iter())
            .filter(|(c, _)| !**c)
            .fold((0.0, 0.0), |a, (_, r)| {
                let w = 1.0 / (r[15] * r[15]);
                (a.0 + w, a.1 + w * r[14])
            });
    Ok(Headline::measured(
        (wx / w, (1.0 / w).sqrt()),
        Some(1.044),
        "k_sim/k_theo, weighted mean over the sweep's points without convection (flow χ² ≤ twice its value at rest); notes §4.4: 1.044 ± 0.004 at ρ̄_A = 0.2",
    ))
}
