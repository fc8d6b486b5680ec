//! The armband's panel: EMG mode, connect and disconnect, and its diagnostics strip.

use handscope_domain::myo::EmgMode;
use leptos::prelude::*;

use super::stream_counts::StreamCounts;
use crate::i18n::{language, tr};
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
    let language = language();
    view! {
        <div class="device armband">
            <h3>{tr("live-armband-heading")}</h3>
            {(!armband.supported()).then(|| view! {
                <p class="hint" id="no-bluetooth">
                    {tr("live-armband-no-bluetooth")}
                </p>
            })}
            <label>
                "EMG "
                <select id="emg-mode" on:change=on_mode>
                    <option value="filtered">{tr("live-emg-filtered")}</option>
                    <option value="raw">{tr("live-emg-raw")}</option>
                </select>
            </label>
            " "
            <button id="connect-armband" on:click=move |_| armband.connect()>{tr("live-armband-connect")}</button>
            " "
            <button id="disconnect-armband" on:click=move |_| armband.disconnect()>{tr("live-disconnect")}</button>
            " "
            <button id="simulate-armband" on:click=move |_| armband.connect_simulated(live.simulated_patient())>
                {tr("live-armband-simulate")}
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
                <div><dt>{tr("live-strip-connection")}</dt><dd class="connection">{move || connection.with(|c| c.text(language.get()))}</dd></div>
                <div><dt>{tr("live-strip-battery")}</dt><dd>{move || battery().map_or("—".to_owned(), |b| {
                    language.get().t_args("live-battery-level", &[("level", b.into())])
                })}</dd></div>
                <StreamCounts snapshot=snapshot malformed="live-strip-malformed-packets" />
            </dl>
        </div>
    }
}
