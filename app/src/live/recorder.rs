//! The recording being made: started and stopped by the therapist, with markers and the
//! modality asked for, and stored in IndexedDB as it grows (a part every half second), so that
//! a reload, a crash or a closed tab loses at most the last half second. A stored part leaves
//! memory: stopping, or exporting while recording, reads the parts back into the file. The next
//! load offers what was kept for recovery (`AppState::recover`). A full IndexedDB is said on
//! the page, and recording goes on with the parts kept in memory and an export offered.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::rc::Rc;
use std::time::Duration;

use handscope_domain::format::native::end_chunk;
use handscope_domain::live::{LiveRecorder, Part, RecorderSummary};
use handscope_domain::recording::{Device, Marker, Metadata, Modality};
use handscope_domain::stream::{Stream, StreamKind};
use handscope_locale::{Arg, Locale, Localize as _};
use leptos::prelude::*;
use leptos::task::spawn_local;

use crate::adapters::{clock, files, settings};
use crate::i18n::Language;
use crate::state::AppState;

/// How often the recording's new bytes are stored.
const PART_INTERVAL: Duration = Duration::from_millis(500);
const PATIENT_KEY: &str = "handscope.live.patient";

/// Handles to the recording.
#[derive(Clone, Copy)]
pub struct RecorderLive {
    /// The name of the recording being made, while one is.
    pub recording: RwSignal<Option<String>>,
    /// What it holds, refreshed a few times a second.
    pub summary: RwSignal<RecorderSummary>,
    /// The patient's pseudonym for the next recording (kept on this machine).
    pub patient: RwSignal<String>,
    /// Why the recording is kept in memory only, if it is.
    pub storage_problem: RwSignal<Option<String>>,
    active: StoredValue<Option<Active>, LocalStorage>,
    /// The page's language, for the problems and notes made here.
    language: Language,
}

/// A recording being made, with where its storing stands.
struct Active {
    name: String,
    metadata: Metadata,
    recorder: LiveRecorder,
    /// Parts that are not in IndexedDB (it failed or is missing), in order.
    in_memory: Rc<RefCell<Vec<Part>>>,
    last_part_at: f64,
    /// Device events (lost, back) already looked at.
    events_seen: usize,
}

impl RecorderLive {
    /// Not recording; the patient's pseudonym as last typed on this machine; problems are said
    /// in `language`.
    pub fn new(language: Language) -> RecorderLive {
        RecorderLive {
            recording: RwSignal::new(None),
            summary: RwSignal::new(RecorderSummary::default()),
            patient: RwSignal::new(settings::load(PATIENT_KEY).unwrap_or_default()),
            storage_problem: RwSignal::new(None),
            active: StoredValue::new_local(None),
            language,
        }
    }

    /// Sets the patient's pseudonym for the next recording and keeps it on this machine.
    pub fn set_patient(self, patient: String) {
        settings::save(PATIENT_KEY, &patient);
        self.patient.set(patient);
    }

    /// Starts a recording at `now` of what the devices stream from then on, naming `devices`
    /// (those connected); the patient and date are filled in here.
    pub fn start(self, devices: BTreeMap<StreamKind, Device>, now: f64) {
        if self.active.with_value(Option::is_some) {
            return;
        }
        let (date, time) = clock::local_date_time();
        let patient = self.patient.get_untracked().trim().to_owned();
        let name = if patient.is_empty() {
            format!("live {date} {time}.hsrec")
        } else {
            format!("live {patient} {date} {time}.hsrec")
        };
        let metadata = Metadata {
            patient,
            session: format!("live {}", time.replace('-', ":")),
            date,
            devices,
            notes: self.language.now().t("live-recorded-notes"),
            ..Metadata::default()
        };
        self.active.set_value(Some(Active {
            name: name.clone(),
            recorder: LiveRecorder::start(&metadata, now),
            metadata,
            in_memory: Rc::default(),
            last_part_at: f64::NEG_INFINITY,
            events_seen: 0,
        }));
        self.storage_problem.set(None);
        self.recording.set(Some(name));
    }

    /// Records what the streams gained and the device `events` (a connection lost, back) of
    /// the recording's time, and stores the new bytes when a part is due.
    pub(super) fn tick(self, app: AppState, streams: &[&Stream], events: &[Marker], now: f64) {
        let storage_problem = self.storage_problem;
        self.active.update_value(|active| {
            let Some(active) = active else {
                return;
            };
            for stream in streams {
                // A live ingest stores only samples the format accepts.
                active.recorder.record(stream).ok();
            }
            let started = active.recorder.started();
            for event in &events[active.events_seen.min(events.len())..] {
                if event.time >= started {
                    active.recorder.mark(event.clone());
                }
            }
            active.events_seen = events.len();
            // Until storage is open (at the page's start) the bytes wait for the next part.
            if now - active.last_part_at < PART_INTERVAL.as_secs_f64()
                || app.storage_opened().is_none()
            {
                return;
            }
            active.last_part_at = now;
            if let Some(part) = active.recorder.take_part() {
                keep(app, active, part, storage_problem, self.language);
            }
        });
    }

