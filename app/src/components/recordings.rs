//! The list of loaded recordings with the model's progress on each, and the model in use.

use leptos::prelude::*;

use crate::library::Status;
use crate::state::AppState;

/// Loaded recordings, each with its patient, date and status; a click selects one.
#[component]
pub fn RecordingList() -> impl IntoView {
    let state = expect_context::<AppState>();
    let model = move || {
        state.model.with(|model| match model {
            Some(model) => format!("Model: {} ({})", model.name, model.summary),
            None => "No model loaded: drop an .onnx file or use the demo model.".to_owned(),
        })
    };
    let rows = move || {
        state.entries.with(|entries| {
            entries
                .iter()
                .map(|entry| {
                    let name = entry.name.clone();
                    let metadata = &entry.recording.metadata;
                    let (status, class) = match &entry.status {
                        Status::Waiting => ("waiting for a model".to_owned(), "waiting"),
                        Status::Running { done, total } if *total > 0 => (
                            format!("estimating {:.0} %", 100.0 * *done as f64 / *total as f64),
                            "running",
                        ),
                        Status::Running { .. } => ("estimating".to_owned(), "running"),
                        Status::Done(_) => ("estimated".to_owned(), "done"),
                        Status::Failed(message) => (message.clone(), "failed"),
                    };
                    let progress = match &entry.status {
                        Status::Running { done, total } if *total > 0 => {
                            Some(view! { <progress max=*total value=*done></progress> })
                        }
                        _ => None,
                    };
                    let select = name.clone();
                    let selected = name.clone();
                    view! {
                        <li
                            class="recording"
                            class:selected=move || state.selected.get().as_deref() == Some(&selected)
                            data-file=name.clone()
                            data-status=class
                            on:click=move |_| state.selected.set(Some(select.clone()))
                        >
                            <span class="name">{name.clone()}</span>
                            <span class="meta">
                                {format!("{} · {} · {}", metadata.patient, metadata.date, metadata.session)}
                            </span>
                            <span class=format!("status {class}")>
                                {if class == "failed" { format!("{name}: {status}") } else { status }}
                            </span>
                            {progress}
                        </li>
                    }
                })
                .collect_view()
        })
    };
    view! {
        <p class="model" id="model-status">{model}</p>
        <ul class="recordings">{rows}</ul>
    }
}
