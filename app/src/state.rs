//! The page's state and the operations on it: loading files, running the model in the worker,
//! keeping files in IndexedDB, deleting a patient's data.
//!
//! Components call these operations and read the signals; the operations call the adapters and
//! the domain's readers. No hand-state rule is decided here.

use std::rc::Rc;

use leptos::prelude::*;
use leptos::task::spawn_local;

use handscope_domain::format::Imported;
use handscope_domain::format::csv::{self, DirFile, Grouped};
use handscope_domain::format::named::read_named;
use handscope_domain::format::native::write_recording;
use handscope_domain::live::{Part, recover};
use handscope_domain::recording::GivenFactsError;
use handscope_domain::stream::Stream;
use handscope_domain::units::AngleUnit;
use handscope_locale::{Arg, Localize as _, Message, args};

use crate::adapters::clock;
use crate::adapters::files::{self, FileKind, PickedFile};
use crate::adapters::settings;
use crate::adapters::storage::{self, Storage, StorageError, StoredFile};
use crate::adapters::worker::{ModelWorker, Reply};
use crate::i18n::{self, Language};
use crate::library::{self, CalibratedModel, Entry, FileProblem, LoadedModel, Status, Unfinished};

/// The bundled demo model, trained by `scripts/make-demo.sh`.
pub const DEMO_MODEL: &str = "assets/demo/model.onnx";

/// The name of a recording made of per-stream CSV files given without a folder (dropped or
/// picked one by one): it ends in `/` as every folder's does.
pub const LOOSE_CSV_FILES: &str = "CSV files/";

/// Where the unit angles are shown in is remembered.
const ANGLES_KEY: &str = "handscope.angles";

/// Handles to the page's state, provided once at the root (docs/design.md, Inside the app: one small `Copy` struct).
#[derive(Clone, Copy)]
pub struct AppState {
    /// The recordings read, sorted by name.
    pub entries: RwSignal<Vec<Entry>, LocalStorage>,
    /// Files that could not be read or run, newest last.
    pub problems: RwSignal<Vec<FileProblem>>,
    /// The model in use.
    pub model: RwSignal<Option<LoadedModel>, LocalStorage>,
    /// The recording shown on the Review page, by name.
    pub selected: RwSignal<Option<String>>,
    /// Whether files are kept in IndexedDB, or why not.
    pub storage_note: RwSignal<Option<Message>>,
    /// Recordings that were being made when the page last closed, offered for recovery.
    pub unfinished: RwSignal<Vec<Unfinished>, LocalStorage>,
    /// Whether what storage holds has been read back (or could not be).
    pub restored: RwSignal<bool>,
    /// The patients' calibrated models, accepted on the Calibrate page, by name.
    pub calibrated: RwSignal<Vec<CalibratedModel>, LocalStorage>,
    /// The unit angles are shown in (degrees unless the user chose radians), remembered on this
    /// machine ([`AppState::set_angles`]).
    pub angles: RwSignal<AngleUnit>,
    worker: StoredValue<Option<ModelWorker>, LocalStorage>,
    storage: StoredValue<Option<Storage>, LocalStorage>,
    /// The root's reactive owner, for what outlives the page that made it.
    root: StoredValue<Owner, LocalStorage>,
    /// The page's language, which problems and notes are written in when they are made.
    language: Language,
}

impl AppState {
    /// Starts the worker, opens storage and restores what it holds. Called under the root, after
    /// the page's [`Language`] is provided.
    pub fn new() -> AppState {
        let worker = ModelWorker::start();
        let state = AppState {
            entries: RwSignal::new_local(Vec::new()),
            problems: RwSignal::new(Vec::new()),
            model: RwSignal::new_local(None),
            selected: RwSignal::new(None),
            storage_note: RwSignal::new(None),
            unfinished: RwSignal::new_local(Vec::new()),
            restored: RwSignal::new(false),
            calibrated: RwSignal::new_local(Vec::new()),
            angles: RwSignal::new(
                settings::load(ANGLES_KEY)
                    .and_then(|name| AngleUnit::from_name(&name))
                    .unwrap_or_default(),
            ),
            worker: StoredValue::new_local(worker.as_ref().ok().cloned()),
            storage: StoredValue::new_local(None),
            root: StoredValue::new_local(Owner::current().unwrap_or_default()),
            language: i18n::language(),
        };
        if let Err(error) = worker {
            let name = state.locale().t("review-problem-model-worker");
            state.problem(&name, error.message());
        }
        spawn_local(async move {
            state.restore().await;
            state.restored.set(true);
        });
        state
    }

