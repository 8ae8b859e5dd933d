//! The report of one state: Fig. 8's profiles beside the Navier–Stokes column, the fields, the
//! summary and its figures.
use super::*;

pub(crate) fn write_state(o: &Outcome, plan: Plan, args: &Args, driver: &Driver) -> RunResult {
    let dir = driver.out();
    let grid = o.blocks[0].grid;
    let m = grid.cells[1];
    let inner = 1..grid.cells[0] - 1;
    let bulk_content = (1..m - 1)
        .map(|k| {
            let v: Vec<f64> = o
                .blocks
                .iter()
                .map(|b| b.region(inner.clone(), k..k + 1).number_density)
                .collect();
            mean_stderr(&v).0 * grid.h(1)
        })
        .sum();
    let (ns, ns_rows) = o.navier_stokes(bulk_content)?;
    // Fig. 8: row profiles, with the equation-of-state ratio p/(n H(ρ_A) T) per block, over the
    // columns away from the side walls (whose cells hold the walls' own density layers, and have no
    // collisional momentum flux through their wall face)
    let row_stat = |k: usize, f: &dyn Fn(&engine::mesh::Fields) -> f64| {
        let v: Vec<f64> = o
            .blocks
            .iter()
            .map(|b| f(&b.region(inner.clone(), k..k + 1)))
            .collect();
        let (mean, s) = mean_stderr(&v);
        (mean, s.unwrap_or(f64::NAN))
    };
    let eos = |f: &engine::mesh::Fields| {
        f.pressure() / (f.number_density * theory::henderson_z(f.area_density) * f.temperature)
    };
    let mut rows = Vec::new();
    let mut prof: [Vec<(f64, f64, f64)>; 4] = Default::default();
    for (k, ns_row) in ns_rows.iter().enumerate() {
        let z = grid.centre(1, k);
        let q = [
            row_stat(k, &|f| f.area_density),
            row_stat(k, &|f| f.temperature),
            row_stat(k, &|f| f.pressure()),
            row_stat(k, &eos),
        ];
        let mut r = vec![z];
        // the headline columns first, then their errors, then the theory
        r.extend(q.iter().map(|x| x.0));
        r.extend(q.iter().map(|x| x.1));
        for (j, x) in q.iter().enumerate() {
            prof[j].push((z, x.0, x.1));
        }
        r.extend(ns_row);
        rows.push(r);
    }
    write_csv(
        dir,
        "profiles.csv",
        &[
            "z",
            "rho_A",
            "T",
            "p",
            "eos_ratio",
            "rho_A_stderr",
            "T_stderr",
            "p_stderr",
            "eos_ratio_stderr",
            "rho_A_navier_stokes",
            "T_navier_stokes",
            "p_navier_stokes",
        ],
        &rows,
    )?;
    write_profile(dir, "rows.csv", 1, &o.blocks)?;
    write_cells(dir, "cells.csv", &o.blocks)?;
    let data = |label: &str, v: &[(f64, f64, f64)]| {
        Series::data(
            label,
            v.iter().map(|p| (p.0, p.1)).collect(),
            Some(v.iter().map(|p| p.2).collect()),
        )
    };
    let line = |label: &str, v: &[f64]| {
        Series::line(label, ns.z.iter().copied().zip(v.iter().copied()).collect())
    };
    let title = format!(
        "N = {}, mean ρ_A = {}, Fr = {:.3}, C_t = {}",
        o.state.gas.n, o.state.gas.density, o.state.fr, o.state.ct
    );
    Panels {
        charts: vec![
            Chart {
                title: format!("T and p ({title})"),
                x_label: "z (σ)".into(),
                y_label: "k_BT, p (σ⁻² k_BT_b)".into(),
                series: vec![
                    data("T", &prof[1]),
                    line("T, Navier–Stokes", &ns.t),
                    data("p", &prof[2]),
                    line("p, Navier–Stokes", &ns.p),
                ],
            },
            Chart {
                title: "Area density".into(),
                x_label: "z (σ)".into(),
                y_label: "ρ_A".into(),
                series: vec![data("ρ_A", &prof[0]), line("ρ_A, Navier–Stokes", &ns.rho_a)],
            },
            Chart {
                title: "Equation of state: p/(n H(ρ_A) k_BT)".into(),
                x_label: "z (σ)".into(),
                y_label: "ratio".into(),
                series: vec![
                    data("measured", &prof[3]),
                    Series::line("1", vec![(0.0, 1.0), (grid.size[1], 1.0)]),
                ],
            },
        ],
        columns: 3,
    }
    .write(dir, "profiles")?;
    FieldMap {
        title: "Temperature".into(),
        grid,
        scalar_label: "k_BT".into(),
        scalar: cell_means(&o.blocks, |f| f.temperature),
        arrow_label: "heat flux q".into(),
        arrows: {
            let qx = cell_means(&o.blocks, |f| f.heat_flux().x);
            let qy = cell_means(&o.blocks, |f| f.heat_flux().y);
            qx.iter()
                .zip(&qy)
                .map(|(&x, &y)| engine::Vec2::new(x, y))
                .collect()
        },
    }
    .write(dir, "temperature_map")?;
    // the relaxation: kinetic energy per disk, averaged over the initial conditions
    let k = o.runs[0].relaxation.len();
    let relax: Vec<Vec<f64>> = (0..k)
        .map(|i| {
            let t = o.runs[0].relaxation[i].0;
            let e = o.runs.iter().map(|r| r.relaxation[i].1).sum::<f64>() / o.runs.len() as f64;
            vec![t, e]
        })
        .collect();
    write_csv(
        dir,
        "relaxation.csv",
        &["t_over_tau", "kinetic_energy_per_disk"],
        &relax,
    )?;
    let fit = relaxation_time(&relax);
    let mut curves = vec![Series::data(
        "measured",
        relax.iter().map(|r| (r[0], r[1])).collect(),
        None,
    )];
    if let Some((rate, e_inf, amp)) = fit {
        curves.push(Series::line(
            format!("E∞ + A e^(−t/τ_fit), τ_fit = {:.2} τ", 1.0 / rate),
            relax
                .iter()
                .map(|r| (r[0], e_inf + amp * (-rate * r[0]).exp()))
                .collect(),
        ));
    }
    Chart {
        title: "Relaxation from a gas at T_b (mean over initial conditions)".into(),
        x_label: "t/τ, τ = L²/(π²κ)".into(),
        y_label: "energy per disk, kinetic + mgz (k_BT_b)".into(),
        series: curves,
    }
    .write(dir, "relaxation")?;

    let mut summary = driver.summary();
    inputs(&mut summary, args, &o.state, plan);
    run_facts(&mut summary, &[o]);
    summary.run("tau", o.state.tau());
    summary.run("collisions_per_tau", o.state.collisions_in(o.state.tau()));
    let notes_t_diff = 8.0 * o.state.gas.density.get() * o.state.gas.n.get() as f64;
    summary.run("notes_t_diff_collisions_per_disk", notes_t_diff);
    let s = &mut summary;
    s.result(
        "k_ratio",
        Headline::measured(
            o.k_ratio(),
            Some(1.044),
            "k_sim/k_theo: eq 87 with ΔT* over eq 88 with Enskog's eq 67 on the rows; notes §4.4 (N = 1521, ρ̄_A = 0.2, Fr* ≈ 1.56, C_t* ≥ 0.5: 1.044 ± 0.004); block errors",
        ),
    );
    s.result(
        "k_ratio_bulk",
        Headline::measured(
            o.get(|m| m.ratio_bulk),
            Some(o.k_ratio().0),
            "q ∫dz/k over (T₁ − T_{M−2}) between the first and last bulk rows (no extrapolation); reference: k_ratio",
        ),
    );
    s.result(
        "dT_ratio",
        Headline::measured(
            o.dt_ratio(),
            Some(0.85),
            "ΔT*/ΔT, T* the bulk profile extrapolated to the walls; notes §4.3 (N = 1521, ρ̄_A = 0.2, C_t = 0.5: ≈ 0.85)",
        ),
    );
    s.result(
        "dT_ratio_jumps",
        Headline::measured(
            o.dt_ratio_jumps(),
            Some(o.dt_ratio().0),
            "1/(1 + ε), ε = (1/Γ_b + 1/Γ_t) k_sim/L from the measured wall hit rates (eq 89, corrected); reference: dT_ratio",
        ),
    );
    let q = o.get(|m| m.q_bulk);
    s.result(
        "q_bulk",
        Headline::measured(q, None, "energy flux through the interior mesh lines (kinetic + collisional), per unit time and length"),
    );
    s.result(
        "q_wall_bottom",
        Headline::measured(
            o.get(|m| m.q_bottom),
            Some(q.0),
            "energy the floor gives the gas, per unit time and length; reference: q_bulk",
        ),
    );
    s.result(
        "q_wall_top",
        Headline::measured(
            o.get(|m| m.q_top),
            Some(q.0),
            "energy the ceiling takes from the gas, per unit time and length; reference: q_bulk",
        ),
    );
    s.result(
        "k_sim",
        Headline::measured(o.get(|m| m.k_sim), None, "q L/ΔT* (eq 87)"),
    );
    s.result(
        "k_theo",
        Headline::measured(o.get(|m| m.k_theo), None, "eq 88 with eq 67"),
    );
    s.result("ct_star", Headline::measured(o.ct_star(), None, "ΔT*/T*_b"));
    s.result(
        "flow_chi2",
        Headline::measured(
            (o.flow_chi2(), f64::NAN),
            Some(o.flow_chi2_at_rest()),
            "mean over cells of the squared flow velocity over its block error, per initial condition; at rest (B − 1)/(B − 3) for B blocks (Student t²), ≫ 1 with convection",
        ),
    );
    s.result("fr_star", Headline::measured(o.fr_star(), None, "g L/ΔT*"));
    s.result(
        "t_bottom_star",
        Headline::measured(
            o.get(|m| m.t_star[0]),
            Some(T_BOTTOM),
            "T*_b; reference: T_b",
        ),
    );
    s.result(
        "t_top_star",
        Headline::measured(
            o.get(|m| m.t_star[1]),
            Some(o.state.t_top()),
            "T*_t; reference: T_t",
        ),
    );
    s.result(
        "q_navier_stokes",
        Headline::measured((ns.q, f64::NAN), Some(q.0), "heat flux of the Navier–Stokes column between T*_b and T*_t with Enskog's k; reference: q_bulk"),
    );
    if let Some((rate, _, _)) = fit {
        s.result(
            "relaxation_time",
            Headline::measured(
                (1.0 / rate, f64::NAN),
                Some(1.0),
                "e-folding time of the energy (kinetic + gravitational) during the relaxation, in units of τ = L²/(π²κ), fitted; reference: 1",
            ),
        );
    }
    let path = driver.write_summary(&summary)?;
    let (kr, dtr) = (o.k_ratio(), o.dt_ratio());
    println!(
        "conduction, N = {}, ρ̄_A = {}, Fr = {:.3}, C_t = {}: {} runs, {} collisions in {:.1} s",
        o.state.gas.n,
        o.state.gas.density,
        o.state.fr,
        o.state.ct,
        o.runs.len(),
        o.collisions(),
        o.seconds()
    );
    println!(
        "  q: bulk {:.5} ± {:.5}, floor {:.5}, ceiling {:.5}",
        q.0,
        q.1,
        o.get(|m| m.q_bottom).0,
        o.get(|m| m.q_top).0
    );
    println!(
        "  ΔT*/ΔT = {:.4} ± {:.4} (notes ≈ 0.85; wall jumps give {:.4}); k_sim/k_theo = {:.4} ± {:.4} (notes 1.044 ± 0.004)",
        dtr.0,
        dtr.1,
        o.dt_ratio_jumps().0,
        kr.0,
        kr.1
    );
    if let Some((rate, _, _)) = fit {
        println!("  relaxation e-folding time {:.2} τ", 1.0 / rate);
    }
    let (chi2, rest) = (o.flow_chi2(), o.flow_chi2_at_rest());
    println!("  mean flow χ² = {chi2:.2} ({rest:.2} at rest)");
    if chi2 > 2.0 * rest {
        println!(
            "  warning: a mean flow stands out of the noise: the gas convects, and k_sim measures more than conduction (lower --fr or --ct)"
        );
    }
    println!(
        "wrote {} and profiles.csv, rows.csv, cells.csv, relaxation.csv, plots",
        path.display()
    );
    Ok(())
}

