//! The study driver as users meet it: every binary takes the shared flags and writes to
//! `out/<name>` by default, and the book's template study (`examples/pressure.rs`) runs, measures
//! and refuses bad input as a chapter binary does.
mod common;
use common::*;
use std::path::PathBuf;

/// The example binary, which `cargo test` builds beside the test executables.
fn pressure() -> String {
    let deps = std::env::current_exe().unwrap();
    let examples: PathBuf = deps.parent().unwrap().parent().unwrap().join("examples");
    examples.join("pressure").display().to_string()
}

#[test]
fn every_binary_takes_the_shared_flags_and_defaults_to_its_own_folder() {
    for bin in BINARIES {
        let name = std::path::Path::new(bin)
            .file_name()
            .unwrap()
            .to_str()
            .unwrap();
        let help = String::from_utf8(run(bin, &["--help"]).stdout).unwrap();
        for flag in ["--seed", "--out", "--quick", "--quiet"] {
            assert!(help.contains(flag), "{name} --help lacks {flag}");
        }
        let default = format!("[default: out/{name}]");
        assert!(help.contains(&default), "{name} --help lacks {default}");
    }
}

#[test]
fn the_template_study_measures_z_and_refuses_a_density_past_close_packing() {
    let bin = pressure();
    let dir = tempfile::tempdir().unwrap();
    let s = quick(&bin, &[], dir.path());
    let (z, e) = value(&s, "Z");
    let henderson = s["results"]["Z"]["reference"].as_f64().unwrap();
    // the quick run (20 blocks of 5 collisions per disk) gives Z = 2.0529 ± 0.0062 against
    // Henderson's 2.0638: 1.8 error bars; 0.3 % of Z is allowed besides for the theory's own error
    assert!(e > 0.0 && e < 0.02, "error bar {e}");
    assert!(
        (z - henderson).abs() < 4.0 * e + 0.003 * henderson,
        "Z = {z} ± {e}"
    );
    assert_eq!(s["inputs"]["seed"], 1);
    assert_eq!(s["inputs"]["quick"], true);
    // an ideal gas's Z = 1 is far outside the error bar: the measurement sees the collisions
    assert!((z - 1.0).abs() > 50.0 * e);
    assert_refused(&bin, &["--density", "0.95"], "density");
    assert_refused(&bin, &["--n", "0"], "n ≥ 1");
    assert_refused(&bin, &["--blocks", "1"], "blocks");
    assert_refused(&bin, &["--seed", "x"], "--seed");
}
