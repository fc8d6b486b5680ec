//! Recording formats: one module per format, each reading bytes or readers and returning a
//! [`Recording`] plus warnings about what it skipped.
//!
//! Partial failure is not failure: a file with a few bad rows still loads, and each skipped row
//! comes back as an [`ImportWarning`] that says where it was. Errors that stop an import say where
//! too; the caller adds the file's name.

use std::fmt;

use crate::recording::Recording;

/// Where in a file something was found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Location {
    /// A text line, counting from 1.
    Line(u64),
    /// A byte offset from the start of the file.
    Byte(u64),
    /// A stream, by its name in the file.
    Stream(String),
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::Line(line) => write!(f, "line {line}"),
            Location::Byte(offset) => write!(f, "byte {offset}"),
            Location::Stream(name) => write!(f, "stream {name:?}"),
        }
    }
}

/// Something an importer skipped, with where it was.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportWarning {
    /// Where the problem is.
    pub location: Location,
    /// What was wrong and what was done about it.
    pub message: String,
}

impl fmt::Display for ImportWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.location, self.message)
    }
}

/// A recording read from a file, and what was skipped on the way.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Imported {
    /// Everything that could be read.
    pub recording: Recording,
    /// What could not, in file order.
    pub warnings: Vec<ImportWarning>,
}
pub mod args;
pub mod csv;
pub mod frames_csv;
pub mod named;
pub mod native;
pub mod xdf;
