//! The `two-balls`, `hard-rods` and `bouncer` binaries as a user runs them: outputs, headline keys,
//! CSV columns, and one-line errors with exit code 2 that leave nothing behind.

mod common;
use common::{assert_refused, header, quick};

#[test]
fn two_balls_conserves_energy_and_writes_its_section() {
    let bin = env!("CARGO_BIN_EXE_two-balls");
    let dir = tempfile::tempdir().unwrap();
    let s = quick(bin, &[], dir.path());
    assert!(s["results"]["energy_error_max"]["value"].as_f64().unwrap() < 1e-12);
    assert!(s["run"]["hits_per_second"].as_f64().unwrap() > 0.0);
    assert!(header(dir.path(), "section.csv").starts_with("ic,x2,v2"));
    for f in ["section.png", "section.svg", "sections.png", "tradeoff.png"] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    assert_refused(bin, &["--r", "-1"], "r");
    assert_refused(bin, &["--ics", "0"], "ics");
    assert_refused(bin, &["--steps", "2"], "steps");
}

#[test]
fn hard_rods_reproduce_the_exact_profile_and_pressure() {
    let bin = env!("CARGO_BIN_EXE_hard-rods");
    let dir = tempfile::tempdir().unwrap();
    let s = quick(bin, &[], dir.path());
    let p = &s["results"]["pressure"];
    let (v, e, r) = (
        p["value"].as_f64().unwrap(),
        p["stderr"].as_f64().unwrap(),
        p["reference"].as_f64().unwrap(),
    );
    assert!((v - r).abs() < 4.0 * e, "p = {v} ± {e}, exact {r}");
    assert!(
        s["results"]["density_chi2_per_dof"]["value"]
            .as_f64()
            .unwrap()
            < 2.0
    );
    assert!(header(dir.path(), "density.csv").starts_with("x,density,stderr,exact"));
    assert!(header(dir.path(), "pair.csv").starts_with("r,density,stderr,exact"));
    assert_refused(bin, &["--packing", "1.2"], "packing");
    assert_refused(bin, &["--n", "0"], "n");
}

#[test]
fn hard_rods_points_measure_the_kurtosis() {
    let bin = env!("CARGO_BIN_EXE_hard-rods");
    let dir = tempfile::tempdir().unwrap();
    let s = quick(bin, &["--points", "--sizes", "2,10"], dir.path());
    assert!(s["results"]["kurtosis"]["value"].as_f64().unwrap() > 1.0);
    assert!(header(dir.path(), "kurtosis.csv").starts_with("n,kurtosis,stderr"));
    assert_refused(bin, &["--points", "--sizes", "1"], "sizes");
}

#[test]
fn bouncer_finds_the_period_one_orbit_and_writes_its_diagram() {
    let bin = env!("CARGO_BIN_EXE_bouncer");
    let dir = tempfile::tempdir().unwrap();
    let s = quick(bin, &["--g-min", "0.9", "--g-max", "1.2"], dir.path());
    assert!(s["results"]["period_one_error"]["value"].as_f64().unwrap() < 1e-9);
    assert!(header(dir.path(), "bifurcation.csv").starts_with("G,v_out"));
    let rows = std::fs::read_to_string(dir.path().join("bifurcation.csv"))
        .unwrap()
        .lines()
        .count();
    assert!(rows > 10);
    assert_refused(bin, &["--eta", "1.5"], "eta");
    assert_refused(bin, &["--g-min", "2", "--g-max", "1"], "g-max");
}

#[test]
fn maxwellization_measures_both_rates_and_h() {
    let bin = env!("CARGO_BIN_EXE_maxwellization");
    let dir = tempfile::tempdir().unwrap();
    let s = quick(bin, &[], dir.path());
    for key in [
        "fourth_moment_rate",
        "fourth_moment_rate_hard_disk",
        "fourth_moment_rate_isotropic",
    ] {
        let r = &s["results"][key];
        let (v, e, t) = (
            r["value"].as_f64().unwrap(),
            r["stderr"].as_f64().unwrap(),
            r["reference"].as_f64().unwrap(),
        );
        assert!((v - t).abs() < 5.0 * e, "{key}: {v} ± {e} vs {t}");
    }
    assert!(header(dir.path(), "H.csv").starts_with("collisions_per_particle,H"));
    assert!(s["run"]["collisions_per_second_per_core"].as_f64().unwrap() > 1e6);
    assert_refused(bin, &["--n", "10"], "n");
    assert_refused(bin, &["--rule", "sticky"], "rule");
}

#[test]
fn ion_electron_cools_into_a_bound_arrested_state() {
    let bin = env!("CARGO_BIN_EXE_ion-electron");
    let dir = tempfile::tempdir().unwrap();
    let s = quick(bin, &[], dir.path());
    let u = s["results"]["potential_energy_per_particle"]["value"]
        .as_f64()
        .unwrap();
    assert!(u < -1.0, "cold: most particles bound, U/N = {u}");
    assert!(s["results"]["diffusion"]["value"].as_f64().unwrap() < 0.1);
    assert!(s["results"]["psi6"]["value"].is_number());
    assert!(header(dir.path(), "rdf.csv").starts_with("r,g_AA,g_AB,g_BB"));
    assert_refused(bin, &["--n", "7"], "n");
    assert_refused(bin, &["--temperatures", "1,-1"], "temperatures");
    assert_refused(bin, &["--density", "0.95"], "density");
}

#[test]
fn bench_measures_every_queue_and_writes_the_scaling_table() {
    let bin = env!("CARGO_BIN_EXE_bench");
    let dir = tempfile::tempdir().unwrap();
    let s = quick(bin, &["--n-max", "1000", "--densities", "0.3"], dir.path());
    assert!(s["run"]["wall_seconds"].as_f64().unwrap() > 0.0);
    let text = std::fs::read_to_string(dir.path().join("scaling.csv")).unwrap();
    assert!(text.starts_with("queue,n,density,collisions_per_second,bytes_per_particle"));
    for queue in ["cbt4", "cbt", "heap", "calendar", "scan"] {
        assert!(
            text.lines().any(|l| l.starts_with(&format!("{queue},"))),
            "{queue} missing"
        );
    }
    assert_refused(bin, &["--densities", "0.95"], "densities");
    assert_refused(bin, &["--n-max", "10"], "n-max");
    let dir = tempfile::tempdir().unwrap();
    quick(bin, &["--sweep", "--densities", "0.3"], dir.path());
    assert!(
        header(dir.path(), "sweep.csv")
            .starts_with("parameter,value,cell_x,cell_y,density,collisions_per_second")
    );
}
