//! The live chart: both estimates over a sliding window ending now, redrawn on every animation
//! frame from the estimates buffer (never through signals, sample by sample).

use handscope_domain::chart;
use leptos::html::Canvas;
use leptos::prelude::*;
use plotters::prelude::IntoDrawingArea as _;
use plotters_canvas::CanvasBackend;

use crate::adapters::animation::use_animation_frame;
use crate::live::LiveState;
use crate::state::now_secs;

/// Canvas size in CSS pixels.
const WIDTH: u32 = 960;
const HEIGHT: u32 = 420;

/// The window lengths offered, in seconds.
pub const WINDOWS: [u32; 3] = [10, 30, 60];

/// The opening and compliance estimated live, over the last `window_secs`, with the stretches
/// where a device was lost shaded.
#[component]
pub fn LiveChart(live: LiveState, window_secs: RwSignal<u32>) -> impl IntoView {
    let canvas = NodeRef::<Canvas>::new();
    let frames = use_animation_frame(move |_| {
        let Some(element) = canvas.get_untracked() else {
            return false;
        };
        let Some(backend) = CanvasBackend::with_canvas_object(element) else {
            leptos::logging::error!("the live chart's canvas has no 2D context");
            return false;
        };
        let window = f64::from(window_secs.get_untracked());
        let now = now_secs();
        let gaps = live.gap_ranges(now);
        let drawn = live.estimator.with_estimates(|estimates| {
            chart::draw_hand_state(
                &backend.into_drawing_area(),
                &estimates.view(now, window, gaps),
            )
        });
        if let Err(error) = drawn {
            leptos::logging::error!("drawing the live chart failed: {error:?}");
            return false;
        }
        true
    });
    Effect::new(move |_| {
        if canvas.get().is_some() {
            frames.start();
        }
    });
    view! {
        <canvas node_ref=canvas class="chart" id="live-chart" width=WIDTH height=HEIGHT aria-label="live hand-state chart"></canvas>
    }
}
