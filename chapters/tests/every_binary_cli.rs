//! What every chapter binary owes its user: malformed arguments are refused
//! with exit code 2 and one line naming the flag; the same seed gives the same results, bit for bit;
//! different seeds give independent runs, whose spread matches the block error bars.

mod common;
use common::{BINARIES, run};
use std::path::Path;

fn refused(bin: &str, args: &[&str], names: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    let mut all = args.to_vec();
    all.extend(["--out", out_dir.to_str().unwrap()]);
    let out = run(bin, &all);
    assert_eq!(out.status.code(), Some(2), "{bin} {args:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim().lines().count(), 1, "{bin} {args:?}: {err}");
    assert!(
        err.contains(names),
        "{bin} {args:?}: {err} should name {names}"
    );
    assert!(!out_dir.exists(), "{bin} {args:?} wrote output");
}

#[test]
fn every_binary_refuses_malformed_arguments_in_one_line() {
    for bin in BINARIES {
        refused(bin, &["--seed", "minus-one"], "--seed");
        refused(bin, &["--seed", "-1"], "--seed");
        refused(bin, &["--no-such-flag"], "--no-such-flag");
        refused(bin, &["--quick", "extra"], "extra");
    }
}

fn results(dir: &Path) -> serde_json::Value {
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    serde_json::json!({ "inputs": s["inputs"], "results": s["results"] })
}

/// The CSV files of a run, without the columns that measure wall-clock time (`*seconds*`), which
/// no seed can reproduce.
fn data_files(dir: &Path) -> Vec<(String, String)> {
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "csv"))
        .map(|p| {
            let text = std::fs::read_to_string(&p).unwrap();
            let mut lines = text.lines();
            let header: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
            let keep: Vec<bool> = header.iter().map(|h| !h.contains("seconds")).collect();
            let strip = |line: &str| {
                line.split(',')
                    .zip(&keep)
                    .filter(|(_, k)| **k)
                    .map(|(f, _)| f)
                    .collect::<Vec<_>>()
                    .join(",")
            };
            let joined = header.join(",");
            let body: Vec<String> = std::iter::once(joined.as_str())
                .chain(lines)
                .map(strip)
                .collect();
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                body.join("\n"),
            )
        })
        .collect();
    files.sort();
    files
}

#[test]
fn the_same_seed_gives_the_same_results_bit_for_bit() {
    std::thread::scope(|s| {
        for bin in BINARIES {
            s.spawn(move || {
                let dir = tempfile::tempdir().unwrap();
                let outs: Vec<_> = ["a", "b"]
                    .iter()
                    .map(|k| {
                        let out = dir.path().join(k);
                        let o = run(
                            bin,
                            &["--quick", "--seed", "5", "--out", out.to_str().unwrap()],
                        );
                        assert!(
                            o.status.success(),
                            "{bin}: {}",
                            String::from_utf8_lossy(&o.stderr)
                        );
                        out
                    })
                    .collect();
                let (ra, rb) = (results(&outs[0]), results(&outs[1]));
                assert_eq!(ra["inputs"], rb["inputs"], "{bin}");
                // bench measures speed, which is not reproducible: its results and tables are
                // timings
                if !bin.ends_with("bench") {
                    assert_eq!(ra["results"], rb["results"], "{bin}");
                    let (a, b) = (data_files(&outs[0]), data_files(&outs[1]));
                    assert!(!a.is_empty(), "{bin} wrote no data");
                    let differ: Vec<&String> = a
                        .iter()
                        .zip(&b)
                        .filter(|(x, y)| x != y)
                        .map(|(x, _)| &x.0)
                        .collect();
                    assert!(
                        differ.is_empty() && a.len() == b.len(),
                        "{bin}: {differ:?} differ"
                    );
                }
            });
        }
    });
}

#[test]
fn independent_seeds_scatter_as_the_block_error_bars_say() {
    let bin = env!("CARGO_BIN_EXE_hard-disks");
    let seeds: Vec<u64> = (1..=10).collect();
    let runs: Vec<(f64, f64)> = std::thread::scope(|s| {
        let handles: Vec<_> = seeds
            .iter()
            .map(|&seed| {
                s.spawn(move || {
                    let dir = tempfile::tempdir().unwrap();
                    let seed = seed.to_string();
                    let o = run(
                        bin,
                        &[
                            "--quick",
                            "--n",
                            "500",
                            "--seed",
                            &seed,
                            "--out",
                            dir.path().to_str().unwrap(),
                        ],
                    );
                    assert!(o.status.success());
                    let r = results(dir.path());
                    let z = &r["results"]["Z"];
                    (z["value"].as_f64().unwrap(), z["stderr"].as_f64().unwrap())
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let k = runs.len() as f64;
    let mean = runs.iter().map(|r| r.0).sum::<f64>() / k;
    let spread = (runs.iter().map(|r| (r.0 - mean).powi(2)).sum::<f64>() / (k - 1.0)).sqrt();
    let block = (runs.iter().map(|r| r.1 * r.1).sum::<f64>() / k).sqrt();
    // with 10 seeds the sample spread is known to about ±25 %; blocks that were correlated would
    // make the block error bars too small, and correlated seeds would make the spread too small
    let ratio = spread / block;
    assert!(
        (0.5..2.0).contains(&ratio),
        "seed spread {spread:e} against block error {block:e}"
    );
    // and no two seeds gave the same run
    for i in 0..runs.len() {
        for j in i + 1..runs.len() {
            assert_ne!(runs[i].0, runs[j].0);
        }
    }
}

#[test]
fn an_output_folder_that_cannot_be_written_is_refused_before_the_run() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("a-file");
    std::fs::write(&file, "not a folder").unwrap();
    for bin in BINARIES {
        for out in [
            file.join("out"),
            Path::new("/proc/no-such-folder").to_path_buf(),
        ] {
            let start = std::time::Instant::now();
            let result = run(bin, &["--quick", "--out", out.to_str().unwrap()]);
            let err = String::from_utf8_lossy(&result.stderr);
            assert_eq!(result.status.code(), Some(2), "{bin} --out {out:?}: {err}");
            assert_eq!(err.trim().lines().count(), 1, "{bin}: {err}");
            assert!(err.contains("out"), "{bin}: {err}");
            // reported at once, not after the run
            assert!(start.elapsed().as_secs_f64() < 2.0, "{bin} ran first");
        }
    }
}
