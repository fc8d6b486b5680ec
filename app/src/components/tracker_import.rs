//! Ground truth for a recording without it: a hand tracker's file (docs/tracker.md), read and
//! aligned by `domain::tracker`, the offset shown for the therapist to accept or correct, then
//! applied to the recording.

use std::sync::Arc;

use handscope_domain::chart::{self, ReviewView};
use handscope_domain::recording::Recording;
use handscope_domain::stream::{Stream, StreamKind};
use handscope_domain::tracker::{OpeningSource, align, read_tracker_csv, shifted};
use handscope_locale::{Arg, Locale, Localize as _, decimal};
use leptos::html::Canvas;
use leptos::prelude::*;
use leptos::task::spawn_local;
use plotters::prelude::IntoDrawingArea as _;
use plotters_canvas::CanvasBackend;

use crate::adapters::canvas_fit::fitted_canvas;
use crate::adapters::files;
use crate::i18n::{language, tr};
use crate::state::AppState;

/// A text said in the page's language at the time it is shown (the language may change after).
type Text = Arc<dyn Fn(Locale) -> String + Send + Sync>;

/// A text that reads the same in every language (a file's name and a message from elsewhere).
fn fixed(text: String) -> Text {
    Arc::new(move |_| text.clone())
}

/// Seconds of the alignment's preview: the motor and the opening, from the recording's start.
const PREVIEW_SECS: f64 = 30.0;

/// A tracker file read and aligned with one recording, waiting to be applied.
#[derive(Clone)]
struct Pending {
    recording: String,
    /// The recording's exoskeleton stream, for the preview.
    exo: Stream,
    tracker: Stream,
}

impl Pending {
    /// The motor's position and current and the tracker's opening moved by `offset_secs`, over
    /// the first [`PREVIEW_SECS`] of the exoskeleton stream: the alignment, to check by eye.
    fn preview(&self, offset_secs: f64) -> Option<(Recording, std::ops::Range<f64>)> {
        let (start, _) = self.exo.time_span()?;
        let window = start..start + PREVIEW_SECS;
        let mut recording = Recording::default();
        recording
            .streams
            .insert(StreamKind::Exo, self.exo.window(&window));
        recording.streams.insert(
            StreamKind::Tracker,
            shifted(&self.tracker, offset_secs).window(&window),
        );
        Some((recording, window))
    }
}

