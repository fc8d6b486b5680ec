//! The Live page: the armband by Web Bluetooth and the exoskeleton by Web Serial, their streams
//! recorded with every fault counted, and the model in use estimating opening and compliance
//! live, drawn over a sliding window and read out large.

use std::f32::consts::FRAC_PI_2;
use std::time::Duration;

use handscope_domain::live::{Announcer, LIVE_MEMORY_SECS, nearest_modality};
use handscope_locale::{Arg, Locale, decimal};
use leptos::prelude::*;

use crate::adapters::clock::now_secs;
use crate::components::angle_unit::AngleUnitChoice;
use crate::components::armband::ArmbandPanel;
use crate::components::calibrated_models::ModelChoice;
use crate::components::exoskeleton::ExoPanel;
use crate::components::live_chart::{LiveChart, WINDOWS};
use crate::components::protocol::ProtocolPanel;
use crate::components::recorder::RecorderPanel;
use crate::i18n::{language, tr};
use crate::live::{LiveState, RunState};
use crate::state::AppState;

/// How often the diagnostics strips and readouts read the counts.
const REFRESH: Duration = Duration::from_millis(200);
/// What the page keeps of the recent past, for the exports' labels.
const KEPT_MINUTES: f64 = LIVE_MEMORY_SECS / 60.0;

/// The landing page: the devices, and live estimates of opening and compliance.
#[component]
pub fn LivePage() -> impl IntoView {
    let live = expect_context::<LiveState>();
    let app = expect_context::<AppState>();
    if let Ok(handle) = set_interval_with_handle(move || live.refresh(), REFRESH) {
        on_cleanup(move || handle.clear());
    }
    let window_secs = RwSignal::new(30);
    let run = live.estimator.state;
    let no_model = move || run.with(|state| *state == RunState::NoModel);
    let language = language();
    let minutes = move |id| {
        language.get().t_args(
            id,
            &[("minutes", handscope_locale::decimal(KEPT_MINUTES, 0))],
        )
    };
    view! {
        <section class="page">
            <h2>{tr("live-heading")}</h2>
            <div class="devices">
                <ArmbandPanel />
                <ExoPanel />
            </div>
            <RecorderPanel />
            <ProtocolPanel />
            <button id="export-live" on:click=move |_| live.export()>{move || minutes("live-export-streamed")}</button>
            " "
            <button id="export-estimates" on:click=move |_| live.export_estimates()>{move || minutes("live-export-estimates")}</button>
            <span class="problem" id="export-problem">{move || live.export_error.get()}</span>
            <p class="live-model" id="live-model" data-state=move || run.with(|s| s.word())>
                {move || app.model.with(|model| model.as_ref().map(|m| {
                    let model = language.get().t_args(
                        "live-model-in-use",
                        &[("name", Arg::from(m.name.as_str())), ("summary", m.summary.clone().into())],
                    );
                    // The space after the sentence, which Fluent would trim.
                    format!("{model} ")
                }))}
                {move || run.with(|s| s.text(language.get()))}
                " "
                {move || no_model().then(|| view! {
                    <button id="live-demo-model" on:click=move |_| app.use_demo_model()>{tr("live-use-demo-model")}</button>
                    " "
                    <button id="live-demo" on:click=move |_| live.play_demo(app)>
                        {tr("live-play-demo")}
                    </button>
                })}
                " "
                <ModelChoice />
            </p>
            <Readouts live=live app=app />
            <label>
                {tr("live-window")} " "
                <select id="live-window" on:change=move |event| {
                    if let Ok(secs) = event_target_value(&event).parse() {
                        window_secs.set(secs);
                    }
                }>
                    {WINDOWS.map(|secs| view! {
                        <option value=secs.to_string() selected=secs == 30>{format!("{secs} s")}</option>
                    })}
                </select>
            </label>
            " "
            <AngleUnitChoice />
            <ReplayChooser live=live app=app />
            <span class="problem" id="demo-problem">{move || live.demo_problem.get()}</span>
            <LiveChart live=live window_secs=window_secs angles=app.angles />
        </section>
    }
}

