//! Recording formats: one module per format, each reading bytes or readers and returning a
//! [`Recording`] plus warnings about what it skipped.
//!
//! Partial failure is not failure: a file with a few bad rows still loads, and each skipped row
//! comes back as an [`ImportWarning`] that says where it was. Errors that stop an import say where
//! too; the caller adds the file's name.

use std::fmt;

use handscope_locale::{Locale, Localize};

use crate::format::args as say;
use crate::recording::Recording;
use crate::stream::SampleError;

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
    fn localize(&self, locale: Locale) -> String {
        match self {
            Location::Line(line) => {
                locale.t_args("error-import-line", &[("line", say::int(locale, *line))])
            }
            Location::Byte(offset) => locale.t_args(
                "error-import-byte",
                &[("offset", say::int(locale, *offset))],
            ),
            Location::Stream(name) => {
                locale.t_args("error-import-stream", &[("stream", say::debug(name))])
            }
        }
    }
}

/// What an importer found wrong, said in each language: a catalogue message and its arguments
/// (`error-import-…` in `errors.ftl`), or a sample's own error. Its `Display` is the English text.
#[derive(Clone, Debug, PartialEq)]
pub enum ImportMessage {
    /// A catalogue message by id, with its arguments by name.
    Said {
        /// The message's id.
        id: &'static str,
        /// Its arguments.
        args: Vec<(&'static str, Arg)>,
    },
    /// A sample that could not join its stream.
    Sample(SampleError),
}

/// An argument of an [`ImportMessage`], written in the reader's language when it is said.
#[derive(Clone, Debug, PartialEq)]
pub enum Arg {
    /// A whole number: plain digits in English, the locale's number otherwise.
    Int(u64),
    /// A number as Rust's `{}` writes it in English, the locale's number otherwise.
    Float(f64),
    /// Text the same in every language (a name, a quoted value, a library's message).
    Text(String),
    /// Another message, said in the same language.
    Message(Box<ImportMessage>),
}

impl Arg {
    /// A count or index.
    pub fn count(n: usize) -> Arg {
        Arg::Int(n as u64)
    }

    /// Any value as its `Display` writes it.
    pub fn text(value: impl fmt::Display) -> Arg {
        Arg::Text(value.to_string())
    }

    /// A value as `{:?}` writes it: a quoted name.
    pub fn debug(value: impl fmt::Debug) -> Arg {
        Arg::Text(format!("{value:?}"))
    }

    fn value(&self, locale: Locale) -> handscope_locale::Value<'static> {
        match self {
            Arg::Int(n) => say::int(locale, *n),
            Arg::Float(x) => say::float(locale, *x),
            Arg::Text(text) => say::text(text),
            Arg::Message(message) => say::text(message.localize(locale)),
        }
    }
}

impl From<ImportMessage> for Arg {
    fn from(message: ImportMessage) -> Arg {
        Arg::Message(Box::new(message))
    }
}

impl ImportMessage {
    /// Message `id` with no arguments yet.
    pub fn new(id: &'static str) -> ImportMessage {
        ImportMessage::Said {
            id,
            args: Vec::new(),
        }
    }

    /// The message with one more argument.
    pub fn with(mut self, name: &'static str, arg: impl Into<Arg>) -> ImportMessage {
        if let ImportMessage::Said { args, .. } = &mut self {
            args.push((name, arg.into()));
        }
        self
    }

    /// The catalogue id, if it is a catalogue message.
    pub fn id(&self) -> Option<&'static str> {
        match self {
            ImportMessage::Said { id, .. } => Some(id),
            ImportMessage::Sample(_) => None,
        }
    }
}

impl Localize for ImportMessage {
    fn localize(&self, locale: Locale) -> String {
        match self {
            ImportMessage::Said { id, args } => {
                let values: Vec<(&str, handscope_locale::Value)> = args
                    .iter()
                    .map(|(name, arg)| (*name, arg.value(locale)))
                    .collect();
                locale.t_args(id, &values)
            }
            ImportMessage::Sample(error) => error.localize(locale),
        }
    }
}

/// Something an importer skipped, with where it was.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportWarning {
    /// Where the problem is.
    pub location: Location,
    /// What was wrong and what was done about it.
    pub message: ImportMessage,
}

impl Localize for ImportWarning {
    fn localize(&self, locale: Locale) -> String {
        locale.t_args(
            "error-import-warning",
            &[
                ("location", say::text(self.location.localize(locale))),
                ("message", say::text(self.message.localize(locale))),
            ],
        )
    }
}

handscope_locale::english_display!(Location, ImportMessage, ImportWarning);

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
