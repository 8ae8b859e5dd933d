//! What the CLI tests share: running a binary as a user does, reading what it wrote, and checking
//! that bad input is refused with one line and exit code 2, leaving nothing behind.
#![allow(dead_code)] // each test file uses the helpers it needs

use std::path::Path;
use std::process::{Command, Output};

/// Every binary of the chapters crate: the ten chapter studies and `bench`.
pub const BINARIES: [&str; 11] = [
    env!("CARGO_BIN_EXE_two-balls"),
    env!("CARGO_BIN_EXE_hard-rods"),
    env!("CARGO_BIN_EXE_bouncer"),
    env!("CARGO_BIN_EXE_hard-disks"),
    env!("CARGO_BIN_EXE_maxwellization"),
    env!("CARGO_BIN_EXE_ion-electron"),
    env!("CARGO_BIN_EXE_thermal-slip"),
    env!("CARGO_BIN_EXE_conduction"),
    env!("CARGO_BIN_EXE_convection"),
    env!("CARGO_BIN_EXE_couette"),
    env!("CARGO_BIN_EXE_bench"),
];

pub fn run(bin: &str, args: &[&str]) -> Output {
    Command::new(bin).args(args).output().expect("runs")
}

pub fn quick(bin: &str, extra: &[&str], dir: &Path) -> serde_json::Value {
    let mut args = vec!["--quick", "--out", dir.to_str().unwrap()];
    args.extend(extra);
    let out = run(bin, &args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

pub fn header(dir: &Path, file: &str) -> String {
    let text = std::fs::read_to_string(dir.join(file)).unwrap();
    text.lines().next().unwrap().to_string()
}

pub fn assert_refused(bin: &str, args: &[&str], flag: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    let mut all = args.to_vec();
    all.extend(["--out", out_dir.to_str().unwrap()]);
    let out = run(bin, &all);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim().lines().count(), 1, "one line: {err}");
    assert!(err.contains(flag), "{err} should name {flag}");
    assert!(!out_dir.exists(), "nothing written for {args:?}");
}

/// Runs `bin --resume ckpt --out out` and returns the summary it wrote.
pub fn resume(bin: &str, ckpt: &Path, out: &Path) -> serde_json::Value {
    let o = run(
        bin,
        &[
            "--resume",
            ckpt.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap()
}

/// The value and standard error (NaN if none) of the headline `key` of a summary.
pub fn value(s: &serde_json::Value, key: &str) -> (f64, f64) {
    let r = &s["results"][key];
    (
        r["value"]
            .as_f64()
            .unwrap_or_else(|| panic!("results.{key}")),
        r["stderr"].as_f64().unwrap_or(f64::NAN),
    )
}
