//! A directory of per-stream files read as one recording: `emg.csv`, `exo.csv`, `tracker.csv`,
//! and optionally `segments.csv`, `markers.csv` and `session.csv` (who and when).
//!
//! The files come in as readers named by their role, not as paths, so the CLI (files on disk) and
//! the page (files picked or dropped in a browser) read a directory with the same code. A file that
//! cannot be read does not stop the others: it comes back in [`CsvDir::failed`], and each caller
//! decides whether that fails the directory (the CLI) or is shown beside what was read (the page).

use handscope_locale::{Localize, Message};
use std::fmt;
use std::io::Read;

use super::{CsvError, read_markers_csv, read_segments_csv, read_session_csv, read_stream_csv};
use crate::format::{ImportWarning, Imported, args};
use crate::stream::StreamKind;

/// The role of one file in a directory, which its name gives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum DirFile {
    /// `emg.csv`, `exo.csv` or `tracker.csv`: one stream's samples.
    Stream(StreamKind),
    /// `segments.csv`: the modality segments.
    Segments,
    /// `markers.csv`: the markers.
    Markers,
    /// `session.csv`: the patient, date, hand and devices.
    Session,
}

impl DirFile {
    /// Every role, in the order a directory is read.
    pub const ALL: [DirFile; 6] = [
        DirFile::Stream(StreamKind::Emg),
        DirFile::Stream(StreamKind::Exo),
        DirFile::Stream(StreamKind::Tracker),
        DirFile::Segments,
        DirFile::Markers,
        DirFile::Session,
    ];

    /// The file's name in the directory, e.g. `exo.csv`.
    pub fn name(self) -> &'static str {
        match self {
            DirFile::Stream(StreamKind::Emg) => "emg.csv",
            DirFile::Stream(StreamKind::Exo) => "exo.csv",
            DirFile::Stream(StreamKind::Tracker) => "tracker.csv",
            DirFile::Segments => "segments.csv",
            DirFile::Markers => "markers.csv",
            DirFile::Session => "session.csv",
        }
    }

    /// The role of a file called `name` (exactly, case and all); `None` for any other file.
    pub fn from_name(name: &str) -> Option<DirFile> {
        DirFile::ALL.into_iter().find(|file| file.name() == name)
    }
}

impl fmt::Display for DirFile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A file of a directory that could not be read.
#[derive(Debug, thiserror::Error)]
pub struct DirFileError {
    /// Which file.
    pub file: DirFile,
    /// Why it could not be read.
    #[source]
    pub error: CsvError,
}

impl Localize for DirFileError {
    fn message(&self) -> Message {
        Message::with(
            "error-csv-dir-file",
            &[
                ("file", crate::format::args::text(self.file)),
                ("error", crate::format::args::message(&self.error)),
            ],
        )
    }
}

handscope_locale::english_display!(DirFileError);

/// What reading a directory gave.
#[derive(Debug, Default)]
pub struct CsvDir {
    /// The recording of every file that could be read. Each warning's message ends with the name
    /// of the file it is about, e.g. `… (in exo.csv)`.
    pub imported: Imported,
    /// The files that could not be read, in [`DirFile::ALL`] order.
    pub failed: Vec<DirFileError>,
}

/// Why a directory is no recording as a whole.
#[derive(Debug, thiserror::Error)]
pub enum CsvDirError {
    /// A file could not be read.
    File(DirFileError),
    /// No stream file was there, or none of them could be read.
    NoStream,
}

impl Localize for CsvDirError {
    fn message(&self) -> Message {
        match self {
            CsvDirError::File(failed) => Message::with(
                "error-csv-dir-reading",
                &[
                    ("file", crate::format::args::text(failed.file)),
                    ("error", crate::format::args::message(&failed.error)),
                ],
            ),
            CsvDirError::NoStream => Message::new("error-csv-dir-no-stream"),
        }
    }
}

handscope_locale::english_display!(CsvDirError);

impl CsvDir {
    /// The files of the stream kinds the recording lacks, e.g. `["exo.csv"]`.
    pub fn missing_streams(&self) -> Vec<DirFile> {
        StreamKind::ALL
            .into_iter()
            .filter(|kind| !self.imported.recording.streams.contains_key(kind))
            .map(DirFile::Stream)
            .collect()
    }

    /// The recording, only if every file was read and one of them holds a stream.
    ///
    /// Errs with the first file that could not be read, or when there is no stream.
    pub fn strict(self) -> Result<Imported, CsvDirError> {
        if let Some(failed) = self.failed.into_iter().next() {
            return Err(CsvDirError::File(failed));
        }
        if self.imported.recording.streams.is_empty() {
            return Err(CsvDirError::NoStream);
        }
        Ok(self.imported)
    }
}

