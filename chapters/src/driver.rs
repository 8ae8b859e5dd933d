//! The study driver: everything a chapter binary does that is not its physics.
//!
//! A study is a clap parser of its own flags that implements [`Study`]: its name, the flags every
//! study shares ([`Common`]: `--seed`, `--out`, `--quick`, `--quiet`), the checkpoint flags if its
//! runs can be saved ([`checkpoint::Flags`]), the checks of its inputs, and [`Study::run`], which
//! composes the scene, measures, analyses and reports. [`main`] does the rest:
//! - parses the command line once, with `--out` defaulting to `out/<name>`; a malformed flag is
//!   one line and exit code 2;
//! - checks, before anything runs, that `--out` can be written, then the study's own checks;
//! - with `--resume`, refuses the flags that the saved run fixes;
//! - hands the study a [`Driver`], which resumes or starts its runs and advances them in blocks
//!   under checkpoints and a progress bar ([`Driver::advance`]), runs sweeps in parallel
//!   ([`Driver::sweep`]), and starts and writes the summary ([`Driver::summary`],
//!   [`Driver::write_summary`]);
//! - turns an input error found later into one line and exit code 2, and any other failure into
//!   one line and exit code 1.
//!
//! # Adding a study
//!
//! Write the study's flags as a clap parser that flattens [`Common`], implement [`Study`] for it,
//! and make `main` call [`main`]. This complete study (`chapters/examples/pressure.rs`, run by
//! `cargo run --release -p chapters --example pressure -- --quick`) measures the compressibility
//! factor Z of hard disks against Henderson's equation of state; the book's *Design* chapter walks
//! through it:
//!
#![doc = "```no_run"]
#![doc = include_str!("../examples/pressure.rs")]
#![doc = "```"]

use crate::checkpoint::{self, Resumable, Session};
use crate::output::Summary;
use engine::InputError;
use indicatif::ProgressBar;
use rayon::prelude::*;
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::path::{Path, PathBuf};

/// What [`Study::run`] returns: nothing, or the failure that ends the run.
pub type RunResult = Result<(), Box<dyn std::error::Error>>;

/// The flags every study takes.
#[derive(clap::Args, Clone, Debug)]
pub struct Common {
    /// Seed of the random initial state; the same seed and binary give the same bits.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
    /// A reduced run that finishes in seconds.
    #[arg(long)]
    pub quick: bool,
    /// No progress bar (it is drawn on stderr only when stderr is a terminal).
    #[arg(long)]
    pub quiet: bool,
}

impl Common {
    /// `full`, or at most `quick` under `--quick`: the size of a reduced run.
    pub fn reduced<T: Ord>(&self, full: T, quick: T) -> T {
        if self.quick { full.min(quick) } else { full }
    }
}

/// A chapter binary's study: its flags (a clap parser that flattens [`Common`], and
/// [`checkpoint::Flags`] if its runs can be saved and resumed) and what it does with them.
pub trait Study: clap::Parser {
    /// The binary's name: its default output folder is `out/<NAME>`, and its checkpoints carry it.
    const NAME: &'static str;
    /// The flags (clap ids) that describe a run, which `--resume` takes from the checkpoint:
    /// giving one with `--resume` is refused. `seed` and `quick` always are; the id of a flattened
    /// struct's group (such as `"Schedule"`) stands for all its flags.
    const FIXED_BY_CHECKPOINT: &'static [&'static str] = &[];
    /// What the checkpoint fixes, in words, for the refusal: what may be given with `--resume`.
    const RESUME_ACCEPTS: &'static str = "--out and --checkpoint";
    /// Defaults of flags the study shares with others but sets for itself (clap id, value): the
    /// lengths of a [`crate::stationary::Schedule`], for one.
    const DEFAULTS: &'static [(&'static str, &'static str)] = &[];

    /// Checks the inputs beyond what parsing checks: a value out of its range, flags that
    /// contradict each other.
    fn check(&self) -> Result<(), InputError> {
        Ok(())
    }
    /// Runs the study: the scene, the measurement, the analysis and the report.
    fn run(&self, driver: &Driver) -> RunResult;
}

