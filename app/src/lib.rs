//! The Handscope dashboard, a client-side Leptos app.
//!
//! Pages wire signals to views; every rule about hand states, recordings and charts lives in
//! `handscope-domain`. The browser's own APIs are reached only through the adapters of this crate.

mod adapters;
mod calibrate;
mod components;
mod computer;
mod i18n;
mod library;
mod live;
mod pages;
mod route;
mod state;

use leptos::prelude::*;

pub use route::Page;

/// The root component: what this computer keeps (the offline copy, and deleting everything),
/// above the session, which ends when everything is deleted.
#[component]
pub fn App() -> impl IntoView {
    provide_context(i18n::Language::new());
    let computer = computer::ThisComputer::new();
    provide_context(computer);
    let kept = Memo::new(move |_| {
        computer
            .erasure
            .with(|erasure| *erasure == computer::Erasure::Kept)
    });
    // Through `view!`, so that the session's own reads are not tracked here: only `kept`
    // decides whether it exists.
    move || {
        if kept.get() {
            view! { <Session /> }.into_any()
        } else {
            view! { <components::this_computer::Erased /> }.into_any()
        }
    }
}

/// The session: header, navigation and the page the location's hash names, with the state
/// they share.
#[component]
fn Session() -> impl IntoView {
    let app = state::AppState::new();
    provide_context(app);
    provide_context(live::LiveState::new(app));
    provide_context(calibrate::CalibrateState::new());
    let (page, set_page) = signal(route::current_page());
    let listener = window_event_listener(leptos::ev::hashchange, move |_| {
        set_page.set(route::current_page());
    });
    on_cleanup(move || listener.remove());

    view! {
        <header class="app-header">
            <h1 class="brand">"Handscope"</h1>
            <nav class="app-nav">
                {Page::ALL
                    .into_iter()
                    .map(|entry| {
                        view! {
                            <a
                                href=entry.href()
                                class:active=move || page.get() == entry
                                data-page=entry.slug()
                            >
                                {i18n::tr(entry.title_id())}
                            </a>
                        }
                    })
                    .collect_view()}
            </nav>
            <i18n::LanguageSwitch />
            <components::this_computer::ThisComputerPanel />
        </header>
        <components::this_computer::UpdateNotice />
        <main class="app-main" data-page=move || page.get().slug()>
            {move || match page.get() {
                Page::Live => pages::live::LivePage().into_any(),
                Page::Review => pages::review::ReviewPage().into_any(),
                Page::Calibrate => pages::calibrate::CalibratePage().into_any(),
                Page::Progress => pages::progress::ProgressPage().into_any(),
            }}
        </main>
    }
}
