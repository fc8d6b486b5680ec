//! Where the pointer is on an element drawn at a size of its own (a canvas that CSS scales).

use wasm_bindgen::JsCast as _;

/// The x position of `event` on the element it happened on, in the element's own pixels when
/// it is `width` of them wide, however wide CSS draws it.
pub fn x_in(event: &leptos::ev::MouseEvent, width: u32) -> f64 {
    let scale = event
        .target()
        .and_then(|target| target.dyn_into::<web_sys::HtmlElement>().ok())
        .map_or(1.0, |element| {
            f64::from(width) / f64::from(element.client_width().max(1))
        });
    // f64 under web_sys_unstable_apis, which .cargo/config.toml sets for wasm32.
    event.offset_x() * scale
}
