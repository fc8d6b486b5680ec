//! What the app keeps on this computer: its offline copy (and updates of it), and the one
//! control that deletes everything of it, for shared computers (docs/offline.md).
//!
//! Provided above the session (`App`), so that deleting everything can end the session (its
//! devices, workers, recording and database connection) and still say what it did.

use handscope_locale::{Arg, Locale};
use leptos::prelude::*;
use leptos::task::spawn_local;

use crate::adapters::offline::{self, EraseError, OfflineStatus};
use crate::adapters::storage;
use crate::library::Entry;
use crate::state::AppState;

/// Where deleting everything is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Erasure {
    /// Nothing deleted: the session runs.
    Kept,
    /// The session has ended and its data is being deleted; `blocked` while another tab holds
    /// the database open.
    Erasing { blocked: bool },
    /// Everything is gone.
    Erased,
    /// Something could not be removed; the error names it.
    Failed(EraseError),
}

/// Handles to what this computer keeps, provided once at the root.
#[derive(Clone, Copy)]
pub struct ThisComputer {
    /// Whether the app works here without a network.
    pub offline: RwSignal<OfflineStatus>,
    /// Where deleting everything is.
    pub erasure: RwSignal<Erasure>,
}

impl ThisComputer {
    /// Registers the service worker, which keeps the app for offline use.
    pub fn new() -> ThisComputer {
        let computer = ThisComputer {
            offline: RwSignal::new(OfflineStatus::Saving),
            erasure: RwSignal::new(Erasure::Kept),
        };
        spawn_local(offline::register(move |status| {
            computer.offline.try_set(status);
        }));
        computer
    }

    /// Ends the session and deletes everything the app keeps in this browser: the database of
    /// recordings and models, the offline copy, the service worker and the settings.
    pub fn erase_everything(self, app: AppState) {
        // Closed first: the database cannot be deleted while this page holds it open, and
        // nothing may be written to it again.
        app.close_storage();
        self.erasure.set(Erasure::Erasing { blocked: false });
        spawn_local(async move {
            let blocked = move || {
                self.erasure.try_set(Erasure::Erasing { blocked: true });
            };
            let outcome = offline::erase_everything(storage::DB_NAME, blocked).await;
            self.erasure.set(match outcome {
                Ok(()) => Erasure::Erased,
                Err(error) => Erasure::Failed(error),
            });
        });
    }
}

/// What deleting everything would remove, one line each in `locale`, for its confirmation.
pub fn what_goes(app: AppState, recording_now: Option<String>, locale: Locale) -> Vec<String> {
    let mut lines = Vec::new();
    app.entries.with(|entries| {
        if !entries.is_empty() {
            lines.push(recordings_line(entries, locale));
        }
    });
    let calibrated = app.calibrated.with(Vec::len);
    if calibrated > 0 {
        lines.push(count(locale, "app-goes-calibrated-models", calibrated));
    }
    if let Some(model) = app
        .model
        .with(|model| model.as_ref().map(|m| m.name.clone()))
    {
        lines.push(locale.t_args("app-goes-model-in-use", &[("model", Arg::from(model))]));
    }
    let unfinished = app.unfinished.with(Vec::len);
    if unfinished > 0 {
        lines.push(count(locale, "app-goes-unfinished", unfinished));
    }
    if let Some(name) = recording_now {
        lines.push(locale.t_args("app-goes-recording-now", &[("name", Arg::from(name))]));
    }
    lines.push(locale.t("app-goes-settings"));
    lines.push(locale.t("app-goes-offline-copy"));
    lines
}

fn recordings_line(entries: &[Entry], locale: Locale) -> String {
    let mut patients: Vec<&str> = entries
        .iter()
        .map(|entry| entry.recording.metadata.patient.as_str())
        .filter(|patient| !patient.is_empty())
        .collect();
    patients.sort_unstable();
    patients.dedup();
    let recordings = count(locale, "app-goes-recordings", entries.len());
    match patients.len() {
        0 => recordings,
        _ => locale.t_args(
            "app-goes-recordings-of-patients",
            &[
                ("recordings", Arg::from(recordings)),
                (
                    "patients",
                    Arg::from(count(locale, "app-goes-patients", patients.len())),
                ),
                ("names", Arg::from(patients.join(", "))),
            ],
        ),
    }
}

/// Message `id`, which says `n` of something (its plural form picked by `n`).
fn count(locale: Locale, id: &str, n: usize) -> String {
    locale.t_args(id, &[("count", n.into())])
}
