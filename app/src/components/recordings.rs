//! The list of loaded recordings with the model's progress on each, and the model in use.

use leptos::prelude::*;

use crate::library::Status;
use crate::state::AppState;

/// Loaded recordings, each with its patient, date and status; a click selects one. Keyed by
/// entry, so a progress message re-renders only its recording's status.
#[component]
pub fn RecordingList() -> impl IntoView {
    let state = expect_context::<AppState>();
    let model = move || {
        state.model.with(|model| match model {
            Some(model) => format!("Model: {} ({})", model.name, model.summary),
            None => "No model loaded: drop an .onnx file or use the demo model.".to_owned(),
        })
    };
    let row = move |id: u64| {
        let entry = state
            .entries
            .with_untracked(|entries| entries.iter().find(|e| e.id == id).cloned())?;
        let name = entry.name.clone();
        let metadata = &entry.recording.metadata;
        let meta = format!(
            "{} · {} · {}",
            metadata.patient, metadata.date, metadata.session
        );
        let status = entry.status;
        let class = move || status.with(Status::class);
        let text = {
            let name = name.clone();
            move || {
                status.with(|status| match status {
                    Status::Failed(_) => format!("{name}: {}", status.text()),
                    _ => status.text(),
                })
            }
        };
        let progress = move || {
            status.with(Status::progress).map(|(done, total)| {
                view! { <progress max=total value=done></progress> }
            })
        };
        let (select, selected) = (name.clone(), name.clone());
        Some(view! {
            <li
                class="recording"
                class:selected=move || state.selected.get().as_deref() == Some(&selected)
                data-file=name.clone()
                data-status=class
                on:click=move |_| state.selected.set(Some(select.clone()))
            >
                <span class="name">{name.clone()}</span>
                <span class="meta">{meta}</span>
                <span class=move || format!("status {}", class())>{text}</span>
                {progress}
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
