//! The (Ra, Fr) map: a run per point, the table of kinds of flow, and the merge of partial runs.
use super::*;

/// The Ra values of the Fig. 12 runs: a convective and a marginal case. The notes' pair is 1200 and
/// 810 on their Ra scale; on ours (J from Enskog and Henderson) the onset sweep puts Ra_c at about
/// 1230, so the pair is 1700 (three initial conditions out of three keep their sign) and 1250 (one of
/// three). With `--quick` (N = 400, which cannot reach them), two below that system's largest Ra.
pub(crate) fn default_ras(args: &Args) -> Vec<f64> {
    if args.common.quick {
        vec![550.0, 350.0]
    } else {
        vec![1700.0, 1250.0]
    }
}

/// The (Ra, Fr) plane: each state convective (every initial condition kept the sign of C), marginal
/// (some did) or not (none did), with the line beyond which T_t would fall below 0.05 T_b.
pub(crate) fn map(
    c: &Context,
    runs: &[Run],
    args: &Args,
    wall: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    let rows: Vec<Vec<f64>> = c
        .states()
        .iter()
        .map(|s| {
            let rs: Vec<&Run> = runs
                .iter()
                .filter(|r| r.state.ra == s.ra && r.state.fr == s.fr)
                .collect();
            let kept = rs.iter().filter(|r| r.convective()).count();
            let c2 = rs.iter().map(|r| r.c2()).sum::<f64>() / rs.len() as f64;
            vec![s.ra, s.fr, kept as f64, rs.len() as f64, c2]
        })
        .collect();
    write_map(&c.base, &rows, &args.common.out)?;
    let mut summary = Summary::default();
    inputs(&mut summary, args, &c.base);
    summary.input("ra", c.ras.clone());
    summary.input("fr", c.frs.clone());
    summary.input("runs_per_point", c.runs_per_ra);
    costs(&mut summary, runs);
    summary.run("wall_seconds", wall);
    let path = summary.write(&args.common.out)?;
    println!(
        "convection map, N = {}, ρ_A = {}: {} states in {wall:.0} s",
        c.base.gas.n,
        c.base.gas.density,
        rows.len()
    );
    for r in &rows {
        println!(
            "  Ra = {:5.0}, Fr = {:.1}: ⟨C²⟩ = {:7.1}, convective in {}/{}",
            r[0], r[1], r[4], r[2], r[3]
        );
    }
    println!("wrote {} and map.csv, map.png", path.display());
    Ok(())
}

/// Writes `map.csv` and `map.png` from rows (Ra, Fr, runs that kept the sign of C, runs, ⟨C²⟩).
pub(crate) fn write_map(
    base: &State,
    rows: &[Vec<f64>],
    dir: &Path,
) -> Result<(), Box<dyn std::error::Error>> {
    write_csv(
        dir,
        "map.csv",
        &["Ra", "Fr", "convective_runs", "runs", "C2"],
        rows,
    )?;
    let class = |r: &Vec<f64>| {
        if r[2] == r[3] {
            0
        } else if r[2] > 0.0 {
            1
        } else {
            2
        }
    };
    let pick = |k: usize| {
        rows.iter()
            .filter(|r| class(r) == k)
            .map(|r| (r[0], r[1]))
            .collect()
    };
    let fr_max = rows.iter().map(|r| r[1]).fold(0.0, f64::max);
    let fr_min = rows.iter().map(|r| r[1]).fold(f64::INFINITY, f64::min);
    // Ra reachable with T_t ≥ 0.05 T_b: Ra < N Fr J (0.95/0.525)²
    let reach = |fr: f64| {
        base.gas.n.get() as f64 * fr * j_factor(base.gas.density.get()) * (0.95f64 / 0.525).powi(2)
    };
    Chart {
        title: format!(
            "Convection in the (Ra, Fr) plane, N = {}, ρ_A = {}",
            base.gas.n, base.gas.density
        ),
        x_label: "Ra (eq 95)".into(),
        y_label: "Fr (eq 94)".into(),
        series: vec![
            Series::data("convective (C kept its sign in every run)", pick(0), None),
            Series::data("marginal (in some runs)", pick(1), None),
            Series::data("not convective", pick(2), None),
            Series::line(
                "reach of the box (T_t = 0.05 T_b)",
                vec![(reach(fr_min), fr_min), (reach(fr_max), fr_max)],
            ),
        ],
    }
    .write(dir, "map")
}

