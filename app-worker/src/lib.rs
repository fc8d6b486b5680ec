//! The app's Web Worker: loads a model file and runs it over recordings, and frame by frame over
//! a live session's frames, off the page's thread.
//!
//! Why a separate crate: the model runtime links tract, which is most of a megabyte of wasm and
//! a few hundred milliseconds of inference over a long recording. In a worker of its own it
//! neither grows the page's module nor freezes the page while it runs; the page posts the file's
//! bytes (transferred, not copied) and gets typed arrays back. `worker.js` beside this crate is
//! the worker's script; `scripts/build-app.sh` builds both into `dist/`. The messages are
//! [`handscope_domain::worker_protocol`]'s, which the page reads with the same types.
//!
//! The worker runs exactly what `handscope predict` runs ([`handscope_estimate`]) and
//! scores with the same function, so the page's R² and RMSE are the CLI's.

use std::cell::RefCell;

use handscope_domain::format::args;
use handscope_domain::format::csv::DirFile;
use handscope_domain::format::named::read_named;
use handscope_domain::live::FrameBuilder;
use handscope_domain::worker_protocol::{
    Reply, Request, ScoreTable, WeightsFile, frames_from_bytes, split_weights,
};
use handscope_estimate::{EstimateError, StreamingRun, estimate_with_progress, live_columns};
use handscope_locale::{Localize, Message};
use handscope_model_runtime::HandStateModel;
use wasm_bindgen::prelude::*;

thread_local! {
    /// The model the page loaded last; a worker serves one page.
    static MODEL: RefCell<Option<HandStateModel>> = const { RefCell::new(None) };
    /// The live session's run of that model, once the page started one.
    static LIVE: RefCell<Option<LiveRun>> = const { RefCell::new(None) };
}

/// A live run: where the model's features sit in a live frame, and the LSTM state so far.
struct LiveRun {
    columns: Vec<usize>,
    run: StreamingRun,
}

/// Answers one request from the page (`request`: a [`Request`] header; `bytes`: its file),
/// posting [`Reply::Progress`] headers through `progress` as it goes. A failure's message is a
/// [`Message`] the page words: this module holds no catalogue (and no Fluent), which keeps it
/// small.
///
/// Returns `{reply: <Reply JSON>}`, with `times` (`Float64Array`) and `estimates`
/// (`Float32Array`, `y_o, y_c` per frame) beside an [`Reply::Estimated`]. A failure is a
/// [`Reply::Failed`], never a thrown error; only a trap (a panic) throws, and `worker.js` reports it.
#[wasm_bindgen]
pub fn handle(request: &str, bytes: &[u8], progress: &js_sys::Function) -> js_sys::Object {
    let answer = match Request::from_json(request) {
        Ok(Request::LoadModel { weights }) => load_model(bytes, &weights),
        Ok(Request::Estimate { name }) => estimate(&name, bytes, progress),
        Ok(Request::LiveStart) => live_start().map(Answer::of),
        Ok(Request::LiveFrames { first_idx }) => live_frames(first_idx, bytes),
        Err(error) => Err(error.message()),
    };
    let answer = answer.unwrap_or_else(|message| Answer::of(Reply::Failed { message }));
    let message = js_sys::Object::new();
    set(&message, "reply", &answer.reply.to_json().into());
    if let Some(times) = answer.times {
        set(&message, "times", &times);
    }
    if let Some(estimates) = answer.estimates {
        set(&message, "estimates", &estimates);
    }
    if let Some(model) = answer.model {
        set(&message, "model", &model);
    }
    message
}

/// A reply and, for estimates, its typed arrays; for a model loaded with its weights files, the
/// self-contained model file (`Uint8Array`) for the page to keep.
struct Answer {
    reply: Reply,
    times: Option<JsValue>,
    estimates: Option<JsValue>,
    model: Option<JsValue>,
}

impl Answer {
    /// A reply without arrays.
    fn of(reply: Reply) -> Answer {
        Answer {
            reply,
            times: None,
            estimates: None,
            model: None,
        }
    }
}

