//! The report of one run (Fig. 4 and Table 4) and of the sweep (the equation of state): headlines
//! with their error bars against Henderson and Enskog, the files and the figures.
use super::*;

pub(crate) fn headline(values: &[f64], reference: Option<f64>, source: &str) -> Headline {
    let (value, stderr) = mean_stderr(values);
    Headline {
        value,
        stderr,
        reference,
        source: source.into(),
    }
}

pub(crate) fn run_facts(summary: &mut Summary, states: &[State]) {
    let c = states
        .iter()
        .fold(Counters::default(), |a, s| a + s.counters);
    let seconds: f64 = states.iter().map(|s| s.seconds).sum();
    summary.run("collisions", c.collisions);
    summary.run(
        "events",
        serde_json::json!({
            "collisions": c.collisions, "cell_crossings": c.crossings, "wall_hits": c.wall_hits,
            "stale": c.stale, "list_overflows": c.overflows,
            "overlapped_collisions": c.overlapped,
        }),
    );
    summary.run(
        "simulated_time",
        states.iter().map(|s| s.simulated_time).sum::<f64>(),
    );
    summary.run("wall_seconds", seconds);
    summary.run("collisions_per_second", c.collisions as f64 / seconds);
    summary.run("bytes_per_particle", states[0].bytes_per_particle);
    summary.run(
        "closest_contact",
        states
            .iter()
            .map(|s| s.closest_contact)
            .fold(f64::INFINITY, f64::min),
    );
    summary.run("note", "wall_seconds and collisions_per_second cover the measured blocks, summed over states; one core per state");
}

/// The run of a single state: new, or resumed from a checkpoint and extended to `--collisions`;
/// saved at the end with `--checkpoint`, or on Ctrl-C ([`checkpoint::Session`]).
pub(crate) fn single(args: &Args, driver: &Driver, p: Params) -> RunResult {
    let mut run = match driver.resumed::<(), Run>() {
        Some(((), mut saved)) => saved.pop().ok_or_else(|| {
            InputError::Contradiction("resume: the checkpoint holds no run".into())
        })?,
        None => Run::start(args.density, p)?,
    };
    let target = (p.collisions / run.per_block) as usize;
    if target < run.blocks_done() {
        return Err(Box::new(InputError::range(
            "collisions",
            p.collisions,
            format!(
                "≥ {} (the saved run has measured {} blocks of {})",
                run.blocks_done() as u64 * run.per_block,
                run.blocks_done(),
                run.per_block
            ),
        )));
    }
    run.target = target;
    if let Some(path) = args.film.path(driver.out()) {
        shoot(&run, &path, driver.quick())?;
    }
    let run = driver.advance(&(), vec![run])?.pop().expect("one run");
    let p = Params {
        n: run.n,
        collisions: target as u64 * run.per_block,
        relax: run.relax,
        blocks: target,
        seed: run.seed,
    };
    let s = run.finish();
    let rho = s.density;
    let t = s.temperature;
    let mut summary = driver.summary();
    inputs(&mut summary, args, s.density, p);
    run_facts(&mut summary, std::slice::from_ref(&s));

    // Fig. 4: the speed histogram against Maxwell, with a χ² built from the block error bars.
    let (mut rows, mut chi2, mut dof) = (Vec::new(), 0.0, 0usize);
    let mut max_dev: f64 = 0.0;
    for k in 0..SPEED_BINS {
        let column: Vec<f64> = s.speed_density.iter().map(|b| b[k]).collect();
        let (h, e) = mean_stderr(&column);
        let (a, b) = (k as f64 * SPEED_WIDTH, (k + 1) as f64 * SPEED_WIDTH);
        let maxwell = theory::maxwell_speed_bin(a, b, t, 1.0) / SPEED_WIDTH;
        let e = e.unwrap_or(0.0);
        if e > 0.0 {
            chi2 += ((h - maxwell) / e).powi(2);
            dof += 1;
        }
        max_dev = max_dev.max((h - maxwell).abs());
        rows.push(vec![0.5 * (a + b), h, maxwell, e]);
    }
    write_csv(
        driver.out(),
        "speeds.csv",
        &["speed", "density", "maxwell", "stderr"],
        &rows,
    )?;
    let chart = Chart {
        title: format!(
            "Speed distribution, N = {}, ρ_A = {rho}, {} collisions",
            p.n, s.measured_collisions
        ),
        x_label: "speed c (units of √(k_B T₀/m))".into(),
        y_label: "probability density of c".into(),
        series: vec![
            Series::line(
                "2D Maxwell (m c/k_B T) exp(−m c²/2k_B T)",
                rows.iter().map(|r| (r[0], r[2])).collect(),
            ),
            Series::data(
                "simulation (time average)",
                rows.iter().map(|r| (r[0], r[1])).collect(),
                Some(rows.iter().map(|r| r[3]).collect()),
            ),
        ],
    };
    chart.write(driver.out(), "speeds")?;
    // the error bars come from the blocks, so each term is Student's t², not χ²₁
    let (expected, spread) = stats::block_chi2_expected(s.speed_density.len(), dof);
    summary.result(
        "speed_chi2_per_dof",
        Headline::measured(
            (chi2 / dof as f64, spread),
            Some(expected),
            &format!(
                "χ²/dof of the histogram against 2D Maxwell, {dof} bins, block error bars; \
                 reference and stderr: what block error bars give for the right law"
            ),
        ),
    );
    summary.result(
        "speed_max_deviation",
        Headline {
            value: max_dev,
            stderr: None,
            reference: Some(0.0),
            source: "max |histogram − Maxwell| over bins".into(),
        },
    );

    equilibrium_results(&mut summary, &s);
    let path = driver.write_summary(&summary)?;
    print_headlines(&s);
    println!(
        "speed histogram: χ²/dof = {:.3} over {dof} bins ({expected:.2} ± {spread:.2} expected)",
        chi2 / dof as f64,
    );
    println!(
        "wrote {} and speeds.csv, speeds.png, speeds.svg",
        path.display()
    );
    Ok(())
}

