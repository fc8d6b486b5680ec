//! The app kept on this computer, and everything of it removed: the service worker
//! (`app/static/sw.js`, which serves the app's files with no network), its updates, and the
//! erasing of the database, the caches, the service worker and the settings (docs/offline.md).

use std::fmt;

use handscope_locale::{Arg, Locale, Localize, Message};
use wasm_bindgen::prelude::*;
use wasm_bindgen_futures::JsFuture;

use super::js_message;

/// Whether the app works on this computer without a network.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum OfflineStatus {
    /// The service worker is registering or saving the app's files.
    Saving,
    /// This version of the app is kept on this computer and opens without a network.
    Ready,
    /// A newer version has been saved: it is used from the next load on that finds no other
    /// Handscope tab open.
    UpdateReady,
    /// The browser keeps no offline copy (no service workers here, or registering failed).
    Unavailable(Unavailable),
}

/// Why the browser keeps no offline copy of the app.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Unavailable {
    /// No service workers here: the page comes neither from https nor from this computer.
    NoServiceWorkers,
    /// Registering the service worker failed, with the browser's message.
    NotRegistered(String),
    /// A file of the app could not be fetched while saving it.
    NotSaved,
}

impl Localize for Unavailable {
    fn message(&self) -> Message {
        match self {
            Unavailable::NoServiceWorkers => Message::new("app-offline-no-service-workers"),
            Unavailable::NotRegistered(detail) => Message::with(
                "app-offline-not-registered",
                &[("detail", Arg::from(detail.as_str()))],
            ),
            Unavailable::NotSaved => Message::new("app-offline-not-saved"),
        }
    }
}

impl fmt::Display for Unavailable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.localize(Locale::En))
    }
}

/// Registers the service worker and reports its state to `report` as it changes.
///
/// An update waiting at load was offered the page already (`app/static/main.js`, before the app
/// started); one still waiting now waits for Handscope's other tabs to close, and is reported.
pub async fn register(report: impl Fn(OfflineStatus) + Clone + 'static) {
    let Some(container) = container() else {
        return report(OfflineStatus::Unavailable(Unavailable::NoServiceWorkers));
    };
    report(OfflineStatus::Saving);
    let registration = match JsFuture::from(container.register("./sw.js")).await {
        Ok(registration) => registration.unchecked_into::<web_sys::ServiceWorkerRegistration>(),
        Err(error) => {
            return report(OfflineStatus::Unavailable(Unavailable::NotRegistered(
                js_message(&error),
            )));
        }
    };
    let controlled = container.controller().is_some();
    // Still waiting after `main.js` asked it to take over: other Handscope tabs are open.
    if registration.waiting().is_some() && controlled {
        report(OfflineStatus::UpdateReady);
    }
    if let Some(installing) = registration.installing() {
        watch(installing, controlled, report.clone());
    } else if registration.active().is_some() {
        report(OfflineStatus::Ready);
    }
    let on_update = Closure::<dyn FnMut()>::new({
        let registration = registration.clone();
        move || {
            if let Some(installing) = registration.installing() {
                // Asked now: the first version took control of this page since it loaded.
                watch(installing, container.controller().is_some(), report.clone());
            }
        }
    });
    registration.set_onupdatefound(Some(on_update.as_ref().unchecked_ref()));
    // Lives as long as the page: the browser may find an update at any time.
    on_update.forget();
}

/// Reports what `installing` becomes: the first version is ready once active; a later one
/// (`controlled`: an older version runs this page) is an update, ready once installed.
fn watch(
    installing: web_sys::ServiceWorker,
    controlled: bool,
    report: impl Fn(OfflineStatus) + 'static,
) {
    let worker = installing.clone();
    let on_change = Closure::<dyn FnMut()>::new(move || match worker.state() {
        web_sys::ServiceWorkerState::Installed if controlled => report(OfflineStatus::UpdateReady),
        web_sys::ServiceWorkerState::Activated if !controlled => report(OfflineStatus::Ready),
        web_sys::ServiceWorkerState::Redundant => {
            report(OfflineStatus::Unavailable(Unavailable::NotSaved))
        }
        _ => {}
    });
    installing.set_onstatechange(Some(on_change.as_ref().unchecked_ref()));
    on_change.forget();
}

