//! Opening recordings by their format, with the file named in every message.
//!
//! `.hsrec` is the project's format, `.xdf` LabRecorder's, `.csv` one long table, and a directory
//! holds one CSV file per stream (`emg.csv`, `exo.csv`, `tracker.csv`, optionally `segments.csv`,
//! `markers.csv` and `session.csv`; docs/csv.md). What a directory's `session.csv` leaves out of
//! its patient, date and session is read from its path where that is
//! `<patient>/<date or day>/<sequence>/` ([`PathFacts`]).

use std::fs::File;
use std::io::BufReader;
use std::path::{Path, PathBuf};

use anyhow::{Context as _, Result, bail};
use handscope_domain::format::Imported;
use handscope_domain::format::csv::{self, DirFile, PathFacts};
use handscope_domain::format::named::{self, RecordingFormat};
use handscope_domain::stream::StreamKind;
use handscope_model_runtime::HandStateModel;
use handscope_trainer::NamedRecording;

/// The largest file the tool reads: far above a day of sessions, far below this machine's memory.
const MAX_FILE_BYTES: u64 = 4 << 30;

/// Reads the recording at `path` and prints its warnings to stderr.
pub fn recording(path: &Path) -> Result<Imported> {
    let imported = read(path).with_context(|| format!("reading {}", path.display()))?;
    for warning in &imported.warnings {
        eprintln!("warning: {warning} in {}", path.display());
    }
    Ok(imported)
}

/// Every recording under `dir`, recursively, sorted by path: `.hsrec`, `.xdf` and long-table
/// `.csv` files, and directories of per-stream CSV files (those holding `emg.csv`, `exo.csv` or
/// `tracker.csv`). Each is named by its path relative to `dir`.
///
/// Errors, naming the file, when one cannot be read; and when there is none.
pub fn recordings_under(dir: &Path) -> Result<Vec<NamedRecording>> {
    let paths = recording_paths(dir)?;
    if paths.is_empty() {
        bail!(
            "no recordings (.hsrec, .xdf, .csv or a directory of per-stream CSV files) under {}",
            dir.display()
        );
    }
    paths
        .iter()
        .map(|path| {
            let name = path.strip_prefix(dir).unwrap_or(path).display().to_string();
            Ok(NamedRecording {
                name,
                recording: recording(path)?.recording,
            })
        })
        .collect()
}

/// Loads the model file at `path`, with the files beside it that hold its weights when it keeps
/// them outside (`model.onnx.data`, as PyTorch's dynamo exporter writes them). A weights file
/// that is not there is named in the error.
pub fn model(path: &Path) -> Result<HandStateModel> {
    let bytes = std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    let loading = || format!("loading the model {}", path.display());
    let folder = path.parent().unwrap_or(Path::new(""));
    let mut weights = Vec::new();
    for name in HandStateModel::weights_files(&bytes).with_context(loading)? {
        let weights_path = folder.join(&name);
        // A name the model gives that is not a plain file name beside it is never opened.
        let beside = Path::new(&name).file_name() == Some(Path::new(&name).as_os_str());
        if beside && weights_path.is_file() {
            let data = std::fs::read(&weights_path)
                .with_context(|| format!("reading {}", weights_path.display()))?;
            weights.push((name, data));
        }
    }
    let weights: Vec<(&str, &[u8])> = weights
        .iter()
        .map(|(name, data)| (name.as_str(), data.as_slice()))
        .collect();
    HandStateModel::from_files(&bytes, &weights).with_context(loading)
}

fn recording_paths(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut paths = Vec::new();
    let mut dirs = vec![dir.to_path_buf()];
    while let Some(dir) = dirs.pop() {
        if is_csv_dir(&dir) {
            paths.push(dir);
            continue;
        }
        let entries =
            std::fs::read_dir(&dir).with_context(|| format!("reading {}", dir.display()))?;
        for entry in entries {
            let path = entry
                .with_context(|| format!("reading {}", dir.display()))?
                .path();
            let is_recording = RecordingFormat::of_name(&path.to_string_lossy()).is_some();
            if path.is_dir() {
                dirs.push(path);
            } else if is_recording {
                paths.push(path);
            }
        }
    }
    paths.sort();
    Ok(paths)
}

fn is_csv_dir(dir: &Path) -> bool {
    StreamKind::ALL
        .iter()
        .any(|&kind| dir.join(DirFile::Stream(kind).name()).is_file())
}

fn read(path: &Path) -> Result<Imported> {
    if path.is_dir() {
        return read_csv_dir(path);
    }
    let size = std::fs::metadata(path)?.len();
    if size > MAX_FILE_BYTES {
        bail!("the file has {size} bytes, more than the {MAX_FILE_BYTES} bytes this tool reads");
    }
    let name = path.to_string_lossy();
    Ok(named::read_named(&name, BufReader::new(File::open(path)?))?)
}

fn read_csv_dir(dir: &Path) -> Result<Imported> {
    let mut files = Vec::new();
    for file in DirFile::ALL {
        let path = dir.join(file.name());
        if path.exists() {
            let reader = File::open(&path).with_context(|| format!("opening {file}"))?;
            files.push((file, BufReader::new(reader)));
        }
    }
    // The file's name is in each warning and error; `recording` adds the directory.
    let mut imported = csv::read_csv_dir(files).strict()?;
    // The whole path, so that `--data P03` still sees `P03/day1/seq1`.
    let path = std::path::absolute(dir).unwrap_or_else(|_| dir.to_path_buf());
    if let Some(facts) = PathFacts::of(&path.to_string_lossy()) {
        facts.fill(&mut imported.recording.metadata);
    }
    Ok(imported)
}
