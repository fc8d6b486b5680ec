//! The exoskeleton's panel: baud rate, connect and disconnect, the commands, the column mapping
//! and its diagnostics strip.

use handscope_domain::exo::{Command, LineFormat, MappingField};
use leptos::prelude::*;

use super::stream_counts::StreamCounts;
use crate::i18n::{language, tr};
use crate::live::{BAUD_RATES, ExoLive, LiveState};

/// The exoskeleton (by Web Serial).
#[component]
pub fn ExoPanel() -> impl IntoView {
    let live = expect_context::<LiveState>();
    let exo = live.exo;
    let connection = exo.connection;
    let snapshot = exo.snapshot;
    let on_baud = move |event: leptos::ev::Event| {
        if let Ok(baud) = event_target_value(&event).parse() {
            exo.set_baud(baud);
        }
    };
    // `label`: the id of the button's text.
    let command = move |id: &'static str, command: Command, label: &'static str| {
        view! { <button id=id on:click=move |_| exo.send(command)>{tr(label)}</button> " " }
    };
    let language = language();
    view! {
        <div class="device exoskeleton">
            <h3>{tr("live-exo-heading")}</h3>
            {(!exo.supported()).then(|| view! {
                <p class="hint" id="no-serial">
                    {tr("live-exo-no-serial")}
                </p>
            })}
            <label>
                {tr("live-exo-baud")} " "
                <select id="exo-baud" on:change=on_baud>
                    {BAUD_RATES.map(|baud| view! {
                        <option value=baud.to_string() selected=move || exo.baud.get() == baud>{baud}</option>
                    })}
                </select>
            </label>
            " "
            <button id="connect-exo" on:click=move |_| exo.connect()>{tr("live-exo-connect")}</button>
            " "
            <button id="disconnect-exo" on:click=move |_| exo.disconnect()>{tr("live-disconnect")}</button>
            " "
            <button id="simulate-exo" on:click=move |_| exo.connect_simulated(live.simulated_patient())>
                {tr("live-exo-simulate")}
            </button>
            <div class="commands">
                {command("exo-start", Command::StartCycle, "live-exo-start-cycle")}
                {command("exo-stop-cycle", Command::StopCycle, "live-exo-stop-after-cycle")}
                {command("exo-stop", Command::Stop, "live-exo-stop-motor")}
                <span class="hint" id="exo-command-note">{move || exo.command_note.get()}</span>
            </div>
            <MappingEditor exo=exo />
            <dl
                class="diagnostics"
                id="exo-diagnostics"
                data-state=move || connection.with(|c| c.word())
                data-samples=move || snapshot.with(|s| s.samples)
                data-malformed=move || snapshot.with(|s| s.malformed)
                data-dropped=move || snapshot.with(|s| s.dropped)
                data-last=move || snapshot.with(|s| s.last_text())
            >
                <div><dt>{tr("live-strip-connection")}</dt><dd class="connection">{move || connection.with(|c| c.text(language.get()))}</dd></div>
                <StreamCounts snapshot=snapshot malformed="live-strip-malformed-lines" />
            </dl>
        </div>
    }
}

/// The column mapping, one input per setting; a change is applied (and kept on this machine)
/// when it reads, and otherwise says what is expected.
#[component]
fn MappingEditor(exo: ExoLive) -> impl IntoView {
    let problem = RwSignal::new(None::<String>);
    let language = language();
    let fields = MappingField::ALL.map(|field| {
        let on_change = move |event: leptos::ev::Event| {
            let locale = language.now();
            match field.set(
                &exo.format.get_untracked(),
                &event_target_value(&event),
                locale,
            ) {
                Ok(format) => {
                    problem.set(None);
                    exo.set_format(format);
                }
                Err(message) => problem.set(Some(format!("{}: {message}", field.label(locale)))),
            }
        };
        view! {
            <label>
                {move || field.label(language.get())}
                <input
                    id=format!("exo-{}", field.key())
                    prop:value=move || exo.format.with(|format| field.value(format))
                    on:change=on_change
                />
            </label>
        }
    });
    view! {
        <details class="mapping" id="exo-mapping">
            <summary>{tr("live-exo-mapping")}</summary>
            <div class="fields">{fields}</div>
            <p class="problem" id="exo-mapping-problem">{move || problem.get()}</p>
            <button id="exo-mapping-reset" on:click=move |_| {
                problem.set(None);
                exo.set_format(LineFormat::default());
            }>{tr("live-exo-mapping-reset")}</button>
        </details>
    }
}