    /// The page's language now, for a message made once.
    pub fn locale(self) -> handscope_locale::Locale {
        self.language.now()
    }

    /// Shows angles in `unit` from now on, and remembers it.
    pub fn set_angles(self, unit: AngleUnit) {
        settings::save(ANGLES_KEY, unit.name());
        self.angles.set(unit);
    }

    /// The model worker, unless it could not start (a problem says why).
    pub fn worker(self) -> Option<ModelWorker> {
        self.worker.get_value()
    }

    /// Reads every file: recordings are added (and run when a model is there), a model replaces
    /// the current one, and each bad file gets its own message. The per-stream CSV files of one
    /// folder (`emg.csv`, `exo.csv`, …, grouped by their path under a picked folder) are one
    /// recording, named after the folder. Weights files (`model.onnx.data`) go with the model
    /// picked or dropped with them, which takes those it names.
    pub fn add_files(self, picked: Vec<PickedFile>) {
        let paths: Vec<String> = picked.iter().map(PickedFile::path).collect();
        let kind = |idx: usize| files::kind_of(&picked[idx].name());
        let groups = csv::group_by_dir(paths.iter().map(String::as_str));
        let singles = || {
            groups.iter().filter_map(|group| match group {
                Grouped::Single(idx) => Some(*idx),
                Grouped::Dir { .. } => None,
            })
        };
        let weights: Vec<PickedFile> = singles()
            .filter(|&idx| kind(idx) == Some(FileKind::Weights))
            .map(|idx| picked[idx].clone())
            .collect();
        let has_model = singles().any(|idx| kind(idx) == Some(FileKind::Model));
        for group in &groups {
            match group {
                Grouped::Single(idx) => match kind(*idx) {
                    Some(FileKind::Weights) if has_model => {}
                    Some(FileKind::Model) if !weights.is_empty() => {
                        let (file, weights) = (picked[*idx].clone(), weights.clone());
                        spawn_local(async move { self.add_model_with(file, weights).await });
                    }
                    _ => {
                        let file = picked[*idx].clone();
                        spawn_local(async move { self.add_file(file).await });
                    }
                },
                Grouped::Dir { path, files } => {
                    let members = files
                        .iter()
                        .map(|&(role, idx)| (role, picked[idx].clone()))
                        .collect();
                    let path = path.clone();
                    spawn_local(async move { self.add_folder(&path, members).await });
                }
            }
        }
    }

    /// Reads a model and the weights files picked with it, loads them as one model and stores
    /// the self-contained file the worker makes of them.
    async fn add_model_with(self, file: PickedFile, weights: Vec<PickedFile>) {
        let name = file.name();
        let bytes = match file.bytes().await {
            Ok(bytes) => bytes,
            Err(error) => return self.problem(&name, error.message()),
        };
        let mut read = Vec::with_capacity(weights.len());
        for weights_file in weights {
            match weights_file.bytes().await {
                Ok(data) => read.push((weights_file.name(), data)),
                Err(error) => {
                    return self.problem(&weights_file.name(), error.message());
                }
            }
        }
        self.load_model_with(name, bytes, &read, Self::store_model);
    }

    async fn add_file(self, file: PickedFile) {
        let name = file.name();
        clock::mark("handscope:load-start");
        match file.bytes().await {
            Ok(bytes) => self.add_picked(name, bytes),
            Err(error) => self.problem(&name, error.message()),
        }
    }

