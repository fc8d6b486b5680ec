//! The calibration worker (`calibrate-worker`): a Web Worker started for one calibration and
//! ended when it is done or cancelled. Its messages are
//! [`handscope_domain::calibration_protocol`]'s; the recordings go to it as transferred buffers.

use std::fmt;

use handscope_domain::calibration_protocol::{CalibrationReply, CalibrationRequest};
use handscope_locale::{Arg, Locale, Localize, Message};
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// What went wrong with the calibration worker itself (the trainer's own failures come as
/// [`CalibrationReply::Failed`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum RunError {
    /// The worker did not start, with the browser's message.
    NotStarted(String),
    /// The request could not be put in a message.
    RequestNotBuilt,
    /// The recordings could not be posted to the worker, with the browser's message.
    NotSent(String),
    /// The trainer stopped, with what the worker caught.
    Crashed(String),
    /// A message from the worker held no reply.
    NoReply,
    /// A message from the worker could not be read, with the reason.
    Unreadable(String),
}

impl Localize for RunError {
    fn message(&self) -> Message {
        let detail = |id: &str, detail: Arg| Message::with(id, &[("detail", detail)]);
        let text = |message: &String| Arg::from(message.as_str());
        match self {
            RunError::NotStarted(message) => detail("calibrate-error-not-started", text(message)),
            RunError::RequestNotBuilt => Message::new("calibrate-error-request"),
            RunError::NotSent(message) => detail("calibrate-error-not-sent", text(message)),
            RunError::Crashed(message) => detail("calibrate-error-crashed", text(message)),
            RunError::NoReply => detail(
                "calibrate-error-unreadable",
                Message::new("calibrate-error-no-reply").into(),
            ),
            RunError::Unreadable(message) => detail("calibrate-error-unreadable", text(message)),
        }
    }
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.localize(Locale::En))
    }
}

impl std::error::Error for RunError {}

/// What the worker sent: a reply (and the model beside a `Done`), or what kept it from replying.
pub type Received = Result<(CalibrationReply, Option<Vec<u8>>), RunError>;

/// A calibration running in its own worker; dropping it ends the worker (cancel).
pub struct CalibrationRun {
    worker: web_sys::Worker,
    _on_message: Closure<dyn FnMut(web_sys::MessageEvent)>,
    _on_error: Closure<dyn FnMut(web_sys::ErrorEvent)>,
}

impl CalibrationRun {
    /// Starts `calibrate.js` and sends it `request` with `files` (name and bytes of each
    /// recording); `on_reply` gets every reply, the last one ([`CalibrationReply::Done`], with
    /// the model's ONNX bytes, or [`CalibrationReply::Failed`]) included, or the worker's
    /// failure to reply.
    ///
    /// Errors with the browser's message if the worker cannot start.
    pub fn start(
        request: &CalibrationRequest,
        files: &[(String, std::rc::Rc<Vec<u8>>)],
        mut on_reply: impl FnMut(Received) + 'static,
    ) -> Result<CalibrationRun, RunError> {
        let options = web_sys::WorkerOptions::new();
        options.set_type(web_sys::WorkerType::Module);
        let worker = web_sys::Worker::new_with_options("./calibrate.js", &options)
            .map_err(|error| RunError::NotStarted(super::js_message(&error)))?;
        let on_message = Closure::<dyn FnMut(web_sys::MessageEvent)>::new(
            move |event: web_sys::MessageEvent| {
                on_reply(read(&event.data()));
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
            .map_err(|_| RunError::RequestNotBuilt)?;
        worker
            .post_message_with_transfer(&message, &buffers)
            .map_err(|error| RunError::NotSent(super::js_message(&error)))?;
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
fn read(data: &JsValue) -> Received {
    let get = |key: &str| js_sys::Reflect::get(data, &key.into()).unwrap_or(JsValue::UNDEFINED);
    if let Some(crashed) = get("crashed").as_string() {
        return Err(RunError::Crashed(crashed));
    }
    let json = get("reply").as_string().ok_or(RunError::NoReply)?;
    let reply = CalibrationReply::from_json(&json)
        .map_err(|error| RunError::Unreadable(error.to_string()))?;
    let model = get("model")
        .dyn_into::<js_sys::Uint8Array>()
        .ok()
        .map(|bytes| bytes.to_vec());
    Ok((reply, model))
}
