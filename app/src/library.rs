//! What the page has loaded: recordings, their estimates and the model, as plain values.
//!
//! The page keeps signals *of* these (docs/design.md, Inside the app); nothing here touches the browser. Recordings are
//! shared behind `Rc` because the charts, the Progress page and storage all read the same one.

use std::rc::Rc;

use handscope_domain::recording::Recording;
use handscope_domain::worker_protocol::ScoreTable;

/// A recording file the page has read.
#[derive(Clone, Debug)]
pub struct Entry {
    /// The key in memory and in storage: the file's name (a second file of the same name
    /// replaces the first).
    pub name: String,
    /// The file's bytes, kept to run another model over it and to store it.
    pub bytes: Rc<Vec<u8>>,
    /// The recording read from them.
    pub recording: Rc<Recording>,
    /// What the reader skipped, one line each.
    pub warnings: Vec<String>,
    /// Where its estimates are.
    pub status: Status,
}

/// How far the model has got with a recording.
#[derive(Clone, Debug)]
pub enum Status {
    /// No model loaded yet.
    Waiting,
    /// The worker runs the model: frames done of the total.
    Running {
        /// Frames estimated so far.
        done: usize,
        /// Frames in the recording.
        total: usize,
    },
    /// The model's estimates and scores.
    Done(Rc<Estimated>),
    /// The model could not run on it; the message says why.
    Failed(String),
}

/// A model's estimates over one recording, as the worker returned them.
#[derive(Debug)]
pub struct Estimated {
    /// Frame times.
    pub times: Vec<f64>,
    /// `[y_o, y_c]` per frame, NaN without estimate.
    pub values: Vec<[f32; 2]>,
    /// R² and RMSE of both targets, over the whole recording and per modality segment.
    pub scores: ScoreTable,
}

/// A problem with one file, shown in the page until dismissed.
#[derive(Clone, Debug, PartialEq)]
pub struct FileProblem {
    /// The file's name.
    pub name: String,
    /// What is wrong with it.
    pub message: String,
}

/// The model the page uses.
#[derive(Clone, Debug)]
pub struct LoadedModel {
    /// The file's name (`model.onnx` for the bundled demo).
    pub name: String,
    /// What the worker said about it.
    pub summary: String,
}

/// Inserts `entry`, replacing one of the same name, and keeps the list sorted by name.
pub fn upsert(entries: &mut Vec<Entry>, entry: Entry) {
    entries.retain(|old| old.name != entry.name);
    let at = entries.partition_point(|old| old.name < entry.name);
    entries.insert(at, entry);
}

/// The patients the entries are of, sorted, each once.
pub fn patients(entries: &[Entry]) -> Vec<String> {
    let mut patients: Vec<String> = entries
        .iter()
        .map(|entry| entry.recording.metadata.patient.clone())
        .collect();
    patients.sort();
    patients.dedup();
    patients
}
