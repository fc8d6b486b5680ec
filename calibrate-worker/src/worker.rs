//! The worker's entry point, as `worker.js` calls it: the page's bytes in, [`calibrate`]'s
//! replies out.

use handscope_domain::calibration_protocol::{CalibrationReply, CalibrationRequest};
use handscope_locale::Message;
use wasm_bindgen::prelude::*;

use crate::calibrate;

/// Answers one calibration request from the page: `names` and `files` are the patient's
/// recordings, progress headers go out through `progress` as the work goes.
///
/// Returns `{reply: <CalibrationReply JSON>, model?: Uint8Array}`: the model beside a
/// [`CalibrationReply::Done`]. A failure is a [`CalibrationReply::Failed`], never a thrown
/// error; only a trap (a panic) throws, and `worker.js` reports it.
#[wasm_bindgen(js_name = calibrate)]
pub fn calibrate_in_worker(
    request: &str,
    names: Vec<String>,
    files: Vec<js_sys::Uint8Array>,
    progress: &js_sys::Function,
) -> js_sys::Object {
    let files: Vec<(String, Vec<u8>)> = names
        .into_iter()
        .zip(files.iter().map(js_sys::Uint8Array::to_vec))
        .collect();
    let mut report = |reply: CalibrationReply| {
        progress.call1(&JsValue::NULL, &reply.to_json().into()).ok();
    };
    let outcome = CalibrationRequest::from_json(request)
        .map_err(|error| {
            Message::with(
                "error-calibration-unreadable",
                &[("reason", handscope_domain::format::args::text(error))],
            )
        })
        .and_then(|request| calibrate(&request, &files, &mut report));
    let message = js_sys::Object::new();
    let (reply, model) = match outcome {
        Ok((calibration, model)) => (CalibrationReply::Done(Box::new(calibration)), Some(model)),
        Err(message) => (CalibrationReply::Failed { message }, None),
    };
    js_sys::Reflect::set(&message, &"reply".into(), &reply.to_json().into()).ok();
    if let Some(model) = model {
        let bytes = js_sys::Uint8Array::from(model.as_slice());
        js_sys::Reflect::set(&message, &"model".into(), &bytes.into()).ok();
    }
    message
}
