//! The Progress page: a patient's sessions over time, a printable one-page report and a CSV of the
//! per-session figures.

use handscope_domain::chart;
use handscope_domain::progress::{self, ProgressConfig, SessionProgress};
use leptos::html::Canvas;
use leptos::prelude::*;
use plotters::prelude::IntoDrawingArea as _;
use plotters_canvas::CanvasBackend;

use crate::adapters::canvas_fit::fitted_canvas;
use crate::adapters::files::download_text;
use crate::adapters::window;
use crate::components::angle_unit::AngleUnitChoice;
use crate::library::{self, Entry, Status};
use crate::state::AppState;

/// A patient's range of motion and engagement across sessions.
#[component]
pub fn ProgressPage() -> impl IntoView {
    let state = expect_context::<AppState>();
    let patients = Memo::new(move |_| state.entries.with(|entries| library::patients(entries)));
    let (patient, set_patient) = signal(None::<String>);
    let (from, set_from) = signal(String::new());
    let (to, set_to) = signal(String::new());
    // Until one is picked: the first patient with an estimated session.
    let chosen = move || {
        patient.get().or_else(|| {
            state.entries.with(|entries| {
                entries
                    .iter()
                    .find(|e| e.status.with(|s| s.estimated().is_some()))
                    .map(|e| e.recording.metadata.patient.clone())
            })
        })
    };
    let sessions = Memo::new(move |_| {
        let Some(patient) = chosen() else {
            return Vec::new();
        };
        let sessions: Vec<SessionProgress> = state.entries.with(|entries| {
            entries
                .iter()
                .filter(|entry| entry.recording.metadata.patient == patient)
                .filter_map(session_of)
                .collect()
        });
        progress::between_dates(sessions, &from.get(), &to.get())
    });
    let canvas = NodeRef::<Canvas>::new();
    let resizes = fitted_canvas(canvas);
    Effect::new(move |_| {
        resizes.track();
        let sessions = sessions.get();
        let angles = state.angles.get();
        let Some(element) = canvas.get() else { return };
        let Some(backend) = CanvasBackend::with_canvas_object(element) else {
            return;
        };
        if let Err(error) = chart::draw_progress(&backend.into_drawing_area(), &sessions, angles) {
            leptos::logging::error!("drawing the progress chart failed: {error:?}");
        }
    });
    let export = move |_| {
        let name = format!("progress-{}.csv", chosen().unwrap_or_default());
        download_text(&name, &progress::progress_csv(&sessions.get_untracked()));
    };
    // Deleting asks first, naming what goes; the date filter does not narrow it.
    let (confirming, set_confirming) = signal(false);
    let delete = move |_| {
        if let Some(patient) = chosen() {
            state.delete_patient(&patient);
            set_patient.set(None);
        }
        set_confirming.set(false);
    };
    let what_goes = move || {
        let patient = chosen().unwrap_or_default();
        let data = state.entries.with(|entries| {
            state
                .calibrated
                .with(|calibrated| library::patient_data(entries, calibrated, &patient))
        });
        let filtered = !from.get().is_empty() || !to.get().is_empty();
        format!(
            "Delete all of {}'s data from this computer: {data}?{}",
            if patient.is_empty() {
                "the sessions without a pseudonym"
            } else {
                &patient
            },
            if filtered {
                " The date filter does not limit this: every session goes."
            } else {
                ""
            }
        )
    };
    let rows = move || {
        sessions
            .get()
            .into_iter()
            .map(|s| {
                // Every cycle's range on hover, the narrowest and widest in the table.
                let row = s.row(state.angles.get());
                let [stiff, neutral, compliant] = row.shares;
                let (agreement, far) = row.agreement.unwrap_or_default();
                view! {
                    <tr class="session" data-session=s.session.clone()>
                        <td>{s.date.clone()}</td>
                        <td>{s.session.clone()}</td>
                        <td>{row.cycles}</td>
                        <td class="estimate" title=row.rom_per_cycle>{row.mean_rom}</td>
                        <td class="estimate">{row.rom_spread}</td>
                        <td>{row.mean_true_rom}</td>
                        <td class="agreement" class:far=far>
                            {far.then_some("⚠ ")}{agreement}
                        </td>
                        <td>{stiff}</td>
                        <td>{neutral}</td>
                        <td>{compliant}</td>
                    </tr>
                }
            })
            .collect_view()
    };
    view! {
        <section class="page progress-report">
            <h2>"Progress over sessions"</h2>
            <p class="hint no-print">"Range of motion and engagement, session after session."</p>
            <div class="progress-actions no-print">
                <label>
                    "patient "
                    <select id="patient" on:change=move |ev| set_patient.set(Some(event_target_value(&ev)))>
                        {move || {
                            let current = chosen();
                            patients
                                .get()
                                .into_iter()
                                .map(|p| {
                                    let label = if p.is_empty() { "(no pseudonym)".to_owned() } else { p.clone() };
                                    let selected = current.as_deref() == Some(p.as_str());
                                    view! { <option value=p.clone() selected=selected>{label}</option> }
                                })
                                .collect_view()
                        }}
                    </select>
                </label>
                <label>" from " <input type="date" on:change=move |ev| set_from.set(event_target_value(&ev)) /></label>
                <label>" to " <input type="date" on:change=move |ev| set_to.set(event_target_value(&ev)) /></label>
                " "
                <AngleUnitChoice />
                " "
                <button id="export-csv" on:click=export>"export CSV"</button>
                " · "
                <button id="print" on:click=move |_| window::print()>"print report"</button>
                " · "
                <button id="delete-patient" on:click=move |_| set_confirming.set(true)>"delete this patient's data…"</button>
            </div>
            {move || {
                let filtered = !from.get().is_empty() || !to.get().is_empty();
                let undated = sessions.with(|s| progress::kept_undated(s));
                (filtered && undated > 0).then(|| view! {
                    <p class="hint" id="undated-kept">
                        {format!("{undated} session(s) without a calendar date are listed whatever the dates chosen.")}
                    </p>
                })
            }}
            <Show when=move || confirming.get()>
                <div id="delete-confirm" class="erase-confirm no-print" role="alertdialog" aria-labelledby="delete-question">
                    <p id="delete-question">{what_goes}</p>
                    <button id="delete-confirm-button" class="danger" on:click=delete>"delete"</button>
                    " "
                    <button id="delete-cancel" on:click=move |_| set_confirming.set(false)>"cancel"</button>
                </div>
            </Show>
            <p class="print-only">
                {move || format!("Patient {} · sessions {} to {}", chosen().unwrap_or_default(),
                    if from.get().is_empty() { "first".to_owned() } else { from.get() },
                    if to.get().is_empty() { "last".to_owned() } else { to.get() })}
            </p>
            <Show
                when=move || !sessions.get().is_empty()
                fallback=|| view! { <p class="hint" id="no-sessions">"No estimated sessions yet: load recordings and a model on the Review page."</p> }
            >
                <table class="progress-table" id="progress-table">
                    <thead>
                        <tr>
                            <th>"date"</th><th>"session"</th><th>"cycles"</th>
                            <th>"range of motion, estimated"</th><th>"per cycle, narrowest–widest (estimated)"</th>
                            <th>"range of motion, tracker (truth)"</th><th>"estimate against the tracker"</th>
                            <th>"time stiff (estimated)"</th><th>"neutral"</th><th>"compliant"</th>
                        </tr>
                    </thead>
                    <tbody>{rows}</tbody>
                </table>
            </Show>
            <canvas node_ref=canvas class="chart progress-chart" width=900 height=420 aria-label="progress chart" aria-describedby="progress-table"></canvas>
        </section>
    }
}

/// The figures of an estimated recording; `None` while it has no estimates.
fn session_of(entry: &Entry) -> Option<SessionProgress> {
    let estimated = entry.status.with(Status::estimated)?;
    Some(progress::estimated_session(
        &entry.name,
        &entry.recording,
        &estimated.times,
        &estimated.values,
        &ProgressConfig::default(),
    ))
}
