//! Where files come in: a drop zone with a file picker and a folder picker, several files at once.

use leptos::prelude::*;

use crate::adapters::files;
use crate::components::calibrated_models::ModelChoice;
use crate::i18n::{language, tr};
use crate::state::AppState;

/// The drop zone and picker for recordings and models; files stay in the browser.
#[component]
pub fn FileLoader() -> impl IntoView {
    let state = expect_context::<AppState>();
    let language = language();
    let (over, set_over) = signal(false);
    let on_drop = move |event: leptos::ev::DragEvent| {
        event.prevent_default();
        set_over.set(false);
        state.add_files(files::dropped(&event));
    };
    let on_pick = move |event: leptos::ev::Event| state.add_files(files::picked(&event));
    view! {
        <div
            class="drop-zone"
            class:over=over
            on:dragover=move |event: leptos::ev::DragEvent| {
                event.prevent_default();
                set_over.set(true);
            }
            on:dragleave=move |_| set_over.set(false)
            on:drop=on_drop
        >
            <p>
                {tr("review-drop-lead")}
                " "
                <label class="button">
                    {tr("review-drop-choose-files")}
                    <input
                        type="file"
                        id="file-input"
                        multiple
                        accept=".hsrec,.xdf,.csv,.onnx,.data"
                        on:change=on_pick
                    />
                </label>
                " " {tr("review-drop-or")} " "
                <label class="button">
                    {tr("review-drop-choose-folder")}
                    <input type="file" id="folder-input" prop:webkitdirectory=true on:change=on_pick />
                </label>
                " " {tr("review-drop-or")} " "
                <button id="demo-model" on:click=move |_| state.use_demo_model()>
                    {tr("review-drop-demo-model")}
                </button>
                " "
                <ModelChoice />
            </p>
            <p class="hint">{tr("review-drop-hint")}</p>
        </div>
        <Show when=move || state.problems.with(|p| !p.is_empty())>
            <ul class="problems" role="alert">
                <For
                    each=move || state.problems.get()
                    key=|problem| problem.id
                    let(problem)
                >
                    <li class="problem" data-file=problem.name.clone()>
                        <strong>{problem.name.clone()}</strong>
                        ": "
                        {move || language.get().word(&problem.message)}
                    </li>
                </For>
                <button on:click=move |_| state.clear_problems()>{tr("review-problems-dismiss")}</button>
            </ul>
        </Show>
    }
}