/// Reads a directory's files, each given with its role, into one recording.
///
/// Each file is read as its layout says ([`read_stream_csv`], [`read_segments_csv`],
/// [`read_markers_csv`]); a file that fails is listed in [`CsvDir::failed`] and the others are
/// still read. A role given twice keeps the later file. Nothing here decides that the directory
/// needs a stream; [`CsvDir::strict`] and [`CsvDir::missing_streams`] tell the caller.
pub fn read_csv_dir<R: Read>(files: impl IntoIterator<Item = (DirFile, R)>) -> CsvDir {
    let mut chosen: Vec<(DirFile, R)> = Vec::new();
    for (file, reader) in files {
        chosen.retain(|(kept, _)| *kept != file);
        chosen.push((file, reader));
    }
    chosen.sort_by_key(|(file, _)| *file);
    let mut dir = CsvDir::default();
    for (file, reader) in chosen {
        match read_one(file, reader, &mut dir.imported) {
            Ok(warnings) => {
                dir.imported
                    .warnings
                    .extend(warnings.into_iter().map(|warning| {
                        ImportWarning {
                            message: Message::new("error-import-in-file")
                                .arg("message", warning.message)
                                .arg("file", args::text(file)),
                            ..warning
                        }
                    }));
            }
            Err(error) => dir.failed.push(DirFileError { file, error }),
        }
    }
    dir
}

fn read_one(
    file: DirFile,
    reader: impl Read,
    imported: &mut Imported,
) -> Result<Vec<ImportWarning>, CsvError> {
    let recording = &mut imported.recording;
    Ok(match file {
        DirFile::Stream(kind) => {
            let (stream, warnings) = read_stream_csv(kind, reader)?;
            recording.streams.insert(kind, stream);
            warnings
        }
        DirFile::Segments => {
            let (segments, warnings) = read_segments_csv(reader)?;
            recording.segments = segments;
            warnings
        }
        DirFile::Markers => {
            let (markers, warnings) = read_markers_csv(reader)?;
            recording.markers = markers;
            warnings
        }
        DirFile::Session => {
            let (metadata, warnings) = read_session_csv(reader)?;
            recording.metadata = metadata;
            warnings
        }
    })
}

/// How a set of picked or dropped files is read: each file on its own, or with the other files
/// of its directory as one recording.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Grouped {
    /// The file at this index is read on its own (by its extension).
    Single(usize),
    /// The per-stream files of one directory, by index, read as one recording.
    Dir {
        /// The directory's path, `a/b` without a trailing slash; empty for files given without
        /// one (dropped or picked one by one).
        path: String,
        /// Each file's role and index.
        files: Vec<(DirFile, usize)>,
    },
}