/// A computation in stages (one state after another, or one phase after another), each a set of
/// runs advanced together; a checkpoint holds the stages done and the runs of the current one.
pub trait Stages: Serialize + DeserializeOwned {
    /// One run of a stage.
    type Run: Resumable;
    /// The fresh runs of the next stage, or `None` when every stage is done.
    fn next_runs(&self) -> Option<Vec<Self::Run>>;
    /// Records the finished runs of the current stage.
    fn record(&mut self, runs: Vec<Self::Run>);
}

/// What a study's run is given: the shared flags, and the machinery to run, save and report.
pub struct Driver {
    name: &'static str,
    common: Common,
    saving: checkpoint::Flags,
}

impl Driver {
    /// A driver for the study `name` with these flags, as [`main`] makes it (and a test may).
    pub fn new(name: &'static str, common: Common, saving: Option<checkpoint::Flags>) -> Self {
        Driver {
            name,
            common,
            saving: saving.unwrap_or_default(),
        }
    }

    /// The output folder.
    pub fn out(&self) -> &Path {
        &self.common.out
    }
    /// The seed of the random initial state.
    pub fn seed(&self) -> u64 {
        self.common.seed
    }
    /// Whether this is the reduced run of `--quick`.
    pub fn quick(&self) -> bool {
        self.common.quick
    }
    /// Whether progress bars are hidden.
    pub fn quiet(&self) -> bool {
        self.common.quiet
    }
    /// The checkpoint being resumed, with `--resume`.
    pub fn resume_file(&self) -> Option<&Path> {
        self.saving.resume.as_deref()
    }
    /// Whether the run is saved, with `--checkpoint` or `--resume`.
    pub fn checkpointed(&self) -> bool {
        self.saving.checkpoint.is_some() || self.saving.resume.is_some()
    }

    /// The checkpoint session of this run: its file and period, and whether it draws a bar; on
    /// Ctrl-C it saves to the `--checkpoint` file, or to `interrupted.ckpt` in the output folder.
    pub fn session(&self) -> Session {
        Session::new(self.name, self.saving.checkpoint.clone(), self.out())
            .every(self.saving.checkpoint_every)
            .quiet(self.quiet())
    }

    /// The context and runs saved in the `--resume` file, or `None` for a fresh start; a file that
    /// is not this program's checkpoint is one line and exit code 2.
    pub fn resumed<C: DeserializeOwned, R: Resumable>(&self) -> Option<(C, Vec<R>)> {
        let file = self.resume_file()?;
        Some(crate::exit_on_input_error(self.session().resume(file)))
    }

    /// Advances `runs` to completion in parallel, in their blocks, with a progress bar over their
    /// collisions, saved with `context` every `--checkpoint-every` seconds and at the end when
    /// `--checkpoint` asks, and on Ctrl-C (exit code 130, no results).
    pub fn advance<C: Serialize, R: Resumable>(
        &self,
        context: &C,
        runs: Vec<R>,
    ) -> Result<Vec<R>, checkpoint::CheckpointError> {
        self.session().run(context, runs)
    }

    /// Runs a computation in stages to its end: fresh from `fresh`, or from the `--resume`
    /// checkpoint (the stages done, and the runs of the one under way). Each stage's runs advance
    /// together under [`Driver::advance`], saved with the stages done so far. Returns the
    /// finished stages and the wall seconds this session took.
    pub fn run_stages<S: Stages>(
        &self,
        fresh: impl FnOnce() -> Result<S, InputError>,
    ) -> Result<(S, f64), Box<dyn std::error::Error>> {
        let clock = std::time::Instant::now();
        let session = self.session();
        let (mut stages, mut pending) = match self.resumed::<S, S::Run>() {
            Some((stages, runs)) => (stages, Some(runs)),
            None => (fresh()?, None),
        };
        while let Some(runs) = pending.take().or_else(|| stages.next_runs()) {
            let runs = session.run(&stages, runs)?;
            stages.record(runs);
        }
        Ok((stages, clock.elapsed().as_secs_f64()))
    }

    /// Runs `work` on every point of a sweep, in parallel over the cores, with a bar counting the
    /// points done (`unit` names them); the results come back in the points' order.
    pub fn sweep<P: Sync, T: Send>(
        &self,
        points: &[P],
        unit: &str,
        work: impl Fn(&P) -> T + Sync + Send,
    ) -> Vec<T> {
        let bar = self.steps(points.len() as u64, unit);
        let results = points
            .par_iter()
            .map(|p| {
                let t = work(p);
                bar.inc(1);
                t
            })
            .collect();
        bar.finish_and_clear();
        results
    }

