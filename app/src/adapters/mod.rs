//! The browser's APIs the pages use, one file each, converting JS values into domain inputs
//! (docs/design.md, Inside the app). Nothing else in the app names web-sys (`tests/tidy.rs`):
//! components take the elements and events Leptos hands them and pass them here.

pub mod animation;
pub mod bluetooth;
pub mod calibration;
pub mod canvas_fit;
pub mod clock;
pub mod files;
pub mod keys;
pub mod offline;
pub mod pointer;
pub mod serial;
pub mod settings;
pub mod storage;
pub mod window;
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
