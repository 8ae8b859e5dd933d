//! Runs that survive faults: a `hard-disks` run killed with SIGKILL at ten moments drawn at random
//! (while it computes, and while it writes its checkpoint, which it does every 0.05 s here), and
//! resumed after each kill from whatever checkpoint is on the disk, ends with the summary and the
//! speed histogram of an uninterrupted run, bit for bit. A checkpoint file left half-written by a
//! kill, or one that is cut, damaged, foreign or of another version, is handled: the first is never
//! read, the others are refused with one line and exit code 2. And the progress bar shows on a
//! terminal, not with `--quiet`, and never in a pipe.
use std::path::Path;
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_hard-disks");

fn run(args: &[&str]) -> Output {
    Command::new(BIN).args(args).output().expect("runs")
}

/// The flags of the run: 2000 disks, 6·10⁶ collisions in 60 blocks.
const RUN: [&str; 8] = [
    "--n", "2000", "--relax", "2", "--blocks", "60", "--seed", "3",
];
const COLLISIONS: &str = "6000000";

fn summary(dir: &Path) -> (serde_json::Value, Vec<u8>) {
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    (
        s["results"].clone(),
        std::fs::read(dir.join("speeds.csv")).unwrap(),
    )
}

/// The arguments that start the run, or continue it from `file` when there is one.
fn start_or_resume(file: &Path, out: &Path) -> Vec<String> {
    let mut args: Vec<String> = if file.exists() {
        vec!["--resume".into(), file.to_str().unwrap().into()]
    } else {
        RUN.iter().map(|s| s.to_string()).collect()
    };
    args.extend(
        [
            "--collisions",
            COLLISIONS,
            "--checkpoint",
            file.to_str().unwrap(),
            "--checkpoint-every",
            "0.05",
            "--out",
            out.to_str().unwrap(),
        ]
        .map(String::from),
    );
    args
}

#[test]
fn a_run_killed_ten_times_and_resumed_ends_as_the_uninterrupted_one() {
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole");
    let mut args: Vec<&str> = RUN.to_vec();
    args.extend(["--collisions", COLLISIONS, "--out", whole.to_str().unwrap()]);
    let out = run(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );

    let file = dir.path().join("run.ckpt");
    let killed = dir.path().join("killed");
    // moments drawn from a fixed sequence (a linear congruential generator): 80–700 ms into each
    // attempt, which at this size covers the relaxation, the blocks and the saves between them
    let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut kills = 0;
    let mut resumed_from_a_checkpoint = 0;
    while kills < 10 {
        x = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let wait = 80 + (x >> 33) % 620;
        let had_file = file.exists();
        let mut child = Command::new(BIN)
            .args(start_or_resume(&file, &killed))
            .stderr(std::process::Stdio::null())
            .stdout(std::process::Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_millis(wait));
        if child.try_wait().unwrap().is_some() {
            break; // it finished before the kill: nothing left to interrupt
        }
        child.kill().unwrap(); // SIGKILL: no handler runs, nothing is flushed
        child.wait().unwrap();
        kills += 1;
        resumed_from_a_checkpoint += had_file as u32;
        assert!(
            !killed.join("summary.json").exists(),
            "a killed run left a summary"
        );
    }
    eprintln!(
        "{kills} kills, {resumed_from_a_checkpoint} of them in runs resumed from a checkpoint"
    );
    assert!(kills >= 5, "only {kills} kills landed before the run ended");
    assert!(
        resumed_from_a_checkpoint >= 3,
        "the checkpoints were not used"
    );
    let last: Vec<String> = start_or_resume(&file, &killed);
    let out = run(&last.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(summary(&whole), summary(&killed));
}

#[test]
fn a_half_written_checkpoint_is_never_read_and_bad_ones_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("run.ckpt");
    let first = dir.path().join("first");
    let mut args: Vec<&str> = RUN.to_vec();
    args.extend([
        "--collisions",
        "100000",
        "--checkpoint",
        file.to_str().unwrap(),
        "--out",
        first.to_str().unwrap(),
    ]);
    assert!(run(&args).status.success());
    let good = std::fs::read(&file).unwrap();
    // what a kill during a save leaves: the temporary file, cut short, beside the whole checkpoint
    std::fs::write(file.with_extension("partial"), &good[..good.len() / 3]).unwrap();
    let resumed = dir.path().join("resumed");
    let out = run(&[
        "--resume",
        file.to_str().unwrap(),
        "--collisions",
        "200000",
        "--out",
        resumed.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // and a checkpoint cut, damaged, of another program or of another format version: one line,
    // exit code 2, nothing written
    let mut foreign = good.clone();
    foreign[14] ^= 0x20; // a letter of the program's name
    let mut version = good.clone();
    version[8] = version[8].wrapping_add(1);
    let mut damaged = good.clone();
    let k = damaged.len() - 50;
    damaged[k] ^= 1;
    for (bytes, what) in [
        (good[..good.len() - 7].to_vec(), "truncated"),
        (damaged, "checksum"),
        (foreign, "saved by"),
        (version, "version"),
    ] {
        let bad = dir.path().join("bad.ckpt");
        std::fs::write(&bad, bytes).unwrap();
        let nothing = dir.path().join("nothing");
        let out = run(&[
            "--resume",
            bad.to_str().unwrap(),
            "--out",
            nothing.to_str().unwrap(),
        ]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{what}: {err}");
        assert!(
            err.contains(what) && err.trim().lines().count() == 1,
            "{err}"
        );
        assert!(!nothing.exists());
    }
}

#[test]
fn a_bad_checkpoint_period_is_refused() {
    for bad in ["0", "-1", "soon"] {
        let out = run(&["--checkpoint-every", bad, "--quick"]);
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("checkpoint-every") && err.trim().lines().count() == 1,
            "{err}"
        );
    }
}

/// What a run writes to a terminal (through `script`, which gives it one).
fn on_a_terminal(bin: &str, args: &[&str]) -> String {
    let command = std::iter::once(bin)
        .chain(args.iter().copied())
        .collect::<Vec<_>>()
        .join(" ");
    let out = Command::new("script")
        .args(["-q", "-e", "-c", &command, "/dev/null"])
        .output()
        .expect("script (util-linux) runs");
    assert!(out.status.success(), "{command}");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn a_terminal_sees_the_progress_bar_and_quiet_hides_it() {
    let dir = tempfile::tempdir().unwrap();
    for bin in [BIN, env!("CARGO_BIN_EXE_couette")] {
        let out = |name: &str| dir.path().join(name).to_str().unwrap().to_string();
        let shown = on_a_terminal(bin, &["--quick", "--out", &out("a")]);
        assert!(
            shown.contains("collisions,") && shown.contains("left"),
            "{bin}: no bar"
        );
        let hidden = on_a_terminal(bin, &["--quick", "--quiet", "--out", &out("b")]);
        assert!(!hidden.contains("collisions,"), "{bin} --quiet drew a bar");
        // and a pipe, as in every other test, never gets one
        let piped = Command::new(bin)
            .args(["--quick", "--out", &out("c")])
            .output()
            .unwrap();
        assert!(!String::from_utf8_lossy(&piped.stderr).contains("collisions,"));
    }
}
