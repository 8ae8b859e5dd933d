//! The onset of convection (eq 96): ⟨C²⟩ against Ra, its linear fit above the noise floor, and
//! the onset on the notes' and on the Enskog–Henderson scales.
use super::*;

/// Weighted least squares of C² = b + a·max(0, Ra − Ra_c) over (Ra, C², error) points: for each
/// Ra_c on a fine grid, a and b are linear; the best Ra_c minimizes χ², and its error is half the
/// width of the interval where χ² stays within 1 of the minimum (χ² scaled to one per degree of
/// freedom when the errors undershoot the scatter).
pub(crate) fn onset_fit(points: &[(f64, f64, f64)]) -> (f64, f64, f64, f64) {
    let chi2 = |rc: f64| -> (f64, f64, f64) {
        let pts: Vec<(f64, f64, f64)> = points
            .iter()
            .map(|p| ((p.0 - rc).max(0.0), p.1, 1.0 / (p.2 * p.2).max(1e-12)))
            .collect();
        let line = line_fit(&pts);
        (line.chi2, line.slope, line.intercept)
    };
    let lo = points.iter().map(|p| p.0).fold(f64::INFINITY, f64::min);
    let hi = points.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max);
    let fits: Vec<(f64, (f64, f64, f64))> = (0..=2000)
        .map(|k| lo + (hi - lo) * k as f64 / 2000.0)
        .map(|rc| (rc, chi2(rc)))
        .collect();
    let (best, (c_min, a, b)) = fits
        .iter()
        .copied()
        .min_by(|x, y| x.1.0.total_cmp(&y.1.0))
        .expect("points");
    let scale = (c_min / (points.len() as f64 - 3.0).max(1.0)).max(1.0);
    let within: Vec<f64> = fits
        .iter()
        .filter(|f| (f.1.0 - c_min) / scale <= 1.0)
        .map(|f| f.0)
        .collect();
    let spread = 0.5 * (within.last().unwrap_or(&best) - within.first().unwrap_or(&best));
    (best, spread, a, b)
}

/// The Ra values of the onset sweep: the user's, or 300 … 1750 in steps of 50 (150 … 450 with
/// `--quick`, whose N = 400 cannot go higher).
pub(crate) fn onset_ras(args: &Args) -> Vec<f64> {
    if !args.ra.is_empty() {
        args.ra.clone()
    } else if args.common.quick {
        vec![150.0, 300.0, 450.0]
    } else {
        (0..30).map(|k| 300.0 + 50.0 * k as f64).collect()
    }
}

/// What one run gives the onset study: its Ra, ⟨C²⟩, rms(C), and whether C kept its sign.
#[derive(Clone, Copy, Debug)]
pub(crate) struct OnsetRun {
    pub(crate) ra: f64,
    pub(crate) c2: f64,
    pub(crate) rms: f64,
    pub(crate) convective: bool,
}

impl OnsetRun {
    pub(crate) fn of(r: &Run) -> Self {
        OnsetRun {
            ra: r.state.ra,
            c2: r.c2(),
            rms: r.rms(),
            convective: r.convective(),
        }
    }
}

pub(crate) fn onset(
    c: &Context,
    runs: &[Run],
    args: &Args,
    wall: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    let (base, ras) = (c.base, &c.ras);
    let (relax, collisions) = (c.plan.relax, c.plan.collisions);
    let points: Vec<OnsetRun> = runs.iter().map(OnsetRun::of).collect();
    let (per_ra, (rc, rc_err)) = onset_tables(&base, &points, &args.common.out)?;
    let ob = 8.0 * PI.powi(4);
    let mut summary = Summary::default();
    inputs(&mut summary, args, &base);
    summary.input("ra", ras.clone());
    summary.input("runs_per_ra", c.runs_per_ra);
    summary.input("relax_collisions", relax);
    summary.input("collisions_per_run", collisions);
    costs(&mut summary, runs);
    summary.run("wall_seconds", wall);
    onset_headlines(&mut summary, rc, rc_err);
    let path = summary.write(&args.common.out)?;
    println!(
        "convection onset at Fr = {}, N = {}, ρ_A = {}: {} runs, {} collisions in {:.0} s on {} threads",
        base.fr,
        base.gas.n,
        base.gas.density,
        runs.len(),
        runs.iter().map(Run::collisions).sum::<u64>(),
        wall,
        rayon::current_num_threads()
    );
    for r in &per_ra {
        println!(
            "  Ra = {:6.0}: ⟨C²⟩ = {:8.3} ± {:.3}, rms(C) = {:.3}, convective in {}/{}",
            r[0], r[1], r[2], r[3], r[5], r[6]
        );
    }
    println!(
        "  Ra_c = {rc:.0} ± {rc_err:.0} (notes eq 96: 712 ± 56; Oberbeck–Boussinesq 8π⁴ = {ob:.0})"
    );
    println!("wrote {} and onset.csv, onset.png", path.display());
    Ok(())
}