fn container() -> Option<web_sys::ServiceWorkerContainer> {
    let navigator = web_sys::window()?.navigator();
    // `navigator.serviceWorker` is undefined outside secure contexts.
    let present = js_sys::Reflect::has(&navigator, &"serviceWorker".into()).unwrap_or(false);
    present.then(|| navigator.service_worker())
}

/// What could not be removed, named for the page.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EraseError {
    /// The page has no window to reach the database through.
    NoWindow,
    /// The browser refused to delete the database.
    Database(String),
    /// A cache of the app's files could not be deleted.
    Caches(String),
    /// The service worker could not be unregistered.
    ServiceWorker(String),
    /// `localStorage` could not be cleared.
    Settings(String),
}

impl Localize for EraseError {
    fn message(&self) -> Message {
        let (id, detail) = match self {
            EraseError::NoWindow => return Message::new("app-erase-no-window"),
            EraseError::Database(detail) => ("app-erase-database", detail),
            EraseError::Caches(detail) => ("app-erase-caches", detail),
            EraseError::ServiceWorker(detail) => ("app-erase-service-worker", detail),
            EraseError::Settings(detail) => ("app-erase-settings", detail),
        };
        Message::with(id, &[("detail", Arg::from(detail.as_str()))])
    }
}

impl fmt::Display for EraseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.localize(Locale::En))
    }
}

impl std::error::Error for EraseError {}

/// Deletes everything the app keeps in this browser: the IndexedDB database `database` (its
/// connections must be closed first; while another tab keeps one open, `on_blocked` is called
/// and the deletion waits for it), every cache, every service worker of this origin, and
/// `localStorage`.
///
/// Errors naming the first part that could not be removed.
pub async fn erase_everything(
    database: &str,
    on_blocked: impl Fn() + 'static,
) -> Result<(), EraseError> {
    let window = web_sys::window().ok_or(EraseError::NoWindow)?;
    let factory = idb::Factory::new().map_err(|error| EraseError::Database(error.to_string()))?;
    let mut request = factory
        .delete(database)
        .map_err(|error| EraseError::Database(error.to_string()))?;
    request.on_blocked(move |_| on_blocked());
    request
        .await
        .map_err(|error| EraseError::Database(error.to_string()))?;

    if let Ok(caches) = window.caches() {
        let keys = JsFuture::from(caches.keys())
            .await
            .map_err(|error| EraseError::Caches(js_message(&error)))?;
        for key in js_sys::Array::from(&keys)
            .iter()
            .filter_map(|key| key.as_string())
        {
            JsFuture::from(caches.delete(&key))
                .await
                .map_err(|error| EraseError::Caches(format!("{key}: {}", js_message(&error))))?;
        }
    }

    if let Some(container) = container() {
        let registrations = JsFuture::from(container.get_registrations())
            .await
            .map_err(|error| EraseError::ServiceWorker(js_message(&error)))?;
        for registration in js_sys::Array::from(&registrations).iter() {
            let registration = registration.unchecked_into::<web_sys::ServiceWorkerRegistration>();
            let unregistered = registration
                .unregister()
                .map_err(|error| EraseError::ServiceWorker(js_message(&error)))?;
            JsFuture::from(unregistered)
                .await
                .map_err(|error| EraseError::ServiceWorker(js_message(&error)))?;
        }
    }

    if let Ok(Some(storage)) = window.local_storage() {
        storage
            .clear()
            .map_err(|error| EraseError::Settings(js_message(&error)))?;
    }
    Ok(())
}