/// Loads the ONNX model in `bytes` (followed by its `weights` files, if any) for the next
/// estimates and describes it in one line; a model given with weights files comes
/// back as one self-contained file beside the reply.
///
/// Errors with the model runtime's message (tract's causes as `{:#}` chains them)
/// when the file is not a usable hand-state model, or a weights file it needs was not given
/// (named).
fn load_model(bytes: &[u8], weights: &[WeightsFile]) -> Result<Answer, Message> {
    let (model_bytes, files) = split_weights(bytes, weights)
        .ok_or_else(|| Message::new("error-worker-files-not-whole"))?;
    let self_contained = if files.is_empty() {
        None
    } else {
        Some(HandStateModel::self_contained(model_bytes, &files).map_err(|error| error.message())?)
    };
    let bytes = self_contained.as_deref().unwrap_or(model_bytes);
    let model = HandStateModel::from_bytes(bytes).map_err(|error| error.message())?;
    let metadata = model.metadata();
    let summary = Message::with(
        if model.can_stream() {
            "error-worker-summary-streaming"
        } else {
            "error-worker-summary-batch"
        },
        &[
            ("count", args::count(metadata.features.len())),
            ("features", args::text(metadata.features.join(", "))),
            ("rate", args::float(metadata.frame_rate_hz)),
        ],
    );
    MODEL.with_borrow_mut(|slot| *slot = Some(model));
    LIVE.with_borrow_mut(|live| *live = None);
    let mut answer = Answer::of(Reply::ModelLoaded { summary });
    answer.model = self_contained.map(|bytes| js_sys::Uint8Array::from(bytes.as_slice()).into());
    Ok(answer)
}

/// Starts a live run of the loaded model, and says at which rate and from which streams the
/// page should build its frames.
///
/// Errors when no model is loaded, it cannot run one frame at a time, or a feature is not live.
fn live_start() -> Result<Reply, Message> {
    MODEL.with_borrow(|model| {
        let Some(model) = model else {
            return Err(Message::new("error-worker-no-model"));
        };
        if !model.can_stream() {
            return Err(Message::new("error-worker-not-live"));
        }
        let (needed, columns) = live_columns(model).map_err(|error| error.message())?;
        let run = StreamingRun::new(model);
        LIVE.with_borrow_mut(|live| *live = Some(LiveRun { columns, run }));
        Ok(Reply::LiveStarted {
            rate_hz: model.metadata().frame_rate_hz,
            needed,
        })
    })
}

/// Runs the live model over the frames in `bytes` (see [`Request::LiveFrames`]).
///
/// Errors when no live run was started (or a new model replaced it) or the model fails.
fn live_frames(first_idx: usize, bytes: &[u8]) -> Result<Answer, Message> {
    let values = frames_from_bytes(bytes);
    MODEL.with_borrow(|model| {
        LIVE.with_borrow_mut(|live| {
            let (Some(model), Some(live)) = (model, live) else {
                return Err(Message::new("error-worker-no-live-run"));
            };
            let raw: Vec<f32> = values
                .chunks_exact(FrameBuilder::WIDTH)
                .flat_map(|row| live.columns.iter().map(|&column| row[column]))
                .collect();
            let estimates = live
                .run
                .push(model, &raw, &mut |_| {})
                .map_err(|error| error.message())?;
            Ok(Answer {
                reply: Reply::LiveEstimated { first_idx },
                times: None,
                estimates: Some(js_sys::Float32Array::from(estimates.as_flattened()).into()),
                model: None,
            })
        })
    })
}

/// Runs the loaded model over the recording in `bytes` (its format from `name`), posting
/// progress headers through `progress`, and scores it with the CLI's function.
///
/// Errors when no model is loaded, the file is no recording, or the model cannot run on it.
fn estimate(name: &str, bytes: &[u8], progress: &js_sys::Function) -> Result<Answer, Message> {
    let imported = read_named(name, bytes).map_err(|error| error.message())?;
    MODEL.with_borrow(|model| {
        let Some(model) = model else {
            return Err(Message::new("error-worker-no-model"));
        };
        let mut report = |done: usize, total: usize| {
            let header = Reply::Progress { done, total }.to_json();
            progress.call1(&JsValue::NULL, &header.into()).ok();
        };
        let estimates = estimate_with_progress(model, &imported.recording, &mut report)
            .map_err(|error| estimate_message(name, &error))?;
        let segments = estimates
            .segment_scores(&imported.recording.segments)
            .into_iter()
            .map(|segment| segment.scores)
            .collect();
        let scores = ScoreTable::new(estimates.scores(), segments);
        let times = js_sys::Float64Array::from(estimates.times.as_slice());
        let values = js_sys::Float32Array::from(estimates.estimates.as_flattened());
        Ok(Answer {
            reply: Reply::Estimated { scores },
            times: Some(times.into()),
            estimates: Some(values.into()),
            model: None,
        })
    })
}

/// Sets `object[key] = value`; on an object this function made, that cannot fail.
fn set(object: &js_sys::Object, key: &str, value: &JsValue) {
    js_sys::Reflect::set(object, &key.into(), value).ok();
}

/// Why the model could not run; for a folder of CSV files, a missing stream names its file.
fn estimate_message(name: &str, error: &EstimateError) -> Message {
    let why = error.message();
    match error {
        EstimateError::MissingStream { kind, .. } if name.ends_with('/') => Message::with(
            "error-worker-folder-lacks-file",
            &[
                ("error", why.into()),
                ("folder", args::text(name)),
                ("file", args::text(DirFile::Stream(*kind))),
            ],
        ),
        _ => why,
    }
}