    /// Reads one folder's per-stream CSV files as one recording called `<folder>/`. A file that
    /// cannot be read gets its own message, named `<folder>/<file>`, and the others still load.
    async fn add_folder(self, path: &str, members: Vec<(DirFile, PickedFile)>) {
        let label = if path.is_empty() {
            LOOSE_CSV_FILES.to_owned()
        } else {
            format!("{path}/")
        };
        clock::mark("handscope:load-start");
        let mut read = Vec::new();
        for (role, file) in members {
            match file.bytes().await {
                Ok(bytes) => read.push((role, bytes)),
                Err(error) => {
                    self.problem(&format!("{label}{role}"), error.message());
                }
            }
        }
        // Loose files are named once read, with no await until their entry is added: two sets
        // dropped one after the other make two recordings, the second never replacing the first.
        let folder = if path.is_empty() {
            self.entries
                .with_untracked(|entries| library::unused_folder_name(LOOSE_CSV_FILES, entries))
        } else {
            label
        };
        let (dir, bytes) = match files::read_folder(path, &read) {
            Ok(read) => read,
            Err(error) => return self.problem(&folder, error.message()),
        };
        let empty = dir.imported.recording.streams.is_empty();
        for failed in &dir.failed {
            let message = if empty {
                failed.error.message()
            } else {
                Message::with(
                    "review-problem-rest-read-without",
                    &[
                        ("error", args::message(&failed.error)),
                        ("folder", Arg::from(folder.as_str())),
                    ],
                )
            };
            self.problem(&format!("{folder}{}", failed.file), message);
        }
        if empty {
            let missing = dir
                .missing_streams()
                .iter()
                .map(|f| f.name())
                .collect::<Vec<_>>();
            let message = Message::with(
                "review-problem-no-stream",
                &[("files", Arg::from(missing.join(", ")))],
            );
            return self.problem(&folder, message);
        }
        let entry = self.add_imported(folder, bytes, dir.imported);
        self.store_recording(&entry);
    }

    /// The recording `name` with `tracker` as its ground truth, moved onto its clock by
    /// `offset_secs`: loaded and stored in its place as `.hsrec` (under the same name when it
    /// was one, else `<name>.hsrec`). Returns the name it goes by.
    ///
    /// Errors when there is no such recording or it cannot be written.
    pub fn add_ground_truth(
        self,
        name: &str,
        tracker: &Stream,
        offset_secs: f64,
    ) -> Result<String, Message> {
        let recording = self
            .entries
            .with_untracked(|entries| {
                entries
                    .iter()
                    .find(|entry| entry.name == name)
                    .map(|entry| Rc::clone(&entry.recording))
            })
            .ok_or_else(|| {
                Message::with("review-truth-not-loaded", &[("name", Arg::from(name))])
            })?;
        let aligned = handscope_domain::tracker::with_tracker(&recording, tracker, offset_secs);
        let bytes = write_recording(&aligned, Vec::new()).map_err(|error| {
            Message::with(
                "review-truth-not-written",
                &[("name", Arg::from(name)), ("error", args::message(&error))],
            )
        })?;
        let new_name = if name.ends_with(".hsrec") {
            name.to_owned()
        } else {
            format!("{name}.hsrec")
        };
        let entry = self.add_recording(new_name.clone(), bytes).ok_or_else(|| {
            Message::with(
                "review-truth-not-read-back",
                &[("name", Arg::from(new_name.as_str()))],
            )
        })?;
        self.store_recording(&entry);
        Ok(new_name)
    }

    /// Keeps `model`, calibrated for its patient and accepted, among the patients' models
    /// (replacing one of the same name) and stores it.
    pub fn keep_calibrated(self, model: CalibratedModel) {
        let file = StoredFile {
            kind: "calibrated".to_owned(),
            name: model.name.clone(),
            patient: model.patient.clone(),
            date: String::new(),
            part: None,
            note: library::note_to_stored(&model.note),
            bytes: model.bytes.to_vec(),
        };
        self.calibrated.update(|models| {
            models.retain(|kept| kept.name != model.name);
            models.push(model);
            models.sort_by(|a, b| a.name.cmp(&b.name));
        });
        self.persist(move |storage| async move { storage.put(&file).await });
    }

