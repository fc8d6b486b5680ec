//! CSV importers for researchers' tables: one file per stream, or one long table of everything.
//!
//! A directory of per-stream files is one recording too ([`read_csv_dir`]); its files come in as
//! readers named by their role, so the CLI and the page read directories with the same code.
//!
//! Both layouts are described for people who write such files by hand in `docs/csv.md`. The
//! readers are strict about headers and lenient about rows. A header that is not exactly the
//! expected one stops the import, because a renamed or missing column would silently shift every
//! value after it. A bad row is skipped and comes back as an [`ImportWarning`] with its line, so
//! one glitch in an hour of samples does not lose the hour; only when no valid row remains is the
//! import an error.
//!
//! Fields are separated by commas and trimmed of spaces; numbers use a decimal point; lines that
//! start with `#` are comments. Readers take any [`Read`](std::io::Read) and stream through it,
//! and they refuse inputs of more than [`MAX_ROWS`] rows rather than exhaust the memory of a
//! browser tab.

mod dir;
mod layout;
mod long;
mod rows;
mod session;
mod stream;
#[cfg(test)]
mod tests;

pub use dir::{CsvDir, CsvDirError, DirFile, DirFileError, Grouped, group_by_dir, read_csv_dir};
pub use layout::PathFacts;
pub use long::read_long_csv;
pub use session::{SESSION_HEADER, SESSION_KEYS, read_session_csv};
pub use stream::{read_markers_csv, read_segments_csv, read_stream_csv, stream_header};

use crate::format::ImportWarning;
use crate::format::args;
use handscope_locale::{Localize, Message};

/// The most data rows (lines after the header, comments and blank lines aside) an import reads.
///
/// Twenty million rows of 8-channel EMG take about 800 MB in memory, which a wasm32 page can still
/// hold; that is over four days of the armband at 50 Hz, or about ten hours of a whole session in
/// the long layout.
pub const MAX_ROWS: u64 = 20_000_000;

/// The most warnings an import lists; one more warning then says how many were left out.
pub const MAX_WARNINGS: usize = 1000;

/// The first column of a stream file; the stream's channel names follow it.
pub const TIME_COLUMN: &str = "time_s";

/// The header of a segments file.
pub const SEGMENTS_HEADER: [&str; 3] = ["start_s", "end_s", "modality"];

/// The header of a markers file.
pub const MARKERS_HEADER: [&str; 2] = ["time_s", "label"];

/// The header of a long table.
pub const LONG_HEADER: [&str; 4] = ["time_s", "stream", "channel", "value"];

/// The `stream` of a long table's segment rows: `channel` is the modality, `value` the end time.
pub const LONG_SEGMENT: &str = "segment";

/// The `stream` of a long table's marker rows: `channel` is the label, `value` is empty.
pub const LONG_MARKER: &str = "marker";

/// Why a CSV import failed as a whole.
#[derive(Debug, thiserror::Error)]
pub enum CsvError {
    /// The input holds no header row.
    Empty {
        /// The header the layout needs.
        expected: String,
    },
    /// The header ends before one of the layout's columns.
    MissingColumn {
        /// The first missing column.
        column: &'static str,
        /// The header the layout needs.
        expected: String,
    },
    /// A header column has another name than the layout's.
    WrongColumn {
        /// The column's position, counting from 1.
        position: usize,
        /// The column's name in the file.
        found: String,
        /// The name the layout has there.
        column: &'static str,
        /// The header the layout needs.
        expected: String,
    },
    /// The header has more columns than the layout.
    ExtraColumn {
        /// The first extra column's name in the file.
        found: String,
        /// The header the layout needs.
        expected: String,
    },
    /// The input has more rows than an import reads.
    TooManyRows {
        /// [`MAX_ROWS`].
        max_rows: u64,
    },
    /// Every row was skipped, or there were none.
    NoValidRows {
        /// What the layout holds, e.g. `emg samples`.
        what: &'static str,
        /// How many problems were found.
        n_warnings: u64,
        /// The first of them, if any.
        first: Option<ImportWarning>,
    },
    /// The reader failed.
    Read {
        /// The line being read.
        line: u64,
        /// What the CSV reader reported.
        #[source]
        source: csv::Error,
    },
}

impl Localize for CsvError {
    fn message(&self) -> Message {
        match self {
            CsvError::Empty { expected } => {
                Message::with("error-csv-empty", &[("expected", args::debug(expected))])
            }
            CsvError::MissingColumn { column, expected } => Message::with(
                "error-csv-missing-column",
                &[
                    ("column", args::debug(column)),
                    ("expected", args::debug(expected)),
                ],
            ),
            CsvError::WrongColumn {
                position,
                found,
                column,
                expected,
            } => Message::with(
                "error-csv-wrong-column",
                &[
                    ("position", args::count(*position)),
                    ("found", args::debug(found)),
                    ("column", args::debug(column)),
                    ("expected", args::debug(expected)),
                ],
            ),
            CsvError::ExtraColumn { found, expected } => Message::with(
                "error-csv-extra-column",
                &[
                    ("found", args::debug(found)),
                    ("expected", args::debug(expected)),
                ],
            ),
            CsvError::TooManyRows { max_rows } => Message::with(
                "error-csv-too-many-rows",
                &[("max_rows", args::int(*max_rows))],
            ),
            CsvError::NoValidRows {
                what,
                n_warnings,
                first,
            } => {
                let what = match *what {
                    "emg samples" => Message::new("error-csv-what-emg"),
                    "exo samples" => Message::new("error-csv-what-exo"),
                    "tracker samples" => Message::new("error-csv-what-tracker"),
                    "segments" => Message::new("error-csv-what-segments"),
                    "markers" => Message::new("error-csv-what-markers"),
                    other => Message::plain(other),
                };
                let arguments = [
                    ("what", what.into()),
                    ("n_warnings", args::int(*n_warnings)),
                ];
                match first {
                    Some(first) => Message::with(
                        "error-csv-no-valid-rows-first",
                        &[
                            arguments[0].clone(),
                            arguments[1].clone(),
                            ("first", args::message(first)),
                        ],
                    ),
                    None => Message::with("error-csv-no-valid-rows", &arguments),
                }
            }
            CsvError::Read { line, .. } => {
                Message::with("error-csv-read", &[("line", args::int(*line))])
            }
        }
    }
}

handscope_locale::english_display!(CsvError);
