//! Input errors: every way a scene can be asked for that cannot be built.
//!
//! Each variant names the parameter and its allowed range, so that a binary can print the message as its
//! one line and exit with code 2.

use thiserror::Error;

/// A scene parameter outside its allowed range, or parameters that contradict each other.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum InputError {
    /// A parameter outside its range; `allowed` says the range in words.
    #[error("{name} = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// The parameter (as the flag a user types, without dashes).
        name: &'static str,
        /// The value given, as text.
        value: String,
        /// The allowed range, in words.
        allowed: String,
    },
    /// Parameters that cannot hold together (e.g. one periodic side facing a wall).
    #[error("{0}")]
    Contradiction(String),
}

impl InputError {
    /// Shorthand for [`InputError::OutOfRange`].
    pub fn range(name: &'static str, value: impl ToString, allowed: impl Into<String>) -> Self {
        InputError::OutOfRange {
            name,
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}
