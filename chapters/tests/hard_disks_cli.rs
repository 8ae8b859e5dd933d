//! The `hard-disks` binary as a user runs it: outputs, headline keys, and errors.

use std::process::Command;

fn hard_disks(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_hard-disks"))
        .args(args)
        .output()
        .expect("runs")
}

#[test]
fn quick_run_writes_the_documented_outputs_and_agrees_with_theory() {
    let dir = tempfile::tempdir().unwrap();
    let out = hard_disks(&["--quick", "--out", dir.path().to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap())
            .unwrap();
    for key in [
        "Z",
        "chi",
        "collision_frequency",
        "mean_free_path",
        "temperature",
    ] {
        assert!(
            summary["results"][key]["value"].is_number(),
            "results.{key} missing"
        );
    }
    assert!(summary["run"]["collisions_per_second"].as_f64().unwrap() > 0.0);
    // the exact identity between pressure and collision rate holds within 4 error bars
    let id = &summary["results"]["identity_residual"];
    assert!(id["value"].as_f64().unwrap().abs() < 4.0 * id["stderr"].as_f64().unwrap());
    // Henderson's EOS is accurate to ~0.1% at ρ_A = 0.16
    let z = summary["results"]["Z"]["value"].as_f64().unwrap();
    assert!((z / summary["results"]["Z"]["reference"].as_f64().unwrap() - 1.0).abs() < 0.005);
    let csv = std::fs::read_to_string(dir.path().join("speeds.csv")).unwrap();
    assert!(csv.starts_with("speed,density,maxwell"));
    for f in ["speeds.png", "speeds.svg"] {
        assert!(
            dir.path().join(f).metadata().unwrap().len() > 1000,
            "{f} missing"
        );
    }
}

#[test]
fn quick_sweep_writes_the_equation_of_state() {
    let dir = tempfile::tempdir().unwrap();
    let out = hard_disks(&["--quick", "--sweep", "--out", dir.path().to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(dir.path().join("eos.csv")).unwrap();
    assert!(csv.starts_with("density,Z,Z_stderr,Z_henderson"));
    assert_eq!(csv.lines().count(), 5);
}

#[test]
fn same_seed_gives_the_same_results() {
    let run = || {
        let dir = tempfile::tempdir().unwrap();
        let out = hard_disks(&[
            "--quick",
            "--seed",
            "5",
            "--out",
            dir.path().to_str().unwrap(),
        ]);
        assert!(out.status.success());
        let s: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(dir.path().join("summary.json")).unwrap(),
        )
        .unwrap();
        s["results"].to_string()
    };
    assert_eq!(run(), run());
}

#[test]
fn bad_input_exits_2_with_one_line_naming_the_flag_and_writes_nothing() {
    for (args, flag) in [
        (vec!["--density", "0.95"], "density"),
        (vec!["--density", "-0.1"], "density"),
        (vec!["--n", "0"], "n"),
        (vec!["--n", "1"], "n"),
        (vec!["--collisions", "10"], "collisions"),
        (vec!["--blocks", "1"], "blocks"),
        (vec!["--n", "abc"], "--n"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let out_dir = dir.path().join("out");
        let mut all = args.clone();
        all.extend(["--out", out_dir.to_str().unwrap()]);
        let out = hard_disks(&all);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(
            !out_dir.join("summary.json").exists(),
            "{args:?} wrote a summary"
        );
    }
    // a density below close packing that no lattice in a square box of 50 disks can hold
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    let out = hard_disks(&[
        "--n",
        "50",
        "--density",
        "0.9",
        "--quick",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    assert!(!out_dir.exists());
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(String::from_utf8_lossy(&out.stderr).lines().count(), 1);
}
