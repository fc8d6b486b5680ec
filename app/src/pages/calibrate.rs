//! The Calibrate page: a patient's model trained from their recordings with ground truth, in a
//! worker of its own, validated by the paper's protocol, and used once the therapist accepts it.

use std::sync::Arc;

use handscope_domain::calibration_protocol::{Calibration, HeldOut, ValidationRow};
use handscope_domain::chart::{
    self, ChartTable, FitLosses, HandStateView, LossesView, Trace, TraceRole,
};
use handscope_domain::features::FeatureSet;
use handscope_domain::units::AngleUnit;
use handscope_locale::{Arg, Locale, Localize as _, decimal};
use leptos::html::Canvas;
use leptos::prelude::*;
use plotters::prelude::IntoDrawingArea as _;
use plotters_canvas::CanvasBackend;

use crate::adapters::canvas_fit::fitted_canvas;
use crate::calibrate::{CalibrateState, CalibrationState, table_label};
use crate::components::calibrated_models::PatientModels;
use crate::components::chart_text::{ChartAsText, ChartTextToggle};
use crate::components::tracker_import::TrackerImport;
use crate::i18n::{language, tr};
use crate::library;
use crate::state::AppState;

/// The models offered, by the trainer's names, with their labels' message ids.
const MODELS: [(&str, &str); 3] = [
    ("lstm", "calibrate-model-lstm"),
    ("mlp", "calibrate-model-mlp"),
    ("linear", "calibrate-model-linear"),
];

/// The feature sets offered, with their labels' message ids.
const FEATURE_SETS: [(FeatureSet, &str); 3] = [
    (FeatureSet::All, "calibrate-features-all"),
    (FeatureSet::Exo, "calibrate-features-exo"),
    (FeatureSet::Emg, "calibrate-features-emg"),
];

/// Calibrating a patient's model from recorded sessions.
#[component]
pub fn CalibratePage() -> impl IntoView {
    let app = expect_context::<AppState>();
    let calibrate = expect_context::<CalibrateState>();
    let language = language();
    let patients = Memo::new(move |_| {
        app.entries.with(|entries| {
            library::patients(entries)
                .into_iter()
                .filter(|patient| !patient.is_empty())
                .collect::<Vec<_>>()
        })
    });
    let settings = calibrate.settings;
    let chosen = move || {
        let picked = settings.patient.get();
        patients.with(|all| {
            picked
                .filter(|patient| all.contains(patient))
                .or_else(|| all.first().cloned())
        })
    };
    let running = move || matches!(calibrate.state.get(), CalibrationState::Running { .. });
    let recordings = move || {
        let Some(patient) = chosen() else {
            return Vec::new();
        };
        let locale = language.get();
        app.entries.with(|entries| {
            entries
                .iter()
                .filter(|entry| entry.recording.metadata.patient == patient)
                .map(|entry| {
                    let metadata = &entry.recording.metadata;
                    let modalities: Vec<&str> = entry
                        .recording
                        .segments
                        .iter()
                        .map(|s| s.modality.name())
                        .collect();
                    let mut modalities = modalities;
                    modalities.dedup();
                    let segments = if modalities.is_empty() {
                        locale.t("calibrate-segments-none")
                    } else {
                        modalities.join(&format!(" {} ", locale.t("calibrate-segments-then")))
                    };
                    let id = if entry.recording.has_tracker() {
                        "calibrate-recording"
                    } else {
                        "calibrate-recording-no-truth"
                    };
                    locale.t_args(
                        id,
                        &[
                            ("name", Arg::from(entry.name.as_str())),
                            ("date", Arg::from(locale.date(&metadata.date))),
                            ("segments", Arg::from(segments)),
                        ],
                    )
                })
                .collect()
        })
    };
    let start = move |_| {
        if let Some(patient) = chosen() {
            calibrate.start(app, &patient);
        }
    };

    view! {
        <section class="page">
            <h2>{tr("calibrate-heading")}</h2>
            <p class="hint">{tr("calibrate-intro")}</p>
            <Show when=move || !patients.with(Vec::is_empty) fallback=|| view! {
                <p class="hint" id="calibrate-empty">{tr("calibrate-empty")}</p>
            }>
                <div class="calibrate-settings">
                    <label>{tr("calibrate-patient")} " "
                        <select id="calibrate-patient" on:change=move |event| settings.patient.set(Some(event_target_value(&event)))>
                            {move || patients.get().into_iter().map(|p| {
                                let selected = chosen().as_deref() == Some(p.as_str());
                                view! { <option value=p.clone() selected=selected>{p.clone()}</option> }
                            }).collect_view()}
                        </select>
                    </label>
                    " "
                    <label>{tr("calibrate-model")} " "
                        <select id="calibrate-model" on:change=move |event| settings.model.set(event_target_value(&event))>
                            {MODELS.into_iter().map(|(name, label)| view! {
                                <option value=name selected=move || settings.model.with(|m| m == name)>{tr(label)}</option>
                            }).collect_view()}
                        </select>
                    </label>
                    " "
                    <label>{tr("calibrate-features")} " "
                        <select id="calibrate-features" on:change=move |event| {
                            if let Some(set) = FeatureSet::from_name(&event_target_value(&event)) {
                                settings.features.set(set);
                            }
                        }>
                            {FEATURE_SETS.into_iter().map(|(set, label)| view! {
                                <option value=set.name() selected=move || settings.features.get() == set>{tr(label)}</option>
                            }).collect_view()}
                        </select>
                    </label>
                    " "
                    <label>
                        <input type="checkbox" id="calibrate-quick" prop:checked=settings.quick
                            on:change=move |event| settings.quick.set(event_target_checked(&event)) />
                        " " {tr("calibrate-quick")}
                    </label>
                </div>
                <ul class="calibrate-recordings" id="calibrate-recordings">
                    {move || recordings().into_iter().map(|line| view! { <li>{line}</li> }).collect_view()}
                </ul>
                <TrackerImport patient=Signal::derive(chosen) />
                <PatientModels patient=Signal::derive(chosen) />
                <button id="calibrate-start" on:click=start disabled=running>{tr("calibrate-start")}</button>
                " "
                <button id="calibrate-cancel" on:click=move |_| calibrate.cancel() disabled=move || !running()>{tr("calibrate-cancel")}</button>
            </Show>
            <Status />
            <LossChart />
            {move || match calibrate.state.get() {
                CalibrationState::Done(calibration) => view! { <Results calibration=calibration /> }.into_any(),
                _ => ().into_any(),
            }}
        </section>
    }
}

