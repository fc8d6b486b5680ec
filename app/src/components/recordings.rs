//! The list of loaded recordings with the model's progress on each, and the model in use; a
//! recording's patient and date can be given (or corrected) here.

use handscope_domain::recording::Metadata;
use handscope_locale::{Arg, Locale, Localize as _};
use leptos::prelude::*;

use crate::i18n::{language, tr};
use crate::library::Status;
use crate::state::AppState;

/// Loaded recordings, each with its patient, date and status; a click on the row, or its name's
/// button from the keyboard, selects one. Keyed by entry, so a progress message re-renders only
/// its recording's status.
#[component]
pub fn RecordingList() -> impl IntoView {
    let state = expect_context::<AppState>();
    let language = language();
    let model = move || {
        let locale = language.get();
        state.model.with(|model| match model {
            Some(model) => locale.t_args(
                "review-model-loaded",
                &[
                    ("name", Arg::from(model.name.as_str())),
                    ("summary", model.summary.clone().into()),
                ],
            ),
            None => locale.t("review-model-none"),
        })
    };
    let row = move |id: u64| {
        let entry = state
            .entries
            .with_untracked(|entries| entries.iter().find(|e| e.id == id).cloned())?;
        let name = entry.name.clone();
        // Read again when an entry changes: its patient and date can be given here.
        let meta = move || {
            state.entries.with(|entries| {
                let entry = entries.iter().find(|e| e.id == id)?;
                Some(facts_text(&entry.recording.metadata, language.get()))
            })
        };
        let status = entry.status;
        let class = move || status.with(Status::class);
        let text = {
            let name = name.clone();
            move || {
                let locale = language.get();
                status.with(|status| match status {
                    Status::Failed(_) => format!("{name}: {}", status.text(locale)),
                    _ => status.text(locale),
                })
            }
        };
        let progress = move || {
            status.with(Status::progress).map(|(done, total)| {
                view! { <progress max=total value=done></progress> }
            })
        };
        let (select, selected, pressed) = (name.clone(), name.clone(), name.clone());
        Some(view! {
            <li
                class="recording"
                class:selected=move || state.selected.get().as_deref() == Some(&selected)
                data-file=name.clone()
                data-status=class
                on:click=move |_| state.selected.set(Some(select.clone()))
            >
                <button
                    class="name"
                    type="button"
                    aria-pressed=move || (state.selected.get().as_deref() == Some(&pressed)).to_string()
                >
                    {name.clone()}
                </button>
                <span class="meta">{meta}</span>
                <span class=move || format!("status {}", class())>{text}</span>
                {progress}
                <FactsEditor id=id name=name.clone() />
            </li>
        })
    };
    view! {
        <p class="model" id="model-status">{model}</p>
        <ul class="recordings">
            <For
                each=move || state.entries.with(|entries| entries.iter().map(|e| e.id).collect::<Vec<_>>())
                key=|id| *id
                children=row
            />
        </ul>
    }
}

/// The patient, date and session as the list shows them, saying which are missing.
fn facts_text(metadata: &Metadata, locale: Locale) -> String {
    let or = |text: String, missing: &'static str| {
        if text.is_empty() {
            locale.t(missing)
        } else {
            text
        }
    };
    let mut parts = vec![
        or(metadata.patient.clone(), "review-facts-no-patient"),
        or(locale.date(&metadata.date), "review-facts-no-date"),
    ];
    if !metadata.session.is_empty() {
        parts.push(metadata.session.clone());
    }
    parts.join(" · ")
}

/// A button that opens a small form giving a recording its patient and date: offered as
/// "give patient and date" where one is missing, as "change patient or date" otherwise.
#[component]
fn FactsEditor(id: u64, name: String) -> impl IntoView {
    let state = expect_context::<AppState>();
    let language = language();
    let open = RwSignal::new(false);
    let patient = RwSignal::new(String::new());
    let date = RwSignal::new(String::new());
    let problem = RwSignal::new(None::<String>);
    let metadata = move || {
        state.entries.with(|entries| {
            entries
                .iter()
                .find(|e| e.id == id)
                .map(|e| e.recording.metadata.clone())
                .unwrap_or_default()
        })
    };
    let missing = move || {
        let metadata = metadata();
        metadata.patient.is_empty() || metadata.date.is_empty()
    };
    let start = move |event: leptos::ev::MouseEvent| {
        event.stop_propagation();
        let metadata = metadata();
        patient.set(metadata.patient);
        // Shown the way this language writes dates, read back into the stored form on saving.
        date.set(language.now().date(&metadata.date));
        problem.set(None);
        open.set(true);
    };
    let save = {
        let name = name.clone();
        move |event: leptos::ev::SubmitEvent| {
            event.prevent_default();
            let date = language.now().stored_date(&date.get_untracked());
            match state.give_facts(&name, &patient.get_untracked(), &date) {
                Ok(()) => open.set(false),
                Err(error) => problem.set(Some(error.localize(language.now()))),
            }
        }
    };
    let patient_id = format!("facts-patient-{id}");
    let date_id = format!("facts-date-{id}");
    // The forms a date is typed in: this language's pattern, or a study's day number.
    let date_hint = move || {
        let locale = language.get();
        let day = locale.t_args("date-study-day", &[("day", Arg::from("N"))]);
        locale.t_args(
            "review-facts-date-hint",
            &[
                ("pattern", Arg::from(locale.date_pattern())),
                ("day", Arg::from(day)),
            ],
        )
    };
    view! {
        <Show
            when=move || open.get()
            fallback=move || view! {
                <button class="facts-open" type="button" on:click=start>
                    {move || language.get().t(if missing() { "review-facts-give" } else { "review-facts-change" })}
                </button>
            }
        >
            <form class="facts" data-file=name.clone() on:submit=save.clone() on:click=|event| event.stop_propagation()>
                <label for=patient_id.clone()>{tr("review-facts-patient")} " "</label>
                <input id=patient_id.clone() class="facts-patient" type="text" autocomplete="off"
                    prop:value=move || patient.get()
                    on:input=move |event| patient.set(event_target_value(&event)) />
                " "
                <label for=date_id.clone()>{tr("review-facts-date")} " "</label>
                <input id=date_id.clone() class="facts-date" type="text" placeholder=date_hint
                    prop:value=move || date.get()
                    on:input=move |event| date.set(event_target_value(&event)) />
                " "
                <button type="submit">{tr("review-facts-save")}</button>
                " "
                <button type="button" on:click=move |_| open.set(false)>{tr("review-facts-cancel")}</button>
                <span class="problem" role="alert">{move || problem.get()}</span>
            </form>
        </Show>
    }
}
