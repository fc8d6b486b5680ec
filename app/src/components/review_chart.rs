//! The review chart on a canvas: pan and zoom with mouse and keyboard, a cursor that reads every
//! series, and playback at the recording's own clock.
//!
//! Interaction state (viewport, playhead, drag) lives in a plain struct outside the reactive
//! graph, and the canvas redraws from it on each event or animation frame (docs/design.md, Inside the app: samples do
//! not go through signals). All arithmetic is the domain's: `Viewport`, `Playback`, `read_out`.

use std::cell::RefCell;
use std::rc::Rc;

use handscope_domain::chart::{
    self, EstimateSeries, Playback, Reading, ReviewLayout, ReviewView, Viewport, format_clock,
};
use handscope_domain::recording::Recording;
use leptos::html::Canvas;
use leptos::prelude::*;
use plotters::prelude::IntoDrawingArea as _;
use plotters_canvas::CanvasBackend;
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

use crate::library::Estimated;
use crate::state::mark_first_draw;

/// Canvas size in device pixels.
const WIDTH: u32 = 1100;
const HEIGHT: u32 = 760;
/// Playback speeds offered, recording seconds per second.
const SPEEDS: [f64; 6] = [0.5, 1.0, 2.0, 4.0, 8.0, 16.0];
/// How far the jump buttons move the playhead.
const JUMP_SECS: f64 = 5.0;

struct ChartState {
    recording: Rc<Recording>,
    estimated: Option<Rc<Estimated>>,
    viewport: Viewport,
    playback: Playback,
    layout: Option<ReviewLayout>,
    hover_secs: Option<f64>,
    drag: Option<(f64, f64)>,
    last_frame_ms: Option<f64>,
    drawn: bool,
}

impl ChartState {
    fn view(&self) -> ReviewView<'_> {
        ReviewView {
            recording: &self.recording,
            estimates: self.estimated.as_deref().map(|e| EstimateSeries {
                times: &e.times,
                values: &e.values,
            }),
            window_secs: self.viewport.window_secs.clone(),
            cursor_secs: self.hover_secs.or(Some(self.playback.time_secs)),
        }
    }
}

