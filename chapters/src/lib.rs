//! What every chapter binary shares: writing its outputs the same way (DESIGN.md, "Output of every
//! chapter binary") and turning input errors into one line and exit code 2.

pub mod checkpoint;
pub mod fields;
pub mod output;
pub mod plot;
pub mod stationary;

/// Prints an input error as one line naming the parameter and exits with code 2.
pub fn exit_on_input_error<T, E: std::fmt::Display>(r: Result<T, E>) -> T {
    r.unwrap_or_else(|e| {
        eprintln!("error: {e}");
        std::process::exit(2)
    })
}

/// Parses the command line; a malformed argument is reported as clap's first line (which names the
/// flag and what it accepts) and exit code 2. `--help` and `--version` print as usual.
pub fn parse_args<A: clap::Parser>() -> A {
    A::try_parse().unwrap_or_else(|e| {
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
    })
}

/// Whether the flag with id `id` (its long name with `_` for `-`) was given on the command line, as
/// opposed to taking its default.
pub fn given_on_command_line<A: clap::CommandFactory>(id: &str) -> bool {
    A::command()
        .try_get_matches()
        .ok()
        .and_then(|m| m.value_source(id))
        .is_some_and(|s| s == clap::parser::ValueSource::CommandLine)
}