/// `--merge`: the (Ra, Fr) map from the output folders of single runs (`--ra X --fr Y --seed S`),
/// as a workflow on many machines produces them (workflows/convection-map); with `--onset`, the
/// onset study at one Fr from such runs instead (its tables and Ra_c fit).
pub(crate) fn merge(dirs: &[PathBuf], args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    let mut points: Vec<(f64, f64, bool, f64)> = Vec::new();
    // (seed, run) for the onset
    let mut onset_runs: Vec<(u64, OnsetRun)> = Vec::new();
    let mut base: Option<State> = None;
    for dir in dirs {
        let s = exit_on_input_error(read_summary(dir));
        let num = |v: &serde_json::Value, what: &str| {
            exit_on_input_error(v.as_f64().ok_or_else(|| {
                InputError::range(
                    "merge",
                    dir.display(),
                    format!("a convection summary with {what}"),
                )
            }))
        };
        let inputs = &s["inputs"];
        let state = State {
            gas: Gas {
                n: DiskCount::new(num(&inputs["n"], "inputs.n") as usize)?,
                density: AreaDensity::new(num(&inputs["density"], "inputs.density"))?,
            },
            fr: num(&inputs["fr"], "inputs.fr"),
            ra: 0.0,
            sides: match inputs["sides"].as_str() {
                Some("thermal") => Sides::Thermal,
                _ => Sides::Specular,
            },
        };
        if base.is_some_and(|b| b.gas != state.gas || b.sides != state.sides) {
            exit_on_input_error::<(), _>(Err(InputError::Contradiction(format!(
                "merge: {} has another N, ρ_A or side walls than the first folder",
                dir.display()
            ))));
        }
        base.get_or_insert(state);
        for ra in inputs["ra"].as_array().cloned().unwrap_or_default() {
            let ra = num(&ra, "inputs.ra");
            let kept = num(
                &s["results"][format!("kept_sign_ra{ra}")]["value"],
                "kept_sign",
            ) > 0.5;
            let c2 = num(&s["results"][format!("c2_ra{ra}")]["value"], "c2");
            points.push((ra, state.fr, kept, c2));
            if args.onset {
                let rms = num(&s["results"][format!("rms_ra{ra}")]["value"], "rms");
                let seed = num(&inputs["seed"], "inputs.seed") as u64;
                let run = OnsetRun {
                    ra,
                    c2,
                    rms,
                    convective: kept,
                };
                onset_runs.push((seed, run));
            }
        }
    }
    let base = exit_on_input_error(
        base.ok_or_else(|| InputError::range("merge", 0, "at least one folder")),
    );
    if args.onset {
        if points.iter().any(|p| p.1 != base.fr) {
            exit_on_input_error::<(), _>(Err(InputError::Contradiction(
                "merge --onset: the folders hold more than one Fr".into(),
            )));
        }
        // Ra by Ra, initial conditions in seed order, as the one-process onset runs them
        onset_runs.sort_by(|a, b| a.1.ra.total_cmp(&b.1.ra).then(a.0.cmp(&b.0)));
        let runs: Vec<OnsetRun> = onset_runs.into_iter().map(|(_, r)| r).collect();
        let (per_ra, (rc, rc_err)) = onset_tables(&base, &runs, &args.common.out)?;
        let mut summary = Summary::default();
        summary.input("merged_runs", dirs.len());
        summary.input("n", base.gas.n);
        summary.input("density", base.gas.density.get());
        summary.input("fr", base.fr);
        summary.run(
            "note",
            "merged from single runs; their costs are in their own summaries",
        );
        onset_headlines(&mut summary, rc, rc_err);
        let path = summary.write(&args.common.out)?;
        println!(
            "merged {} runs into the onset at {} Ra values: Ra_c = {rc:.0} ± {rc_err:.0}; wrote {} and onset.csv, onset.png",
            runs.len(),
            per_ra.len(),
            path.display()
        );
        return Ok(());
    }
    let mut keys: Vec<(f64, f64)> = points.iter().map(|p| (p.0, p.1)).collect();
    keys.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.total_cmp(&b.0)));
    keys.dedup();
    let rows: Vec<Vec<f64>> = keys
        .iter()
        .map(|&(ra, fr)| {
            let ps: Vec<_> = points.iter().filter(|p| p.0 == ra && p.1 == fr).collect();
            let kept = ps.iter().filter(|p| p.2).count();
            let c2 = ps.iter().map(|p| p.3).sum::<f64>() / ps.len() as f64;
            vec![ra, fr, kept as f64, ps.len() as f64, c2]
        })
        .collect();
    write_map(&base, &rows, &args.common.out)?;
    let mut summary = Summary::default();
    summary.input("merged_runs", dirs.len());
    summary.input("n", base.gas.n);
    summary.input("density", base.gas.density.get());
    summary.run(
        "note",
        "merged from single runs; their costs are in their own summaries",
    );
    let path = summary.write(&args.common.out)?;
    println!(
        "merged {} runs into {} states; wrote {} and map.csv, map.png",
        dirs.len(),
        rows.len(),
        path.display()
    );
    Ok(())
}
