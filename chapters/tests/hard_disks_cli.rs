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
    // the rate names the processor it was measured on
    let machine = summary["run"]["machine"].as_str().unwrap();
    assert!(
        machine.ends_with(" cores") && machine.len() > 8,
        "{machine}"
    );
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

#[test]
fn twenty_and_forty_blocks_follow_the_same_trajectory() {
    // closing a block reads the disks' flights without moving them: the run is the same, bit for
    // bit, however many blocks observe it
    let time = |blocks: &str| {
        let dir = tempfile::tempdir().unwrap();
        let out = hard_disks(&[
            "--n",
            "2000",
            "--density",
            "0.5",
            "--collisions",
            "400000",
            "--seed",
            "9",
            "--blocks",
            blocks,
            "--out",
            dir.path().to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let path = dir.path().join("summary.json");
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        summary["run"]["simulated_time"].as_f64().unwrap()
    };
    assert_eq!(time("20").to_bits(), time("40").to_bits());
}

fn results(dir: &std::path::Path) -> serde_json::Value {
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    s["results"].clone()
}

#[test]
fn a_checkpointed_and_resumed_run_is_bit_for_bit_the_uninterrupted_one() {
    let dir = tempfile::tempdir().unwrap();
    let (whole, first, second) = (
        dir.path().join("whole"),
        dir.path().join("first"),
        dir.path().join("second"),
    );
    let file = dir.path().join("run.ckpt");
    let s = |p: &std::path::Path| p.to_str().unwrap().to_string();
    let ok = |args: &[String]| {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = hard_disks(&a);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    };
    let common = ["--n", "400", "--relax", "5"].map(String::from);
    let mut a = common.to_vec();
    a.extend(
        [
            "--collisions",
            "240000",
            "--blocks",
            "6",
            "--out",
            &s(&whole),
        ]
        .map(String::from),
    );
    ok(&a);
    let mut b = common.to_vec();
    b.extend(
        [
            "--collisions",
            "120000",
            "--blocks",
            "3",
            "--out",
            &s(&first),
        ]
        .map(String::from),
    );
    b.extend(["--checkpoint".to_string(), s(&file)]);
    ok(&b);
    ok(&[
        "--resume",
        &s(&file),
        "--collisions",
        "240000",
        "--out",
        &s(&second),
    ]
    .map(String::from));
    assert_eq!(results(&whole), results(&second));
    assert_eq!(
        std::fs::read(whole.join("speeds.csv")).unwrap(),
        std::fs::read(second.join("speeds.csv")).unwrap()
    );
    // a damaged or cut checkpoint is refused, naming what is wrong
    let bytes = std::fs::read(&file).unwrap();
    for (damaged, what) in [
        (bytes[..bytes.len() / 2].to_vec(), "truncated"),
        (
            {
                let mut b = bytes.clone();
                let k = b.len() - 100;
                b[k] ^= 1;
                b
            },
            "checksum",
        ),
    ] {
        let bad = dir.path().join("bad.ckpt");
        std::fs::write(&bad, damaged).unwrap();
        let out = hard_disks(&[
            "--resume",
            bad.to_str().unwrap(),
            "--out",
            &s(&dir.path().join("x")),
        ]);
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains(what) && err.trim().lines().count() == 1,
            "{err}"
        );
        assert!(!dir.path().join("x").exists());
    }
    // the saved run fixes its own parameters
    let out = hard_disks(&[
        "--resume",
        &s(&file),
        "--density",
        "0.3",
        "--out",
        &s(&dir.path().join("y")),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--density"));
}

#[test]
fn ctrl_c_saves_the_run_and_resuming_finishes_it_as_if_uninterrupted() {
    let dir = tempfile::tempdir().unwrap();
    let (whole, rest) = (dir.path().join("whole"), dir.path().join("rest"));
    let file = dir.path().join("int.ckpt");
    let args = |out: &std::path::Path| {
        vec![
            "--n".to_string(),
            "2000".into(),
            "--relax".into(),
            "2".into(),
            "--collisions".into(),
            "40000000".into(),
            "--blocks".into(),
            "400".into(),
            "--out".into(),
            out.to_str().unwrap().into(),
        ]
    };
    let child = Command::new(env!("CARGO_BIN_EXE_hard-disks"))
        .args(args(&dir.path().join("interrupted")))
        .args(["--checkpoint", file.to_str().unwrap()])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let kill = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(130),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("--resume"));
    assert!(
        !dir.path().join("interrupted").join("summary.json").exists(),
        "no partial result"
    );
    // finish a shorter run both ways: 30 blocks of 100 000
    let resumed = hard_disks(&[
        "--resume",
        file.to_str().unwrap(),
        "--collisions",
        "3000000",
        "--out",
        rest.to_str().unwrap(),
    ]);
    let uninterrupted = {
        let mut a = args(&whole);
        a[5] = "3000000".into();
        a[7] = "30".into();
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        hard_disks(&a)
    };
    // the interruption may come later than 30 blocks on a fast machine; then the resume is refused
    if resumed.status.success() {
        assert!(uninterrupted.status.success());
        assert_eq!(results(&whole), results(&rest));
    } else {
        assert!(String::from_utf8_lossy(&resumed.stderr).contains("saved run has measured"));
    }
}
