//! The `conduction` and `thermal-slip` binaries as a user runs them: outputs, headline keys, CSV
//! columns, the physics their quick runs can already show, and one-line errors with exit code 2.

mod common;
use common::{assert_refused, header, quick, value};
use serde_json::Value;
use std::path::Path;

#[test]
fn conduction_balances_the_heat_and_reports_the_conductivity() {
    let bin = env!("CARGO_BIN_EXE_conduction");
    let dir = tempfile::tempdir().unwrap();
    let s = quick(bin, &[], dir.path());
    // the energy the floor gives and the ceiling takes is the energy through the bulk
    let q = value(&s, "q_bulk");
    assert!(q.0 > 0.0, "heat flows up from the hot floor");
    for wall in ["q_wall_bottom", "q_wall_top"] {
        let w = value(&s, wall);
        let sigma = (q.1 * q.1 + w.1 * w.1).sqrt();
        assert!(
            (w.0 - q.0).abs() < 4.0 * sigma,
            "{wall} {w:?} against {q:?}"
        );
    }
    // the walls' temperature jumps shrink the bulk difference, by about what the hit rates say
    let dt = value(&s, "dT_ratio");
    assert!(dt.0 > 0.6 && dt.0 < 0.95, "{dt:?}");
    let jumps = value(&s, "dT_ratio_jumps");
    assert!((jumps.0 - dt.0).abs() < 0.06, "{jumps:?} against {dt:?}");
    // Enskog's conductivity is right to ~10 %; the quick run's error bar is a few per cent
    let k = value(&s, "k_ratio");
    assert!((k.0 - 1.05).abs() < 0.15 && k.1 < 0.1, "{k:?}");
    assert!(s["run"]["collisions_per_second"].as_f64().unwrap() > 0.0);
    assert!(header(dir.path(), "profiles.csv").starts_with("z,rho_A,T,p,eos_ratio"));
    let h = header(dir.path(), "profiles.csv");
    for col in ["eos_ratio", "rho_A_navier_stokes", "T_navier_stokes"] {
        assert!(h.contains(col), "{col} in {h}");
    }
    for f in [
        "profiles.png",
        "profiles.svg",
        "relaxation.png",
        "temperature_map.png",
        "rows.csv",
        "cells.csv",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    assert_refused(bin, &["--ct", "1.2"], "ct");
    assert_refused(bin, &["--fr", "-1"], "fr");
    assert_refused(bin, &["--density", "0.95"], "density");
    assert_refused(bin, &["--n", "0"], "n");
    assert_refused(bin, &["--mesh", "1"], "mesh");
    assert_refused(bin, &["--runs", "0"], "runs");
    assert_refused(bin, &["--sweep", "ct", "--values", "0.5,1.5"], "ct");
    assert_refused(bin, &["--sweep", "temperature"], "sweep");
}

#[test]
fn conduction_sweeps_write_their_table() {
    let bin = env!("CARGO_BIN_EXE_conduction");
    let dir = tempfile::tempdir().unwrap();
    let s = quick(
        bin,
        &["--sweep", "ct", "--values", "0.3,0.6", "--runs", "2"],
        dir.path(),
    );
    assert!(value(&s, "k_ratio").0 > 0.8);
    let text = std::fs::read_to_string(dir.path().join("sweep.csv")).unwrap();
    assert!(text.starts_with("n,density,fr,ct,ct_star"));
    assert_eq!(text.lines().count(), 3, "a header and two states");
    assert!(dir.path().join("ratio_vs_ct.png").exists());
}

#[test]
fn thermal_slip_flows_towards_the_hot_wall() {
    let bin = env!("CARGO_BIN_EXE_thermal-slip");
    let dir = tempfile::tempdir().unwrap();
    let s = quick(bin, &[], dir.path());
    let q8p = value(&s, "q_over_8p");
    assert!(q8p.0 > 0.0, "heat flows up from the hot floor");
    // the gas next to the side walls moves down, towards the hot floor, at about q/(8p) (eq 58)
    let v = value(&s, "v_slip");
    assert!(v.0 < 0.0, "{v:?}");
    assert!(
        (v.0 + q8p.0).abs() < 4.0 * v.1 + 0.3 * q8p.0,
        "{v:?} against −{q8p:?}"
    );
    assert!(value(&s, "pressure").0 > 0.0);
    assert!(header(dir.path(), "profile.csv").starts_with("z,T,v_z_wall"));
    for f in [
        "velocity_field.png",
        "velocity_across.png",
        "temperature.png",
        "table5.csv",
    ] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    assert_refused(bin, &["--t-top", "1.5"], "t-top");
    assert_refused(bin, &["--density", "0.3"], "density");
    assert_refused(bin, &["--blocks", "1"], "blocks");
    assert_refused(bin, &["--measure", "0"], "measure");
}

#[test]
fn convection_measures_the_circulation_and_finds_an_onset() {
    let bin = env!("CARGO_BIN_EXE_convection");
    let dir = tempfile::tempdir().unwrap();
    let s = quick(bin, &[], dir.path());
    assert!(value(&s, "circulation").0 > 0.0);
    // at rest C² is a noise floor; the hotter case (larger Ra) circulates more
    let (hot, mild) = (value(&s, "c2_ra550").0, value(&s, "c2_ra350").0);
    assert!(hot > mild, "{hot} vs {mild}");
    assert!(header(dir.path(), "circulation.csv").starts_with("t,C"));
    for f in ["circulation.png", "roll_ra550.png"] {
        assert!(dir.path().join(f).exists(), "{f}");
    }
    let onset = tempfile::tempdir().unwrap();
    let s = quick(bin, &["--onset"], onset.path());
    let rc = value(&s, "Ra_c").0;
    assert!(rc > 0.0 && rc < 600.0, "{rc}");
    assert!(header(onset.path(), "onset.csv").starts_with("Ra,C2,C2_stderr"));
    // a saved set of runs gives the same results when resumed
    let ckpt = onset.path().join("onset.ckpt");
    let again = onset.path().join("again");
    let first = quick(
        bin,
        &["--onset", "--checkpoint", ckpt.to_str().unwrap()],
        &onset.path().join("first"),
    );
    let resumed = common::resume(bin, &ckpt, &again);
    assert_eq!(first["results"], resumed["results"]);
    assert_refused(
        bin,
        &["--resume", ckpt.to_str().unwrap(), "--fr", "2"],
        "--fr",
    );
    assert_refused(bin, &["--merge", "/no/such/run"], "merge");
    assert_refused(bin, &["--ra", "5000"], "ra");
    assert_refused(bin, &["--fr", "0"], "fr");
    assert_refused(bin, &["--cycle", "10"], "cycle");
    assert_refused(bin, &["--density", "0.7"], "density");
}

#[test]
fn a_resumed_conduction_run_is_bit_for_bit_the_uninterrupted_one() {
    let bin = env!("CARGO_BIN_EXE_conduction");
    let dir = tempfile::tempdir().unwrap();
    let p = |k: &str| dir.path().join(k).to_str().unwrap().to_string();
    let ok = |args: &[&str]| {
        let out = common::run(bin, args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    let base = ["--n", "300", "--relax", "3", "--runs", "2"];
    // eight blocks of 40 000 collisions in one go, or four and then four more
    let mut whole = base.to_vec();
    whole.extend(["--collisions", "320000", "--blocks", "8", "--out"]);
    let whole_dir = p("whole");
    whole.push(&whole_dir);
    ok(&whole);
    let (ckpt, first_dir, second_dir) = (p("run.ckpt"), p("first"), p("second"));
    let mut first = base.to_vec();
    first.extend([
        "--collisions",
        "160000",
        "--blocks",
        "4",
        "--checkpoint",
        &ckpt,
        "--out",
        &first_dir,
    ]);
    ok(&first);
    ok(&[
        "--resume",
        &ckpt,
        "--collisions",
        "320000",
        "--out",
        &second_dir,
    ]);
    let results = |d: &str| {
        let s: Value = serde_json::from_str(
            &std::fs::read_to_string(Path::new(d).join("summary.json")).unwrap(),
        )
        .unwrap();
        s["results"].clone()
    };
    assert_eq!(results(&whole_dir), results(&second_dir));
    for f in ["profiles.csv", "cells.csv", "relaxation.csv"] {
        assert_eq!(
            std::fs::read(Path::new(&whole_dir).join(f)).unwrap(),
            std::fs::read(Path::new(&second_dir).join(f)).unwrap(),
            "{f}"
        );
    }
    assert_refused(bin, &["--resume", &ckpt, "--ct", "0.3"], "--ct");
    assert_refused(bin, &["--sweep", "ct", "--checkpoint", &ckpt], "checkpoint");
    assert_refused(bin, &["--merge", "/no/such/run"], "--sweep");
    assert_refused(bin, &["--sweep", "ct", "--merge", "/no/such/run"], "merge");
}

#[test]
fn an_interrupted_thermal_slip_computation_resumes_bit_for_bit() {
    let bin = env!("CARGO_BIN_EXE_thermal-slip");
    let dir = tempfile::tempdir().unwrap();
    let whole = quick(bin, &[], &dir.path().join("whole"));
    let ckpt = dir.path().join("ts.ckpt");
    let child = std::process::Command::new(bin)
        .args(["--quick", "--checkpoint", ckpt.to_str().unwrap()])
        .args(["--checkpoint-every", "0.3", "--out"])
        .arg(dir.path().join("cut"))
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // the first periodic save says the run is under way, seconds before its end: interrupt it then
    let start = std::time::Instant::now();
    while !ckpt.exists() {
        assert!(start.elapsed().as_secs() < 60, "no checkpoint written");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let kill = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(130),
        "interrupted, saved, exit code 130: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        !dir.path().join("cut").join("summary.json").exists(),
        "no partial result"
    );
    let again = dir.path().join("again");
    let resumed = common::resume(bin, &ckpt, &again);
    assert_eq!(whole["results"], resumed["results"]);
    assert_eq!(
        std::fs::read(dir.path().join("whole").join("profile.csv")).unwrap(),
        std::fs::read(again.join("profile.csv")).unwrap()
    );
}
