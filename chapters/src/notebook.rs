//! A study run from a notebook: the chapter binary built and run with the given flags (`--quick`,
//! say) into `target/notebook-runs/<binary>`, then its `summary.json` and CSV columns read back, for
//! a notebook to plot against theory from the engine.
//!
//! ```no_run
//! let run = chapters::notebook::Study::run("thermal-slip", &["--quick"]).unwrap();
//! let slip = run.result("v_slip").unwrap(); // .value, .stderr, .reference
//! let z = run.column("profile.csv", "z").unwrap();
//! # let _ = (slip, z);
//! ```

use crate::output::Headline;
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The outputs of one run of a chapter binary.
pub struct Study {
    /// The folder the run wrote.
    pub dir: PathBuf,
    /// Its `summary.json`.
    pub summary: Value,
}

/// What went wrong in a notebook's run, in one line.
pub type Error = Box<dyn std::error::Error>;

impl Study {
    /// Builds (if needed) and runs `binary` with `args`, from the workspace root, into
    /// `target/notebook-runs/<binary>`, and reads its summary.
    pub fn run(binary: &str, args: &[&str]) -> Result<Self, Error> {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"))
            .parent()
            .ok_or("no workspace")?;
        let dir = root.join("target/notebook-runs").join(binary);
        let status = Command::new(env!("CARGO"))
            .current_dir(root)
            .args(["run", "--release", "--quiet", "--bin", binary, "--"])
            .args(args)
            .arg("--out")
            .arg(&dir)
            .status()?;
        if !status.success() {
            return Err(format!("{binary} {} failed: {status}", args.join(" ")).into());
        }
        let summary = serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json"))?)?;
        Ok(Study { dir, summary })
    }

    /// A headline result of the summary: its value, error bar and reference.
    pub fn result(&self, key: &str) -> Result<Headline, Error> {
        let r = &self.summary["results"][key];
        if r.is_null() {
            return Err(format!("no result {key} in {}", self.dir.display()).into());
        }
        Ok(Headline {
            value: r["value"].as_f64().unwrap_or(f64::NAN),
            stderr: r["stderr"].as_f64(),
            reference: r["reference"].as_f64(),
            source: r["source"].as_str().unwrap_or_default().into(),
        })
    }

    /// A column of one of the run's CSV files, by its header, as numbers (NaN where a cell is not one).
    pub fn column(&self, file: &str, name: &str) -> Result<Vec<f64>, Error> {
        let mut reader = csv::Reader::from_path(self.dir.join(file))?;
        let k = reader
            .headers()?
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| format!("{file} has no column {name}"))?;
        reader
            .records()
            .map(|r| Ok(r?.get(k).and_then(|x| x.parse().ok()).unwrap_or(f64::NAN)))
            .collect()
    }
}