    /// A bar over `total` pieces of the study (stages, columns, runs), named by `unit`.
    pub fn steps(&self, total: u64, unit: &str) -> ProgressBar {
        crate::progress::steps(total, unit, self.quiet())
    }

    /// A bar over `total` collisions.
    pub fn collisions(&self, total: u64) -> ProgressBar {
        crate::progress::collisions(total, self.quiet())
    }

    /// A summary with the shared inputs (`seed`, `quick`) filled in.
    pub fn summary(&self) -> Summary {
        let mut s = Summary::default();
        s.input("seed", self.seed());
        s.input("quick", self.quick());
        if let Some(file) = self.resume_file() {
            s.input("resumed_from", file.display().to_string());
        }
        s
    }

    /// Writes `summary.json` into the output folder.
    pub fn write_summary(&self, summary: &Summary) -> std::io::Result<PathBuf> {
        summary.write(self.out())
    }
}

/// Runs the study `S` as a binary's `main`: parses, checks, runs, and exits with code 2 on an input
/// error (one line naming the parameter and its range), 1 on any other failure.
pub fn main<S: Study>() {
    let (args, driver) = parse::<S>();
    crate::exit_on_input_error(args.check());
    if let Err(e) = args.run(&driver) {
        eprintln!("error: {e}");
        let input = e.downcast_ref::<InputError>().is_some();
        std::process::exit(if input { 2 } else { 1 });
    }
}

/// Parses the command line of `S` once, `--out` defaulting to `out/<NAME>`, into the study's flags
/// and its driver (the shared flags and the checkpoint flags, read from the same matches): a
/// malformed flag is clap's first line (which names the flag and what it accepts) and exit code
/// 2; `--help` and `--version` print as usual. Then refuses an `--out` that cannot be written and,
/// with `--resume`, the flags that the checkpoint fixes, in the same way, before anything runs.
fn parse<S: Study>() -> (S, Driver) {
    use clap::FromArgMatches;
    let refuse = crate::refuse_arguments;
    let default_out: &'static str = Box::leak(format!("out/{}", S::NAME).into_boxed_str());
    let mut command = S::command().mut_arg("out", |a| a.default_value(default_out).required(false));
    for &(id, value) in S::DEFAULTS {
        command = command.mut_arg(id, |a| a.default_value(value).required(false));
    }
    // a study that can be saved flattens the checkpoint flags; the others have no --resume
    let saves = command
        .get_arguments()
        .any(|a| a.get_id() == "checkpoint_every");
    // the seed and --quick always come from the checkpoint; a group's id (a flattened struct's,
    // such as "Schedule") stands for all its flags
    let fixed: Vec<String> = ["seed", "quick"]
        .iter()
        .chain(S::FIXED_BY_CHECKPOINT)
        .flat_map(
            |&id| match command.get_groups().find(|g| g.get_id() == id) {
                Some(group) => group.get_args().map(|a| a.to_string()).collect(),
                None => vec![id.to_string()],
            },
        )
        .collect();
    let matches = command.try_get_matches().unwrap_or_else(|e| refuse(e));
    let args = S::from_arg_matches(&matches).unwrap_or_else(|e| refuse(e));
    let common = Common::from_arg_matches(&matches).unwrap_or_else(|e| refuse(e));
    let saving =
        saves.then(|| checkpoint::Flags::from_arg_matches(&matches).unwrap_or_else(|e| refuse(e)));
    crate::exit_on_input_error(crate::check_output_folder(&common.out));
    let given = |id: &&String| {
        matches
            .value_source(id)
            .is_some_and(|s| s == clap::parser::ValueSource::CommandLine)
    };
    if saving.as_ref().is_some_and(|s| s.resume.is_some())
        && let Some(flag) = fixed.iter().find(given)
    {
        crate::exit_on_input_error::<(), _>(Err(InputError::Contradiction(format!(
            "--{} with --resume: the saved run fixes it; give only {}",
            flag.replace('_', "-"),
            S::RESUME_ACCEPTS
        ))));
    }
    (args, Driver::new(S::NAME, common, saving))
}