    /// Loads `bytes` (a model file called `name`, e.g. one calibrated here) as the model in use,
    /// and stores it.
    pub fn use_model(self, name: String, bytes: Vec<u8>) {
        self.load_model(name, bytes, Self::store_model);
    }

    /// Loads the bundled demo model.
    pub fn use_demo_model(self) {
        spawn_local(async move {
            match files::fetch_bundled(DEMO_MODEL).await {
                Ok(bytes) => self.load_model("model.onnx".to_owned(), bytes, Self::store_model),
                Err(error) => self.problem("model.onnx", error.message()),
            }
        });
    }

    /// Dismisses every file message.
    pub fn clear_problems(self) {
        self.problems.set(Vec::new());
    }

    /// Lists the recording `name` under `patient` and `date` from now on, in memory and in
    /// storage (so Progress has it with the patient's sessions); its file stays as it was.
    ///
    /// Errors, changing nothing, when the pseudonym is empty or the date in no form dates are
    /// read in.
    pub fn give_facts(self, name: &str, patient: &str, date: &str) -> Result<(), GivenFactsError> {
        let Some(mut metadata) = self.entries.with_untracked(|entries| {
            entries
                .iter()
                .find(|e| e.name == name)
                .map(|e| e.recording.metadata.clone())
        }) else {
            return Ok(());
        };
        metadata.give(patient, date)?;
        let mut stored = None;
        self.entries.update(|entries| {
            if let Some(entry) = entries.iter_mut().find(|e| e.name == name) {
                Rc::make_mut(&mut entry.recording).metadata = metadata;
                stored = Some(self.stored_recording(entry));
            }
        });
        if let Some(file) = stored {
            self.persist(move |storage| async move { storage.put(&file).await });
        }
        Ok(())
    }

    /// Forgets every recording of `patient`, in memory and in storage.
    pub fn delete_patient(self, patient: &str) {
        let mut keys = Vec::new();
        self.entries.update(|entries| {
            entries.retain(|entry| {
                let keep = entry.recording.metadata.patient != patient;
                if !keep {
                    keys.push(storage::key("recording", &entry.name));
                    entry.status.dispose();
                }
                keep
            });
        });
        if let Some(selected) = self.selected.get_untracked()
            && self
                .entries
                .with_untracked(|entries| entries.iter().all(|e| e.name != selected))
        {
            self.selected.set(None);
        }
        self.calibrated.update(|models| {
            models.retain(|model| {
                let keep = model.patient != patient;
                if !keep {
                    keys.push(storage::key("calibrated", &model.name));
                }
                keep
            });
        });
        self.persist(move |storage| async move { storage.delete(&keys).await });
    }

    /// Closes the database for good (before it is deleted): from then on nothing is stored.
    pub fn close_storage(self) {
        if let Some(storage) = self.storage.get_value() {
            storage.close();
        }
        self.storage.set_value(None);
    }

    /// Whether storage can be written: `None` while it is being opened, then whether it was.
    pub fn storage_opened(self) -> Option<bool> {
        if self.storage.with_value(Option::is_some) {
            Some(true)
        } else {
            self.storage_note
                .with_untracked(Option::is_some)
                .then_some(false)
        }
    }

    /// Stores part of the recording being made called `name`; `failed` hears why it could not
    /// be (a full disk, for one) and gets the part back, which is then kept in memory.
    pub fn store_part(
        self,
        name: &str,
        patient: &str,
        part: Part,
        failed: impl FnOnce(StorageError, Part) + 'static,
    ) {
        let Some(storage) = self.storage.get_value() else {
            let why = self.storage_note.get_untracked();
            failed(
                StorageError::Unavailable(
                    why.unwrap_or_else(|| Message::new("review-storage-not-open"))
                        .into(),
                ),
                part,
            );
            return;
        };
        let file = StoredFile {
            kind: "part".to_owned(),
            note: String::new(),
            name: name.to_owned(),
            patient: patient.to_owned(),
            date: String::new(),
            part: Some(part.seq),
            bytes: part.bytes,
        };
        spawn_local(async move {
            if let Err(error) = storage.put(&file).await {
                let seq = file.part.unwrap_or_default();
                failed(
                    error,
                    Part {
                        seq,
                        bytes: file.bytes,
                    },
                );
            }
        });
    }

