//! The `couette` binary as a user runs it: outputs, headline keys and CSV columns, the physics a
//! quick run can already show (exact balances, and Grad's theory within its error bars), one-line
//! errors with exit code 2, and a resumed run bit for bit.

mod common;
use common::{assert_refused, header, quick, value};

#[test]
fn a_quick_channel_balances_momentum_and_energy_and_follows_grad() {
    let bin = env!("CARGO_BIN_EXE_couette");
    let dir = tempfile::tempdir().unwrap();
    let s = quick(bin, &["--n", "2539"], dir.path());
    // P_xy through the gas is the traction of the walls (momentum balance, exact)
    let r = &s["results"]["Pxy"];
    let (p_xy, traction) = (value(&s, "Pxy"), r["reference"].as_f64().unwrap());
    assert!(
        p_xy.0 < 0.0 && traction < 0.0,
        "x-momentum flows down from the top wall"
    );
    assert!(
        (p_xy.0 - traction).abs() < 4.0 * p_xy.1,
        "{p_xy:?} against {traction}"
    );
    // q_y + P_xy v_x = 0 at every height (energy balance, exact)
    let e = value(&s, "energy_balance");
    assert!(e.0.abs() < 4.0 * e.1 + 0.02, "{e:?}");
    // the walls slip, so the strain is below ε of eq 108; the bulk strain is Grad's γ* (eq 110)
    // to within a few per cent, and the gas heats up in the middle
    let eps = s["inputs"]["epsilon"].as_f64().unwrap();
    let (g_theory, g_bulk) = (value(&s, "gamma_theory"), value(&s, "gamma_bulk"));
    assert!(
        g_theory.0 > 0.6 * eps && g_theory.0 < eps,
        "{g_theory:?}, ε = {eps}"
    );
    assert!(
        (g_bulk.0 / g_theory.0 - 1.0).abs() < 0.08,
        "{g_bulk:?} against {g_theory:?}"
    );
    assert!(value(&s, "xi").0 < 0.0);
    assert!(value(&s, "T_max").0 > 1.1);
    assert!(value(&s, "closed_form_deviation").0 < 1e-6);
    assert!(header(dir.path(), "profiles.csv").starts_with("y,gamma,T,v_x,q_x,q_y,p"));
    for f in [
        "gamma.png",
        "temperature_gradient.png",
        "heat_flux_y.png",
        "heat_flux_x.png",
        "pressure.png",
        "t_max_fits.csv",
        "rows.csv",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    // the measured T' follows eq 113 with √(2K), not the draft's √K: compare the outer rows
    let text = std::fs::read_to_string(dir.path().join("profiles.csv")).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let col = |name: &str| {
        text.lines()
            .next()
            .unwrap()
            .split(',')
            .position(|h| h == name)
            .unwrap()
    };
    let (dt, dt_theory) = (col("dT"), col("dT_theory"));
    let m = rows.len();
    let outer: Vec<&Vec<f64>> = [2, 3, m - 4, m - 3].iter().map(|&k| &rows[k]).collect();
    for r in outer {
        assert!(
            (r[dt] / r[dt_theory] - 1.0).abs() < 0.35,
            "{} against {}",
            r[dt],
            r[dt_theory]
        );
    }
}

#[test]
fn a_sweep_writes_the_stress_law_and_bad_input_is_refused() {
    let bin = env!("CARGO_BIN_EXE_couette");
    let dir = tempfile::tempdir().unwrap();
    let s = quick(
        bin,
        &["--n", "400", "--sweep", "--runs", "1", "--blocks", "4"],
        dir.path(),
    );
    assert!(value(&s, "gamma_theory").0 > 0.0);
    let text = std::fs::read_to_string(dir.path().join("sweep.csv")).unwrap();
    assert!(text.starts_with("n,v0,epsilon,gamma_bulk"));
    assert_eq!(
        text.lines().count(),
        12,
        "the main state and the notes' ten"
    );
    assert!(dir.path().join("xi_vs_gamma.png").exists());
    assert!(dir.path().join("n400-v0-128").join("profiles.csv").exists());
    // a row merged from a single run's folder (the workflow's last step): here the main state's
    let single = dir.path().join("single");
    std::fs::create_dir(&single).unwrap();
    std::fs::copy(dir.path().join("summary.json"), single.join("summary.json")).unwrap();
    let merged = dir.path().join("merged");
    let o = common::run(
        bin,
        &[
            "--merge",
            single.to_str().unwrap(),
            "--out",
            merged.to_str().unwrap(),
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let one = std::fs::read_to_string(merged.join("sweep.csv")).unwrap();
    assert_eq!(one.lines().count(), 2, "a header and the main state");
    assert!(
        text.contains(one.lines().nth(1).unwrap()),
        "the main state's row, bit for bit"
    );
    // a whole sweep's folder contributes its table
    let main = dir.path().to_str().unwrap().to_string();
    let again = dir.path().join("again");
    let o = common::run(bin, &["--merge", &main, "--out", again.to_str().unwrap()]);
    assert!(o.status.success());
    assert_eq!(
        std::fs::read_to_string(again.join("sweep.csv")).unwrap(),
        text
    );
    assert_refused(bin, &["--merge", "/no/such/run"], "merge");
    assert_refused(bin, &["--v0", "0"], "v0");
    assert_refused(bin, &["--v0", "-1"], "v0");
    assert_refused(bin, &["--density", "0.3"], "density");
    assert_refused(bin, &["--n", "8"], "n");
    assert_refused(bin, &["--mesh", "2"], "mesh");
    assert_refused(bin, &["--blocks", "1"], "blocks");
    assert_refused(bin, &["--measure", "0"], "measure");
}

#[test]
fn same_strain_runs_the_second_system_at_the_first_ones_epsilon() {
    let bin = env!("CARGO_BIN_EXE_couette");
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "--n",
        "400,1600",
        "--same-strain",
        "--runs",
        "1",
        "--blocks",
        "4",
    ];
    quick(bin, &args, dir.path());
    // ε = (v₀/2)/√(ρ_A N) is the same at v₀ = 1.4, N = 400 and v₀ = 2.8, N = 1600
    assert!(
        dir.path()
            .join("n1600-v0-2.8")
            .join("profiles.csv")
            .exists()
    );
    // the first system's figures carry the second's profile beside its own
    assert!(dir.path().join("temperature_gradient.svg").exists());
    let svg = std::fs::read_to_string(dir.path().join("temperature_gradient.svg")).unwrap();
    assert!(
        svg.contains("N = 1600, v₀ = 2.800"),
        "the second system is in Fig. 14"
    );
}

#[test]
fn a_saved_couette_run_resumes_bit_for_bit() {
    let bin = env!("CARGO_BIN_EXE_couette");
    let dir = tempfile::tempdir().unwrap();
    // long enough (about 3 s here) that the interrupt lands in the middle however fast the engine
    let args = [
        "--n",
        "2539",
        "--runs",
        "1",
        "--blocks",
        "4",
        "--collisions",
        "1000000",
    ];
    let whole = quick(bin, &args, &dir.path().join("whole"));
    let ckpt = dir.path().join("c.ckpt");
    let child = std::process::Command::new(bin)
        .args(["--quick", "--checkpoint", ckpt.to_str().unwrap(), "--out"])
        .arg(dir.path().join("cut"))
        .args(args)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(800));
    let _ = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status();
    let out = child.wait_with_output().unwrap();
    let code = out.status.code();
    assert_eq!(code, Some(130), "interrupted, saved, exit code 130");
    let again = dir.path().join("again");
    let resumed = common::resume(bin, &ckpt, &again);
    assert_eq!(whole["results"], resumed["results"]);
    assert_eq!(
        std::fs::read(dir.path().join("whole").join("profiles.csv")).unwrap(),
        std::fs::read(again.join("profiles.csv")).unwrap()
    );
    assert_refused(
        bin,
        &["--resume", ckpt.to_str().unwrap(), "--v0", "2"],
        "--v0",
    );
}
