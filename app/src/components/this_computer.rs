//! The header's "this computer" panel: whether the app works offline, a new version waiting,
//! and deleting everything the app keeps here (with a confirmation naming what goes); and the
//! page that replaces the app once everything is deleted.

use leptos::prelude::*;

use crate::adapters::offline::OfflineStatus;
use crate::computer::{self, Erasure, ThisComputer};
use crate::live::LiveState;
use crate::state::AppState;

/// The header's button and the panel it opens.
#[component]
pub fn ThisComputerPanel() -> impl IntoView {
    let computer = expect_context::<ThisComputer>();
    let app = expect_context::<AppState>();
    let live = expect_context::<LiveState>();
    let (open, set_open) = signal(false);
    let (confirming, set_confirming) = signal(false);
    let status = move || {
        computer.offline.with(|status| match status {
            OfflineStatus::Saving => {
                "Saving the app on this computer for use without a network…".to_owned()
            }
            OfflineStatus::Ready => {
                "Works without a network: this version of the app is kept on this computer."
                    .to_owned()
            }
            OfflineStatus::UpdateReady => update_text().to_owned(),
            OfflineStatus::Unavailable(why) => format!("Needs the network to open: {why}."),
        })
    };
    let goes = move || {
        computer::what_goes(app, live.recorder.recording.get())
            .into_iter()
            .map(|line| view! { <li>{line}</li> })
            .collect_view()
    };
    view! {
        <button
            id="this-computer"
            class="computer-button"
            aria-expanded=move || open.get().to_string()
            aria-controls="computer-panel"
            on:click=move |_| set_open.update(|open| *open = !*open)
        >
            "this computer"
        </button>
        <Show when=move || open.get()>
            <section id="computer-panel" class="computer-panel" aria-label="This computer">
                <p id="offline-status">{status}</p>
                <p class="hint">
                    "Recordings, models and settings stay in this browser on this computer; \
                     nothing is sent anywhere."
                </p>
                <Show
                    when=move || confirming.get()
                    fallback=move || {
                        view! {
                            <button id="erase-start" on:click=move |_| set_confirming.set(true)>
                                "delete everything Handscope keeps on this computer…"
                            </button>
                        }
                    }
                >
                    <div id="erase-confirm" class="erase-confirm" role="alertdialog"
                        aria-labelledby="erase-question">
                        <p id="erase-question">"This deletes from this computer, for good:"</p>
                        <ul id="erase-list">{goes}</ul>
                        <p>
                            "Files you exported or downloaded elsewhere are not touched. Another \
                             Handscope tab must be closed for the deletion to finish."
                        </p>
                        <button id="erase-confirm-button" class="danger"
                            on:click=move |_| computer.erase_everything(app)>
                            "delete everything"
                        </button>
                        " "
                        <button id="erase-cancel" on:click=move |_| set_confirming.set(false)>
                            "cancel"
                        </button>
                    </div>
                </Show>
            </section>
        </Show>
    }
}

/// The notice under the header while a new version waits.
#[component]
pub fn UpdateNotice() -> impl IntoView {
    let computer = expect_context::<ThisComputer>();
    view! {
        <Show when=move || computer.offline.with(|status| *status == OfflineStatus::UpdateReady)>
            <p id="update-ready" class="update-notice" role="status">{update_text()}</p>
        </Show>
    }
}

fn update_text() -> &'static str {
    "A new version of Handscope is ready: it is used the next time Handscope loads with no \
     other Handscope tab open."
}

/// What replaces the app while and after everything is deleted.
#[component]
pub fn Erased() -> impl IntoView {
    let computer = expect_context::<ThisComputer>();
    let text = move || {
        computer.erasure.with(|erasure| match erasure {
            Erasure::Kept | Erasure::Erasing { blocked: false } => {
                "Deleting everything Handscope keeps on this computer…".to_owned()
            }
            Erasure::Erasing { blocked: true } => {
                "Waiting for Handscope's other tabs to close: they hold its database open. \
                 Close them and the deletion finishes."
                    .to_owned()
            }
            Erasure::Erased => "Everything Handscope kept on this computer is deleted: its \
                 database of recordings and models, its settings and its offline copy. Nothing \
                 of it is left. Close this tab; opening Handscope again starts empty."
                .to_owned(),
            Erasure::Failed(why) => format!(
                "Not everything could be deleted: {why}. Delete this site's data in the \
                 browser's settings (Privacy, Site data) to finish."
            ),
        })
    };
    let state = move || {
        computer.erasure.with(|erasure| match erasure {
            Erasure::Erased => "erased",
            Erasure::Failed(_) => "failed",
            _ => "erasing",
        })
    };
    view! {
        <main class="app-main erased" id="erased" data-state=state>
            <h2>"Handscope"</h2>
            <p id="erased-text" role="status">{text}</p>
        </main>
    }
}
