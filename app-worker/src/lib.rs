//! The app's Web Worker: loads a model file and runs it over recordings, off the page's thread.
//!
//! Why a separate crate: the model runtime links tract, which is most of a megabyte of wasm and
//! a few hundred milliseconds of inference over a long recording. In a worker of its own it
//! neither grows the page's module nor freezes the page while it runs; the page posts the file's
//! bytes (transferred, not copied) and gets typed arrays back. `worker.js` beside this crate is
//! the worker's script; `scripts/build-app.sh` builds both into `dist/`.
//!
//! The worker runs exactly what `handscope predict` runs ([`handscope_trainer::estimate`]) and
//! scores with the same function, so the page's R² and RMSE are the CLI's.

use std::cell::RefCell;

use handscope_domain::format::Imported;
use handscope_domain::format::csv::DirFile;
use handscope_domain::format::native::{Limits, read_recording};
use handscope_domain::format::xdf::{XdfMapping, read_xdf};
use handscope_domain::metrics::Scores;
use handscope_model_runtime::HandStateModel;
use handscope_trainer::estimate::{EstimateError, estimate_with_progress};
use wasm_bindgen::prelude::*;

thread_local! {
    /// The model the page loaded last; a worker serves one page.
    static MODEL: RefCell<Option<HandStateModel>> = const { RefCell::new(None) };
}

/// Loads the ONNX model in `bytes` for the next estimates and describes it in one line.
///
/// Errors with the model runtime's message when the file is not a usable hand-state model.
#[wasm_bindgen]
pub fn load_model(bytes: &[u8]) -> Result<String, JsError> {
    let model =
        HandStateModel::from_bytes(bytes).map_err(|error| JsError::new(&format!("{error:#}")))?;
    let metadata = model.metadata();
    let summary = format!(
        "{} features ({}), {} Hz, {}",
        metadata.features.len(),
        metadata.features.join(", "),
        metadata.frame_rate_hz,
        if model.can_stream() {
            "streaming"
        } else {
            "batch only"
        }
    );
    MODEL.with_borrow_mut(|slot| *slot = Some(model));
    Ok(summary)
}

/// Runs the loaded model over the recording in `bytes` (its format from `name`'s extension),
/// calling `progress(frames_done, n_frames)` as it goes.
///
/// Returns `{times: Float64Array, estimates: Float32Array (y_o, y_c per frame), scores:
/// Float64Array}`, where `scores` holds `r2_o, rmse_o, r2_c, rmse_c` for the whole recording and
/// then for each modality segment in the recording's order, NaN where a target has no ground
/// truth. Errors when no model is loaded, the file is no recording, or the model cannot run on it.
#[wasm_bindgen]
pub fn estimate(
    name: &str,
    bytes: &[u8],
    progress: &js_sys::Function,
) -> Result<js_sys::Object, JsError> {
    let imported = read(name, bytes).map_err(|message| JsError::new(&message))?;
    MODEL.with_borrow(|model| {
        let Some(model) = model else {
            return Err(JsError::new("no model is loaded"));
        };
        let mut report = |done: usize, total: usize| {
            progress
                .call2(
                    &JsValue::NULL,
                    &JsValue::from(done as f64),
                    &JsValue::from(total as f64),
                )
                .ok();
        };
        let estimates = estimate_with_progress(model, &imported.recording, &mut report)
            .map_err(|error| JsError::new(&estimate_message(name, &error)))?;
        let mut scores = Vec::new();
        push_scores(&mut scores, estimates.scores());
        for segment in estimates.segment_scores(&imported.recording.segments) {
            push_scores(&mut scores, segment.scores);
        }
        let result = js_sys::Object::new();
        let set = |key: &str, value: JsValue| {
            js_sys::Reflect::set(&result, &key.into(), &value).map(|_| ())
        };
        set(
            "times",
            js_sys::Float64Array::from(estimates.times.as_slice()).into(),
        )
        .and_then(|()| {
            set(
                "estimates",
                js_sys::Float32Array::from(estimates.estimates.as_flattened()).into(),
            )
        })
        .and_then(|()| {
            set(
                "scores",
                js_sys::Float64Array::from(scores.as_slice()).into(),
            )
        })
        .map_err(|_| JsError::new("could not build the result object"))?;
        Ok(result)
    })
}

fn push_scores(out: &mut Vec<f64>, scores: [Option<Scores>; 2]) {
    for target in scores {
        let (r2, rmse) = target.map_or((f64::NAN, f64::NAN), |s| (s.r2, s.rmse));
        out.extend([r2, rmse]);
    }
}

/// Why the model could not run; for a folder of CSV files, a missing stream names its file.
fn estimate_message(name: &str, error: &EstimateError) -> String {
    match error {
        EstimateError::MissingStream { kind, .. } if name.ends_with('/') => {
            format!("{error:#}: {name} has no {}", DirFile::Stream(*kind))
        }
        _ => format!("{error:#}"),
    }
}

/// Reads a recording by its file name's extension, as the page does; a name ending in `/` is a
/// folder of per-stream CSV files, which the page hands over in the project's format.
fn read(name: &str, bytes: &[u8]) -> Result<Imported, String> {
    let extension = if name.ends_with('/') {
        Some("hsrec".to_owned())
    } else {
        name.rsplit_once('.')
            .map(|(_, ext)| ext.to_ascii_lowercase())
    };
    match extension.as_deref() {
        Some("hsrec") => read_recording(bytes, &Limits::default()).map_err(|e| format!("{e:#}")),
        Some("xdf") => read_xdf(bytes, &XdfMapping::default()).map_err(|e| format!("{e:#}")),
        Some("csv") => {
            handscope_domain::format::csv::read_long_csv(bytes).map_err(|e| format!("{e:#}"))
        }
        _ => Err("not a recording: expected .hsrec, .xdf or .csv".to_owned()),
    }
}
