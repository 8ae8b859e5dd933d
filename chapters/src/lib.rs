//! What every chapter binary shares: writing its outputs the same way (DESIGN.md, "Output of every
//! chapter binary") and turning input errors into one line and exit code 2.

pub mod output;
pub mod plot;

/// Prints an input error as one line naming the parameter and exits with code 2.
pub fn exit_on_input_error<T, E: std::fmt::Display>(r: Result<T, E>) -> T {
    r.unwrap_or_else(|e| {
        eprintln!("error: {e}");
        std::process::exit(2)
    })
}
