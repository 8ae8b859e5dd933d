//! The sweep over v₀: its table, rebuilt from the runs' summaries, and the merge of partial runs.
use super::*;

/// The notes' v₀ series (§6.1).
pub(crate) const SWEEP: [f64; 10] = [0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0];

/// The columns of `sweep.csv`, one row per state.
pub(crate) const SWEEP_COLUMNS: [&str; 16] = [
    "n",
    "v0",
    "epsilon",
    "gamma_bulk",
    "gamma_bulk_stderr",
    "gamma_theory",
    "gamma_theory_stderr",
    "xi",
    "xi_stderr",
    "Pxy",
    "Pyy",
    "T_max",
    "T_middle",
    "collisions",
    "gamma_bulk_ideal",
    "gamma_bulk_ideal_stderr",
];

/// A state's row of `sweep.csv`.
pub(crate) fn sweep_row(a: &Analysis) -> Vec<f64> {
    vec![
        a.channel.n.get() as f64,
        a.channel.v0,
        a.channel.epsilon(),
        a.gamma_bulk.0,
        a.gamma_bulk.1,
        a.gamma_theory.0,
        a.gamma_theory.1,
        a.xi.0,
        a.xi.1,
        a.p_xy.0,
        a.p_yy.0,
        a.theory.map_or(f64::NAN, |p| p.t_max),
        a.t_middle(),
        a.stage.counters.collisions as f64,
        a.gamma_bulk_ideal.0,
        a.gamma_bulk_ideal.1,
    ]
}

/// The same row read back from the `summary.json` of a single run, as `--merge` does.
pub(crate) fn sweep_row_from_summary(s: &serde_json::Value) -> Option<Vec<f64>> {
    let r = &s["results"];
    let value = |k: &str| r[k]["value"].as_f64().unwrap_or(f64::NAN);
    let stderr = |k: &str| r[k]["stderr"].as_f64().unwrap_or(f64::NAN);
    let input = |k: &str| s["inputs"][k].as_f64();
    Some(vec![
        input("n")?,
        input("v0")?,
        input("epsilon")?,
        value("gamma_bulk"),
        stderr("gamma_bulk"),
        value("gamma_theory"),
        stderr("gamma_theory"),
        value("xi"),
        stderr("xi"),
        value("Pxy"),
        value("Pyy"),
        // the fit to the pooled profile is the reference of T_max
        r["T_max"]["reference"].as_f64().unwrap_or(f64::NAN),
        value("T_middle"),
        s["run"]["state_collisions"].as_f64()?,
        value("gamma_bulk_ideal"),
        stderr("gamma_bulk_ideal"),
    ])
}

/// The sweep's table, rows sorted by (N, v₀), and the chart of the non-linear stress law against
/// Newton's.
pub(crate) fn write_sweep(
    mut rows: Vec<Vec<f64>>,
    dir: &Path,
) -> Result<(), Box<dyn std::error::Error>> {
    rows.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    write_csv(dir, "sweep.csv", &SWEEP_COLUMNS, &rows)?;
    // ξ against Newton's −γ: the ratio −ξ/γ is 1 for Newton and falls as eq 110 says
    let top = 1.1 * rows.iter().map(|r| r[3]).fold(0.0, f64::max);
    let curve = (1..=200)
        .map(|i| top * i as f64 / 200.0)
        .filter(|&g| g < grad::GAMMA_LIMIT)
        .map(|g| (g, -grad::stress_ratio(g) / g))
        .collect();
    let mut series = vec![
        Series::line("eq 110 (Grad, uniform strain)", curve),
        Series::line("Newton: ξ = −γ (eq 117)", vec![(0.0, 1.0), (top, 1.0)]),
    ];
    let mut ns: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    ns.dedup();
    for n in ns {
        let of: Vec<&Vec<f64>> = rows.iter().filter(|r| r[0] == n).collect();
        for (label, g) in [("τ at the measured p", 3), ("τ at nT", 14)] {
            series.push(Series::data(
                format!("measured, N = {n}, {label}"),
                of.iter().map(|r| (r[g], -r[7] / r[g])).collect(),
                Some(of.iter().map(|r| r[8] / r[g]).collect()),
            ));
        }
    }
    Chart {
        title: "Stress ratio against Newton's law, v₀ = 0.25 … 128".into(),
        x_label: "bulk strain γ = τ v_x'".into(),
        y_label: "−ξ/γ = −P_xy/(γ P_yy)".into(),
        series,
    }
    .write(dir, "xi_vs_gamma")?;
    Ok(())
}

/// `--merge`: the sweep from the output folders of single runs (`--n N --v0 V --seed S`), as a
/// workflow on many machines produces them (workflows/couette-sweep), or of whole sweeps (a folder
/// with a `sweep.csv` contributes its rows), so that series at several N go into one table.
pub(crate) fn merge(dirs: &[PathBuf], out: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let mut rows: Vec<Vec<f64>> = Vec::new();
    for dir in dirs {
        if let Some(table) = read_table(dir, "sweep.csv") {
            rows.extend(table?);
            continue;
        }
        let s = read_summary(dir)?;
        rows.push(
            sweep_row_from_summary(&s)
                .ok_or_else(|| InputError::range("merge", dir.display(), "a couette summary"))?,
        );
    }
    let count = rows.len();
    write_sweep(rows, out)?;
    let mut summary = Summary::default();
    summary.input("merged_states", count);
    summary.input("merged_folders", dirs.len());
    summary.run(
        "note",
        "merged from single runs; their costs are in their own summaries",
    );
    let path = summary.write(out)?;
    println!(
        "merged {count} states from {} folders; wrote {} and sweep.csv, xi_vs_gamma.png",
        dirs.len(),
        path.display()
    );
    Ok(())
}
