//! The counts every device's diagnostics strip shows: samples, rate, and what was refused.

use leptos::prelude::*;

use crate::i18n::{language, tr};
use crate::live::StreamSnapshot;

/// Samples stored, the measured rate, and the samples refused or missing, as `<dt>`/`<dd>` pairs
/// inside a strip's `<dl>`. `malformed` is the id of the message naming what this device
/// delivers that can be malformed.
#[component]
pub fn StreamCounts(snapshot: RwSignal<StreamSnapshot>, malformed: &'static str) -> impl IntoView {
    let language = language();
    view! {
        <div><dt>{tr("live-strip-samples")}</dt><dd>{move || snapshot.with(|s| s.samples)}</dd></div>
        <div><dt>{tr("live-strip-rate")}</dt><dd>{move || snapshot.with(|s| s.rate_text(language.get()))}</dd></div>
        <div><dt>{tr(malformed)}</dt><dd>{move || snapshot.with(|s| s.malformed)}</dd></div>
        <div><dt>{tr("live-strip-lost")}</dt><dd>{move || snapshot.with(|s| s.dropped)}</dd></div>
        <div><dt>{tr("live-strip-clock-back")}</dt><dd>{move || snapshot.with(|s| s.clock_back)}</dd></div>
    }
}
