//! The model worker (`app-worker`): one Web Worker per page, spoken to by messages.
//!
//! File bytes go to the worker in a fresh `ArrayBuffer` that is transferred, not copied, and the
//! estimates come back as transferred typed arrays, so a one-hour recording crosses once each way.

use std::cell::{Cell, RefCell};
use std::collections::BTreeMap;
use std::rc::Rc;

use handscope_domain::format::args;
use handscope_domain::stream::StreamKind;
use handscope_domain::worker_protocol::{self as protocol, Request};
use handscope_locale::{Localize, Message};
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

use crate::library::Estimated;

/// What the worker answered one request, with its arrays read back.
#[derive(Debug)]
pub enum Reply {
    /// Frames done so far of the total.
    Progress {
        /// Frames estimated.
        done: usize,
        /// Frames in the recording.
        total: usize,
    },
    /// The model loaded.
    Model {
        /// The worker's one-line description.
        summary: Message,
        /// For a model sent with its weights files, the one self-contained file to keep instead.
        self_contained: Option<Vec<u8>>,
    },
    /// The estimates over the recording and their scores.
    Estimates(Estimated),
    /// A live run started: build frames at `rate_hz` once the `needed` streams have samples.
    LiveStarted {
        /// The model's frame rate.
        rate_hz: f64,
        /// The streams its features come from.
        needed: Vec<StreamKind>,
    },
    /// The estimates of live frames from `first_idx` on.
    LiveEstimates {
        /// The first frame's index, as sent.
        first_idx: usize,
        /// `[y_o, y_c]` per frame, NaN for a frame with a gap.
        values: Vec<[f32; 2]>,
    },
    /// The request failed; the message says why (worded where it is shown).
    Error(Message),
}

type Handler = Box<dyn FnMut(Reply)>;

/// How long a new worker may take to load its module before it is replaced by another.
const START_TIMEOUT_MS: i32 = 5_000;
/// Workers started in a row that never loaded, before the page says the worker cannot start.
const START_ATTEMPTS: u32 = 6;

/// The running worker and the handlers of requests still open.
///
/// A Rust panic inside the worker ends as a WebAssembly trap (wasm32 does not unwind), after
/// which that instance cannot be trusted; `worker.js` then reports the request as crashed and
/// closes. The crashed request gets an error saying so, any other open request an error too, and
/// a fresh worker takes over with the last model that loaded, so the page keeps working.
#[derive(Clone)]
pub struct ModelWorker {
    inner: Rc<Inner>,
}

struct Inner {
    worker: RefCell<web_sys::Worker>,
    on_message: Closure<dyn FnMut(web_sys::MessageEvent)>,
    /// Whether the current worker said it has loaded its module (`{started}` from worker.js).
    started: Cell<bool>,
    /// Workers started in a row that have not said so yet.
    attempts: Cell<u32>,
    /// Messages and their transferred buffers, held until the worker has started: a worker that
    /// never starts is replaced, and they go to the next one.
    held: RefCell<Vec<(js_sys::Object, js_sys::Array)>>,
    /// This, for the start watch of each replacement worker.
    this: std::rc::Weak<Inner>,
    next_id: Cell<u32>,
    handlers: RefCell<BTreeMap<u32, Handler>>,
    /// The bytes of the last model the worker loaded, given again to a restarted worker.
    last_model: RefCell<Option<Rc<Vec<u8>>>>,
    /// Why no worker runs, once a restart could not start one: every request then gets it.
    dead: RefCell<Option<Dead>>,
}

/// Why no model worker runs any more.
#[derive(Clone, Debug)]
enum Dead {
    /// [`START_ATTEMPTS`] workers in a row never loaded `worker.js`.
    NeverStarted,
    /// The browser refused a new worker.
    Refused(WorkerError),
}

impl Localize for Dead {
    fn message(&self) -> Message {
        match self {
            Dead::NeverStarted => Message::with(
                "error-page-worker-never-started",
                &[("attempts", args::int(START_ATTEMPTS))],
            ),
            Dead::Refused(error) => error.message(),
        }
    }
}

impl ModelWorker {
    /// Starts `worker.js` from the app's origin as a module worker.
    ///
    /// Errors with the browser's message if workers are unavailable.
    pub fn start() -> Result<ModelWorker, WorkerError> {
        let worker = spawn()?;
        let inner = Rc::new_cyclic(|weak: &std::rc::Weak<Inner>| {
            let this = weak.clone();
            let weak = weak.clone();
            let on_message = Closure::<dyn FnMut(web_sys::MessageEvent)>::new(
                move |event: web_sys::MessageEvent| {
                    if let Some(inner) = weak.upgrade() {
                        inner.receive(&event.data());
                    }
                },
            );
            Inner {
                worker: RefCell::new(worker),
                on_message,
                started: Cell::new(false),
                attempts: Cell::new(1),
                held: RefCell::default(),
                this,
                next_id: Cell::new(0),
                handlers: RefCell::default(),
                last_model: RefCell::default(),
                dead: RefCell::default(),
            }
        });
        inner
            .worker
            .borrow()
            .set_onmessage(Some(inner.on_message.as_ref().unchecked_ref()));
        watch_start(&inner);
        Ok(ModelWorker { inner })
    }

