//! The one error type of user-facing input: a one-line message naming the bad input.

use std::fmt;

/// Bad input: the message names the input (file, option, value) and says what is wrong with it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InputError(String);

impl InputError {
    pub fn new(msg: impl Into<String>) -> Self {
        // one line, always
        InputError(msg.into().replace('\n', " "))
    }
    pub fn message(&self) -> &str {
        &self.0
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InputError {}
