//! `summary.json` and CSV files in the `--out` folder.
//!
//! `summary.json` holds `"inputs"`, `"run"` and `"results"`; each result is
//! `{"value": x, "stderr": s, "reference": r, "source": "…"}`: the measured value, its error bar,
//! the number it is compared with and where that number comes from.

use engine::Counters;
use serde::Serialize;
use serde_json::{Map, Value, json};
use std::path::{Path, PathBuf};

/// Creates the output folder if needed. Every writer calls it, so a folder appears only when a run
/// has results to put in it.
pub fn ensure_dir(dir: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)
}

/// A headline number with its error bar and what it is compared with.
pub struct Headline {
    /// Measured value.
    pub value: f64,
    /// Standard error, where one applies.
    pub stderr: Option<f64>,
    /// Reference value (theory or the notes), where one exists.
    pub reference: Option<f64>,
    /// Where the reference comes from (equation, table), or how the error bar was made.
    pub source: String,
}

impl Headline {
    /// A measured value with its standard error, `(value, stderr)` as the block averages give
    /// them, against `reference` (from `source`) where there is one.
    pub fn measured((value, stderr): (f64, f64), reference: Option<f64>, source: &str) -> Self {
        Headline {
            value,
            stderr: Some(stderr),
            reference,
            source: source.into(),
        }
    }
}

/// The summary of one run, filled in as the run goes and written once at the end.
#[derive(Default)]
pub struct Summary {
    inputs: Map<String, Value>,
    run: Map<String, Value>,
    results: Map<String, Value>,
}

/// A value as JSON: numbers, strings, lists, and the engine's checked parameters (a density, a disk
/// count) as the numbers they hold.
fn as_value(value: impl Serialize) -> Value {
    serde_json::to_value(value).expect("a plain value serializes to JSON")
}

impl Summary {
    /// Records an input parameter.
    pub fn input(&mut self, key: &str, value: impl Serialize) {
        self.inputs.insert(key.into(), as_value(value));
    }

    /// Records a fact about the run (cost, counts).
    pub fn run(&mut self, key: &str, value: impl Serialize) {
        self.run.insert(key.into(), as_value(value));
    }

    /// Records what the events cost: the collisions, wall hits and cell crossings counted in
    /// `events`, the CPU seconds they took, and the rate per core.
    pub fn cost(&mut self, events: Counters, cpu_seconds: f64) {
        self.run("collisions", events.collisions);
        self.run("wall_hits", events.wall_hits);
        self.run("cell_crossings", events.crossings);
        self.run("cpu_seconds", cpu_seconds);
        self.run(
            "collisions_per_second",
            events.collisions as f64 / cpu_seconds,
        );
    }

    /// Records a headline result.
    pub fn result(&mut self, key: &str, h: Headline) {
        let num = |x: f64| if x.is_finite() { json!(x) } else { Value::Null };
        let v = json!({
            "value": num(h.value),
            "stderr": h.stderr.map_or(Value::Null, num),
            "reference": h.reference.map_or(Value::Null, num),
            "source": h.source,
        });
        self.results.insert(key.into(), v);
    }

    /// Writes `summary.json` into `dir`, with the machine the run was made on in `"run"`
    /// ([`machine`]): every rate and wall time in the file belongs to it.
    pub fn write(&self, dir: &Path) -> std::io::Result<PathBuf> {
        ensure_dir(dir)?;
        let path = dir.join("summary.json");
        let mut run = self.run.clone();
        run.insert("machine".into(), machine().into());
        let v = json!({ "inputs": self.inputs, "run": run, "results": self.results });
        std::fs::write(&path, serde_json::to_string_pretty(&v)? + "\n")?;
        Ok(path)
    }
}

/// The processor this program runs on and how many cores it may use, as "`<model name>` (family F,
/// model M), C cores": the first processor of `/proc/cpuinfo` ("unknown processor" where there is
/// none). The model name alone does not tell a processor's generations apart.
pub fn machine() -> String {
    let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let field = |key: &str| {
        cpuinfo.lines().find_map(|l| {
            let (k, v) = l.split_once(':')?;
            (k.trim() == key).then(|| v.trim().to_string())
        })
    };
    let mut name = field("model name").unwrap_or_else(|| "unknown processor".into());
    if let (Some(family), Some(model)) = (field("cpu family"), field("model")) {
        name += &format!(" (family {family}, model {model})");
    }
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    format!("{name}, {cores} cores")
}

/// A numeric table as a JSON array of objects keyed by `header` (NaN as null), for `summary.json`:
/// the rows of a CSV file in the form scripts read.
pub fn table_json(header: &[&str], rows: &[Vec<f64>]) -> Value {
    let num = |x: f64| if x.is_finite() { json!(x) } else { Value::Null };
    rows.iter()
        .map(|r| {
            Value::Object(
                header
                    .iter()
                    .zip(r)
                    .map(|(k, &x)| (k.to_string(), num(x)))
                    .collect(),
            )
        })
        .collect()
}

/// Writes a CSV file with a header row and numeric rows.
pub fn write_csv(
    dir: &Path,
    name: &str,
    header: &[&str],
    rows: &[Vec<f64>],
) -> std::io::Result<PathBuf> {
    ensure_dir(dir)?;
    let path = dir.join(name);
    let mut w = csv::Writer::from_path(&path)?;
    w.write_record(header)?;
    for row in rows {
        w.write_record(row.iter().map(|x| x.to_string()))?;
    }
    w.flush()?;
    Ok(path)
}

/// The `summary.json` of the run whose output folder is `dir`, as `--merge` reads it; a missing or
/// malformed file is an input error naming `--merge` and the folder.
pub fn read_summary(dir: &Path) -> Result<Value, engine::InputError> {
    let refuse = |what: String| engine::InputError::range("merge", dir.display(), what);
    let text = std::fs::read_to_string(dir.join("summary.json"))
        .map_err(|e| refuse(format!("a run's output folder ({e})")))?;
    serde_json::from_str(&text).map_err(|e| refuse(format!("a summary.json ({e})")))
}

/// The numeric rows of the CSV file `name` in `dir` (its header skipped), as `--merge` reads a
/// sweep's table; `None` if there is no such file, an input error if it is not all numbers.
pub fn read_table(dir: &Path, name: &str) -> Option<Result<Vec<Vec<f64>>, engine::InputError>> {
    let mut reader = csv::Reader::from_path(dir.join(name)).ok()?;
    let refuse = |what: String| engine::InputError::range("merge", dir.display(), what);
    Some(
        reader
            .records()
            .map(|record| {
                let record = record.map_err(|e| refuse(format!("a readable {name} ({e})")))?;
                record
                    .iter()
                    .map(|x| x.parse::<f64>())
                    .collect::<Result<Vec<f64>, _>>()
                    .map_err(|e| refuse(format!("a {name} of numbers ({e})")))
            })
            .collect(),
    )
}