/// The calibration's state, progress bar and time left.
#[component]
fn Status() -> impl IntoView {
    let calibrate = expect_context::<CalibrateState>();
    let language = language();
    let text = move || {
        let locale = language.get();
        match calibrate.state.get() {
            CalibrationState::Idle => String::new(),
            CalibrationState::Running { fit, epochs } => {
                let (fits, max_epochs) = calibrate
                    .plan
                    .with(|plan| (plan.fits.clone(), plan.max_epochs));
                match fits.get(fit) {
                    Some(label) => locale.t_args(
                        "calibrate-status-training",
                        &[
                            ("fit", label.clone().into()),
                            ("epoch", epochs.into()),
                            ("max", max_epochs.into()),
                        ],
                    ),
                    None => locale.t("calibrate-status-reading"),
                }
            }
            CalibrationState::Done(_) => locale.t("calibrate-status-done"),
            CalibrationState::Failed(failure) => locale.t_args(
                "calibrate-status-failed",
                &[("reason", Arg::from(failure.localize(locale)))],
            ),
            CalibrationState::Cancelled => locale.t("calibrate-status-cancelled"),
        }
    };
    let left = move || {
        let (_, left) = calibrate.progress();
        let locale = language.get();
        left.map(|secs| {
            let secs = decimal(secs.ceil(), 0);
            format!(
                " · {}",
                locale.t_args("calibrate-time-left", &[("secs", secs)])
            )
        })
    };
    view! {
        <p class="calibrate-status" id="calibrate-status" data-state=move || calibrate.state.with(CalibrationState::word)>
            {text}{left}
        </p>
        <progress id="calibrate-progress" max="1" prop:value=move || calibrate.progress().0></progress>
        <ul class="calibrate-notes">
            {move || {
                let locale = language.get();
                calibrate.plan.with(|plan| plan.notes.iter().map(|note| locale.word(note)).collect::<Vec<_>>())
                    .into_iter().map(|note| view! { <li>{note}</li> }).collect_view()
            }}
        </ul>
    }
}

