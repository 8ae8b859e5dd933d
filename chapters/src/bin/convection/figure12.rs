//! Fig. 12: the circulation's time series and histograms, the roll's fields, and the summary of a
//! set of runs.
use super::*;

pub(crate) fn headline(
    value: f64,
    stderr: Option<f64>,
    reference: Option<f64>,
    source: &str,
) -> Headline {
    Headline {
        value,
        stderr,
        reference,
        source: source.into(),
    }
}

pub(crate) fn histogram(c: &[f64], bins: usize) -> Vec<(f64, f64)> {
    let lo = c.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let w = ((hi - lo) / bins as f64).max(1e-12);
    let mut h = vec![0.0; bins];
    for &x in c {
        h[(((x - lo) / w) as usize).min(bins - 1)] += 1.0;
    }
    (0..bins)
        .map(|k| (lo + (k as f64 + 0.5) * w, h[k] / (c.len() as f64 * w)))
        .collect()
}

pub(crate) fn figure12(runs: &[Run], args: &Args) -> Result<(), Box<dyn std::error::Error>> {
    let dir = &args.common.out;
    let rows: Vec<Vec<f64>> = runs
        .iter()
        .flat_map(|r| {
            r.cycles
                .iter()
                .enumerate()
                .map(move |(k, &(t, c))| vec![t, c, r.state.ra, k as f64])
        })
        .collect();
    write_csv(dir, "circulation.csv", &["t", "C", "Ra", "cycle"], &rows)?;
    let series = |f: &dyn Fn(&Run) -> Vec<(f64, f64)>| {
        runs.iter()
            .map(|r| {
                Series::data(
                    format!(
                        "Ra = {}{}",
                        r.state.ra,
                        if r.convective() {
                            ""
                        } else {
                            " (changes sign)"
                        }
                    ),
                    f(r),
                    None,
                )
            })
            .collect::<Vec<_>>()
    };
    Panels {
        charts: vec![
            Chart {
                title: format!(
                    "C per cycle of {} collisions, N = {}, Fr = {}",
                    args.cycle, runs[0].state.gas.n, runs[0].state.fr
                ),
                x_label: "cycle".into(),
                y_label: "C (σ √(k_BT_b/m))".into(),
                series: series(&|r| {
                    r.cycles
                        .iter()
                        .enumerate()
                        .map(|(k, c)| (k as f64, c.1))
                        .collect()
                }),
            },
            Chart {
                title: "Histogram of the cycle means of C".into(),
                x_label: "C".into(),
                y_label: "probability density".into(),
                series: series(&|r| histogram(&r.c_values(), 30)),
            },
        ],
        columns: 2,
    }
    .write(dir, "circulation")?;
    for r in runs.iter().filter(|r| !r.blocks().is_empty()) {
        let grid = r.blocks()[0].grid;
        let vx = cell_means(r.blocks(), |f| f.velocity.x);
        let vy = cell_means(r.blocks(), |f| f.velocity.y);
        FieldMap {
            title: format!("Ra = {}, Fr = {}: temperature", r.state.ra, r.state.fr),
            grid,
            scalar_label: "k_BT/k_BT_b".into(),
            scalar: cell_means(r.blocks(), |f| f.temperature),
            arrow_label: "velocity".into(),
            arrows: vx.iter().zip(&vy).map(|(&x, &y)| Vec2::new(x, y)).collect(),
        }
        .write(dir, &format!("roll_ra{}", r.state.ra))?;
        // the fields cell by cell, for a circulation ∮ v·dl of one's own
        write_cells(dir, &format!("roll_ra{}.csv", r.state.ra), r.blocks())?;
    }
    let mut summary = Summary::default();
    inputs(&mut summary, args, &runs[0].state);
    summary.input("ra", runs.iter().map(|r| r.state.ra).collect::<Vec<_>>());
    costs(&mut summary, runs);
    for (k, r) in runs.iter().enumerate() {
        let c = r.c_values();
        let (m, s) = mean_stderr(&c.iter().map(|x| x.abs()).collect::<Vec<_>>());
        let key = if k == 0 {
            "circulation".to_string()
        } else {
            format!("circulation_ra{}", r.state.ra)
        };
        summary.result(
            &key,
            headline(
                m,
                s,
                None,
                &format!(
                    "mean |C| over {} cycles at Ra = {} ({}); stderr treats cycles as independent",
                    c.len(),
                    r.state.ra,
                    if r.convective() {
                        "convective: C kept its sign"
                    } else {
                        "C changed sign"
                    }
                ),
            ),
        );
        summary.result(
            &format!("c2_ra{}", r.state.ra),
            headline(r.c2(), None, None, "⟨C²⟩ over the cycles"),
        );
        summary.result(
            &format!("rms_ra{}", r.state.ra),
            headline(
                r.rms(),
                None,
                None,
                "r.m.s. fluctuation of C about its mean",
            ),
        );
        summary.result(
            &format!("kept_sign_ra{}", r.state.ra),
            headline(
                f64::from(u8::from(r.convective())),
                None,
                None,
                "1 if C kept its sign over every cycle (convective by §5.2's rule), else 0",
            ),
        );
    }
    let path = summary.write(dir)?;
    for r in runs {
        println!(
            "  Ra = {:6}: ΔT = {:.4}, g = {:.5}; ⟨C²⟩ = {:.3}, rms(C) = {:.3}, {}  [{} collisions, {:.1} s]",
            r.state.ra,
            r.state.delta_t(),
            r.state.g(),
            r.c2(),
            r.rms(),
            if r.convective() {
                "convective"
            } else {
                "C changes sign"
            },
            r.collisions(),
            r.seconds
        );
    }
    println!("wrote {} and circulation.csv, plots", path.display());
    Ok(())
}

pub(crate) fn inputs(s: &mut Summary, args: &Args, state: &State) {
    s.input("n", state.gas.n);
    s.input("density", state.gas.density.get());
    s.input("fr", state.fr);
    s.input("sides", format!("{:?}", state.sides).to_lowercase());
    s.input("j", j_factor(state.gas.density.get()));
    s.input("cycle", args.cycle);
    s.input("seed", args.common.seed);
    s.input("quick", args.common.quick);
    s.input("onset", args.onset);
}

pub(crate) fn costs(s: &mut Summary, runs: &[Run]) {
    let total: u64 = runs.iter().map(|r| r.sim.counters().collisions).sum();
    let measured: u64 = runs.iter().map(Run::collisions).sum();
    let seconds: f64 = runs.iter().map(|r| r.seconds).sum();
    s.run("collisions", total);
    s.run("measured_collisions", measured);
    s.run("cpu_seconds", seconds);
    s.run("collisions_per_second", total as f64 / seconds);
    s.run(
        "note",
        "collisions, seconds and rates include relaxation; measured_collisions are the cycles (and fields); one core per run",
    );
}