/// Z, χ, ν, ℓ, T and the pressure–collision-rate identity for one state.
pub(crate) fn equilibrium_results(summary: &mut Summary, s: &State) {
    let (rho, t) = (s.density, s.temperature);
    let chi: Vec<f64> = s.z.iter().map(|z| (z - 1.0) / (2.0 * rho)).collect();
    let chi_h = theory::chi_henderson(rho);
    let ell: Vec<f64> = s.v_th.iter().zip(&s.nu).map(|(v, nu)| v / nu).collect();
    let identity: Vec<f64> =
        s.z.iter()
            .zip(&s.nu)
            .map(|(z, nu)| z - theory::z_from_collision_frequency(*nu, 1.0, t, 1.0))
            .collect();
    summary.result(
        "Z",
        headline(
            &s.z,
            Some(theory::henderson_z(rho)),
            "Henderson eq 4; stderr from block averages",
        ),
    );
    summary.result(
        "chi",
        headline(&chi, Some(chi_h), "eq 5 (Henderson); χ = (Z − 1)/(2ρ_A)"),
    );
    summary.result(
        "collision_frequency",
        headline(
            &s.nu,
            Some(theory::collision_frequency(rho, chi_h, 1.0, t, 1.0)),
            "Table 4 with eq 5: ν = 2χnσ√(πk_BT/m)",
        ),
    );
    summary.result(
        "mean_free_path",
        headline(
            &ell,
            Some(theory::mean_free_path(rho, chi_h, 1.0)),
            "Table 4 with eq 5: ℓ = πσ/(8√2 χ ρ_A); measured ℓ = ⟨|c|⟩/ν",
        ),
    );
    summary.result(
        "thermal_velocity",
        headline(
            &s.v_th,
            Some(theory::thermal_velocity(t, 1.0)),
            "Table 4: v_th = √(πk_BT/2m)",
        ),
    );
    summary.result(
        "temperature",
        Headline {
            value: t,
            stderr: None,
            reference: Some(1.0),
            source: "kinetic temperature 2K/(dN), constant in an elastic periodic box".into(),
        },
    );
    summary.result(
        "identity_residual",
        headline(
            &identity,
            Some(0.0),
            "Z − [1 + (√π/4) ν σ √(m/k_BT)]: exact at equilibrium (book, hard-disks)",
        ),
    );
}

