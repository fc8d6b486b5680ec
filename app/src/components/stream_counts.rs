//! The counts every device's diagnostics strip shows: samples, rate, and what was refused.

use leptos::prelude::*;

use crate::live::StreamSnapshot;

/// Samples stored, the measured rate, and the samples refused or missing, as `<dt>`/`<dd>` pairs
/// inside a strip's `<dl>`. `malformed` names what this device delivers that can be malformed.
#[component]
pub fn StreamCounts(snapshot: RwSignal<StreamSnapshot>, malformed: &'static str) -> impl IntoView {
    view! {
        <div><dt>"samples"</dt><dd>{move || snapshot.with(|s| s.samples)}</dd></div>
        <div><dt>"rate"</dt><dd>{move || snapshot.with(|s| s.rate_text())}</dd></div>
        <div><dt>{malformed}</dt><dd>{move || snapshot.with(|s| s.malformed)}</dd></div>
        <div><dt>"lost"</dt><dd>{move || snapshot.with(|s| s.dropped)}</dd></div>
        <div><dt>"clock went back"</dt><dd>{move || snapshot.with(|s| s.clock_back)}</dd></div>
    }
}