    /// Sets a marker at `now`, labelled `label`.
    pub fn mark(self, now: f64, label: String) {
        self.active.update_value(|active| {
            if let Some(active) = active {
                active.recorder.mark(Marker { time: now, label });
            }
        });
        self.refresh();
    }

    /// The modality asked for from `now` on (`None`: no label).
    pub fn set_modality(self, now: f64, modality: Option<Modality>) {
        self.active.update_value(|active| {
            if let Some(active) = active {
                active.recorder.set_modality(now, modality);
            }
        });
        self.refresh();
    }

    /// Names the devices now connected in the recording (one connected while recording).
    pub(super) fn set_devices(self, devices: BTreeMap<StreamKind, Device>) {
        self.active.update_value(|active| {
            let Some(active) = active else {
                return;
            };
            let mut named = active.metadata.devices.clone();
            named.extend(devices);
            if named != active.metadata.devices {
                active.metadata.devices = named;
                active.recorder.set_metadata(&active.metadata);
            }
        });
    }

    /// Offers the recording so far as a download, a finished file as of now; recording goes on.
    pub fn export(self, app: AppState) {
        let storage_problem = self.storage_problem;
        let pending = self.active.try_update_value(|active| {
            let active = active.as_mut()?;
            if let Some(part) = active.recorder.take_part() {
                keep(app, active, part, storage_problem, self.language);
            }
            Some((active.name.clone(), Rc::clone(&active.in_memory)))
        });
        let Some(Some((name, in_memory))) = pending else {
            return;
        };
        let locale = self.language.now();
        spawn_local(async move {
            match assemble(app, &name, &in_memory, end_chunk(), locale).await {
                Ok(bytes) => files::download_bytes(&name, &bytes),
                Err(problem) => storage_problem.set(Some(locale.t_args(
                    "live-record-export-failed",
                    &[("problem", Arg::from(problem))],
                ))),
            }
        });
    }

    /// Stops at `now`: the finished recording, read back from its parts, joins the loaded ones
    /// (on Review and Progress) and is stored whole in place of its parts.
    pub fn stop(self, app: AppState, now: f64) {
        let Some(active) = self.active.try_update_value(Option::take).flatten() else {
            return;
        };
        self.recording.set(None);
        let storage_problem = self.storage_problem;
        let locale = self.language.now();
        let last = match active.recorder.finish(now) {
            Ok(last) => last,
            Err(error) => {
                storage_problem.set(Some(locale.t_args(
                    "live-record-finish-failed",
                    &[("error", Arg::from(error.to_string()))],
                )));
                return;
            }
        };
        let parts = last.seq + 1;
        spawn_local(async move {
            match assemble(app, &active.name, &active.in_memory, last.bytes, locale).await {
                Ok(bytes) => {
                    // Kept in memory only: the file is offered at once, as well as kept on the
                    // pages.
                    if storage_problem.with_untracked(Option::is_some) {
                        files::download_bytes(&active.name, &bytes);
                    }
                    app.add_recorded(active.name, bytes, parts);
                }
                Err(problem) => storage_problem.set(Some(locale.t_args(
                    "live-record-assemble-failed",
                    &[("problem", Arg::from(problem))],
                ))),
            }
        });
    }

    /// Takes a fresh summary for the page.
    pub fn refresh(self) {
        if let Some(summary) = self
            .active
            .with_value(|active| active.as_ref().map(|a| a.recorder.summary()))
        {
            self.summary.set(summary);
        }
    }
}

/// Stores `part` of `active`, or keeps it in memory when storage has failed before or fails
/// now (said through `storage_problem`, in `language`).
fn keep(
    app: AppState,
    active: &Active,
    part: Part,
    storage_problem: RwSignal<Option<String>>,
    language: Language,
) {
    if storage_problem.with_untracked(Option::is_some) {
        active.in_memory.borrow_mut().push(part);
        return;
    }
    let in_memory = Rc::clone(&active.in_memory);
    app.store_part(
        &active.name,
        &active.metadata.patient,
        part,
        move |error, part| {
            in_memory.borrow_mut().push(part);
            storage_problem.try_set(Some(language.now().t_args(
                "live-record-in-memory",
                &[("error", Arg::from(error.localize(language.now())))],
            )));
        },
    );
}

/// The recording called `name` as a file: its stored parts and those `in_memory`, in order,
/// then `tail` (the last part, or an end chunk for a file as of now).
///
/// Errors, naming it (in `locale`), when storage cannot be read or a part is missing.
async fn assemble(
    app: AppState,
    name: &str,
    in_memory: &RefCell<Vec<Part>>,
    tail: Vec<u8>,
    locale: Locale,
) -> Result<Vec<u8>, String> {
    let mut parts = app
        .stored_parts(name)
        .await
        .map_err(|error| error.to_string())?;
    parts.extend(in_memory.borrow().iter().cloned());
    parts.sort_by_key(|part| part.seq);
    parts.dedup_by_key(|part| part.seq);
    if let Some(missing) = (0..).zip(&parts).find(|(seq, part)| part.seq != *seq) {
        return Err(locale.t_args("live-record-part-missing", &[("part", missing.0.into())]));
    }
    let mut bytes: Vec<u8> = parts.into_iter().flat_map(|part| part.bytes).collect();
    bytes.extend(tail);
    Ok(bytes)
}
