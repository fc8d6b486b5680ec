//! The header's "this computer" panel: whether the app works offline, a new version waiting,
//! and deleting everything the app keeps here (with a confirmation naming what goes); and the
//! page that replaces the app once everything is deleted.

use handscope_locale::{Arg, Localize as _};
use leptos::prelude::*;

use crate::adapters::offline::OfflineStatus;
use crate::computer::{self, Erasure, ThisComputer};
use crate::i18n::{language, tr};
use crate::live::LiveState;
use crate::state::AppState;

/// The header's button and the panel it opens.
#[component]
pub fn ThisComputerPanel() -> impl IntoView {
    let computer = expect_context::<ThisComputer>();
    let app = expect_context::<AppState>();
    let live = expect_context::<LiveState>();
    let language = language();
    let (open, set_open) = signal(false);
    let (confirming, set_confirming) = signal(false);
    let status = move || {
        let locale = language.get();
        computer.offline.with(|status| match status {
            OfflineStatus::Saving => locale.t("app-offline-saving"),
            OfflineStatus::Ready => locale.t("app-offline-ready"),
            OfflineStatus::UpdateReady => locale.t("app-offline-update-ready"),
            OfflineStatus::Unavailable(why) => locale.t_args(
                "app-offline-unavailable",
                &[("reason", Arg::from(why.localize(locale)))],
            ),
        })
    };
    let goes = move || {
        computer::what_goes(app, live.recorder.recording.get(), language.get())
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
            {tr("app-computer-button")}
        </button>
        <Show when=move || open.get()>
            <section id="computer-panel" class="computer-panel" aria-label=tr("app-computer-panel-label")>
                <p id="offline-status">{status}</p>
                <p class="hint">{tr("app-computer-privacy")}</p>
                <Show
                    when=move || confirming.get()
                    fallback=move || {
                        view! {
                            <button id="erase-start" on:click=move |_| set_confirming.set(true)>
                                {tr("app-erase-start")}
                            </button>
                        }
                    }
                >
                    <div id="erase-confirm" class="erase-confirm" role="alertdialog"
                        aria-labelledby="erase-question">
                        <p id="erase-question">{tr("app-erase-question")}</p>
                        <ul id="erase-list">{goes}</ul>
                        <p>{tr("app-erase-untouched")}</p>
                        <button id="erase-confirm-button" class="danger"
                            on:click=move |_| computer.erase_everything(app)>
                            {tr("app-erase-confirm")}
                        </button>
                        " "
                        <button id="erase-cancel" on:click=move |_| set_confirming.set(false)>
                            {tr("app-erase-cancel")}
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
            <p id="update-ready" class="update-notice" role="status">{tr("app-offline-update-ready")}</p>
        </Show>
    }
}

/// What replaces the app while and after everything is deleted.
#[component]
pub fn Erased() -> impl IntoView {
    let computer = expect_context::<ThisComputer>();
    let language = language();
    let text = move || {
        let locale = language.get();
        computer.erasure.with(|erasure| match erasure {
            Erasure::Kept | Erasure::Erasing { blocked: false } => locale.t("app-erased-erasing"),
            Erasure::Erasing { blocked: true } => locale.t("app-erased-blocked"),
            Erasure::Erased => locale.t("app-erased-done"),
            Erasure::Failed(why) => locale.t_args(
                "app-erased-failed",
                &[("reason", Arg::from(why.localize(locale)))],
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
