//! What the page has loaded: recordings, their estimates and the model.
//!
//! Plain values, but for one signal per recording, its [`Status`]: a progress message from the
//! worker then re-renders that recording's row, not the list (docs/design.md, Inside the app).
//! Nothing here touches the browser. Recordings are shared behind `Rc` because the charts, the
//! Progress page and storage all read the same one.

use std::cell::Cell;
use std::rc::Rc;

use handscope_locale::{Arg, Locale, Message, decimal};
use leptos::prelude::*;

use handscope_domain::recording::Recording;
use handscope_domain::worker_protocol::ScoreTable;

/// A recording file the page has read.
#[derive(Clone, Debug)]
pub struct Entry {
    /// Unique for the page's life: what lists are keyed by (a file read again gets a new one).
    pub id: u64,
    /// The key in memory and in storage: the file's name (a second file of the same name
    /// replaces the first).
    pub name: String,
    /// The file's bytes, kept to run another model over it and to store it.
    pub bytes: Rc<Vec<u8>>,
    /// The recording read from them.
    pub recording: Rc<Recording>,
    /// What the reader skipped, one line each (worded where they are shown).
    pub warnings: Vec<Message>,
    /// Where its estimates are; disposed when the entry is removed.
    pub status: RwSignal<Status, LocalStorage>,
}

/// A patient's model calibrated in the tab and accepted.
#[derive(Clone, Debug, PartialEq)]
pub struct CalibratedModel {
    /// Its file name, e.g. `p-07 calibrated 2026-12-18 14-05.onnx`.
    pub name: String,
    /// The patient it was calibrated for.
    pub patient: String,
    /// Its validation in one line, as the Calibrate page showed it (worded where it is shown).
    pub note: Message,
    /// The ONNX file.
    pub bytes: Rc<Vec<u8>>,
}

/// A calibrated model's note as storage keeps it: the message as JSON, worded when it is shown.
pub fn note_to_stored(note: &Message) -> String {
    serde_json::to_string(note).unwrap_or_default()
}

/// A stored note read back; a note stored as text (before notes were kept as messages) is
/// shown as it is.
pub fn note_from_stored(stored: &str) -> Message {
    serde_json::from_str(stored).unwrap_or_else(|_| Message::plain(stored))
}

/// A recording that was being made when the page closed: its stored parts, in order, which
/// can be recovered into a finished recording.
#[derive(Clone, Debug, PartialEq)]
pub struct Unfinished {
    /// The recording's name.
    pub name: String,
    /// The part numbers found, in order (to delete them once recovered).
    pub seqs: Vec<u32>,
    /// Their bytes, in the same order.
    pub parts: Vec<Vec<u8>>,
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
    Failed(Message),
}

impl Status {
    /// The status in a word, for the row's `data-status` and CSS class.
    pub fn class(&self) -> &'static str {
        match self {
            Status::Waiting => "waiting",
            Status::Running { .. } => "running",
            Status::Done(_) => "done",
            Status::Failed(_) => "failed",
        }
    }

    /// The status as the recording's row says it in `locale`.
    pub fn text(&self, locale: Locale) -> String {
        match self {
            Status::Waiting => locale.t("review-status-waiting"),
            Status::Running { done, total } if *total > 0 => locale.t_args(
                "review-status-estimating-percent",
                &[("percent", decimal(100.0 * *done as f64 / *total as f64, 0))],
            ),
            Status::Running { .. } => locale.t("review-status-estimating"),
            Status::Done(_) => locale.t("review-status-estimated"),
            Status::Failed(message) => locale.word(message),
        }
    }

    /// Frames done of the total, while the model runs and knows the total.
    pub fn progress(&self) -> Option<(usize, usize)> {
        match self {
            Status::Running { done, total } if *total > 0 => Some((*done, *total)),
            _ => None,
        }
    }

    /// The estimates, once they are there.
    pub fn estimated(&self) -> Option<Rc<Estimated>> {
        match self {
            Status::Done(estimated) => Some(Rc::clone(estimated)),
            _ => None,
        }
    }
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
    /// Unique for the page's life: what the list is keyed by.
    pub id: u64,
    /// The file's name.
    pub name: String,
    /// What is wrong with it.
    pub message: Message,
}

