//! The model worker (`app-worker`): one Web Worker per page, spoken to by messages.
//!
//! File bytes go to the worker in a fresh `ArrayBuffer` that is transferred, not copied, and the
//! estimates come back as transferred typed arrays, so a one-hour recording crosses once each way.

use std::cell::{Cell, RefCell};
use std::collections::BTreeMap;
use std::rc::Rc;

use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// What the worker answers.
#[derive(Debug)]
pub enum Reply {
    /// Frames done so far of the total.
    Progress {
        /// Frames estimated.
        done: usize,
        /// Frames in the recording.
        total: usize,
    },
    /// The model loaded; the worker's one-line description.
    Model(String),
    /// The estimates: frame times, `y_o, y_c` interleaved, and the flat scores.
    Estimates {
        /// Frame times.
        times: Vec<f64>,
        /// `y_o, y_c` per frame.
        values: Vec<f32>,
        /// `r2_o, rmse_o, r2_c, rmse_c`, whole then per segment.
        scores: Vec<f64>,
    },
    /// The request failed; the message says why.
    Error(String),
}

type Handler = Box<dyn FnMut(Reply)>;

/// The running worker and the handlers of requests still open.
#[derive(Clone)]
pub struct ModelWorker {
    worker: web_sys::Worker,
    next_id: Rc<Cell<u32>>,
    handlers: Rc<RefCell<BTreeMap<u32, Handler>>>,
}

impl ModelWorker {
    /// Starts `worker.js` from the app's origin as a module worker.
    ///
    /// Errors with the browser's message if workers are unavailable.
    pub fn start() -> Result<ModelWorker, String> {
        let options = web_sys::WorkerOptions::new();
        options.set_type(web_sys::WorkerType::Module);
        let worker = web_sys::Worker::new_with_options("./worker.js", &options)
            .map_err(|error| format!("the model worker did not start: {error:?}"))?;
        let handlers: Rc<RefCell<BTreeMap<u32, Handler>>> = Rc::default();
        let on_message = {
            let handlers = Rc::clone(&handlers);
            Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |event: web_sys::MessageEvent| {
                let data = event.data();
                let Some(id) = get(&data, "id").as_f64() else {
                    return;
                };
                let id = id as u32;
                let reply = reply_of(&data);
                let last = !matches!(reply, Reply::Progress { .. });
                let handler = handlers.borrow_mut().remove(&id);
                if let Some(mut handler) = handler {
                    handler(reply);
                    if !last {
                        handlers.borrow_mut().insert(id, handler);
                    }
                }
            })
        };
        worker.set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        // The worker lives as long as the page, and so does its message handler.
        on_message.forget();
        Ok(ModelWorker {
            worker,
            next_id: Rc::new(Cell::new(0)),
            handlers,
        })
    }

    /// Loads a model in the worker; `on_reply` gets `Model` or `Error`.
    pub fn load_model(&self, bytes: &[u8], on_reply: impl FnMut(Reply) + 'static) {
        self.post("model", None, bytes, Box::new(on_reply));
    }

    /// Runs the loaded model over the recording file `name`; `on_reply` gets any number of
    /// `Progress`, then `Estimates` or `Error`.
    pub fn estimate(&self, name: &str, bytes: &[u8], on_reply: impl FnMut(Reply) + 'static) {
        self.post("estimate", Some(name), bytes, Box::new(on_reply));
    }

    fn post(&self, kind: &str, name: Option<&str>, bytes: &[u8], mut handler: Handler) {
        let id = self.next_id.get();
        self.next_id.set(id + 1);
        let buffer = js_sys::Uint8Array::from(bytes).buffer();
        let message = js_sys::Object::new();
        let set = |key: &str, value: &JsValue| js_sys::Reflect::set(&message, &key.into(), value);
        let built = set("id", &JsValue::from(id))
            .and_then(|_| set("kind", &JsValue::from_str(kind)))
            .and_then(|_| set("bytes", &buffer))
            .and_then(|_| set("name", &name.map_or(JsValue::UNDEFINED, JsValue::from_str)));
        let transfer = js_sys::Array::of1(&buffer);
        let posted =
            built.and_then(|_| self.worker.post_message_with_transfer(&message, &transfer));
        match posted {
            Ok(()) => {
                self.handlers.borrow_mut().insert(id, handler);
            }
            Err(error) => handler(Reply::Error(format!(
                "could not reach the model worker: {error:?}"
            ))),
        }
    }
}

fn get(object: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(object, &key.into()).unwrap_or(JsValue::UNDEFINED)
}

fn reply_of(data: &JsValue) -> Reply {
    let number = |key| get(data, key).as_f64().unwrap_or(0.0) as usize;
    match get(data, "kind").as_string().as_deref() {
        Some("progress") => Reply::Progress {
            done: number("done"),
            total: number("total"),
        },
        Some("model") => Reply::Model(get(data, "summary").as_string().unwrap_or_default()),
        Some("estimates") => Reply::Estimates {
            times: js_sys::Float64Array::new(&get(data, "times")).to_vec(),
            values: js_sys::Float32Array::new(&get(data, "estimates")).to_vec(),
            scores: js_sys::Float64Array::new(&get(data, "scores")).to_vec(),
        },
        _ => Reply::Error(
            get(data, "message")
                .as_string()
                .unwrap_or_else(|| "the model worker failed".to_owned()),
        ),
    }
}
