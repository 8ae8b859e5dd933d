//! Checkpoint files: the full state of a run, saved so that it can be resumed bit for bit
//! (`--checkpoint FILE` saves on Ctrl-C, `--resume FILE` continues; the book's engine chapter,
//! *Long runs, round-off and restarts*).
//!
//! A file is, in order: the 8 bytes `EDMDCKPT`; the format version (u32, little-endian); the length
//! of the program's name (u16) and the name, so that one binary never resumes another's state; the
//! length of the payload (u64) and its CRC-32; and the payload, the run's state encoded by `postcard`
//! (f64 as their exact bits). A file that is not a checkpoint, of another version or program,
//! truncated, or corrupted is refused with an error that says which.

use rayon::prelude::*;
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// Bumped whenever the layout of any saved state changes.
pub const FORMAT_VERSION: u32 = 8;
const MAGIC: &[u8; 8] = b"EDMDCKPT";

/// Why a checkpoint could not be written or read.
#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    /// The file system refused.
    #[error("checkpoint {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// What the system said.
        source: std::io::Error,
    },
    /// Not a checkpoint, another version, another program, cut short or damaged.
    #[error("checkpoint {path}: {what}")]
    Invalid {
        /// The file.
        path: String,
        /// What is wrong with it.
        what: String,
    },
}

/// Writes `state` of program `program` to `path` atomically: a temporary file, written and flushed to
/// the disk, then renamed over `path`, so that a save interrupted at any moment (even by SIGKILL or
/// a power cut) leaves the previous checkpoint whole.
pub fn save<T: Serialize>(path: &Path, program: &str, state: &T) -> Result<(), CheckpointError> {
    let io = |source| CheckpointError::Io {
        path: path.display().to_string(),
        source,
    };
    let payload = postcard::to_stdvec(state).map_err(|e| CheckpointError::Invalid {
        path: path.display().to_string(),
        what: format!("cannot encode the state: {e}"),
    })?;
    let mut bytes = Vec::with_capacity(payload.len() + 64);
    bytes.extend_from_slice(MAGIC);
    bytes.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    bytes.extend_from_slice(&(program.len() as u16).to_le_bytes());
    bytes.extend_from_slice(program.as_bytes());
    bytes.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    bytes.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
    bytes.extend_from_slice(&payload);
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    let tmp = path.with_extension("partial");
    let mut file = std::fs::File::create(&tmp).map_err(io)?;
    file.write_all(&bytes).map_err(io)?;
    file.sync_all().map_err(io)?;
    drop(file);
    std::fs::rename(&tmp, path).map_err(io)?;
    // the rename itself reaches the disk with the folder's entry
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::File::open(dir)
            .and_then(|d| d.sync_all())
            .map_err(io)?;
    }
    Ok(())
}

/// Reads the state of program `program` from `path`.
pub fn load<T: DeserializeOwned>(path: &Path, program: &str) -> Result<T, CheckpointError> {
    let bytes = std::fs::read(path).map_err(|source| CheckpointError::Io {
        path: path.display().to_string(),
        source,
    })?;
    let invalid = |what: String| CheckpointError::Invalid {
        path: path.display().to_string(),
        what,
    };
    let mut rest: &[u8] = &bytes;
    let mut take = |k: usize, what: &str| -> Result<&[u8], CheckpointError> {
        if rest.len() < k {
            return Err(invalid(format!("truncated (in the {what})")));
        }
        let (head, tail) = rest.split_at(k);
        rest = tail;
        Ok(head)
    };
    if take(8, "header")? != MAGIC {
        return Err(invalid("not a checkpoint file".into()));
    }
    let version = u32::from_le_bytes(take(4, "header")?.try_into().unwrap());
    if version != FORMAT_VERSION {
        return Err(invalid(format!(
            "format version {version}, this program reads version {FORMAT_VERSION}"
        )));
    }
    let name_len = u16::from_le_bytes(take(2, "header")?.try_into().unwrap()) as usize;
    let name = String::from_utf8_lossy(take(name_len, "header")?).into_owned();
    if name != program {
        return Err(invalid(format!("saved by `{name}`, not by `{program}`")));
    }
    let len = u64::from_le_bytes(take(8, "header")?.try_into().unwrap()) as usize;
    let crc = u32::from_le_bytes(take(4, "header")?.try_into().unwrap());
    let payload = take(len, "state")?;
    if crc32fast::hash(payload) != crc {
        return Err(invalid("corrupted (checksum mismatch)".into()));
    }
    let state = postcard::from_bytes(payload)
        .map_err(|e| invalid(format!("cannot decode the state: {e}")))?;
    if !rest.is_empty() {
        return Err(invalid(format!(
            "{} unexpected bytes after the state",
            rest.len()
        )));
    }
    Ok(state)
}