pub(crate) fn inputs(s: &mut Summary, args: &Args, state: &State, plan: Plan) {
    s.input("n", state.gas.n);
    s.input("density", state.gas.density.get());
    s.input("fr", state.fr);
    s.input(
        "fr_star_requested",
        args.fr_star || args.sweep == Some(Sweep::Density),
    );
    s.input("ct", state.ct);
    s.input("walls", format!("{:?}", state.walls).to_lowercase());
    s.input("t_bottom", T_BOTTOM);
    s.input("mesh", args.mesh);
    s.input("relax_tau", args.schedule.relax);
    s.input("measure_tau", args.schedule.measure);
    s.input("relax_collisions", plan.relax);
    s.input("collisions_per_run", plan.per_block * plan.blocks as u64);
    s.input("runs", args.schedule.runs);
    s.input("blocks", args.schedule.blocks);
}

pub(crate) fn run_facts(s: &mut Summary, outcomes: &[&Outcome]) {
    let c = outcomes
        .iter()
        .flat_map(|o| o.runs.iter().map(|r| r.counters))
        .fold(Counters::default(), |a, b| a + b);
    let seconds: f64 = outcomes.iter().map(|o| o.seconds()).sum();
    s.cost(c, seconds);
    s.run(
        "simulated_time_per_run",
        outcomes[0].blocks.iter().map(|b| b.duration).sum::<f64>() / outcomes[0].runs.len() as f64,
    );
    s.run("note", "collisions, seconds and rates cover relaxation and measurement of every initial condition; one core per run");
}