/// The onset's headline results.
pub(crate) fn onset_headlines(summary: &mut Summary, rc: f64, rc_err: f64) {
    summary.result(
        "Ra_c",
        headline(
            rc,
            Some(rc_err),
            Some(712.0),
            "weighted least squares of ⟨C²⟩ = b + a·max(0, Ra − Ra_c) over the Ra points (mean of the initial conditions, their standard error); error from Δχ² = 1; notes eq 96: 712 ± 56 (Fr = 1, N = 1600, ρ̄_A = 0.25)",
        ),
    );
    summary.result(
        "Ra_c_oberbeck_boussinesq",
        headline(
            8.0 * PI.powi(4),
            None,
            None,
            "8π⁴: one roll in a square box with stress-free walls",
        ),
    );
}

/// The onset's rows per Ra (Ra, ⟨C²⟩ and its error, rms(C) and its error, convective runs, runs)
/// and the fitted (Ra_c, error).
pub(crate) type OnsetTable = (Vec<Vec<f64>>, (f64, f64));

/// Writes onset.csv (per Ra: the mean over initial conditions of ⟨C²⟩ and rms(C), and how many
/// kept their sign), onset_runs.csv and the onset chart from the runs, in the order given (Ra by
/// Ra, initial conditions in seed order); returns the per-Ra rows and the fitted (Ra_c, error).
pub(crate) fn onset_tables(
    base: &State,
    runs: &[OnsetRun],
    dir: &Path,
) -> Result<OnsetTable, Box<dyn std::error::Error>> {
    let mut ras: Vec<f64> = runs.iter().map(|r| r.ra).collect();
    ras.dedup();
    let per_ra: Vec<Vec<f64>> = ras
        .iter()
        .map(|&ra| {
            let rs: Vec<&OnsetRun> = runs.iter().filter(|r| r.ra == ra).collect();
            let (c2, c2e) = mean_stderr(&rs.iter().map(|r| r.c2).collect::<Vec<_>>());
            let (rms, rmse) = mean_stderr(&rs.iter().map(|r| r.rms).collect::<Vec<_>>());
            let conv = rs.iter().filter(|r| r.convective).count();
            vec![
                ra,
                c2,
                c2e.unwrap_or(f64::NAN),
                rms,
                rmse.unwrap_or(f64::NAN),
                conv as f64,
                rs.len() as f64,
            ]
        })
        .collect();
    write_csv(
        dir,
        "onset.csv",
        &[
            "Ra",
            "C2",
            "C2_stderr",
            "rms_C",
            "rms_C_stderr",
            "convective_runs",
            "runs",
        ],
        &per_ra,
    )?;
    let runs_rows: Vec<Vec<f64>> = runs
        .iter()
        .map(|r| vec![r.ra, r.c2, r.rms, f64::from(u8::from(r.convective))])
        .collect();
    write_csv(
        dir,
        "onset_runs.csv",
        &["Ra", "C2", "rms_C", "convective"],
        &runs_rows,
    )?;
    let (rc, rc_err, a, b) = onset_fit(
        &per_ra
            .iter()
            .map(|r| (r[0], r[1], r[2]))
            .collect::<Vec<_>>(),
    );
    let runs_per_ra = per_ra.first().map_or(0.0, |r| r[6]);
    let ob = 8.0 * PI.powi(4);
    let hi = ras.iter().copied().fold(0.0, f64::max);
    let lo = ras.iter().copied().fold(f64::INFINITY, f64::min);
    Panels {
        charts: vec![
            Chart {
                title: format!(
                    "Onset at Fr = {}: ⟨C²⟩ against Ra (N = {}, ρ_A = {})",
                    base.fr, base.gas.n, base.gas.density
                ),
                x_label: "Ra (eq 95)".into(),
                y_label: "⟨C²⟩".into(),
                series: vec![
                    Series::data(
                        format!("mean of {runs_per_ra} initial conditions"),
                        per_ra.iter().map(|r| (r[0], r[1])).collect(),
                        Some(per_ra.iter().map(|r| r[2]).collect()),
                    ),
                    Series::line(
                        format!("fit: Ra_c = {rc:.0} ± {rc_err:.0}"),
                        [lo, rc, hi]
                            .iter()
                            .map(|&x| (x, b + a * (x - rc).max(0.0)))
                            .collect(),
                    ),
                    Series::line(
                        "Oberbeck–Boussinesq, stress-free: 8π⁴ = 779",
                        vec![
                            (ob, 0.0),
                            (ob, per_ra.iter().map(|r| r[1]).fold(0.0, f64::max)),
                        ],
                    ),
                ],
            },
            Chart {
                title: "Fluctuations of C, and runs that kept their sign".into(),
                x_label: "Ra".into(),
                y_label: "rms(C); fraction convective × max rms".into(),
                series: {
                    let top = per_ra.iter().map(|r| r[3]).fold(0.0, f64::max);
                    vec![
                        Series::data(
                            "rms(C)",
                            per_ra.iter().map(|r| (r[0], r[3])).collect(),
                            Some(per_ra.iter().map(|r| r[4]).collect()),
                        ),
                        Series::data(
                            "fraction of runs convective (scaled)",
                            per_ra.iter().map(|r| (r[0], top * r[5] / r[6])).collect(),
                            None,
                        ),
                    ]
                },
            },
        ],
        columns: 2,
    }
    .write(dir, "onset")?;
    Ok((per_ra, (rc, rc_err)))
}