/// Imports a tracker file for one of `patient`'s recordings.
#[component]
pub fn TrackerImport(#[prop(into)] patient: Signal<Option<String>>) -> impl IntoView {
    let app = expect_context::<AppState>();
    let language = language();
    let recordings = move || {
        let Some(patient) = patient.get() else {
            return Vec::new();
        };
        app.entries.with(|entries| {
            entries
                .iter()
                .filter(|entry| entry.recording.metadata.patient == patient)
                .map(|entry| {
                    let has_truth = entry.recording.has_tracker();
                    (entry.name.clone(), has_truth)
                })
                .collect::<Vec<_>>()
        })
    };
    let (target, set_target) = signal(None::<String>);
    let chosen = move || {
        let all = recordings();
        target
            .get()
            .filter(|name| all.iter().any(|(n, _)| n == name))
            .or_else(|| {
                all.iter()
                    .find(|(_, has_truth)| !has_truth)
                    .or(all.first())
                    .map(|(name, _)| name.clone())
            })
    };
    let pending = StoredValue::new_local(None::<Pending>);
    let (summary, set_summary) = signal(None::<Text>);
    let (offset, set_offset) = signal(String::new());
    let (problem, set_problem) = signal(None::<Text>);
    // Bumped when a file is read, so the preview redraws for it.
    let (previewed, set_previewed) = signal(0u32);
    let canvas = NodeRef::<Canvas>::new();
    let resizes = fitted_canvas(canvas);
    Effect::new(move |_| {
        previewed.track();
        resizes.track();
        let Ok(offset_secs) = offset.get().trim().parse::<f64>() else {
            return;
        };
        let Some(element) = canvas.get() else { return };
        let Some((recording, window)) = pending.with_value(|p| p.as_ref()?.preview(offset_secs))
        else {
            return;
        };
        let Some(backend) = CanvasBackend::with_canvas_object(element) else {
            return;
        };
        let view = ReviewView::recording(&recording, window, app.angles.get(), language.get());
        if let Err(error) = chart::draw_review(&backend.into_drawing_area(), &view) {
            leptos::logging::error!("drawing the alignment failed: {error:?}");
        }
    });

    let on_file = move |event: leptos::ev::Event| {
        let Some(recording) = chosen() else { return };
        set_problem.set(None);
        set_summary.set(None);
        spawn_local(async move {
            let Some((file, bytes)) = files::first_picked(event).await else {
                return;
            };
            let bytes = match bytes {
                Ok(bytes) => bytes,
                Err(error) => {
                    return set_problem.set(Some(fixed(format!(
                        "{file}: {}",
                        error.localize(language.now())
                    ))));
                }
            };
            let read = match read_tracker_csv(bytes.as_slice()) {
                Ok(read) => read,
                Err(error) => {
                    return set_problem.set(Some(fixed(format!(
                        "{file}: {}",
                        error.localize(language.now())
                    ))));
                }
            };
            let target = app.entries.with_untracked(|entries| {
                entries
                    .iter()
                    .find(|entry| entry.name == recording)
                    .map(|entry| std::rc::Rc::clone(&entry.recording))
            });
            let Some(target) = target else { return };
            match align(&target, &read.stream) {
                Ok(alignment) => {
                    let source = match read.source {
                        OpeningSource::Column => "calibrate-tracker-source-column",
                        OpeningSource::Joints => "calibrate-tracker-source-joints",
                    };
                    let clock = if alignment.same_clock {
                        "calibrate-tracker-same-clock"
                    } else {
                        "calibrate-tracker-other-clock"
                    };
                    let id = if alignment.correlation < 0.5 {
                        "calibrate-tracker-aligned-low"
                    } else {
                        "calibrate-tracker-aligned"
                    };
                    let (file, samples, skipped) = (file.clone(), read.stream.len(), read.skipped);
                    let (offset_secs, correlation) = (alignment.offset_secs, alignment.correlation);
                    set_summary.set(Some(Arc::new(move |locale: Locale| {
                        locale.t_args(
                            id,
                            &[
                                ("file", Arg::from(file.as_str())),
                                ("samples", samples.into()),
                                ("source", Arg::from(locale.t(source))),
                                ("clock", Arg::from(locale.t(clock))),
                                ("skipped", skipped.into()),
                                ("offset", Arg::from(signed(locale, offset_secs))),
                                ("correlation", decimal(correlation, 2)),
                            ],
                        )
                    })));
                    set_offset.set(format!("{:.3}", alignment.offset_secs));
                    let exo = target
                        .stream(StreamKind::Exo)
                        .cloned()
                        .unwrap_or_else(|| Stream::new(StreamKind::Exo));
                    pending.set_value(Some(Pending {
                        recording,
                        exo,
                        tracker: read.stream,
                    }));
                    set_previewed.update(|n| *n += 1);
                }
                Err(error) => set_problem.set(Some(fixed(format!(
                    "{file}: {}",
                    error.localize(language.now())
                )))),
            }
        });
    };
    let apply = move |_| {
        let Some(next) = pending.get_value() else {
            return;
        };
        let Ok(offset_secs) = offset.get_untracked().trim().parse::<f64>() else {
            return set_problem.set(Some(Arc::new(|locale: Locale| {
                locale.t("calibrate-tracker-offset-not-number")
            })));
        };
        match app.add_ground_truth(&next.recording, &next.tracker, offset_secs) {
            Ok(name) => {
                pending.set_value(None);
                set_summary.set(Some(Arc::new(move |locale: Locale| {
                    locale.t_args(
                        "calibrate-tracker-applied",
                        &[
                            ("name", Arg::from(name.as_str())),
                            ("offset", Arg::from(signed(locale, offset_secs))),
                        ],
                    )
                })));
            }
            Err(message) => {
                set_problem.set(Some(Arc::new(move |locale: Locale| locale.word(&message))))
            }
        }
    };

    view! {
        <details class="tracker-import" id="tracker-import">
            <summary>{tr("calibrate-tracker-summary")}</summary>
            <p class="hint">
                {tr("calibrate-tracker-hint-format")} " " {tr("calibrate-tracker-hint-align")}
            </p>
            <label>{tr("calibrate-tracker-recording")} " "
                <select id="tracker-recording" on:change=move |event| set_target.set(Some(event_target_value(&event)))>
                    {move || recordings().into_iter().map(|(name, has_truth)| {
                        let selected = chosen().as_deref() == Some(name.as_str());
                        let label = if has_truth {
                            language.get().t_args("calibrate-tracker-has-truth", &[("name", Arg::from(name.as_str()))])
                        } else {
                            name.clone()
                        };
                        view! { <option value=name.clone() selected=selected>{label}</option> }
                    }).collect_view()}
                </select>
            </label>
            " "
            <input type="file" id="tracker-file" accept=".csv,text/csv" on:change=on_file />
            <p id="tracker-alignment">{move || summary.get().map(|text| text(language.get()))}</p>
            <canvas node_ref=canvas class="chart" id="tracker-chart" width=960 height=300
                aria-label=tr("calibrate-tracker-chart-label")
                hidden=move || previewed.get() == 0></canvas>
            <label>{tr("calibrate-tracker-offset")} " "
                <input type="number" step="0.001" id="tracker-offset" prop:value=offset
                    on:input=move |event| set_offset.set(event_target_value(&event)) />
            </label>
            " "
            <button id="tracker-apply" on:click=apply disabled=move || offset.with(String::is_empty)>{tr("calibrate-tracker-apply")}</button>
            <p class="problem" id="tracker-problem">{move || problem.get().map(|text| text(language.get()))}</p>
        </details>
    }
}

/// Seconds with 3 decimals and their sign always written, `+0.120` or `-1.500`, the locale's way.
fn signed(locale: Locale, secs: f64) -> String {
    let number = locale.number(secs, 3);
    match number.strip_prefix('-') {
        Some(_) => number,
        None if secs.is_sign_negative() => format!("-{number}"),
        None => format!("+{number}"),
    }
}
