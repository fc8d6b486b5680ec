//! Keyboard shortcuts: whether a key press was meant as text, so a page's shortcut keys leave
//! typing in its fields alone.

use wasm_bindgen::JsCast as _;

/// Whether `event` was typed into a text field or list, or with a modifier held (the
/// browser's and the system's own shortcuts).
pub fn meant_as_text(event: &web_sys::KeyboardEvent) -> bool {
    let in_field = event
        .target()
        .and_then(|target| target.dyn_into::<web_sys::HtmlElement>().ok())
        .is_some_and(|element| {
            matches!(element.tag_name().as_str(), "INPUT" | "SELECT" | "TEXTAREA")
        });
    in_field || event.ctrl_key() || event.meta_key() || event.alt_key()
}
