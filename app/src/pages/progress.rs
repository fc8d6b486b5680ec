//! The Progress page: a patient's sessions over time, a printable one-page report and a CSV of the
//! per-session figures.

use handscope_domain::chart;
use handscope_domain::progress::{self, ProgressConfig, SessionProgress};
use handscope_locale::{Arg, Locale};
use leptos::html::Canvas;
use leptos::prelude::*;
use plotters::prelude::IntoDrawingArea as _;
use plotters_canvas::CanvasBackend;

use crate::adapters::canvas_fit::fitted_canvas;
use crate::adapters::files::download_text;
use crate::adapters::window;
use crate::components::angle_unit::AngleUnitChoice;
use crate::i18n::{language, tr};
use crate::library::{self, Entry, Status};
use crate::state::AppState;

/// A patient's range of motion and engagement across sessions.
#[component]
pub fn ProgressPage() -> impl IntoView {
    let state = expect_context::<AppState>();
    let language = language();
    let patients = Memo::new(move |_| state.entries.with(|entries| library::patients(entries)));
    let (patient, set_patient) = signal(None::<String>);
    // The dates the filter compares, in the stored form (`2026-03-04`), empty for none.
    let from = RwSignal::new(String::new());
    let to = RwSignal::new(String::new());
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
        let locale = language.get();
        let Some(element) = canvas.get() else { return };
        let Some(backend) = CanvasBackend::with_canvas_object(element) else {
            return;
        };
        let area = backend.into_drawing_area();
        if let Err(error) = chart::draw_progress(&area, &sessions, angles, locale) {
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
        let locale = language.get();
        let patient = chosen().unwrap_or_default();
        let data = state.entries.with(|entries| {
            state
                .calibrated
                .with(|calibrated| library::patient_data(entries, calibrated, &patient, locale))
        });
        let filtered = !from.get().is_empty() || !to.get().is_empty();
        let whose = if patient.is_empty() {
            locale.t("progress-delete-no-pseudonym")
        } else {
            patient
        };
        let question = locale.t_args(
            "progress-delete-question",
            &[("patient", Arg::from(whose)), ("data", Arg::from(data))],
        );
        if filtered {
            format!("{question} {}", locale.t("progress-delete-filter-note"))
        } else {
            question
        }
    };
    let rows = move || {
        sessions
            .get()
            .into_iter()
            .map(|s| {
                // Every cycle's range on hover, the narrowest and widest in the table.
                let row = s.row(state.angles.get(), language.get());
                let [stiff, neutral, compliant] = row.shares;
                let (agreement, far) = row.agreement.unwrap_or_default();
                view! {
                    <tr class="session" data-session=s.session.clone()>
                        <td>{language.get().date(&s.date)}</td>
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
            <h2>{tr("progress-heading")}</h2>
            <p class="hint no-print">{tr("progress-hint")}</p>
            <div class="progress-actions no-print">
                <label>
                    {tr("progress-patient")}
                    " "
                    <select id="patient" on:change=move |ev| set_patient.set(Some(event_target_value(&ev)))>
                        {move || {
                            let current = chosen();
                            let locale = language.get();
                            patients
                                .get()
                                .into_iter()
                                .map(|p| {
                                    let label = if p.is_empty() { locale.t("progress-no-pseudonym") } else { p.clone() };
                                    let selected = current.as_deref() == Some(p.as_str());
                                    view! { <option value=p.clone() selected=selected>{label}</option> }
                                })
                                .collect_view()
                        }}
                    </select>
                </label>
                <DateFilterField id="progress-from" label="progress-from" stored=from />
                <DateFilterField id="progress-to" label="progress-to" stored=to />
                " "
                <AngleUnitChoice />
                " "
                <button id="export-csv" on:click=export>{tr("progress-export-csv")}</button>
                " · "
                <button id="print" on:click=move |_| window::print()>{tr("progress-print")}</button>
                " · "
                <button id="delete-patient" on:click=move |_| set_confirming.set(true)>{tr("progress-delete")}</button>
            </div>
            {move || {
                let filtered = !from.get().is_empty() || !to.get().is_empty();
                let undated = sessions.with(|s| progress::kept_undated(s));
                (filtered && undated > 0).then(|| view! {
                    <p class="hint" id="undated-kept">
                        {move || language.get().t_args("progress-undated-kept", &[("count", undated.into())])}
                    </p>
                })
            }}
            <Show when=move || confirming.get()>
                <div id="delete-confirm" class="erase-confirm no-print" role="alertdialog" aria-labelledby="delete-question">
                    <p id="delete-question">{what_goes}</p>
                    <button id="delete-confirm-button" class="danger" on:click=delete>{tr("progress-delete-confirm")}</button>
                    " "
                    <button id="delete-cancel" on:click=move |_| set_confirming.set(false)>{tr("progress-delete-cancel")}</button>
                </div>
            </Show>
            <p class="print-only">
                {move || print_heading(language.get(), chosen().unwrap_or_default(), &from.get(), &to.get())}
            </p>
            <Show
                when=move || !sessions.get().is_empty()
                fallback=|| view! { <p class="hint" id="no-sessions">{tr("progress-no-sessions")}</p> }
            >
                <table class="progress-table" id="progress-table">
                    <thead>
                        <tr>
                            <th>{tr("progress-column-date")}</th>
                            <th>{tr("progress-column-session")}</th>
                            <th>{tr("progress-column-cycles")}</th>
                            <th>{tr("progress-column-rom")}</th>
                            <th>{tr("progress-column-rom-spread")}</th>
                            <th>{tr("progress-column-true-rom")}</th>
                            <th>{tr("progress-column-agreement")}</th>
                            <th>{tr("progress-column-stiff")}</th>
                            <th>{tr("progress-column-neutral")}</th>
                            <th>{tr("progress-column-compliant")}</th>
                        </tr>
                    </thead>
                    <tbody>{rows}</tbody>
                </table>
            </Show>
            <canvas node_ref=canvas class="chart progress-chart" width=900 height=420 aria-label=tr("progress-chart-label") aria-describedby="progress-table"></canvas>
        </section>
    }
}

/// The printed report's line naming the patient and the sessions' dates.
fn print_heading(locale: Locale, patient: String, from: &str, to: &str) -> String {
    let or = |date: &str, id: &str| {
        if date.is_empty() {
            locale.t(id)
        } else {
            locale.date(date)
        }
    };
    locale.t_args(
        "progress-print-heading",
        &[
            ("patient", Arg::from(patient)),
            ("from", Arg::from(or(from, "progress-print-first"))),
            ("to", Arg::from(or(to, "progress-print-last"))),
        ],
    )
}

/// Whether `text` is a date in the stored form, `YYYY-MM-DD`, which the filter compares.
fn is_iso_date(text: &str) -> bool {
    let bytes = text.as_bytes();
    bytes.len() == 10
        && bytes.iter().enumerate().all(|(i, b)| match i {
            4 | 7 => *b == b'-',
            _ => b.is_ascii_digit(),
        })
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

/// One end of the date filter: a text field where a date is typed the page language's way (a
/// date input would speak the browser's language), its language's pattern as its hint; `stored`
/// gets the date in the stored form (`2026-03-04`), or nothing while what is typed is no date,
/// which the field marks as invalid.
#[component]
fn DateFilterField(
    /// The field's element id.
    id: &'static str,
    /// The message id of its label.
    label: &'static str,
    /// The date the filter compares.
    stored: RwSignal<String>,
) -> impl IntoView {
    let language = language();
    let typed = RwSignal::new(String::new());
    let read = move |text: String| {
        let date = language.now().stored_date(&text);
        stored.set(if is_iso_date(&date) {
            date
        } else {
            String::new()
        });
        typed.set(text);
    };
    // The date it holds in the page's language (following a switch), else what was typed.
    let shown = move || {
        let date = stored.get();
        if date.is_empty() {
            typed.get()
        } else {
            language.get().date(&date)
        }
    };
    let invalid =
        move || (stored.get().is_empty() && !typed.get().trim().is_empty()).then_some("true");
    view! {
        <label>
            " " {tr(label)} " "
            <input type="text" id=id autocomplete="off"
                placeholder=move || language.get().date_pattern()
                aria-invalid=invalid
                prop:value=shown
                on:change=move |ev| read(event_target_value(&ev)) />
        </label>
    }
}