    /// Loads a model in the worker, with the files that hold weights it keeps outside itself
    /// (none for a self-contained file); `on_reply` gets `Model` or `Error`.
    pub fn load_model(
        &self,
        bytes: &[u8],
        weights: &[(String, Vec<u8>)],
        mut on_reply: impl FnMut(Reply) + 'static,
    ) {
        let (sent, files) = protocol::weights_to_bytes(bytes, weights);
        let kept = Rc::new(bytes.to_vec());
        let inner = Rc::downgrade(&self.inner);
        let remember = move |reply: Reply| {
            if let (Reply::Model { self_contained, .. }, Some(inner)) = (&reply, inner.upgrade()) {
                // What a restarted worker gets again: one file, whatever came with it.
                let model = self_contained
                    .as_ref()
                    .map_or_else(|| Rc::clone(&kept), |bytes| Rc::new(bytes.clone()));
                *inner.last_model.borrow_mut() = Some(model);
            }
            on_reply(reply);
        };
        let request = Request::LoadModel { weights: files };
        self.inner.post(request, &sent, Box::new(remember));
    }

    /// Runs the loaded model over the recording file `name`; `on_reply` gets any number of
    /// `Progress`, then `Estimates` or `Error`.
    pub fn estimate(&self, name: &str, bytes: &[u8], on_reply: impl FnMut(Reply) + 'static) {
        let request = Request::Estimate {
            name: name.to_owned(),
        };
        self.inner.post(request, bytes, Box::new(on_reply));
    }

    /// Starts a live run of the loaded model; `on_reply` gets `LiveStarted` or `Error`.
    pub fn live_start(&self, on_reply: impl FnMut(Reply) + 'static) {
        self.inner.post(Request::LiveStart, &[], Box::new(on_reply));
    }

    /// Runs the live model over frames from `first_idx` (`FrameBuilder::WIDTH` values each);
    /// `on_reply` gets `LiveEstimates` or `Error`.
    pub fn live_frames(
        &self,
        first_idx: usize,
        values: &[f32],
        on_reply: impl FnMut(Reply) + 'static,
    ) {
        let request = Request::LiveFrames { first_idx };
        self.inner.post(
            request,
            &protocol::frames_to_bytes(values),
            Box::new(on_reply),
        );
    }
}

/// Why the model worker could not start: the browser refused the module worker. Its `Display`
/// is English; [`Localize::localize`] says it in the page's language (the browser's own words
/// stay as they are).
#[derive(Clone, Debug, thiserror::Error)]
pub struct WorkerError(String);

impl Localize for WorkerError {
    fn message(&self) -> Message {
        Message::with(
            "error-page-worker-refused",
            &[("reason", args::text(&self.0))],
        )
    }
}

handscope_locale::english_display!(WorkerError);

fn spawn() -> Result<web_sys::Worker, WorkerError> {
    let options = web_sys::WorkerOptions::new();
    options.set_type(web_sys::WorkerType::Module);
    web_sys::Worker::new_with_options("./worker.js", &options)
        .map_err(|error| WorkerError(format!("{error:?}")))
}

/// The worker ends with the last handle to it (when the session ends, everything is deleted).
impl Drop for Inner {
    fn drop(&mut self) {
        self.worker.borrow().terminate();
    }
}

/// Replaces the current worker if it has not started within [`START_TIMEOUT_MS`], up to
/// [`START_ATTEMPTS`] workers; then every request gets an error saying so. (A module worker can
/// hang before its first line, with no error event: seen when one is created while the page
/// is still settling after loading.)
fn watch_start(inner: &Rc<Inner>) {
    let weak = Rc::downgrade(inner);
    let check = Closure::once_into_js(move || {
        let Some(inner) = weak.upgrade() else { return };
        if inner.started.get() {
            return;
        }
        if inner.attempts.get() >= START_ATTEMPTS {
            let dead = Dead::NeverStarted;
            let message = dead.message();
            *inner.dead.borrow_mut() = Some(dead);
            let open = std::mem::take(&mut *inner.handlers.borrow_mut());
            for mut handler in open.into_values() {
                handler(Reply::Error(message.clone()));
            }
            inner.held.borrow_mut().clear();
            return;
        }
        inner.attempts.set(inner.attempts.get() + 1);
        inner.replace_worker().ok();
    });
    if let Some(window) = web_sys::window() {
        window
            .set_timeout_with_callback_and_timeout_and_arguments_0(
                check.unchecked_ref(),
                START_TIMEOUT_MS,
            )
            .ok();
    }
}

