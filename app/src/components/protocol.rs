//! The guided calibration panel of the Live page: the paper's protocol, sequence by sequence,
//! with what to ask of the patient and the time left.

use handscope_domain::live::ProtocolStep;
use handscope_domain::live::protocol::{PAPER_SEQUENCE_SECS, instruction};
use handscope_locale::{Arg, decimal};
use leptos::prelude::*;

use crate::i18n::{language, tr};
use crate::live::LiveState;
use crate::state::AppState;

/// Records a patient's calibration: 3 sequences each of helping, passive and opposing.
#[component]
pub fn ProtocolPanel() -> impl IntoView {
    let live = expect_context::<LiveState>();
    let app = expect_context::<AppState>();
    let protocol = live.protocol;
    let (secs, set_secs) = signal(PAPER_SEQUENCE_SECS.to_string());
    let step = protocol.step;
    let recording = move || live.recorder.recording.with(Option::is_some);
    let language = language();
    let status = move || {
        let locale = language.get();
        match step.get() {
            None => String::new(),
            Some(ProtocolStep::Ready { idx, modality }) => locale.t_args(
                "live-protocol-ready",
                &[
                    ("number", (idx + 1).into()),
                    ("total", protocol.total().into()),
                    ("modality", Arg::from(modality.label(locale))),
                    ("instruction", Arg::from(instruction(modality, locale))),
                ],
            ),
            Some(ProtocolStep::Running {
                idx,
                modality,
                left_secs,
            }) => locale.t_args(
                "live-protocol-running",
                &[
                    ("number", (idx + 1).into()),
                    ("total", protocol.total().into()),
                    ("modality", Arg::from(modality.label(locale))),
                    ("instruction", Arg::from(instruction(modality, locale))),
                    ("left", decimal(left_secs, 0)),
                ],
            ),
            Some(ProtocolStep::Finished) => locale.t_args(
                "live-protocol-finished",
                &[("total", protocol.total().into())],
            ),
        }
    };
    let word = move || match step.get() {
        None => "idle",
        Some(ProtocolStep::Ready { .. }) => "ready",
        Some(ProtocolStep::Running { .. }) => "running",
        Some(ProtocolStep::Finished) => "finished",
    };
    let begin = move |_| {
        let secs = secs
            .get_untracked()
            .trim()
            .parse::<f64>()
            .unwrap_or(PAPER_SEQUENCE_SECS);
        protocol.begin(secs);
    };
    view! {
        <details class="protocol" id="protocol">
            <summary>{tr("live-protocol-summary")}</summary>
            <p class="hint">{tr("live-protocol-hint")}</p>
            <label>{tr("live-protocol-secs")} " "
                <input type="number" min="1" id="protocol-secs" prop:value=secs
                    on:input=move |event| set_secs.set(event_target_value(&event)) />
            </label>
            " "
            <button id="protocol-begin" on:click=begin disabled=move || step.with(Option::is_some)>{tr("live-protocol-begin")}</button>
            <p id="protocol-status" data-step=word>{status}</p>
            <button id="protocol-start"
                disabled=move || !matches!(step.get(), Some(ProtocolStep::Ready { .. })) || recording() || !live.any_connected()
                on:click=move |_| protocol.start_sequence(live)>{tr("live-protocol-start")}</button>
            " "
            <button id="protocol-end" disabled=move || step.with(Option::is_none)
                on:click=move |_| protocol.end(live, app)>{tr("live-protocol-end")}</button>
            <ul class="protocol-recorded">
                {move || protocol.recorded.get().into_iter().map(|name| view! { <li>{name}</li> }).collect_view()}
            </ul>
        </details>
    }
}