/// The `--checkpoint` and `--resume` flags, flattened into each binary's arguments.
#[derive(clap::Args, Clone, Debug)]
pub struct Flags {
    /// Save the full state to this file while the run goes (every --checkpoint-every seconds), when
    /// it ends, and at its next step on Ctrl-C, to continue it with --resume.
    #[arg(long)]
    pub checkpoint: Option<PathBuf>,
    /// With --checkpoint: seconds of run time between two saves. A run killed at any moment loses
    /// at most this much.
    #[arg(long, default_value_t = 300.0, value_parser = positive_seconds)]
    pub checkpoint_every: f64,
    /// Continue the run saved in this file: to --collisions in total where the binary extends runs
    /// (hard-disks, conduction), else to its planned end. The result is bit for bit that of an
    /// uninterrupted run.
    #[arg(long)]
    pub resume: Option<PathBuf>,
}

/// Parses `--checkpoint-every`: a number of seconds, more than 0.
fn positive_seconds(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(x) if x > 0.0 && x.is_finite() => Ok(x),
        _ => Err(format!("{s}: seconds, more than 0")),
    }
}

impl Default for Flags {
    fn default() -> Self {
        Flags {
            checkpoint: None,
            checkpoint_every: 300.0,
            resume: None,
        }
    }
}

/// A run that advances in steps (a block, a sample of a relaxation curve) and can be saved between
/// any two of them.
pub trait Resumable: Serialize + DeserializeOwned + Send {
    /// Advances by one step; false once the run is complete (then it does nothing).
    fn advance(&mut self) -> bool;
    /// Where the run stands, for the message printed when it is interrupted.
    fn progress(&self) -> String;
    /// Collisions done so far and planned in all, for the progress bar.
    fn collisions(&self) -> (u64, u64);
}

/// How a binary's runs are saved: with `--checkpoint FILE`, to that file every so many seconds of
/// run time and at their end; and on Ctrl-C (to that file, or to `interrupted.ckpt` in the output
/// folder) at the next step of every run.
pub struct Session {
    program: &'static str,
    file: Option<PathBuf>,
    fallback: PathBuf,
    interrupted: Arc<AtomicBool>,
    every: Option<Duration>,
    quiet: bool,
}

