//! The choice of the unit angles are shown in, app-wide and remembered on this machine.

use handscope_domain::units::AngleUnit;
use leptos::prelude::*;

use crate::i18n::{language, tr};
use crate::state::AppState;

/// A labelled select between degrees and radians.
#[component]
pub fn AngleUnitChoice() -> impl IntoView {
    let app = expect_context::<AppState>();
    let language = language();
    view! {
        <label>
            {tr("review-angles-in")}
            " "
            <select
                id="angle-unit"
                on:change=move |event| {
                    if let Some(unit) = AngleUnit::from_name(&event_target_value(&event)) {
                        app.set_angles(unit);
                    }
                }
                prop:value=move || app.angles.get().name()
            >
                {AngleUnit::ALL
                    .map(|unit| {
                        let text = move || unit.label(language.get());
                        view! { <option value=unit.name()>{text}</option> }
                    })}
            </select>
        </label>
    }
}
