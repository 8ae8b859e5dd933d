//! What every chapter binary shares: the study driver ([`driver`]) that parses its flags, runs,
//! saves and reports it; writing its outputs the same way (`summary.json` and CSV files in the
//! `--out` folder, figures as PNG and SVG); and turning input errors into one line and exit code 2.

pub mod checkpoint;
pub mod driver;
pub mod fields;
pub mod film;
pub mod notebook;
pub mod output;
pub mod plot;
pub mod progress;
pub mod stationary;

/// Prints an input error as one line naming the parameter and exits with code 2.
pub fn exit_on_input_error<T, E: std::fmt::Display>(r: Result<T, E>) -> T {
    r.unwrap_or_else(|e| {
        eprintln!("error: {e}");
        std::process::exit(2)
    })
}

/// Checks, before a run starts, that its output folder can be written: the folder if it exists,
/// else the nearest folder above it, where it would be created. Leaves nothing behind.
pub fn check_output_folder(dir: &std::path::Path) -> Result<(), engine::InputError> {
    check_writable("out", dir)
}

/// The same for the folder `dir` of the flag `name`.
pub fn check_writable(name: &'static str, dir: &std::path::Path) -> Result<(), engine::InputError> {
    let mut existing = dir;
    while !existing.exists() {
        match existing.parent() {
            Some(p) if !p.as_os_str().is_empty() => existing = p,
            _ => {
                existing = std::path::Path::new(".");
                break;
            }
        }
    }
    let refused = |why: String| engine::InputError::range(name, dir.display(), why);
    if !existing.is_dir() {
        return Err(refused(format!(
            "a folder ({} is a file)",
            existing.display()
        )));
    }
    let probe = existing.join(format!(".write-probe-{}", std::process::id()));
    match std::fs::File::create(&probe) {
        Ok(_) => std::fs::remove_file(&probe)
            .map_err(|e| refused(format!("a folder this program can write in ({e})"))),
        Err(e) => Err(refused(format!(
            "a folder this program can write in ({}: {e})",
            existing.display()
        ))),
    }
}

/// Parses the command line of a tool that is not a study (the exercise checker): a malformed
/// argument is clap's first line and exit code 2. Studies parse through [`driver::main`].
pub fn parse_args<A: clap::Parser>() -> A {
    A::try_parse().unwrap_or_else(|e| refuse_arguments(e))
}

/// Ends the program on a command line clap refused: `--help` and `--version` print as usual;
/// anything else prints clap's first line (which names the flag and what it accepts) and exits
/// with code 2.
pub fn refuse_arguments(e: clap::Error) -> ! {
    use clap::error::ErrorKind;
    if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
        e.exit();
    }
    let text = e.to_string();
    eprintln!(
        "{}",
        text.lines().next().unwrap_or("error: invalid arguments")
    );
    std::process::exit(2)
}

/// The book's pages as doc comments, so that their Rust examples compile and run with the tests
/// (`cargo test --doc -p chapters`) and the text cannot drift from the code. Blocks tagged
/// `rust,ignore` (code pulled from the sources with `{{#include}}`), `text` and `sh` are not run.
#[cfg(doctest)]
mod book {
    macro_rules! pages {
        ($($page:ident => $file:literal),* $(,)?) => {
            $(
                #[doc = include_str!(concat!("../../book/src/", $file))]
                struct $page;
            )*
        };
    }
    pages!(
        Introduction => "introduction.md",
        Engine => "engine.md",
        Measurements => "measurements.md",
        Design => "design.md",
        Speed => "speed.md",
        TwoBalls => "two-balls.md",
        HardRods => "hard-rods.md",
        Bouncer => "bouncer.md",
        HardDisks => "hard-disks.md",
        EosResults => "eos-results.md",
        Maxwellization => "maxwellization.md",
        KineticProblems => "kinetic-problems.md",
        IonElectron => "ion-electron.md",
        ThermalSlip => "thermal-slip.md",
        Conduction => "conduction.md",
        Convection => "convection.md",
        Couette => "couette.md",
        Errata => "errata.md",
        Glossary => "glossary.md",
        References => "references.md",
        Instructor => "instructor.md",
        InstructorAnswers => "instructor-answers.md",
    );
}
