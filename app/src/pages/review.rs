//! The Review page: recordings and a model dropped in, the model's estimates against the ground
//! truth, R² and RMSE whole and per segment.

use std::rc::Rc;

use leptos::prelude::*;

use crate::components::loader::FileLoader;
use crate::components::recordings::RecordingList;
use crate::components::review_chart::ReviewChart;
use crate::components::scores::ScoresTable;
use crate::library::{Entry, Status};
use crate::state::AppState;

/// What decides whether the chart must be built again: the selected file's name, its recording
/// and its estimates (by address), so progress updates of other files leave the chart alone.
fn shown_key(entry: &Entry) -> (String, usize, Option<usize>) {
    let estimates = match &entry.status {
        Status::Done(estimated) => Some(Rc::as_ptr(estimated) as usize),
        _ => None,
    };
    (
        entry.name.clone(),
        Rc::as_ptr(&entry.recording) as usize,
        estimates,
    )
}

/// Reviewing uploaded session logs; recordings never leave the browser.
#[component]
pub fn ReviewPage() -> impl IntoView {
    let state = expect_context::<AppState>();
    let shown = Memo::new(move |_| {
        let name = state.selected.get()?;
        state
            .entries
            .with(|entries| entries.iter().find(|e| e.name == name).map(shown_key))
    });
    let entry = move |name: &str| {
        state
            .entries
            .with_untracked(|entries| entries.iter().find(|e| e.name == name).cloned())
    };
    view! {
        <section class="page">
            <h2>"Review a recording"</h2>
            <p class="hint">
                "Session logs you open here stay on this computer: nothing is uploaded."
            </p>
            {move || state.storage_note.get().map(|note| view! { <p class="storage-note" role="status">{note}</p> })}
            <FileLoader />
            <RecordingList />
            {move || {
                shown
                    .get()
                    .and_then(|(name, _, _)| entry(&name))
                    .map(|entry| {
                        let estimated = match &entry.status {
                            Status::Done(estimated) => Some(Rc::clone(estimated)),
                            _ => None,
                        };
                        let scores = estimated.clone().map(|estimated| {
                            view! { <ScoresTable segments=entry.recording.segments.clone() estimated /> }
                        });
                        let warnings = entry.warnings.clone();
                        view! {
                            <h3 class="shown" data-file=entry.name.clone()>{entry.name.clone()}</h3>
                            {(!warnings.is_empty()).then(|| view! {
                                <details class="warnings">
                                    <summary>{format!("{} warnings while reading", warnings.len())}</summary>
                                    <ul>{warnings.into_iter().map(|w| view! { <li>{w}</li> }).collect_view()}</ul>
                                </details>
                            })}
                            {scores}
                            <ReviewChart recording=Rc::clone(&entry.recording) estimated />
                        }
                    })
            }}
        </section>
    }
}
