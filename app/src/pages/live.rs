//! The Live page: the armband connected by Web Bluetooth, its EMG recorded with every fault
//! counted, and until then the embedded demo's trace.

use std::time::Duration;

use handscope_domain::demo;
use handscope_domain::myo::EmgMode;
use leptos::prelude::*;

use crate::components::chart::HandStateChart;
use crate::live::LiveState;

/// Seconds of demo session shown on the landing page: helping, passive and opposing, 30 s each.
const DEMO_SECS: f64 = 90.0;
/// The demo's frame rate, the armband's 50 Hz.
const DEMO_RATE_HZ: f64 = 50.0;
/// How often the diagnostics strip reads the counts.
const REFRESH: Duration = Duration::from_millis(200);

/// The landing page: the devices, and live estimates of opening and compliance.
#[component]
pub fn LivePage() -> impl IntoView {
    let trace = demo::hand_state_trace(DEMO_SECS, DEMO_RATE_HZ);
    view! {
        <section class="page">
            <h2>"Live session"</h2>
            <ArmbandPanel />
            <p class="hint">
                "No estimates yet: showing a simulated demo session (helping, passive, opposing)."
            </p>
            <HandStateChart trace=trace />
        </section>
    }
}

/// The armband: mode, connect, and the diagnostics strip.
#[component]
fn ArmbandPanel() -> impl IntoView {
    let live = expect_context::<LiveState>();
    if let Ok(handle) = set_interval_with_handle(move || live.refresh(), REFRESH) {
        on_cleanup(move || handle.clear());
    }
    let connection = live.connection;
    let on_mode = move |event: leptos::ev::Event| {
        let mode = match event_target_value(&event).as_str() {
            "raw" => EmgMode::Raw200Hz,
            _ => EmgMode::Filtered50Hz,
        };
        live.mode.set(mode);
    };
    let rate = move || {
        live.emg.with(|emg| {
            emg.rate_hz
                .map_or("—".to_owned(), |rate| format!("{rate:.0} Hz"))
        })
    };
    let last = move || {
        live.emg.with(|emg| {
            emg.last.as_ref().map_or(String::new(), |values| {
                values
                    .iter()
                    .map(|v| v.to_string())
                    .collect::<Vec<_>>()
                    .join(" ")
            })
        })
    };
    view! {
        <div class="device armband">
            <h3>"Armband (Myo, Bluetooth)"</h3>
            {(!live.bluetooth_supported()).then(|| view! {
                <p class="hint" id="no-bluetooth">
                    "This browser has no Web Bluetooth: open Handscope in Chrome or Edge to connect the armband."
                </p>
            })}
            <label>
                "EMG "
                <select id="emg-mode" on:change=on_mode>
                    <option value="filtered">"filtered, 50 Hz"</option>
                    <option value="raw">"raw, 200 Hz (research)"</option>
                </select>
            </label>
            " "
            <button id="connect-armband" on:click=move |_| live.connect_armband()>"connect armband"</button>
            " "
            <button id="disconnect-armband" on:click=move |_| live.disconnect_armband()>"disconnect"</button>
            " "
            <button id="export-live" on:click=move |_| live.export()>"export recording (.hsrec)"</button>
            <dl
                class="diagnostics"
                id="armband-diagnostics"
                data-state=move || connection.with(|c| c.word())
                data-samples=move || live.emg.with(|e| e.samples)
                data-malformed=move || live.emg.with(|e| e.malformed)
                data-last=last
                data-battery=move || live.battery.get().map(|b| b.to_string()).unwrap_or_default()
            >
                <div><dt>"connection"</dt><dd class="connection">{move || connection.with(|c| c.text())}</dd></div>
                <div><dt>"battery"</dt><dd>{move || live.battery.get().map_or("—".to_owned(), |b| format!("{b} %"))}</dd></div>
                <div><dt>"samples"</dt><dd>{move || live.emg.with(|e| e.samples)}</dd></div>
                <div><dt>"rate"</dt><dd>{rate}</dd></div>
                <div><dt>"malformed packets"</dt><dd>{move || live.emg.with(|e| e.malformed)}</dd></div>
                <div><dt>"clock went back"</dt><dd>{move || live.emg.with(|e| e.clock_back)}</dd></div>
            </dl>
        </div>
    }
}