/// The linked charts of one recording and its estimates, with their controls.
#[component]
pub fn ReviewChart(
    /// The recording to show.
    recording: Rc<Recording>,
    /// The model's estimates over it, if they are there.
    estimated: Option<Rc<Estimated>>,
) -> impl IntoView {
    let span = recording.time_span().unwrap_or((0.0, 1.0));
    let span = span.0..span.1;
    let canvas = NodeRef::<Canvas>::new();
    let chart = Rc::new(RefCell::new(ChartState {
        recording,
        estimated,
        viewport: Viewport::whole(span.clone()),
        playback: Playback::at(span.start),
        layout: None,
        hover_secs: None,
        drag: None,
        last_frame_ms: None,
        drawn: false,
    }));
    let readings = RwSignal::new(Vec::<Reading>::new());
    let clock = RwSignal::new(format_clock(span.start));
    let playing = RwSignal::new(false);
    let speed = RwSignal::new(1.0);
    let chart = StoredValue::new_local(chart);

    let redraw = move || {
        let Some(element) = canvas.get_untracked() else {
            return;
        };
        let chart = chart.get_value();
        let mut state = chart.borrow_mut();
        draw(&element, &mut state);
        let time = state.hover_secs.unwrap_or(state.playback.time_secs);
        readings.set(chart::read_out(&state.view(), time));
        clock.set(format_clock(state.playback.time_secs));
        playing.set(state.playback.playing);
    };
    Effect::new(move |_| {
        if canvas.get().is_some() {
            redraw();
        }
    });

    let with_state = move |change: &dyn Fn(&mut ChartState)| {
        change(&mut chart.get_value().borrow_mut());
        redraw();
    };
    let tick = animation_loop(chart, redraw);
    let play_pause = move || {
        let start = {
            let chart = chart.get_value();
            let mut state = chart.borrow_mut();
            state.playback.playing = !state.playback.playing;
            state.last_frame_ms = None;
            state.playback.playing
        };
        if start {
            tick();
        }
        redraw();
    };
    let on_key = move |event: leptos::ev::KeyboardEvent| {
        match event.key().as_str() {
            "ArrowLeft" => with_state(&|s| s.viewport.pan(-0.1 * s.viewport.width_secs())),
            "ArrowRight" => with_state(&|s| s.viewport.pan(0.1 * s.viewport.width_secs())),
            "+" | "=" => with_state(&|s| s.viewport.zoom(0.8, centre(&s.viewport))),
            "-" => with_state(&|s| s.viewport.zoom(1.25, centre(&s.viewport))),
            "Home" => with_state(&|s| s.viewport = Viewport::whole(s.viewport.span_secs.clone())),
            " " => play_pause(),
            "j" => with_state(&|s| jump(s, -JUMP_SECS)),
            "l" => with_state(&|s| jump(s, JUMP_SECS)),
            _ => return,
        }
        event.prevent_default();
    };
    let on_wheel = move |event: leptos::ev::WheelEvent| {
        event.prevent_default();
        let x = canvas_x(&event);
        let factor = (event.delta_y() * 0.002).exp();
        with_state(&|s| {
            if let Some(anchor) = s.layout.as_ref().map(|l| l.time_at(x)) {
                s.viewport.zoom(factor, anchor);
            }
        });
    };
    let on_down = move |event: leptos::ev::MouseEvent| {
        let x = canvas_x(&event);
        with_state(&|s| s.drag = Some((x, s.viewport.window_secs.start)));
    };
    let on_move = move |event: leptos::ev::MouseEvent| {
        let x = canvas_x(&event);
        with_state(&|s| {
            let Some(layout) = s.layout.clone() else {
                return;
            };
            if let Some((x0, start0)) = s.drag {
                let plot_px = f64::from((layout.plot_x_px.end - layout.plot_x_px.start).max(1));
                let delta = -(x - x0) / plot_px * s.viewport.width_secs();
                s.viewport
                    .pan(start0 + delta - s.viewport.window_secs.start);
            }
            s.hover_secs = Some(layout.time_at(x));
        });
    };
    let on_up = move |_| with_state(&|s| s.drag = None);
    let on_leave = move |_| {
        with_state(&|s| {
            s.drag = None;
            s.hover_secs = None;
        });
    };
    let on_speed = move |event: leptos::ev::Event| {
        let value: f64 = event_target_value(&event).parse().unwrap_or(1.0);
        speed.set(value);
        with_state(&|s| s.playback.speed = value);
    };

    view! {
        <div class="chart-controls">
            <button id="play" on:click=move |_| play_pause()>
                {move || if playing.get() { "pause" } else { "play" }}
            </button>
            <button id="back" on:click=move |_| with_state(&|s| jump(s, -JUMP_SECS))>"− 5 s"</button>
            <button id="forward" on:click=move |_| with_state(&|s| jump(s, JUMP_SECS))>"+ 5 s"</button>
            <label>
                "speed "
                <select id="speed" on:change=on_speed prop:value=move || speed.get().to_string()>
                    {SPEEDS.map(|s| view! { <option value=s.to_string()>{format!("{s}×")}</option> })}
                </select>
            </label>
            <button on:click=move |_| with_state(&|s| s.viewport.zoom(0.5, centre(&s.viewport)))>"zoom in"</button>
            <button on:click=move |_| with_state(&|s| s.viewport.zoom(2.0, centre(&s.viewport)))>"zoom out"</button>
            <button on:click=move |_| with_state(&|s| s.viewport = Viewport::whole(s.viewport.span_secs.clone()))>
                "whole recording"
            </button>
            <span class="clock" id="clock" title="the playhead on the recording's clock">{clock}</span>
        </div>
        <canvas
            node_ref=canvas
            class="chart review-chart"
            width=WIDTH
            height=HEIGHT
            tabindex="0"
            aria-label="recording chart: arrows pan, + and − zoom, space plays"
            on:keydown=on_key
            on:wheel=on_wheel
            on:mousedown=on_down
            on:mousemove=on_move
            on:mouseup=on_up
            on:mouseleave=on_leave
        ></canvas>
        <dl class="readout" id="readout">
            {move || {
                readings
                    .get()
                    .into_iter()
                    .map(|reading| {
                        let value = reading.value.map_or("—".to_owned(), |v| format!("{v:.3}"));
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

fn draw(element: &web_sys::HtmlCanvasElement, state: &mut ChartState) {
    let Some(backend) = CanvasBackend::with_canvas_object(element.clone()) else {
        leptos::logging::error!("the chart's canvas has no 2D context");
        return;
    };
    match chart::draw_review(&backend.into_drawing_area(), &state.view()) {
        Ok(layout) => state.layout = Some(layout),
        Err(error) => leptos::logging::error!("drawing the review chart failed: {error:?}"),
    }
    if !state.drawn && state.estimated.is_some() {
        state.drawn = true;
        mark_first_draw();
    }
}

fn centre(viewport: &Viewport) -> f64 {
    0.5 * (viewport.window_secs.start + viewport.window_secs.end)
}

fn jump(state: &mut ChartState, delta_secs: f64) {
    let span = state.viewport.span_secs.clone();
    state.playback.jump(delta_secs, &span);
    state.viewport.follow(state.playback.time_secs);
}

/// The event's x position in canvas pixels (the canvas is scaled by CSS).
fn canvas_x(event: &web_sys::MouseEvent) -> f64 {
    let scale = event
        .target()
        .and_then(|target| target.dyn_into::<web_sys::HtmlElement>().ok())
        .map_or(1.0, |element| {
            f64::from(WIDTH) / f64::from(element.client_width().max(1))
        });
    // f64 under web_sys_unstable_apis, which .cargo/config.toml sets for wasm32.
    event.offset_x() * scale
}

/// The animation-frame callback, made once and kept for the chart's life.
type Frame = Rc<RefCell<Option<Closure<dyn FnMut(f64)>>>>;

/// A function that starts the playback loop: one step per animation frame while playing.
fn animation_loop(
    chart: StoredValue<Rc<RefCell<ChartState>>, LocalStorage>,
    redraw: impl Fn() + Copy + 'static,
) -> impl Fn() + Copy + 'static {
    let frame: StoredValue<Frame, LocalStorage> = StoredValue::new_local(Rc::default());
    move || {
        let slot = frame.get_value();
        if slot.borrow().is_some() {
            request_frame(&slot);
            return;
        }
        let again = Rc::clone(&slot);
        *slot.borrow_mut() = Some(Closure::new(move |now_ms: f64| {
            let playing = {
                let chart = chart.get_value();
                let mut state = chart.borrow_mut();
                let wall_secs = state
                    .last_frame_ms
                    .map_or(0.0, |last| (now_ms - last) / 1000.0);
                state.last_frame_ms = Some(now_ms);
                let span = state.viewport.span_secs.clone();
                state.playback.advance(wall_secs, &span);
                let time = state.playback.time_secs;
                state.viewport.follow(time);
                state.playback.playing
            };
            redraw();
            if playing {
                request_frame(&again);
            }
        }));
        request_frame(&slot);
    }
}

fn request_frame(slot: &Frame) {
    let (Some(window), Some(callback)) = (
        web_sys::window(),
        slot.borrow().as_ref().map(|c| c.as_ref().clone()),
    ) else {
        return;
    };
    window
        .request_animation_frame(callback.unchecked_ref())
        .ok();
}