pub(crate) fn print_headlines(s: &State) {
    if s.counters.overlapped > 0 {
        println!(
            "  note: {} collisions found the disks overlapping by round-off (closest {:.12} σ); the engine collided them at once, so no overlap deepened",
            s.counters.overlapped, s.closest_contact
        );
    }
    let rho = s.density;
    let (z, ze) = mean_stderr(&s.z);
    let (nu, nue) = mean_stderr(&s.nu);
    let chi_h = theory::chi_henderson(rho);
    println!(
        "hard disks, N = {}, ρ_A = {rho}: {} collisions in {:.1} s ({:.2} M collisions/s)",
        s.n,
        s.measured_collisions,
        s.seconds,
        s.measured_collisions as f64 / s.seconds / 1e6
    );
    println!(
        "  Z = {z:.4} ± {:.4}   (Henderson eq 4: {:.4})",
        ze.unwrap_or(f64::NAN),
        theory::henderson_z(rho)
    );
    println!(
        "  ν = {nu:.4} ± {:.4}   (Enskog, Table 4 + eq 5: {:.4})",
        nue.unwrap_or(f64::NAN),
        theory::collision_frequency(rho, chi_h, 1.0, s.temperature, 1.0)
    );
    println!(
        "  identity Z − 1 = (√π/4) ν √(m/T): {:.5} vs {:.5}",
        z - 1.0,
        theory::z_from_collision_frequency(nu, 1.0, s.temperature, 1.0) - 1.0
    );
}

pub(crate) fn inputs(summary: &mut Summary, args: &Args, density: f64, p: Params) {
    summary.input("n", p.n);
    summary.input("density", density);
    summary.input("collisions", p.collisions);
    summary.input("relax_collisions_per_disk", p.relax);
    summary.input("blocks", p.blocks);
    summary.input("seed", p.seed);
    summary.input("sweep", args.sweep);
    summary.input("walls", "periodic");
    summary.input("temperature", 1.0);
}