/// The model the page uses.
#[derive(Clone, Debug)]
pub struct LoadedModel {
    /// The file's name (`model.onnx` for the bundled demo).
    pub name: String,
    /// What the worker said about it.
    pub summary: Message,
}

/// A new id for an [`Entry`] or a [`FileProblem`].
pub fn next_id() -> u64 {
    thread_local! {
        static NEXT: Cell<u64> = const { Cell::new(0) };
    }
    NEXT.with(|next| {
        let id = next.get();
        next.set(id + 1);
        id
    })
}

/// Inserts `entry`, replacing (and disposing) one of the same name, and keeps the list sorted
/// by name.
pub fn upsert(entries: &mut Vec<Entry>, entry: Entry) {
    entries.retain(|old| {
        let keep = old.name != entry.name;
        if !keep {
            old.status.dispose();
        }
        keep
    });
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

/// `folder` (a name ending in `/`) if no entry has it, else the first of `folder (2)/`,
/// `folder (3)/`, … that none has: loose CSV files dropped twice make two recordings, never one
/// that silently replaces the other.
pub fn unused_folder_name(folder: &str, entries: &[Entry]) -> String {
    let taken = |name: &str| entries.iter().any(|entry| entry.name == name);
    if !taken(folder) {
        return folder.to_owned();
    }
    let stem = folder.trim_end_matches('/');
    (2..)
        .map(|n| format!("{stem} ({n})/"))
        .find(|name| !taken(name))
        .unwrap_or_else(|| folder.to_owned())
}

/// What deleting `patient`'s data removes, for its confirmation in `locale`: the recordings
/// (with the dates they span) and calibrated models.
pub fn patient_data(
    entries: &[Entry],
    calibrated: &[CalibratedModel],
    patient: &str,
    locale: Locale,
) -> String {
    let mut dates: Vec<&str> = entries
        .iter()
        .filter(|entry| entry.recording.metadata.patient == patient)
        .map(|entry| entry.recording.metadata.date.as_str())
        .collect();
    let recordings = dates.len();
    dates.retain(|date| !date.is_empty());
    dates.sort_unstable();
    let recordings = locale.t_args("progress-data-recordings", &[("count", recordings.into())]);
    let text = match (dates.first(), dates.last()) {
        (Some(first), Some(last)) if first != last => locale.t_args(
            "progress-data-recordings-between",
            &[
                ("recordings", Arg::from(recordings)),
                ("first", Arg::from(locale.date(first))),
                ("last", Arg::from(locale.date(last))),
            ],
        ),
        (Some(date), _) => locale.t_args(
            "progress-data-recordings-on",
            &[
                ("recordings", Arg::from(recordings)),
                ("date", Arg::from(locale.date(date))),
            ],
        ),
        _ => recordings,
    };
    let models = calibrated
        .iter()
        .filter(|model| model.patient == patient)
        .count();
    if models == 0 {
        return text;
    }
    let models = locale.t_args("progress-data-models", &[("count", models.into())]);
    locale.t_args(
        "progress-data-and-models",
        &[
            ("recordings", Arg::from(text)),
            ("models", Arg::from(models)),
        ],
    )
}

/// Stored parts `(recording name, part number, bytes)`, in any order, as the unfinished
/// recordings they belong to, each with its parts in order.
pub fn unfinished(parts: impl IntoIterator<Item = (String, u32, Vec<u8>)>) -> Vec<Unfinished> {
    let mut by_name: std::collections::BTreeMap<String, Vec<(u32, Vec<u8>)>> = Default::default();
    for (name, seq, bytes) in parts {
        by_name.entry(name).or_default().push((seq, bytes));
    }
    by_name
        .into_iter()
        .map(|(name, mut parts)| {
            parts.sort_by_key(|(seq, _)| *seq);
            let (seqs, parts) = parts.into_iter().unzip();
            Unfinished { name, seqs, parts }
        })
        .collect()
}