impl Inner {
    fn receive(&self, data: &JsValue) {
        if get(data, "started").is_truthy() {
            self.started.set(true);
            self.attempts.set(0);
            for (message, transfer) in std::mem::take(&mut *self.held.borrow_mut()) {
                self.worker
                    .borrow()
                    .post_message_with_transfer(&message, &transfer)
                    .ok();
            }
            return;
        }
        let Some(id) = get(data, "id").as_f64() else {
            return;
        };
        let id = id as u32;
        let crashed = get(data, "crashed").as_string();
        let reply = match &crashed {
            // worker.js's message (the trap's, English) stays as it is.
            Some(message) => Reply::Error(Message::with(
                "error-page-worker-crashed",
                &[("reason", args::text(message))],
            )),
            None => reply_of(data),
        };
        let last = !matches!(reply, Reply::Progress { .. });
        let handler = self.handlers.borrow_mut().remove(&id);
        if let Some(mut handler) = handler {
            handler(reply);
            if !last {
                self.handlers.borrow_mut().insert(id, handler);
            }
        }
        if crashed.is_some() {
            self.restart();
        }
    }

    /// Replaces the crashed worker with a fresh one holding the last model that loaded.
    fn restart(&self) {
        let open: Vec<Handler> = std::mem::take(&mut *self.handlers.borrow_mut())
            .into_values()
            .collect();
        for mut handler in open {
            handler(Reply::Error(Message::new("error-page-worker-restarted")));
        }
        if self.replace_worker().is_err() {
            return;
        }
        let last_model = self.last_model.borrow().clone();
        if let Some(bytes) = last_model {
            let request = Request::LoadModel { weights: vec![] };
            self.post(request, &bytes, Box::new(|_| {}));
        }
    }

    /// Starts a fresh worker in place of the current one, which ends; messages held for the old
    /// one go to it once it has started.
    ///
    /// Errors when the browser refuses a worker: every request is then answered with why.
    fn replace_worker(&self) -> Result<(), ()> {
        let worker = match spawn() {
            Ok(worker) => worker,
            Err(error) => {
                *self.dead.borrow_mut() = Some(Dead::Refused(error));
                return Err(());
            }
        };
        worker.set_onmessage(Some(self.on_message.as_ref().unchecked_ref()));
        self.started.set(false);
        self.worker.replace(worker).terminate();
        if let Some(this) = self.this.upgrade() {
            watch_start(&this);
        }
        Ok(())
    }

    /// Sends `request`, its bytes transferred.
    fn post(&self, request: Request, bytes: &[u8], mut handler: Handler) {
        if let Some(dead) = self.dead.borrow().clone() {
            return handler(Reply::Error(dead.message()));
        }
        let id = self.next_id.get();
        self.next_id.set(id + 1);
        let buffer = js_sys::Uint8Array::from(bytes).buffer();
        let message = js_sys::Object::new();
        let set = |key: &str, value: &JsValue| js_sys::Reflect::set(&message, &key.into(), value);
        let built = set("id", &JsValue::from(id))
            .and_then(|_| set("request", &JsValue::from_str(&request.to_json())))
            .and_then(|_| set("bytes", &buffer));
        let transfer = js_sys::Array::of1(&buffer);
        let posted = built.and_then(|_| {
            if self.started.get() {
                self.worker
                    .borrow()
                    .post_message_with_transfer(&message, &transfer)
            } else {
                self.held.borrow_mut().push((message, transfer));
                Ok(())
            }
        });
        match posted {
            Ok(()) => {
                self.handlers.borrow_mut().insert(id, handler);
            }
            Err(error) => handler(Reply::Error(Message::with(
                "error-page-worker-unreachable",
                &[("reason", args::debug(&error))],
            ))),
        }
    }
}

fn get(object: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(object, &key.into()).unwrap_or(JsValue::UNDEFINED)
}

/// The reply in a message from the worker (`{reply, times?, estimates?, model?}`, see
/// [`handscope_domain::worker_protocol`]); one that cannot be read is an error saying so.
fn reply_of(data: &JsValue) -> Reply {
    let header = get(data, "reply").as_string().unwrap_or_default();
    match protocol::Reply::from_json(&header) {
        Ok(protocol::Reply::Progress { done, total }) => Reply::Progress { done, total },
        Ok(protocol::Reply::ModelLoaded { summary }) => {
            let model = get(data, "model");
            Reply::Model {
                summary,
                self_contained: (!model.is_undefined())
                    .then(|| js_sys::Uint8Array::new(&model).to_vec()),
            }
        }
        Ok(protocol::Reply::Estimated { scores }) => Reply::Estimates(Estimated {
            times: js_sys::Float64Array::new(&get(data, "times")).to_vec(),
            values: protocol::estimate_pairs(
                &js_sys::Float32Array::new(&get(data, "estimates")).to_vec(),
            ),
            scores,
        }),
        Ok(protocol::Reply::LiveStarted { rate_hz, needed }) => {
            Reply::LiveStarted { rate_hz, needed }
        }
        Ok(protocol::Reply::LiveEstimated { first_idx }) => Reply::LiveEstimates {
            first_idx,
            values: protocol::estimate_pairs(
                &js_sys::Float32Array::new(&get(data, "estimates")).to_vec(),
            ),
        },
        Ok(protocol::Reply::Failed { message }) => Reply::Error(message),
        Err(error) => Reply::Error(error.message()),
    }
}