pub(crate) fn sweep(args: &Args, driver: &Driver, p: Params) -> RunResult {
    let densities: Vec<f64> = if driver.quick() {
        vec![0.1, 0.3, 0.5, 0.7]
    } else {
        (1..=14).map(|k| 0.05 * k as f64).collect()
    };
    let states = driver.sweep(&densities, "densities", |&d| run_state(d, p));
    let states: Vec<State> = states.into_iter().collect::<Result<_, _>>()?;
    let mut summary = driver.summary();
    inputs(&mut summary, args, args.density.get(), p);
    summary.input("densities", densities.clone());
    run_facts(&mut summary, &states);
    let mut rows = Vec::new();
    for s in &states {
        let rho = s.density;
        let (z, ze) = mean_stderr(&s.z);
        let (nu, nue) = mean_stderr(&s.nu);
        let chi_h = theory::chi_henderson(rho);
        let ze = ze.unwrap_or(f64::NAN);
        rows.push(vec![
            rho,
            z,
            ze,
            theory::henderson_z(rho),
            (z - 1.0) / (2.0 * rho),
            ze / (2.0 * rho),
            chi_h,
            nu,
            nue.unwrap_or(f64::NAN),
            theory::collision_frequency(rho, chi_h, 1.0, s.temperature, 1.0),
            theory::z_from_collision_frequency(nu, 1.0, s.temperature, 1.0),
        ]);
        println!(
            "ρ_A = {rho:.2}: Z = {z:.4} ± {ze:.4} (Henderson {:.4}), ν = {nu:.4} (Enskog {:.4})",
            theory::henderson_z(rho),
            rows.last().unwrap()[9]
        );
    }
    write_csv(
        driver.out(),
        "eos.csv",
        &[
            "density",
            "Z",
            "Z_stderr",
            "Z_henderson",
            "chi",
            "chi_stderr",
            "chi_henderson",
            "nu",
            "nu_stderr",
            "nu_enskog",
            "Z_from_nu",
        ],
        &rows,
    )?;
    let fine: Vec<f64> = (0..=140).map(|k| 0.005 * k as f64).collect();
    Chart {
        title: format!("Equation of state of hard disks, N = {}", p.n),
        x_label: "area density ρ_A".into(),
        y_label: "Z = pA/(N k_B T)".into(),
        series: vec![
            Series::line(
                "Henderson eq 4",
                fine.iter().map(|&r| (r, theory::henderson_z(r))).collect(),
            ),
            Series::data(
                "simulation (virial)",
                rows.iter().map(|r| (r[0], r[1])).collect(),
                Some(rows.iter().map(|r| r[2]).collect()),
            ),
            Series::data(
                "from collision rate (exact identity)",
                rows.iter().map(|r| (r[0], r[10])).collect(),
                None,
            ),
        ],
    }
    .write(driver.out(), "eos")?;
    Chart {
        title: "Contact value of the pair correlation".into(),
        x_label: "area density ρ_A".into(),
        y_label: "χ = g(σ⁺)".into(),
        series: vec![
            Series::line(
                "eq 5 (Henderson)",
                fine.iter()
                    .map(|&r| (r, theory::chi_henderson(r)))
                    .collect(),
            ),
            Series::data(
                "simulation, (Z − 1)/(2ρ_A)",
                rows.iter().map(|r| (r[0], r[4])).collect(),
                Some(rows.iter().map(|r| r[5]).collect()),
            ),
        ],
    }
    .write(driver.out(), "chi")?;
    // The headline keys describe the state at --density if the sweep has it, else the sweep's first.
    let pick = states
        .iter()
        .find(|s| (s.density - args.density.get()).abs() < 1e-9)
        .unwrap_or(&states[0]);
    equilibrium_results(&mut summary, pick);
    summary.input("headline_density", pick.density);
    let path = driver.write_summary(&summary)?;
    println!(
        "wrote {} and eos.csv, eos.png/svg, chi.png/svg",
        path.display()
    );
    Ok(())
}

/// Films a copy of the run from where it stands: 120 frames (24 with --quick) a quarter of a mean
/// free time apart, a corner of the box, the disks coloured by speed. The run itself goes on
/// untouched.
fn shoot(run: &Run, path: &std::path::Path, quick: bool) -> Result<(), Box<dyn std::error::Error>> {
    let (rho, t) = (run.density, run.temperature);
    let schedule = film::Schedule::quarter_free_times(quick, rho, t);
    // a corner of at most 60σ × 60σ, where disks are drawn large enough to see them collide
    let l = run.sim.box_size();
    let view = [l[0].min(60.0), l[1].min(60.0)];
    let colour = |_, v: engine::Vec2| film::speed_colour(v.norm(), t);
    let frames = film::record(&mut run.sim.clone(), schedule, view, colour);
    let title = format!(
        "N = {}, ρ_A = {rho}: {:.0}σ × {:.0}σ, colour: speed",
        run.n, view[0], view[1]
    );
    film::write_gif(path, view, &frames, &title, 600, 100)?;
    println!(
        "wrote the film {} ({} frames)",
        path.display(),
        frames.len()
    );
    Ok(())
}
