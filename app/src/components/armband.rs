//! The armband's panel: EMG mode, connect and disconnect, and its diagnostics strip.

use handscope_domain::myo::EmgMode;
use leptos::prelude::*;

use super::stream_counts::StreamCounts;
use crate::live::LiveState;

/// The armband (Myo, by Web Bluetooth).
#[component]
pub fn ArmbandPanel() -> impl IntoView {
    let live = expect_context::<LiveState>();
    let armband = live.armband;
    let connection = armband.connection;
    let snapshot = armband.snapshot;
    let on_mode = move |event: leptos::ev::Event| {
        let mode = match event_target_value(&event).as_str() {
            "raw" => EmgMode::Raw200Hz,
            _ => EmgMode::Filtered50Hz,
        };
        armband.mode.set(mode);
    };
    let battery = move || armband.battery.get();
    view! {
        <div class="device armband">
            <h3>"Armband (Myo, Bluetooth)"</h3>
            {(!armband.supported()).then(|| view! {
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
            <button id="connect-armband" on:click=move |_| armband.connect()>"connect armband"</button>
            " "
            <button id="disconnect-armband" on:click=move |_| armband.disconnect()>"disconnect"</button>
            " "
            <button id="simulate-armband" on:click=move |_| armband.connect_simulated(live.simulated_patient())>
                "simulated armband"
            </button>
            <dl
                class="diagnostics"
                id="armband-diagnostics"
                data-state=move || connection.with(|c| c.word())
                data-samples=move || snapshot.with(|s| s.samples)
                data-malformed=move || snapshot.with(|s| s.malformed)
                data-last=move || snapshot.with(|s| s.last_text())
                data-battery=move || battery().map(|b| b.to_string()).unwrap_or_default()
            >
                <div><dt>"connection"</dt><dd class="connection">{move || connection.with(|c| c.text())}</dd></div>
                <div><dt>"battery"</dt><dd>{move || battery().map_or("—".to_owned(), |b| format!("{b} %"))}</dd></div>
                <StreamCounts snapshot=snapshot malformed="malformed packets" />
            </dl>
        </div>
    }
}