/// Each fit's training and validation loss, redrawn as epochs end.
#[component]
fn LossChart() -> impl IntoView {
    let calibrate = expect_context::<CalibrateState>();
    let canvas = NodeRef::<Canvas>::new();
    let resizes = fitted_canvas(canvas);
    let language = language();
    Effect::new(move |_| {
        resizes.track();
        let locale = language.get();
        let (labels, max_epochs) = calibrate
            .plan
            .with(|plan| (plan.fits.clone(), plan.max_epochs));
        calibrate.losses.with(|losses| {
            let fits: Vec<FitLosses> = losses
                .iter()
                .zip(&labels)
                .map(|(fit, label)| FitLosses {
                    label: locale.word(label),
                    ..fit.clone()
                })
                .collect();
            let Some(element) = canvas.get() else { return };
            let Some(backend) = CanvasBackend::with_canvas_object(element) else {
                return;
            };
            let view = LossesView {
                fits: &fits,
                max_epochs,
                locale,
            };
            if let Err(error) = chart::draw_losses(&backend.into_drawing_area(), &view) {
                leptos::logging::error!("drawing the losses failed: {error:?}");
            }
        });
    });
    view! {
        <canvas node_ref=canvas class="chart" id="calibrate-losses" width=960 height=280
            aria-label=tr("calibrate-losses-label") aria-describedby="calibrate-losses-table"
            hidden=move || calibrate.losses.with(Vec::is_empty)></canvas>
        <LossTable />
    }
}

/// The loss chart as a table: each fit's epochs so far, its last training loss and its best
/// validation loss (what early stopping keeps).
#[component]
fn LossTable() -> impl IntoView {
    let calibrate = expect_context::<CalibrateState>();
    let language = language();
    let rows = move || {
        let locale = language.get();
        let labels = calibrate.plan.with(|plan| plan.fits.clone());
        calibrate.losses.with(|losses| {
            losses
                .iter()
                .zip(&labels)
                .filter(|(fit, _)| !fit.validation.is_empty())
                .map(|(fit, label)| {
                    let number = |loss: Option<f64>| {
                        loss.map_or_else(
                            || locale.t("chart-no-value"),
                            |loss| locale.number(loss, 4),
                        )
                    };
                    view! {
                        <tr>
                            <th scope="row">{locale.word(label)}</th>
                            <td>{locale.number(fit.validation.len() as f64, 0)}</td>
                            <td>{number(fit.last_train())}</td>
                            <td>{number(fit.best_validation())}</td>
                        </tr>
                    }
                })
                .collect_view()
        })
    };
    view! {
        <table class="scores" id="calibrate-losses-table" hidden=move || calibrate.losses.with(|losses| losses.iter().all(|fit| fit.validation.is_empty()))>
            <thead><tr>
                <th scope="col">{tr("calibrate-losses-fit")}</th>
                <th scope="col">{tr("calibrate-losses-epochs")}</th>
                <th scope="col">{tr("calibrate-losses-train")}</th>
                <th scope="col">{tr("calibrate-losses-best")}</th>
            </tr></thead>
            <tbody>{rows}</tbody>
        </table>
    }
}

/// Rows of the held-out chart's table.
const TABLE_ROWS: usize = 20;

