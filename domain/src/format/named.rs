//! Reading a recording by its file name: the one dispatch from a name to a reader, shared by the
//! app's page, its worker and the CLI, so all three accept the same files and say the same thing
//! about the ones they refuse.

use handscope_locale::{Locale, Localize, Message};
use std::io::Read;

use super::Imported;
use super::csv::{self, CsvError};
use super::native::{self, Limits, NativeError};
use super::xdf::{self, XdfError, XdfMapping};

/// A format a recording can be read from, known from its file name.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RecordingFormat {
    /// `.hsrec`, the project's format (docs/recording-format.md).
    Native,
    /// `.xdf`, LabRecorder's format.
    Xdf,
    /// `.csv`, one long table (docs/csv.md).
    LongCsv,
}

impl RecordingFormat {
    /// The format `name` names by its extension, case-insensitively; `None` for any other.
    ///
    /// A name ending in `/` is a folder of per-stream CSV files, which the app reads with
    /// [`csv::read_csv_dir`] and keeps in the project's format, so it names [`Native`](Self::Native).
    pub fn of_name(name: &str) -> Option<RecordingFormat> {
        if name.ends_with('/') {
            return Some(RecordingFormat::Native);
        }
        match extension(name)?.as_str() {
            "hsrec" => Some(RecordingFormat::Native),
            "xdf" => Some(RecordingFormat::Xdf),
            "csv" => Some(RecordingFormat::LongCsv),
            _ => None,
        }
    }
}

/// Why a named file could not be read as a recording.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The name's extension is not one of the recording formats.
    #[error("{}", self.localize(Locale::En))]
    UnknownFormat {
        /// The name's extension, lowercased, if it has one.
        extension: Option<String>,
    },
    /// The project's reader refused the file.
    #[error(transparent)]
    Native(#[from] NativeError),
    /// The XDF reader refused the file.
    #[error(transparent)]
    Xdf(#[from] XdfError),
    /// The CSV reader refused the file.
    #[error(transparent)]
    Csv(#[from] CsvError),
    /// The bytes could not be read at all.
    #[error("{}", self.localize(Locale::En))]
    Io(#[from] std::io::Error),
}

impl Localize for ReadError {
    fn message(&self) -> Message {
        match self {
            ReadError::UnknownFormat { extension } => {
                let why = match extension {
                    Some(ext) => Message::with(
                        "error-read-extension",
                        &[("extension", super::args::text(ext))],
                    ),
                    None => Message::new("error-read-no-extension"),
                };
                Message::with("error-read-unknown-format", &[("why", why.into())])
            }
            ReadError::Native(error) => error.message(),
            ReadError::Xdf(error) => error.message(),
            ReadError::Csv(error) => error.message(),
            // The system's own message stays as it is.
            ReadError::Io(error) => {
                Message::with("error-read-io", &[("error", super::args::text(error))])
            }
        }
    }
}

/// Reads the recording in `reader` in the format `name` names ([`RecordingFormat::of_name`]),
/// with the readers' default settings.
///
/// Errors when the name names no recording format, or with the reader's own error (not a
/// recording, truncated, a bad header, …). XDF is read whole into memory; the others stream.
pub fn read_named(name: &str, mut reader: impl Read) -> Result<Imported, ReadError> {
    let Some(format) = RecordingFormat::of_name(name) else {
        return Err(ReadError::UnknownFormat {
            extension: extension(name),
        });
    };
    Ok(match format {
        RecordingFormat::Native => native::read_recording(reader, &Limits::default())?,
        RecordingFormat::Xdf => {
            let mut bytes = Vec::new();
            reader.read_to_end(&mut bytes)?;
            xdf::read_xdf(&bytes, &XdfMapping::default())?
        }
        RecordingFormat::LongCsv => csv::read_long_csv(reader)?,
    })
}

/// The extension of the last path component of `name`, lowercased.
fn extension(name: &str) -> Option<String> {
    let file = name.rsplit(['/', '\\']).next().unwrap_or(name);
    file.rsplit_once('.')
        .filter(|(stem, _)| !stem.is_empty())
        .map(|(_, ext)| ext.to_ascii_lowercase())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_come_from_the_extension_case_insensitively() {
        let cases = [
            ("a.hsrec", Some(RecordingFormat::Native)),
            ("dir/b.XDF", Some(RecordingFormat::Xdf)),
            ("c.Csv", Some(RecordingFormat::LongCsv)),
            ("session-b/", Some(RecordingFormat::Native)),
            ("model.onnx", None),
            ("notes", None),
            (".csv", None),
            ("v1.2/notes", None),
        ];
        for (name, expected) in cases {
            assert_eq!(RecordingFormat::of_name(name), expected, "{name}");
        }
    }

    #[test]
    fn an_unknown_name_is_refused_with_its_extension() {
        let error = read_named("notes.txt", &b"hello"[..]).unwrap_err();
        assert_eq!(
            error.to_string(),
            "not a recording: the extension is .txt, expected .hsrec, .xdf, .csv or a folder of per-stream CSV files"
        );
        let error = read_named("notes", &b"hello"[..]).unwrap_err();
        assert!(
            error.to_string().contains("the name has no extension"),
            "{error}"
        );
    }

    #[test]
    fn each_reader_names_what_is_wrong() {
        let error = read_named("a.hsrec", &b"hello, not a recording"[..]).unwrap_err();
        assert!(matches!(error, ReadError::Native(_)), "{error:?}");
        assert!(
            error.to_string().starts_with("not a Handscope recording"),
            "{error}"
        );
        let error = read_named("a.xdf", &b"hello"[..]).unwrap_err();
        assert!(
            matches!(error, ReadError::Xdf(XdfError::NotXdf)),
            "{error:?}"
        );
        let error = read_named("a.csv", &b""[..]).unwrap_err();
        assert!(matches!(error, ReadError::Csv(_)), "{error:?}");
    }
}
