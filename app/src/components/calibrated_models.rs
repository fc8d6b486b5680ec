//! The patients' calibrated models (accepted on the Calibrate page): chosen as the model in use
//! on the Live and Review pages, listed per patient with their validation on the Calibrate page.

use leptos::prelude::*;

use crate::adapters::files;
use crate::i18n::{language, tr};
use crate::library::CalibratedModel;
use crate::state::AppState;

/// A choice of the calibrated models as the model in use; nothing when there are none.
#[component]
pub fn ModelChoice() -> impl IntoView {
    let app = expect_context::<AppState>();
    let in_use = move || {
        app.model
            .with(|model| model.as_ref().map(|m| m.name.clone()))
    };
    let choose = move |event: leptos::ev::Event| {
        let name = event_target_value(&event);
        if let Some(model) = find(app, &name) {
            app.use_model(model.name, model.bytes.to_vec());
        }
    };
    view! {
        <Show when=move || !app.calibrated.with(Vec::is_empty)>
            <label class="model-choice">{tr("calibrate-model-choice")} " "
                <select class="model-choice" on:change=choose>
                    <option value="" selected=move || !app.calibrated.with(|all| all.iter().any(|m| Some(&m.name) == in_use().as_ref()))>
                        {tr("calibrate-model-choice-none")}
                    </option>
                    {move || app.calibrated.get().into_iter().map(|model| {
                        let name = model.name.clone();
                        let selected = move || in_use().as_deref() == Some(name.as_str());
                        view! { <option value=model.name.clone() selected=selected>{model.name.clone()}</option> }
                    }).collect_view()}
                </select>
            </label>
        </Show>
    }
}

/// `patient`'s calibrated models with their validation, each to use or download.
#[component]
pub fn PatientModels(#[prop(into)] patient: Signal<Option<String>>) -> impl IntoView {
    let app = expect_context::<AppState>();
    let language = language();
    let models = move || {
        let patient = patient.get();
        app.calibrated.with(|all| {
            all.iter()
                .filter(|model| Some(&model.patient) == patient.as_ref())
                .cloned()
                .collect::<Vec<_>>()
        })
    };
    view! {
        <Show when=move || !models().is_empty()>
            <h3>{tr("calibrate-models-heading")}</h3>
            <ul class="calibrated-models" id="calibrated-models">
                {move || models().into_iter().map(|model| {
                    let (use_name, download_name) = (model.name.clone(), model.name.clone());
                    view! {
                        <li class="calibrated-model" data-name=model.name.clone()>
                            <strong>{model.name.clone()}</strong>" — "{move || language.get().word(&model.note)}" "
                            <button class="use-model" on:click=move |_| {
                                if let Some(model) = find(app, &use_name) {
                                    app.use_model(model.name, model.bytes.to_vec());
                                }
                            }>{tr("calibrate-models-use")}</button>
                            " "
                            <button class="download-model" on:click=move |_| {
                                if let Some(model) = find(app, &download_name) {
                                    files::download_bytes(&model.name, &model.bytes);
                                }
                            }>{tr("calibrate-models-download")}</button>
                        </li>
                    }
                }).collect_view()}
            </ul>
        </Show>
    }
}

fn find(app: AppState, name: &str) -> Option<CalibratedModel> {
    app.calibrated
        .with_untracked(|all| all.iter().find(|model| model.name == name).cloned())
}
