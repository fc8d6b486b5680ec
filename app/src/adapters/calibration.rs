//! The calibration worker (`calibrate-worker`): a Web Worker started for one calibration and
//! ended when it is done or cancelled. Its messages are
//! [`handscope_domain::calibration_protocol`]'s; the recordings go to it as transferred buffers.

use handscope_domain::calibration_protocol::{CalibrationReply, CalibrationRequest};
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// A calibration running in its own worker; dropping it ends the worker (cancel).
pub struct CalibrationRun {
    worker: web_sys::Worker,
    _on_message: Closure<dyn FnMut(web_sys::MessageEvent)>,
    _on_error: Closure<dyn FnMut(web_sys::ErrorEvent)>,
}

impl CalibrationRun {
    /// Starts `calibrate.js` and sends it `request` with `files` (name and bytes of each
    /// recording); `on_reply` gets every reply, the last one ([`CalibrationReply::Done`], with
    /// the model's ONNX bytes, or [`CalibrationReply::Failed`]) included.
    ///
    /// Errors with the browser's message if the worker cannot start.
    pub fn start(
        request: &CalibrationRequest,
        files: &[(String, std::rc::Rc<Vec<u8>>)],
        mut on_reply: impl FnMut(CalibrationReply, Option<Vec<u8>>) + 'static,
    ) -> Result<CalibrationRun, String> {
        let options = web_sys::WorkerOptions::new();
        options.set_type(web_sys::WorkerType::Module);
        let worker =
            web_sys::Worker::new_with_options("./calibrate.js", &options).map_err(|error| {
                format!(
                    "the calibration worker did not start: {}",
                    super::js_message(&error)
                )
            })?;
        let on_message = Closure::<dyn FnMut(web_sys::MessageEvent)>::new(
            move |event: web_sys::MessageEvent| {
                let data = event.data();
                let (reply, model) = read(&data);
                on_reply(reply, model);
            },
        );
        worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        let on_error =
            Closure::<dyn FnMut(web_sys::ErrorEvent)>::new(|event: web_sys::ErrorEvent| {
                leptos::logging::error!("the calibration worker failed: {}", event.message());
            });
        worker.set_onerror(Some(on_error.as_ref().unchecked_ref()));

        let names = js_sys::Array::new();
        let buffers = js_sys::Array::new();
        for (name, bytes) in files {
            names.push(&name.as_str().into());
            buffers.push(&js_sys::Uint8Array::from(bytes.as_slice()).buffer());
        }
        let message = js_sys::Object::new();
        let set = |key: &str, value: &JsValue| js_sys::Reflect::set(&message, &key.into(), value);
        set("request", &request.to_json().into())
            .and_then(|_| set("names", &names))
            .and_then(|_| set("files", &buffers))
            .map_err(|_| "the calibration request could not be built".to_owned())?;
        worker
            .post_message_with_transfer(&message, &buffers)
            .map_err(|error| {
                format!(
                    "the recordings could not be sent to the calibration worker: {}",
                    super::js_message(&error)
                )
            })?;
        Ok(CalibrationRun {
            worker,
            _on_message: on_message,
            _on_error: on_error,
        })
    }
}

impl Drop for CalibrationRun {
    fn drop(&mut self) {
        self.worker.terminate();
    }
}

/// The reply in a message from the worker, and the model beside a `Done`.
fn read(data: &JsValue) -> (CalibrationReply, Option<Vec<u8>>) {
    let get = |key: &str| js_sys::Reflect::get(data, &key.into()).unwrap_or(JsValue::UNDEFINED);
    if let Some(crashed) = get("crashed").as_string() {
        let message =
            format!("the trainer stopped ({crashed}): try again, or with other recordings");
        return (CalibrationReply::Failed { message }, None);
    }
    let reply = get("reply")
        .as_string()
        .ok_or_else(|| "no reply".to_owned())
        .and_then(|json| CalibrationReply::from_json(&json).map_err(|error| error.to_string()))
        .unwrap_or_else(|error| CalibrationReply::Failed {
            message: format!(
                "the calibration worker's message could not be read ({error}); reload the page"
            ),
        });
    let model = get("model")
        .dyn_into::<js_sys::Uint8Array>()
        .ok()
        .map(|bytes| bytes.to_vec());
    (reply, model)
}
