//! The browser's APIs the pages use, one file each, converting JS values into domain inputs
//! (docs/design.md, Inside the app). A few UI files still call web-sys for their own element or
//! the window: `state.rs` (the picked `File`s and `performance.now`), `route.rs` (the hash),
//! `pages/progress.rs` (printing), `components/loader.rs` (the file and folder inputs) and
//! `components/review_chart/mod.rs` (its canvas, keys and animation frames).

pub mod animation;
pub mod bluetooth;
pub mod calibration;
pub mod clock;
pub mod files;
pub mod keys;
pub mod offline;
pub mod serial;
pub mod settings;
pub mod storage;
pub mod worker;

use wasm_bindgen::{JsCast as _, JsValue};

/// The message of a JS error or rejection: an `Error`'s message, a thrown string, or else the
/// value as the console would show it.
fn js_message(error: &JsValue) -> String {
    error
        .dyn_ref::<js_sys::Error>()
        .map(|error| String::from(error.message()))
        .or_else(|| error.as_string())
        .unwrap_or_else(|| format!("{error:?}"))
}
