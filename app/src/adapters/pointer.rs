//! Where the pointer is on a canvas, in the canvas's own pixels.

use wasm_bindgen::JsCast as _;

/// The x position of `event` on the canvas it happened on, in the canvas's buffer pixels,
/// however wide CSS draws it (the same as CSS pixels once [`super::canvas_fit`] has fitted it).
pub fn x_in(event: &leptos::ev::MouseEvent) -> f64 {
    let scale = event
        .target()
        .and_then(|target| target.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        .map_or(1.0, |canvas| {
            f64::from(canvas.width()) / f64::from(canvas.client_width().max(1))
        });
    // f64 under web_sys_unstable_apis, which .cargo/config.toml sets for wasm32.
    event.offset_x() * scale
}