impl Session {
    /// Installs the Ctrl-C handler: from now on Ctrl-C asks the runs to stop and be saved.
    pub fn new(program: &'static str, file: Option<PathBuf>, out: &Path) -> Self {
        let interrupted = Arc::new(AtomicBool::new(false));
        let flag = interrupted.clone();
        // one handler per process: a second session in the same process shares the first's flag
        let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));
        Session {
            program,
            file,
            fallback: out.join("interrupted.ckpt"),
            interrupted,
            every: None,
            quiet: false,
        }
    }

    /// Draws no progress bar.
    pub fn quiet(mut self, quiet: bool) -> Self {
        self.quiet = quiet;
        self
    }

    /// Saves to the `--checkpoint` file every `seconds` of run time, besides at the end.
    pub fn every(mut self, seconds: f64) -> Self {
        self.every = Some(Duration::from_secs_f64(seconds));
        self
    }

    /// The context (what the runs are runs of: parameters, plans) and the runs saved in `file` by
    /// this program.
    pub fn resume<C: DeserializeOwned, R: Resumable>(
        &self,
        file: &Path,
    ) -> Result<(C, Vec<R>), CheckpointError> {
        load(file, self.program)
    }

    /// Advances every run to completion, in parallel. With `--checkpoint`, the runs pause at their
    /// next step every period and are saved together; a run resumed from any of these saves ends
    /// bit for bit as an uninterrupted one, since a pause between two steps touches nothing. On
    /// Ctrl-C the runs are saved with `context` and the process exits with code 130, writing no
    /// results; at the end they are saved if `--checkpoint` asked.
    pub fn run<C: Serialize, R: Resumable>(
        &self,
        context: &C,
        mut runs: Vec<R>,
    ) -> Result<Vec<R>, CheckpointError> {
        let period = self.every.filter(|_| self.file.is_some());
        let (done, planned) = runs
            .iter()
            .map(R::collisions)
            .fold((0, 0), |a, b| (a.0 + b.0, a.1 + b.1));
        let bar = crate::progress::collisions(planned, self.quiet);
        bar.set_position(done);
        loop {
            let deadline = period.map(|p| Instant::now() + p);
            let paused = AtomicBool::new(false);
            runs.par_iter_mut().for_each(|r| {
                while !self.interrupted.load(Ordering::SeqCst) {
                    if deadline.is_some_and(|d| Instant::now() >= d) {
                        paused.store(true, Ordering::SeqCst);
                        break;
                    }
                    let before = r.collisions().0;
                    if !r.advance() {
                        break;
                    }
                    bar.inc(r.collisions().0.saturating_sub(before));
                }
            });
            if self.interrupted.load(Ordering::SeqCst) {
                bar.abandon();
                let file = self.file.clone().unwrap_or_else(|| self.fallback.clone());
                save(&file, self.program, &(context, &runs))?;
                let progress: Vec<String> = runs.iter().map(R::progress).collect();
                eprintln!(
                    "interrupted ({}): the state is in {}; continue with --resume {}",
                    progress.join("; "),
                    file.display(),
                    file.display()
                );
                std::process::exit(130);
            }
            if let Some(file) = &self.file {
                save(file, self.program, &(context, &runs))?;
            }
            if !paused.load(Ordering::SeqCst) {
                bar.finish_and_clear();
                return Ok(runs);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_state_comes_back_bit_for_bit_and_damage_is_named() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("run.ckpt");
        let state = (
            vec![0.1f64, -0.0, f64::MIN_POSITIVE, 1e300],
            7u64,
            "x".to_string(),
        );
        save(&path, "test", &state).unwrap();
        let back: (Vec<f64>, u64, String) = load(&path, "test").unwrap();
        assert_eq!(
            back.0.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            state.0.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
        assert_eq!((back.1, &back.2), (state.1, &state.2));
        let err = |bytes: &[u8], program: &str| {
            std::fs::write(&path, bytes).unwrap();
            load::<(Vec<f64>, u64, String)>(&path, program)
                .unwrap_err()
                .to_string()
        };
        save(&path, "test", &state).unwrap();
        let good = std::fs::read(&path).unwrap();
        assert!(err(&good, "other").contains("saved by `test`"));
        assert!(err(&good[..good.len() - 3], "test").contains("truncated"));
        assert!(err(&good[..10], "test").contains("truncated"));
        let mut flipped = good.clone();
        let last = flipped.len() - 2;
        flipped[last] ^= 0x10;
        assert!(err(&flipped, "test").contains("checksum"));
        let mut newer = good.clone();
        newer[8] = 99;
        assert!(err(&newer, "test").contains("version 99"));
        assert!(err(b"hello, world, this is text", "test").contains("not a checkpoint"));
        let mut longer = good.clone();
        longer.push(0);
        assert!(err(&longer, "test").contains("unexpected bytes"));
    }
}
