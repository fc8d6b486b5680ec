//! The review chart on a canvas: pan and zoom with mouse and keyboard, a cursor that reads every
//! series, and playback at the recording's own clock.
//!
//! Interaction state (viewport, playhead, drag) lives in [`state::ChartState`], outside the
//! reactive graph; every event becomes a [`ChartAction`] applied to it, then the canvas redraws
//! (docs/design.md, Inside the app: samples do not go through signals). Playback runs on an
//! animation-frame loop that stops when the chart goes away.

mod state;

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use handscope_domain::chart::{self, ChartTable, Reading, format_clock};
use handscope_domain::recording::Recording;
use handscope_domain::units::AngleUnit;
use handscope_locale::Locale;
use leptos::html::Canvas;
use leptos::prelude::*;
use plotters::prelude::IntoDrawingArea as _;
use plotters_canvas::CanvasBackend;

use self::state::{ChartAction, ChartState, JUMP_SECS};
use crate::adapters::animation::use_animation_frame;
use crate::adapters::canvas_fit::fit_canvas;
use crate::adapters::pointer;
use crate::components::angle_unit::AngleUnitChoice;
use crate::components::chart_text::{ChartAsText, ChartTextToggle};
use crate::i18n::{language, tr};
use crate::library::Estimated;
use crate::state::{AppState, mark_first_draw};

/// Canvas size in pixels until the page's layout gives it its own ([`fit_canvas`]).
const WIDTH: u32 = 1100;
const HEIGHT: u32 = 700;
/// Rows of the chart's table view, across the window shown.
const TABLE_ROWS: usize = 20;
/// Playback speeds offered, recording seconds per second.
const SPEEDS: [f64; 6] = [0.5, 1.0, 2.0, 4.0, 8.0, 16.0];