    /// The parts of the recording being made called `name` that are stored, in order (none
    /// without storage). A read started after a part's [`AppState::store_part`] sees it.
    ///
    /// Errors when storage cannot be read.
    pub async fn stored_parts(self, name: &str) -> Result<Vec<Part>, StorageError> {
        let Some(storage) = self.storage.get_value() else {
            return Ok(Vec::new());
        };
        Ok(storage
            .parts(name)
            .await?
            .into_iter()
            .filter_map(|file| {
                Some(Part {
                    seq: file.part?,
                    bytes: file.bytes,
                })
            })
            .collect())
    }

    /// A recording made here, finished: added like a loaded file and stored whole, and then
    /// its first `parts` parts deleted (in that order, so a crash in between loses nothing).
    pub fn add_recorded(self, name: String, bytes: Vec<u8>, parts: u32) {
        let Some(entry) = self.add_recording(name.clone(), bytes) else {
            return;
        };
        let file = self.stored_recording(&entry);
        let keys: Vec<String> = (0..parts)
            .map(|seq| storage::part_key(&name, seq))
            .collect();
        self.persist(move |storage| async move {
            storage.put(&file).await?;
            storage.delete(&keys).await
        });
    }

    /// Reads the unfinished recording called `name` back from its parts, then keeps it as a
    /// finished one (on Review and Progress) and deletes the parts.
    pub fn recover(self, name: &str) {
        let Some(unfinished) = self
            .unfinished
            .with_untracked(|all| all.iter().find(|u| u.name == name).cloned())
        else {
            return;
        };
        match recover(&unfinished.parts) {
            Ok(recovered) => {
                if let Some(first) = recovered.warnings.first() {
                    let message = Message::with(
                        "review-problem-recovered-in-part",
                        &[("warning", args::message(first))],
                    );
                    self.problem(name, message);
                }
                let Some(entry) = self.add_recording(name.to_owned(), recovered.bytes) else {
                    return;
                };
                let file = self.stored_recording(&entry);
                let keys: Vec<String> = unfinished
                    .seqs
                    .iter()
                    .map(|&seq| storage::part_key(name, seq))
                    .collect();
                self.persist(move |storage| async move {
                    storage.put(&file).await?;
                    storage.delete(&keys).await
                });
            }
            Err(error) => {
                let message = Message::with(
                    "review-problem-not-recovered",
                    &[("error", args::message(&error))],
                );
                self.problem(name, message);
            }
        }
        self.unfinished.update(|all| all.retain(|u| u.name != name));
    }

    /// A file the user picked or dropped: read, and kept in storage if it is usable.
    fn add_picked(self, name: String, bytes: Vec<u8>) {
        match files::kind_of(&name) {
            None => self.problem(&name, Message::new("review-problem-unknown-kind")),
            Some(FileKind::Model) => self.load_model(name, bytes, Self::store_model),
            Some(FileKind::Weights) => {
                self.problem(&name, Message::new("review-problem-weights-alone"));
            }
            Some(FileKind::Recording) => {
                if let Some(entry) = self.add_recording(name, bytes) {
                    self.store_recording(&entry);
                }
            }
        }
    }

    /// A file restored from storage: read again, not stored again. A recording is listed under
    /// the patient and date stored with it, which a person may have given on the page.
    fn add_stored(self, file: StoredFile) {
        match files::kind_of(&file.name) {
            Some(FileKind::Model) => self.load_model(file.name, file.bytes, |_, _, _| {}),
            Some(FileKind::Recording) => {
                if let Some(mut imported) = self.read_recording(&file.name, &file.bytes) {
                    if !file.date.is_empty() {
                        // Stored as the page had it: a refusal leaves the file's own.
                        imported
                            .recording
                            .metadata
                            .give(&file.patient, &file.date)
                            .ok();
                    }
                    self.add_imported(file.name, file.bytes, imported);
                }
            }
            Some(FileKind::Weights) | None => {
                self.problem(&file.name, Message::new("review-problem-stored-unknown"));
            }
        }
    }

