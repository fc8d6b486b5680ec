//! Recording formats: one module per format, each reading bytes or readers and returning a
//! [`Recording`] plus warnings about what it skipped.
//!
//! Partial failure is not failure: a file with a few bad rows still loads, and each skipped row
//! comes back as an [`ImportWarning`] that says where it was. Errors that stop an import say where
//! too; the caller adds the file's name.

use handscope_locale::{Localize, Message};

use crate::format::args as say;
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

impl Localize for Location {
    fn message(&self) -> Message {
        match self {
            Location::Line(line) => {
                Message::with("error-import-line", &[("line", say::int(*line))])
            }
            Location::Byte(offset) => {
                Message::with("error-import-byte", &[("offset", say::int(*offset))])
            }
            Location::Stream(name) => {
                Message::with("error-import-stream", &[("stream", say::debug(name))])
            }
        }
    }
}

/// Something an importer skipped, with where it was.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportWarning {
    /// Where the problem is.
    pub location: Location,
    /// What was wrong and what was done about it (an `error-import-…` message of `errors.ftl`).
    pub message: Message,
}

impl Localize for ImportWarning {
    fn message(&self) -> Message {
        Message::with(
            "error-import-warning",
            &[
                ("location", say::message(&self.location)),
                ("message", say::message(&self.message)),
            ],
        )
    }
}

handscope_locale::english_display!(Location, ImportWarning);

/// A recording read from a file, and what was skipped on the way.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Imported {
    /// Everything that could be read.
    pub recording: Recording,
    /// What could not, in file order.
    pub warnings: Vec<ImportWarning>,
}

/// The arguments of error texts, from the catalogues' crate (where the other crates find them too).
pub use handscope_locale::args;
pub mod csv;
pub mod frames_csv;
pub mod named;
pub mod native;
pub mod xdf;

#[cfg(test)]
mod error_text_tests {
    use handscope_locale::{Locale, Localize};

    use crate::format::native::NativeError;
    use crate::recording::GivenFactsError;
    use crate::stream::{SampleError, StreamKind};

    #[test]
    fn english_numbers_are_as_format_wrote_them_and_the_others_the_locales() {
        let large = NativeError::TooLarge {
            offset: 123_456,
            max_samples: 10_000_000,
        };
        assert_eq!(
            large.to_string(),
            "byte 123456: more than 10000000 samples, the limit for one recording"
        );
        assert_eq!(
            large.localize(Locale::De),
            "Byte 123.456: mehr als 10.000.000 Messwerte, die Grenze für eine Aufzeichnung"
        );
        let backwards = SampleError::Backwards {
            kind: StreamKind::Emg,
            previous: 2.5,
            time: f64::NAN,
        };
        assert_eq!(
            backwards.to_string(),
            "emg timestamp NaN s goes back before the previous 2.5 s"
        );
        assert!(backwards.localize(Locale::It).contains("NaN s"));
        assert!(backwards.localize(Locale::It).contains("2,5 s"));
    }

    #[test]
    fn a_date_is_asked_for_in_the_languages_own_pattern() {
        let date = GivenFactsError::Date("32/13".to_owned());
        assert_eq!(
            date.to_string(),
            "\"32/13\" is not a date: give it as YYYY-MM-DD, or as \"day N\" where the study \
             numbers its days"
        );
        assert!(date.localize(Locale::It).contains("GG/MM/AAAA"));
        assert!(date.localize(Locale::De).contains("TT.MM.JJJJ"));
    }
}