/// The linked charts of one recording and its estimates, with their controls.
#[component]
pub fn ReviewChart(
    /// The recording to show.
    recording: Rc<Recording>,
    /// The model's estimates over it, if they are there.
    estimated: Option<Rc<Estimated>>,
) -> impl IntoView {
    let app = expect_context::<AppState>();
    let language = language();
    let chart = Rc::new(RefCell::new(ChartState::new(recording, estimated)));
    let canvas = NodeRef::<Canvas>::new();
    let readings = RwSignal::new(Vec::<Reading>::new());
    let clock = RwSignal::new(format_clock(language.now(), chart.borrow().playhead_secs()));
    let playing = RwSignal::new(false);
    let speed = RwSignal::new(1.0);
    // The chart in words and as a table, for whoever cannot see it: made while it is shown,
    // for the window shown, and again only when the window or the unit changes (not for every
    // redraw of a cursor moving over the same window).
    let as_text = RwSignal::new(false);
    let described = RwSignal::new(None::<(String, ChartTable)>);
    let described_for = Rc::new(Cell::new(None::<(f64, f64, AngleUnit, Locale)>));

    // Draws the chart and updates the read-out; every handler and the animation loop call it.
    let redraw = {
        let chart = Rc::clone(&chart);
        let described_for = Rc::clone(&described_for);
        Rc::new(move || {
            let Some(element) = canvas.get_untracked() else {
                return;
            };
            let mut state = chart.borrow_mut();
            state.angles = app.angles.get_untracked();
            state.locale = language.now();
            draw(CanvasBackend::with_canvas_object(element), &mut state);
            readings.set(chart::read_out(&state.view(), state.cursor_secs()));
            if as_text.get_untracked() {
                let view = state.view();
                let window = &view.window_secs;
                let shown = (window.start, window.end, view.angles, view.locale);
                if described_for.get() != Some(shown) {
                    described_for.set(Some(shown));
                    described.set(Some((
                        chart::summary(&view),
                        chart::table(&view, TABLE_ROWS),
                    )));
                }
            }
            clock.set(format_clock(state.locale, state.playhead_secs()));
            playing.set(state.playing());
        })
    };
    let frames = {
        let (chart, redraw) = (Rc::clone(&chart), Rc::clone(&redraw));
        use_animation_frame(move |now_ms| {
            chart.borrow_mut().apply(ChartAction::Frame(now_ms));
            redraw();
            chart.borrow().playing()
        })
    };
    let act = {
        let chart = Rc::clone(&chart);
        let redraw = Rc::clone(&redraw);
        let act = move |action: ChartAction| {
            let started = chart.borrow_mut().apply(action);
            if started {
                frames.start();
            }
            redraw();
        };
        StoredValue::new_local(Rc::new(act) as Rc<dyn Fn(ChartAction)>)
    };
    // Handlers run only while the chart is on the page, so the stored handle is alive for them.
    let act = move |action: ChartAction| act.with_value(|act| act(action));
    Effect::new({
        let redraw = Rc::clone(&redraw);
        move |_| {
            app.angles.track();
            language.get();
            as_text.track();
            if canvas.get().is_some() {
                redraw();
            }
        }
    });
    fit_canvas(canvas, move || redraw());

    let on_key = move |event: leptos::ev::KeyboardEvent| {
        if let Some(action) = ChartAction::of_key(&event.key()) {
            act(action);
            event.prevent_default();
        }
    };
    let on_wheel = move |event: leptos::ev::WheelEvent| {
        event.prevent_default();
        let factor = (event.delta_y() * 0.002).exp();
        act(ChartAction::ZoomAt {
            factor,
            x_px: pointer::x_in(&event),
        });
    };
    let on_speed = move |event: leptos::ev::Event| {
        let value: f64 = event_target_value(&event).parse().unwrap_or(1.0);
        speed.set(value);
        act(ChartAction::Speed(value));
    };

    view! {
        <div class="chart-controls">
            <button id="play" on:click=move |_| act(ChartAction::PlayPause)>
                {move || language.get().t(if playing.get() { "review-chart-pause" } else { "review-chart-play" })}
            </button>
            <button id="back" on:click=move |_| act(ChartAction::Jump(-JUMP_SECS))>"− 5 s"</button>
            <button id="forward" on:click=move |_| act(ChartAction::Jump(JUMP_SECS))>"+ 5 s"</button>
            <label>
                {tr("review-chart-speed")}
                " "
                <select id="speed" on:change=on_speed prop:value=move || speed.get().to_string()>
                    {SPEEDS.map(|s| {
                        // 0.5× or 0,5×, 2×: a decimal only where the speed has one.
                        let decimals = if s.fract() == 0.0 { 0 } else { 1 };
                        let text = move || format!("{}×", language.get().number(s, decimals));
                        view! { <option value=s.to_string()>{text}</option> }
                    })}
                </select>
            </label>
            <button on:click=move |_| act(ChartAction::Zoom(0.5))>{tr("review-chart-zoom-in")}</button>
            <button on:click=move |_| act(ChartAction::Zoom(2.0))>{tr("review-chart-zoom-out")}</button>
            <button on:click=move |_| act(ChartAction::ShowWhole)>{tr("review-chart-whole")}</button>
            <AngleUnitChoice />
            <span class="clock" id="clock" title=tr("review-chart-clock-title")>{clock}</span>
        </div>
        <canvas
            node_ref=canvas
            class="chart review-chart"
            width=WIDTH
            height=HEIGHT
            tabindex="0"
            aria-label=tr("review-chart-label")
            on:keydown=on_key
            on:wheel=on_wheel
            on:mousedown=move |event| act(ChartAction::PointerDown(pointer::x_in(&event)))
            on:mousemove=move |event| act(ChartAction::PointerMove(pointer::x_in(&event)))
            on:mouseup=move |_| act(ChartAction::PointerUp)
            on:mouseleave=move |_| act(ChartAction::PointerLeave)
        ></canvas>
        <ChartTextToggle shown=as_text id="chart-as-text" />
        {move || as_text.get().then(|| view! { <ChartAsText described id="review-as-text" summary_id="review-summary" /> })}
        <dl class="readout" id="readout">
            {move || {
                readings
                    .get()
                    .into_iter()
                    .map(|reading| {
                        let value = reading.text(language.get());
                        view! {
                            <div>
                                <dt>{reading.label}</dt>
                                <dd>{value}</dd>
                            </div>
                        }
                    })
                    .collect_view()
            }}
        </dl>
    }
}

fn draw(backend: Option<CanvasBackend>, state: &mut ChartState) {
    let Some(backend) = backend else {
        leptos::logging::error!("the chart's canvas has no 2D context");
        return;
    };
    match chart::draw_review(&backend.into_drawing_area(), &state.view()) {
        Ok(layout) => state.layout = Some(layout),
        Err(error) => leptos::logging::error!("drawing the review chart failed: {error:?}"),
    }
    if !state.drawn && state.has_estimates() {
        state.drawn = true;
        mark_first_draw();
    }
}