    /// Reads a recording and adds it; `None` (with the problem shown) when it cannot be read.
    fn add_recording(self, name: String, bytes: Vec<u8>) -> Option<Entry> {
        let imported = self.read_recording(&name, &bytes)?;
        Some(self.add_imported(name, bytes, imported))
    }

    /// Reads a recording; `None` (with the problem shown) when it cannot be read or is empty.
    fn read_recording(self, name: &str, bytes: &[u8]) -> Option<Imported> {
        match read_named(name, bytes) {
            Ok(imported) if imported.recording.streams.values().all(|s| s.is_empty()) => {
                self.problem(name, Message::new("review-problem-no-samples"));
                None
            }
            Ok(imported) => Some(imported),
            Err(error) => {
                self.problem(name, error.message());
                None
            }
        }
    }

    /// Adds a read recording (replacing one of the same name), selects it if nothing is, and
    /// runs the model over it when one is loaded.
    fn add_imported(self, name: String, bytes: Vec<u8>, imported: Imported) -> Entry {
        clock::mark("handscope:loaded");
        if let Some(first) = imported.warnings.first() {
            // A torn or damaged file loads in part: say so next to the files that failed.
            let message = Message::with(
                "review-problem-read-in-part",
                &[
                    ("count", imported.warnings.len().into()),
                    ("first", args::message(first)),
                ],
            );
            self.problem(&name, message);
        }
        let entry = Entry {
            id: library::next_id(),
            name: name.clone(),
            bytes: Rc::new(bytes),
            recording: Rc::new(imported.recording),
            warnings: imported
                .warnings
                .iter()
                .map(handscope_locale::Localize::message)
                .collect(),
            // Owned by the root, not by the page whose click added it: the entry outlives it.
            status: self
                .root
                .with_value(|root| root.with(|| RwSignal::new_local(Status::Waiting))),
        };
        let added = entry.clone();
        self.entries
            .update(|entries| library::upsert(entries, entry));
        if self.selected.get_untracked().is_none() {
            self.selected.set(Some(name.clone()));
        }
        if self.model.with_untracked(Option::is_some) {
            self.estimate(name, &added.bytes);
        }
        added
    }

    fn store_recording(self, entry: &Entry) {
        let file = self.stored_recording(entry);
        self.persist(move |storage| async move { storage.put(&file).await });
    }

    fn stored_recording(self, entry: &Entry) -> StoredFile {
        StoredFile {
            kind: "recording".to_owned(),
            note: String::new(),
            name: entry.name.clone(),
            patient: entry.recording.metadata.patient.clone(),
            date: entry.recording.metadata.date.clone(),
            part: None,
            bytes: entry.bytes.to_vec(),
        }
    }

    fn store_model(self, name: &str, bytes: &[u8]) {
        let file = StoredFile {
            kind: "model".to_owned(),
            note: String::new(),
            name: name.to_owned(),
            patient: String::new(),
            date: String::new(),
            part: None,
            bytes: bytes.to_vec(),
        };
        self.persist(move |storage| async move { storage.put(&file).await });
    }

    /// Loads a model in the worker; once it has loaded, `loaded` gets its name and bytes (to keep
    /// it) and every recording is run through it.
    fn load_model(self, name: String, bytes: Vec<u8>, loaded: fn(AppState, &str, &[u8])) {
        self.load_model_with(name, bytes, &[], loaded);
    }

    /// [`load_model`](Self::load_model) for a model with the files that hold its weights; what
    /// `loaded` gets (and storage keeps) is then the one self-contained file the worker made.
    fn load_model_with(
        self,
        name: String,
        bytes: Vec<u8>,
        weights: &[(String, Vec<u8>)],
        loaded: fn(AppState, &str, &[u8]),
    ) {
        let Some(worker) = self.worker.get_value() else {
            return;
        };
        let bytes = Rc::new(bytes);
        let kept = Rc::clone(&bytes);
        worker.load_model(&bytes, weights, move |reply| match reply {
            Reply::Model {
                summary,
                self_contained,
            } => {
                loaded(self, &name, self_contained.as_deref().unwrap_or(&kept));
                self.model.set(Some(LoadedModel {
                    name: name.clone(),
                    summary,
                }));
                let all: Vec<(String, Rc<Vec<u8>>)> = self.entries.with_untracked(|entries| {
                    entries
                        .iter()
                        .map(|e| (e.name.clone(), Rc::clone(&e.bytes)))
                        .collect()
                });
                for (name, bytes) in all {
                    self.estimate(name, &bytes);
                }
            }
            Reply::Error(message) => self.problem(&name, message),
            _ => {}
        });
    }

