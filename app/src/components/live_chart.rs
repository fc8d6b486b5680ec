//! The live charts: both estimates, and the devices' EMG, motor position and current, over one
//! sliding window ending now, redrawn on every animation frame from the live buffers (never
//! through signals, sample by sample); once a second, stepping instead of scrolling, when the
//! user's system asks for less motion.

use handscope_domain::chart;
use handscope_domain::units::AngleUnit;
use leptos::html::Canvas;
use leptos::prelude::*;
use plotters::prelude::IntoDrawingArea as _;
use plotters_canvas::CanvasBackend;

use crate::adapters::animation::use_animation_frame;
use crate::adapters::canvas_fit::fit_canvas;
use crate::adapters::clock::now_secs;
use crate::adapters::window;
use crate::i18n::{language, tr};
use crate::live::LiveState;

/// Canvas sizes in pixels until the page's layout gives them their own ([`fit_canvas`]).
const WIDTH: u32 = 960;
const HEIGHT: u32 = 420;
const INPUTS_HEIGHT: u32 = 480;

/// How often the charts are redrawn when the user asked for less motion, in seconds: the window
/// steps instead of scrolling.
const REDUCED_MOTION_STEP_SECS: f64 = 1.0;

/// The window lengths offered, in seconds.
pub const WINDOWS: [u32; 3] = [10, 30, 60];

/// The opening and compliance estimated live over the last `window_secs`, with the stretches
/// where a device was lost shaded, and below them the devices' streams over the same window;
/// angles in `angles`.
#[component]
pub fn LiveChart(
    live: LiveState,
    window_secs: RwSignal<u32>,
    angles: RwSignal<AngleUnit>,
) -> impl IntoView {
    let canvas = NodeRef::<Canvas>::new();
    let inputs_canvas = NodeRef::<Canvas>::new();
    let reduced_motion = window::prefers_reduced_motion();
    let language = language();
    let mut last_drawn = f64::NEG_INFINITY;
    let frames = use_animation_frame(move |_| {
        let now = now_secs();
        if reduced_motion && now - last_drawn < REDUCED_MOTION_STEP_SECS {
            return true;
        }
        last_drawn = now;
        let (Some(element), Some(inputs_element)) =
            (canvas.get_untracked(), inputs_canvas.get_untracked())
        else {
            return false;
        };
        let (Some(backend), Some(inputs_backend)) = (
            CanvasBackend::with_canvas_object(element),
            CanvasBackend::with_canvas_object(inputs_element),
        ) else {
            leptos::logging::error!("a live chart's canvas has no 2D context");
            return false;
        };
        let window = f64::from(window_secs.get_untracked());
        let gaps = live.gap_ranges(now);
        let angles = angles.get_untracked();
        let locale = language.now();
        let drawn = live.estimator.with_estimates(|estimates| {
            chart::draw_hand_state(
                &backend.into_drawing_area(),
                &estimates.view(now, window, gaps, angles, locale),
            )
        });
        let span = now - window..now;
        let inputs = live.inputs(&span);
        let inputs_drawn = chart::draw_review(
            &inputs_backend.into_drawing_area(),
            &chart::ReviewView::recording(&inputs, span, angles, locale),
        );
        if let Err(error) = drawn {
            leptos::logging::error!("drawing the live chart failed: {error:?}");
            return false;
        }
        if let Err(error) = inputs_drawn {
            leptos::logging::error!("drawing the live inputs failed: {error:?}");
            return false;
        }
        live.estimator.drawn(now_secs());
        true
    });
    Effect::new({
        let frames = frames.clone();
        move |_| {
            // Drawn again in a language chosen while nothing else moves (a paused replay).
            language.get();
            if canvas.get().is_some() && inputs_canvas.get().is_some() {
                frames.start();
            }
        }
    });
    for node in [canvas, inputs_canvas] {
        let frames = frames.clone();
        fit_canvas(node, move || frames.start());
    }
    view! {
        <canvas node_ref=canvas class="chart" id="live-chart" width=WIDTH height=HEIGHT aria-label=tr("live-chart-label") aria-describedby="live-estimates"></canvas>
        <canvas node_ref=inputs_canvas class="chart" id="live-inputs" width=WIDTH height=INPUTS_HEIGHT aria-label=tr("live-inputs-chart-label")></canvas>
    }
}
