//! A canvas whose drawing buffer follows the box CSS gives it, so a chart uses the page's width
//! (and the height the style sheet allows) at one buffer pixel per CSS pixel, never stretched.
//!
//! A `ResizeObserver` watches the canvas: when its box changes size, the buffer is resized to it
//! and the chart redrawn. Nothing is read from the layout on an animation frame, so a live chart
//! redrawing 60 times a second forces no layout of its own.

use std::rc::Rc;

use leptos::html::Canvas;
use leptos::prelude::*;
use send_wrapper::SendWrapper;
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// Keeps the buffer of the canvas `node` as large as its CSS box, calling `redraw` after each
/// resize (the buffer is cleared by it). Stops observing when the calling component goes away.
pub fn fit_canvas(node: NodeRef<Canvas>, redraw: impl Fn() + 'static) {
    let redraw = Rc::new(redraw);
    Effect::new(move |_| {
        let Some(canvas) = node.get() else { return };
        let target: web_sys::HtmlCanvasElement = canvas.clone();
        let redraw = Rc::clone(&redraw);
        let on_resize = Closure::<dyn FnMut(js_sys::Array)>::new(move |_entries| {
            if resize_to_box(&target) {
                redraw();
            }
        });
        let Ok(observer) = web_sys::ResizeObserver::new(on_resize.as_ref().unchecked_ref()) else {
            leptos::logging::error!("this browser has no ResizeObserver: charts keep their size");
            return;
        };
        observer.observe(&canvas);
        // Cleanups run on the page's one thread; the wrapper only satisfies `on_cleanup`'s bound.
        let kept = SendWrapper::new((observer, on_resize));
        on_cleanup(move || kept.0.disconnect());
    });
}

/// [`fit_canvas`] for a chart that an effect draws: the number of resizes so far, for the
/// effect to track so that it redraws after each.
pub fn fitted_canvas(node: NodeRef<Canvas>) -> ReadSignal<u32> {
    let (resizes, set_resizes) = signal(0u32);
    fit_canvas(node, move || set_resizes.update(|n| *n += 1));
    resizes
}

/// Sets the buffer of `canvas` to its box's size in CSS pixels; whether it changed.
fn resize_to_box(canvas: &web_sys::HtmlCanvasElement) -> bool {
    let (width, height) = (canvas.client_width(), canvas.client_height());
    if width <= 0 || height <= 0 {
        return false;
    }
    let (width, height) = (width as u32, height as u32);
    if canvas.width() == width && canvas.height() == height {
        return false;
    }
    canvas.set_width(width);
    canvas.set_height(height);
    true
}
