//! The guided calibration panel of the Live page: the paper's protocol, sequence by sequence,
//! with what to ask of the patient and the time left.

use handscope_domain::live::ProtocolStep;
use handscope_domain::live::protocol::{PAPER_SEQUENCE_SECS, instruction};
use leptos::prelude::*;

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
    let status = move || match step.get() {
        None => String::new(),
        Some(ProtocolStep::Ready { idx, modality }) => format!(
            "Sequence {} of {}, {}: ask the patient to {}, then start it.",
            idx + 1,
            protocol.total(),
            modality.name(),
            instruction(modality)
        ),
        Some(ProtocolStep::Running {
            idx,
            modality,
            left_secs,
        }) => format!(
            "Recording sequence {} of {}, {}: the patient should {}. {left_secs:.0} s left.",
            idx + 1,
            protocol.total(),
            modality.name(),
            instruction(modality)
        ),
        Some(ProtocolStep::Finished) => {
            format!(
                "All {} sequences are recorded (on Review): calibrate the patient's model on the Calibrate page.",
                protocol.total()
            )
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
            <summary>"Guided calibration: the paper's 3 sequences each of helping, passive and opposing"</summary>
            <p class="hint">
                "Each sequence is its own recording with its modality, for the Calibrate page. Type the patient's "
                "pseudonym above and connect (or simulate) both devices; the hand tracker's file can be added on "
                "the Calibrate page (simulated devices record their patient's tracker themselves)."
            </p>
            <label>"seconds per sequence "
                <input type="number" min="1" id="protocol-secs" prop:value=secs
                    on:input=move |event| set_secs.set(event_target_value(&event)) />
            </label>
            " "
            <button id="protocol-begin" on:click=begin disabled=move || step.with(Option::is_some)>"begin"</button>
            <p id="protocol-status" data-step=word>{status}</p>
            <button id="protocol-start"
                disabled=move || !matches!(step.get(), Some(ProtocolStep::Ready { .. })) || recording() || !live.any_connected()
                on:click=move |_| protocol.start_sequence(live)>"start this sequence"</button>
            " "
            <button id="protocol-end" disabled=move || step.with(Option::is_none)
                on:click=move |_| protocol.end(live, app)>"end the guided calibration"</button>
            <ul class="protocol-recorded">
                {move || protocol.recorded.get().into_iter().map(|name| view! { <li>{name}</li> }).collect_view()}
            </ul>
        </details>
    }
}
