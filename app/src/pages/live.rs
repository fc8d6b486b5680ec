//! The Live page: the armband by Web Bluetooth and the exoskeleton by Web Serial, their streams
//! recorded with every fault counted, and until estimates run live the embedded demo's trace.

use std::time::Duration;

use handscope_domain::demo;
use leptos::prelude::*;

use crate::components::armband::ArmbandPanel;
use crate::components::chart::HandStateChart;
use crate::components::exoskeleton::ExoPanel;
use crate::live::LiveState;

/// Seconds of demo session shown on the landing page: helping, passive and opposing, 30 s each.
const DEMO_SECS: f64 = 90.0;
/// The demo's frame rate, the armband's 50 Hz.
const DEMO_RATE_HZ: f64 = 50.0;
/// How often the diagnostics strips read the counts.
const REFRESH: Duration = Duration::from_millis(200);

/// The landing page: the devices, and live estimates of opening and compliance.
#[component]
pub fn LivePage() -> impl IntoView {
    let live = expect_context::<LiveState>();
    if let Ok(handle) = set_interval_with_handle(move || live.refresh(), REFRESH) {
        on_cleanup(move || handle.clear());
    }
    let trace = demo::hand_state_trace(DEMO_SECS, DEMO_RATE_HZ);
    view! {
        <section class="page">
            <h2>"Live session"</h2>
            <div class="devices">
                <ArmbandPanel />
                <ExoPanel />
            </div>
            <button id="export-live" on:click=move |_| live.export()>"export recording (.hsrec)"</button>
            <span class="problem" id="export-problem">{move || live.export_error.get()}</span>
            <p class="hint">
                "No estimates yet: showing a simulated demo session (helping, passive, opposing)."
            </p>
            <HandStateChart trace=trace />
        </section>
    }
}