/// The validation: scores by the paper's protocol, a held-out sequence against its ground
/// truth, and the choice to use the model.
#[component]
fn Results(calibration: Arc<Calibration>) -> impl IntoView {
    let app = expect_context::<AppState>();
    let calibrate = expect_context::<CalibrateState>();
    let language = language();
    let angles = app.angles.get_untracked();
    let rows = calibration
        .rows
        .iter()
        .map(|row| score_row(row, angles))
        .collect_view();
    let held_out = StoredValue::new(Arc::clone(&calibration));
    let locale = language.now();
    let names: Vec<String> = calibration
        .held_out
        .iter()
        .map(|held| {
            format!(
                "{} ({})",
                held.recording,
                locale.word(&table_label(&held.table))
            )
        })
        .collect();
    let (shown, set_shown) = signal(0usize);
    let as_text = RwSignal::new(false);
    let described = RwSignal::new(None::<(String, ChartTable)>);
    // The held-out sequence in words and as a table, made while they are shown.
    Effect::new(move |_| {
        if !as_text.get() {
            return;
        }
        let (idx, angles, locale) = (shown.get(), app.angles.get(), language.get());
        held_out.with_value(|calibration| {
            if let Some(held) = calibration.held_out.get(idx) {
                let view = held_out_view(held, angles, locale);
                described.set(Some((
                    chart::hand_state_summary(&view),
                    chart::hand_state_table(&view, TABLE_ROWS),
                )));
            }
        });
    });
    let canvas = NodeRef::<Canvas>::new();
    // Drawn in a task of its own, after the table: the page's main thread never holds on to
    // the validation's arrival and its drawing in one long task.
    let resizes = fitted_canvas(canvas);
    Effect::new(move |_| {
        resizes.track();
        let idx = shown.get();
        let angles = app.angles.get();
        let locale = language.get();
        let Some(element) = canvas.get() else { return };
        set_timeout(
            move || {
                held_out.with_value(|calibration| {
                    let Some(held) = calibration.held_out.get(idx) else {
                        return;
                    };
                    let Some(backend) = CanvasBackend::with_canvas_object(element) else {
                        return;
                    };
                    if let Err(error) = chart::draw_hand_state(
                        &backend.into_drawing_area(),
                        &held_out_view(held, angles, locale),
                    ) {
                        leptos::logging::error!("drawing the held-out sequence failed: {error:?}");
                    }
                });
            },
            std::time::Duration::ZERO,
        );
    });
    view! {
        <h3>{tr("calibrate-validation-heading")}</h3>
        <p class="hint">
            {tr("calibrate-validation-cross")} " " {tr("calibrate-validation-later")}
        </p>
        <table class="scores" id="calibrate-scores">
            <thead><tr>
                <th scope="col">{tr("calibrate-column-validated-on")}</th>
                <th scope="col">{tr("calibrate-column-opening-r2")}</th>
                <th scope="col">{move || language.get().t_args(
                    "calibrate-column-opening-error",
                    &[("unit", Arg::from(angles.symbol()))],
                )}</th>
                <th scope="col">{tr("calibrate-column-compliance-r2")}</th>
                <th scope="col">{tr("calibrate-column-compliance-error")}</th>
            </tr></thead>
            <tbody>{rows}</tbody>
        </table>
        <p>{move || language.get().t_args(
            "calibrate-model-to-use",
            &[("summary", calibration.summary.clone().into())],
        )}</p>
        <label>{tr("calibrate-held-out")} " "
            <select id="calibrate-held-out" on:change=move |event| {
                if let Ok(idx) = event_target_value(&event).parse() {
                    set_shown.set(idx);
                }
            }>
                {names.into_iter().enumerate().map(|(idx, name)| view! { <option value=idx.to_string()>{name}</option> }).collect_view()}
            </select>
        </label>
        <canvas node_ref=canvas class="chart" id="calibrate-held-out-chart" width=960 height=380
            aria-label=tr("calibrate-held-out-label")></canvas>
        <ChartTextToggle shown=as_text id="calibrate-chart-as-text" />
        {move || as_text.get().then(|| view! {
            <ChartAsText described id="calibrate-as-text" summary_id="calibrate-summary" />
        })}
        <p>
            <button id="calibrate-accept" on:click=move |_| calibrate.accept(app) disabled=move || calibrate.accepted.with(Option::is_some)>
                {tr("calibrate-accept")}
            </button>
            " "
            <button id="calibrate-download" on:click=move |_| calibrate.download()>{tr("calibrate-download")}</button>
            " "
            <span id="calibrate-accepted">{move || calibrate.accepted.get().map(|name| {
                language.get().t_args("calibrate-accepted", &[("name", Arg::from(name))])
            })}</span>
        </p>
    }
}

/// One validation's scores; the opening's typical error (RMSE) in `angles`.
fn score_row(row: &ValidationRow, angles: AngleUnit) -> impl IntoView + use<> {
    let [opening, compliance] = row.scores;
    let table = row.table.clone();
    let language = language();
    let number = move |x: f64| move || language.get().number(x, 3);
    view! {
        <tr data-table=row.table.clone()>
            <td>{move || language.get().word(&table_label(&table))}</td>
            <td class="r2-opening">{number(opening.r2)}</td>
            <td>{move || angles.format(language.get(), opening.rmse)}</td>
            <td class="r2-compliance">{number(compliance.r2)}</td>
            <td>{number(compliance.rmse)}</td>
        </tr>
    }
}

/// A held-out recording as the hand-state chart draws it: ground truth and estimate of both
/// targets over the whole sequence, in `locale`.
fn held_out_view(held: &HeldOut, angles: AngleUnit, locale: Locale) -> HandStateView<'_> {
    let end = held
        .opening
        .iter()
        .chain(&held.compliance)
        .filter_map(|points| points.last().map(|p| p.0))
        .fold(1.0_f64, f64::max);
    fn traces(pair: &[Vec<(f64, f64)>; 2], truth: String, estimate: String) -> Vec<Trace<'_>> {
        vec![
            Trace {
                label: truth,
                role: TraceRole::Truth,
                points: &pair[0],
            },
            Trace {
                label: estimate,
                role: TraceRole::Estimate,
                points: &pair[1],
            },
        ]
    }
    let estimate = locale.t("chart-estimate");
    HandStateView {
        opening: traces(
            &held.opening,
            locale.t("chart-tracker-truth"),
            estimate.clone(),
        ),
        compliance: traces(&held.compliance, locale.t("chart-label-truth"), estimate),
        window_secs: 0.0..end,
        gaps: Vec::new(),
        angles,
        locale,
    }
}