/// Groups files by their directory: `paths` are `/`-separated relative paths (a browser's
/// `webkitRelativePath`, or the bare file name when there is none). In each directory the files
/// named as a directory's files are one recording, the others are read on their own.
///
/// Groups come in the order of their first file; a directory given twice stays one group.
pub fn group_by_dir<'a>(paths: impl IntoIterator<Item = &'a str>) -> Vec<Grouped> {
    let mut groups: Vec<Grouped> = Vec::new();
    for (idx, path) in paths.into_iter().enumerate() {
        let (dir, name) = path.rsplit_once('/').unwrap_or(("", path));
        let Some(file) = DirFile::from_name(name) else {
            groups.push(Grouped::Single(idx));
            continue;
        };
        let group = groups.iter_mut().find_map(|group| match group {
            Grouped::Dir { path, files } if path == dir => Some(files),
            _ => None,
        });
        match group {
            Some(files) => files.push((file, idx)),
            None => groups.push(Grouped::Dir {
                path: dir.to_owned(),
                files: vec![(file, idx)],
            }),
        }
    }
    groups
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::format::native::{Limits, read_recording, write_recording};
    use crate::recording::Modality;

    const EXO: &str =
        "time_s,motor_position_rad,motor_current_a\n0,0.5,1\n0.05,0.25,x\n0.1,0.75,2\n";
    const TRACKER: &str = "time_s,opening_rad\n0,0.1\n0.011,0.2\n";
    const SEGMENTS: &str = "start_s,end_s,modality\n0,1,helping\n2,3,opposing\n";

    fn read(files: &[(&str, &str)]) -> CsvDir {
        read_csv_dir(
            files
                .iter()
                .map(|(name, text)| (DirFile::from_name(name).unwrap(), text.as_bytes())),
        )
    }

    #[test]
    fn names_and_roles_match() {
        for file in DirFile::ALL {
            assert_eq!(DirFile::from_name(file.name()), Some(file));
        }
        assert_eq!(DirFile::from_name("EMG.csv"), None);
        assert_eq!(DirFile::from_name("session.csv"), Some(DirFile::Session));
        assert_eq!(DirFile::from_name("Session.csv"), None);
    }

    #[test]
    fn reads_every_file_and_names_it_in_warnings() {
        let dir = read(&[
            ("segments.csv", SEGMENTS),
            ("exo.csv", EXO),
            ("tracker.csv", TRACKER),
        ]);
        assert!(dir.failed.is_empty());
        assert_eq!(dir.missing_streams(), [DirFile::Stream(StreamKind::Emg)]);
        let recording = &dir.imported.recording;
        assert_eq!(recording.stream(StreamKind::Exo).unwrap().len(), 2);
        assert_eq!(recording.stream(StreamKind::Tracker).unwrap().len(), 2);
        assert_eq!(recording.segments.len(), 2);
        assert_eq!(recording.segments[1].modality, Modality::Opposing);
        let warnings: Vec<String> = dir
            .imported
            .warnings
            .iter()
            .map(ToString::to_string)
            .collect();
        assert_eq!(
            warnings,
            ["line 3: motor_current_a is \"x\", not a finite number; row skipped (in exo.csv)"]
        );
        dir.strict().unwrap();
    }

    #[test]
    fn a_bad_file_is_listed_and_the_others_still_read() {
        let dir = read(&[
            ("exo.csv", "time_s,position,motor_current_a\n0,1,2\n"),
            ("tracker.csv", TRACKER),
            ("markers.csv", "time_s,label\n"),
        ]);
        assert!(dir.imported.recording.stream(StreamKind::Tracker).is_some());
        let failed: Vec<String> = dir.failed.iter().map(ToString::to_string).collect();
        assert_eq!(
            failed,
            [
                "exo.csv: header column 2 is \"position\", not \"motor_position_rad\"; the header \
                 must be \"time_s,motor_position_rad,motor_current_a\"",
                "markers.csv: no valid markers in the CSV input (0 problems)",
            ]
        );
        assert_eq!(
            dir.strict().unwrap_err().to_string(),
            "reading exo.csv: header column 2 is \"position\", not \"motor_position_rad\"; the \
             header must be \"time_s,motor_position_rad,motor_current_a\""
        );
    }

    #[test]
    fn a_directory_without_a_stream_is_no_recording() {
        let dir = read(&[("segments.csv", SEGMENTS)]);
        assert_eq!(dir.missing_streams().len(), 3);
        assert_eq!(
            dir.strict().unwrap_err().to_string(),
            "no emg.csv, exo.csv or tracker.csv in the directory"
        );
    }

    #[test]
    fn the_later_of_two_files_with_one_role_is_kept() {
        let dir = read(&[("tracker.csv", "bad"), ("tracker.csv", TRACKER)]);
        assert!(dir.failed.is_empty());
        assert_eq!(
            dir.imported
                .recording
                .stream(StreamKind::Tracker)
                .unwrap()
                .len(),
            2
        );
    }

    /// The page keeps a directory it read as the project's format; nothing may change on the way.
    #[test]
    fn a_directory_survives_the_native_format_unchanged() {
        let dir = read(&[
            ("exo.csv", EXO),
            ("tracker.csv", TRACKER),
            ("segments.csv", SEGMENTS),
            ("markers.csv", "time_s,label\n0.5,\"cue, open\"\n"),
        ]);
        let recording = dir.strict().unwrap().recording;
        let bytes = write_recording(&recording, Vec::new()).unwrap();
        let back = read_recording(bytes.as_slice(), &Limits::default()).unwrap();
        assert!(back.warnings.is_empty(), "{:?}", back.warnings);
        assert_eq!(back.recording, recording);
    }

    #[test]
    fn files_group_by_their_directory() {
        let groups = group_by_dir([
            "a/emg.csv",
            "a/notes.csv",
            "b/c/exo.csv",
            "a/exo.csv",
            "tracker.csv",
            "session.hsrec",
            "b/c/segments.csv",
        ]);
        let dir = |path: &str, files: &[(DirFile, usize)]| Grouped::Dir {
            path: path.to_owned(),
            files: files.to_vec(),
        };
        let (emg, exo) = (
            DirFile::Stream(StreamKind::Emg),
            DirFile::Stream(StreamKind::Exo),
        );
        assert_eq!(
            groups,
            [
                dir("a", &[(emg, 0), (exo, 3)]),
                Grouped::Single(1),
                dir("b/c", &[(exo, 2), (DirFile::Segments, 6)]),
                dir("", &[(DirFile::Stream(StreamKind::Tracker), 4)]),
                Grouped::Single(5),
            ]
        );
    }
}
