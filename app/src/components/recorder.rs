//! The recording panel: the patient's pseudonym, start and stop, markers, the modality being
//! asked for, what is recorded so far, and the unfinished recordings a closed tab left behind.
//! Keys while the page has focus (outside a text field): `m` sets a marker, `1`, `2`, `3` ask
//! for helping, passive, opposing, and `0` ends the label.

use handscope_domain::recording::Modality;
use handscope_locale::{Arg, decimal};
use leptos::prelude::*;

use crate::adapters::keys;
use crate::i18n::{language, tr};
use crate::live::LiveState;
use crate::state::AppState;

/// What a key does on the Live page, if anything.
fn key_action(key: &str) -> Option<KeyAction> {
    match key {
        "m" | "M" => Some(KeyAction::Mark),
        "0" => Some(KeyAction::Modality(None)),
        "1" => Some(KeyAction::Modality(Some(Modality::Helping))),
        "2" => Some(KeyAction::Modality(Some(Modality::Passive))),
        "3" => Some(KeyAction::Modality(Some(Modality::Opposing))),
        _ => None,
    }
}

#[derive(Clone, Copy)]
enum KeyAction {
    Mark,
    Modality(Option<Modality>),
}

/// Start, stop, markers and modality of the recording being made.
#[component]
pub fn RecorderPanel() -> impl IntoView {
    let live = expect_context::<LiveState>();
    let app = expect_context::<AppState>();
    let recorder = live.recorder;
    let recording = move || recorder.recording.with(Option::is_some);
    let listener = window_event_listener(leptos::ev::keydown, move |event| {
        if keys::meant_as_text(&event) {
            return;
        }
        match key_action(&event.key()) {
            Some(KeyAction::Mark) => live.mark(),
            Some(KeyAction::Modality(modality)) => live.set_modality(modality),
            None => {}
        }
    });
    on_cleanup(move || listener.remove());
    let summary = recorder.summary;
    let modality = move || summary.with(|s| s.modality);
    let language = language();
    // `label`: the id of the button's text.
    let modality_button = move |id: &'static str, choice: Option<Modality>, label: &'static str| {
        view! {
            <button
                id=id
                class:active=move || recording() && modality() == choice
                disabled=move || !recording()
                on:click=move |_| live.set_modality(choice)
            >
                {tr(label)}
            </button>
            " "
        }
    };
    view! {
        <div
            class="recorder"
            id="recorder"
            data-state=move || if recording() { "recording" } else { "idle" }
            data-samples=move || summary.with(|s| s.samples)
            data-until=move || summary.with(|s| s.until.map(|t| t.to_string()).unwrap_or_default())
            data-markers=move || summary.with(|s| s.markers)
            data-modality=move || modality().map(Modality::name).unwrap_or_default()
        >
            <Unfinished app=app />
            <label>
                {tr("live-record-patient")} " "
                <input
                    id="record-patient"
                    prop:value=move || recorder.patient.get()
                    disabled=recording
                    on:change=move |event| recorder.set_patient(event_target_value(&event))
                />
            </label>
            " "
            {move || if recording() {
                view! { <button id="record-stop" class="recording" on:click=move |_| live.stop_recording(app)>{tr("live-record-stop")}</button> }.into_any()
            } else {
                view! { <button id="record-start" on:click=move |_| live.start_recording()>{tr("live-record-start")}</button> }.into_any()
            }}
            " "
            <button id="record-mark" disabled=move || !recording() on:click=move |_| live.mark()>{tr("live-record-mark")}</button>
            " " {tr("live-record-asked-for")} " "
            {modality_button("modality-helping", Some(Modality::Helping), "live-record-helping")}
            {modality_button("modality-passive", Some(Modality::Passive), "live-record-passive")}
            {modality_button("modality-opposing", Some(Modality::Opposing), "live-record-opposing")}
            {modality_button("modality-none", None, "live-record-no-label")}
            <p class="recording-status">
                {move || recorder.recording.get().map(|name| summary.with(|s| language.get().t_args(
                    "live-record-status",
                    &[
                        ("name", Arg::from(name)),
                        ("secs", decimal(s.secs, 0)),
                        ("samples", s.samples.into()),
                        ("markers", s.markers.into()),
                    ],
                )))}
            </p>
            {move || recording().then(|| view! {
                <button id="record-export" on:click=move |_| recorder.export(app)>{tr("live-record-export")}</button>
            })}
            <p class="problem" id="record-problem">{move || recorder.storage_problem.get()}</p>
        </div>
    }
}

/// The recordings that were being made when the page last closed, each with a button that
/// recovers it.
#[component]
fn Unfinished(app: AppState) -> impl IntoView {
    let language = language();
    view! {
        <div id="unfinished" data-count=move || app.unfinished.with(Vec::len)>
            {move || app.unfinished.get().into_iter().map(|unfinished| {
                let name = unfinished.name.clone();
                let text = {
                    let name = unfinished.name.clone();
                    move || language.get().t_args("live-unfinished", &[("name", Arg::from(name.as_str()))])
                };
                view! {
                    <p class="problem unfinished" data-name=unfinished.name.clone()>
                        {text}
                        " "
                        <button class="recover" on:click=move |_| app.recover(&name)>{tr("live-unfinished-recover")}</button>
                    </p>
                }
            }).collect_view()}
        </div>
    }
}
