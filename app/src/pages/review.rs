//! The Review page: recordings and a model dropped in, the model's estimates against the ground
//! truth, R² and RMSE whole and per segment.

use std::rc::Rc;

use leptos::prelude::*;

use crate::components::loader::FileLoader;
use crate::components::recordings::RecordingList;
use crate::components::review_chart::ReviewChart;
use crate::components::scores::ScoresTable;
use crate::i18n::{language, tr};
use crate::library::Status;
use crate::state::AppState;

/// Reviewing uploaded session logs; recordings never leave the browser.
#[component]
pub fn ReviewPage() -> impl IntoView {
    let state = expect_context::<AppState>();
    let language = language();
    // The chart is built again when another recording is shown, or the shown one's status
    // changes class (its estimates arrive, or a new model starts): not on every progress message.
    let shown = Memo::new(move |_| {
        let name = state.selected.get()?;
        state.entries.with(|entries| {
            let entry = entries.iter().find(|e| e.name == name)?;
            Some((entry.id, entry.status.with(Status::class)))
        })
    });
    let entry = move |id: u64| {
        state
            .entries
            .with_untracked(|entries| entries.iter().find(|e| e.id == id).cloned())
    };
    // The files and recordings beside the chart where the window is wide enough (the style
    // sheet decides); the scores below it, where the table has the chart's width.
    let scores = move || {
        let entry = entry(shown.get()?.0)?;
        let estimated = entry.status.with_untracked(Status::estimated)?;
        Some(view! { <ScoresTable segments=entry.recording.segments.clone() estimated /> })
    };
    let chart = move || {
        let entry = entry(shown.get()?.0)?;
        let estimated = entry.status.with_untracked(Status::estimated);
        let warnings = entry.warnings.clone();
        let count = warnings.len();
        Some(view! {
            <h3 class="shown" data-file=entry.name.clone()>{entry.name.clone()}</h3>
            {(!warnings.is_empty()).then(|| view! {
                <details class="warnings">
                    <summary>
                        {move || language.get().t_args("review-warnings", &[("count", count.into())])}
                    </summary>
                    <ul>{warnings.into_iter().map(|w| view! { <li>{move || language.get().word(&w)}</li> }).collect_view()}</ul>
                </details>
            })}
            <ReviewChart recording=Rc::clone(&entry.recording) estimated />
        })
    };
    view! {
        <section class="page">
            <h2>{tr("review-heading")}</h2>
            <p class="hint">{tr("review-hint")}</p>
            {move || state.storage_note.get().map(|note| view! { <p class="storage-note" role="status">{move || language.get().word(&note)}</p> })}
            <div class="review-layout">
                <div class="review-side">
                    <FileLoader />
                    <RecordingList />
                </div>
                <div class="review-main">{chart} {scores}</div>
            </div>
        </section>
    }
}
