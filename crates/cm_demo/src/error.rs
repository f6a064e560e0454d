//! The demo's one error type: a message for the user.

use std::fmt;

/// A failure explained in words (bad path, no Vulkan, ...).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DemoError(String);

impl DemoError {
    /// An error with this message.
    pub fn new(msg: impl Into<String>) -> Self {
        Self(msg.into())
    }
}

impl fmt::Display for DemoError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for DemoError {}

impl From<String> for DemoError {
    fn from(s: String) -> Self {
        Self(s)
    }
}

impl From<ffvk::SnapshotError> for DemoError {
    fn from(e: ffvk::SnapshotError) -> Self {
        Self(format!("cannot read the frame back: {e}"))
    }
}