/// The current opening (as an angle in the chosen unit and as a share of closed) and
/// compliance, large enough to read from across the room, and the delay from a sample's arrival
/// to its estimate drawn.
#[component]
fn Readouts(live: LiveState, app: AppState) -> impl IntoView {
    let language = language();
    let snapshot = live.estimator.snapshot;
    let latest = move || snapshot.with(|s| s.latest);
    let opening = move || {
        latest().map_or("—".to_owned(), |[y_o, _]| {
            let locale = language.get();
            locale.t_args(
                "live-readout-opening-value",
                &[
                    (
                        "opening",
                        Arg::from(app.angles.get().format(locale, f64::from(y_o))),
                    ),
                    (
                        "closed",
                        decimal(f64::from((y_o / FRAC_PI_2 * 100.0).clamp(0.0, 100.0)), 0),
                    ),
                ],
            )
        })
    };
    let compliance = move || {
        latest().map_or("—".to_owned(), |[_, y_c]| {
            let locale = language.get();
            format!(
                "{} ({})",
                nearest_modality(y_c).label(locale),
                signed(locale, f64::from(y_c), 2)
            )
        })
    };
    // What a screen reader is told: the modality when it changes and holds, with the opening
    // then, at most every few seconds (`domain::live::announce`).
    let announcer = StoredValue::new(Announcer::default());
    let announcement = RwSignal::new(String::new());
    Effect::new(move |_| {
        let Some([y_o, y_c]) = latest() else { return };
        let word = announcer
            .try_update_value(|a| a.update(now_secs(), y_c))
            .flatten();
        if let Some(modality) = word {
            let locale = language.now();
            let opening = app.angles.get_untracked().format(locale, f64::from(y_o));
            announcement.set(locale.t_args(
                "live-announcement",
                &[
                    ("word", Arg::from(modality.label(locale))),
                    ("opening", Arg::from(opening)),
                ],
            ));
        }
    });
    let delay = move || {
        snapshot.with(|s| {
            s.delay.map_or("—".to_owned(), |(median, p99)| {
                language.get().t_args(
                    "live-delay-value",
                    &[
                        ("median", decimal(median * 1e3, 0)),
                        ("p99", decimal(p99 * 1e3, 0)),
                    ],
                )
            })
        })
    };
    view! {
        <div
            class="readouts"
            id="live-estimates"
            data-frames=move || snapshot.with(|s| s.frames)
            data-opening=move || latest().map(|l| l[0].to_string()).unwrap_or_default()
            data-compliance=move || latest().map(|l| l[1].to_string()).unwrap_or_default()
            data-delay-median=move || snapshot.with(|s| s.delay.map(|d| d.0.to_string()).unwrap_or_default())
            data-delay-p99=move || snapshot.with(|s| s.delay.map(|d| d.1.to_string()).unwrap_or_default())
        >
            <div class="readout"><span class="label">{tr("live-readout-opening")}</span><span class="value" id="readout-opening">{opening}</span></div>
            <div class="readout"><span class="label">{tr("live-readout-compliance")}</span><span class="value" id="readout-compliance">{compliance}</span></div>
            <div class="readout small"><span class="label">{tr("live-readout-delay")}</span><span class="value">{delay}</span></div>
            <p class="sr-only" aria-live="polite" id="live-announcement">{move || announcement.get()}</p>
        </div>
    }
}

/// A loaded recording to replay as if it were live, through the model in use (shown once a
/// recording is loaded).
#[component]
fn ReplayChooser(live: LiveState, app: AppState) -> impl IntoView {
    let names = move || {
        app.entries
            .with(|entries| entries.iter().map(|e| e.name.clone()).collect::<Vec<_>>())
    };
    let chosen = RwSignal::new(String::new());
    view! {
        <Show when=move || app.entries.with(|entries| !entries.is_empty())>
            <p class="replay">
                <label>
                    {tr("live-replay-label")} " "
                    <select id="live-replay" on:change=move |event| chosen.set(event_target_value(&event))>
                        <option value="">{tr("live-replay-choose")}</option>
                        {move || names().into_iter().map(|name| view! {
                            <option value=name.clone()>{name.clone()}</option>
                        }).collect_view()}
                    </select>
                </label>
                " "
                <button
                    id="live-replay-start"
                    disabled=move || chosen.with(String::is_empty)
                    on:click=move |_| live.replay_loaded(app, &chosen.get_untracked())
                >
                    {tr("live-replay-start")}
                </button>
            </p>
        </Show>
    }
}

/// `value` with `decimals` decimals in `locale`, always signed ("+0.25", "-0.25"): the sign of
/// a negative value that rounds to zero kept, as Rust's `{:+}` keeps it.
fn signed(locale: Locale, value: f64, decimals: usize) -> String {
    let sign = if value.is_sign_negative() { '-' } else { '+' };
    format!("{sign}{}", locale.number(value.abs(), decimals))
}