    fn estimate(self, name: String, bytes: &[u8]) {
        let Some(worker) = self.worker.get_value() else {
            return;
        };
        self.set_status(&name, Status::Running { done: 0, total: 0 });
        let key = name.clone();
        worker.estimate(&name, bytes, move |reply| match reply {
            Reply::Progress { done, total } => {
                self.set_status(&key, Status::Running { done, total })
            }
            Reply::Estimates(estimated) => {
                clock::mark("handscope:estimated");
                self.set_status(&key, Status::Done(Rc::new(estimated)));
            }
            Reply::Error(message) => self.set_status(&key, Status::Failed(message)),
            _ => {}
        });
    }

    /// Sets one recording's status: its row re-renders, the list does not.
    fn set_status(self, name: &str, status: Status) {
        let signal = self.entries.with_untracked(|entries| {
            entries
                .iter()
                .find(|entry| entry.name == name)
                .map(|entry| entry.status)
        });
        if let Some(signal) = signal {
            signal.try_set(status);
        }
    }

    fn problem(self, name: &str, message: Message) {
        self.problems.update(|problems| {
            problems.push(FileProblem {
                id: library::next_id(),
                name: name.to_owned(),
                message,
            });
        });
    }

    async fn restore(self) {
        let storage = match Storage::open().await {
            Ok(storage) => storage,
            Err(error) => {
                self.storage_note.set(Some(self.memory_only(&error)));
                return;
            }
        };
        self.storage.set_value(Some(storage.clone()));
        let stored = match storage.all().await {
            Ok(stored) => stored,
            Err(error) => {
                self.storage_note.set(Some(self.memory_only(&error)));
                return;
            }
        };
        let (parts, stored): (Vec<_>, Vec<_>) =
            stored.into_iter().partition(|file| file.kind == "part");
        self.unfinished.set(library::unfinished(
            parts
                .into_iter()
                .filter_map(|file| Some((file.name, file.part?, file.bytes))),
        ));
        let (calibrated, stored): (Vec<_>, Vec<_>) = stored
            .into_iter()
            .partition(|file| file.kind == "calibrated");
        self.calibrated.set(
            calibrated
                .into_iter()
                .map(|file| CalibratedModel {
                    name: file.name,
                    patient: file.patient,
                    note: library::note_from_stored(&file.note),
                    bytes: Rc::new(file.bytes),
                })
                .collect(),
        );
        // The model first, so the recordings run as soon as it is there.
        let (models, recordings): (Vec<_>, Vec<_>) =
            stored.into_iter().partition(|file| file.kind == "model");
        for file in models.into_iter().chain(recordings) {
            self.add_stored(file);
        }
    }

    /// The note that files stay in memory because of storage's `error`.
    fn memory_only(self, error: &StorageError) -> Message {
        Message::with(
            "review-storage-memory-only",
            &[("error", args::message(error))],
        )
    }

    /// Runs a storage write; a failure is shown once, and the page keeps working in memory.
    fn persist<F>(self, write: impl FnOnce(Storage) -> F + 'static)
    where
        F: Future<Output = Result<(), StorageError>> + 'static,
    {
        let Some(storage) = self.storage.get_value() else {
            return;
        };
        spawn_local(async move {
            if let Err(error) = write(storage).await {
                self.storage_note.set(Some(self.memory_only(&error)));
            }
        });
    }
}

/// Marks that a recording with its estimates has been drawn for the first time.
pub fn mark_first_draw() {
    clock::mark("handscope:first-draw");
}
