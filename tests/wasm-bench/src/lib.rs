//! The model runtime timed inside a browser page, beside onnxruntime-web in the same page
//! (`tests/bench/bench.html`, driven by `cargo bench -p handscope-e2e`), and the LSTM's training
//! timed in wasm32 (`bench_lstm_training`, run in Node by `cargo bench -p handscope-trainer`).

// The native training benchmark's data and network, so that both train the same.
#[path = "../../../trainer/benches/shared/simulated_user.rs"]
mod simulated_user;

use handscope_model_runtime::{HandStateModel, LstmKernel, ModelMetadata};
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
extern "C" {
    /// `performance.now()` of whatever global scope runs the module: page, worker or Node.
    #[wasm_bindgen(js_namespace = performance, js_name = now)]
    fn performance_now() -> f64;
}

/// Trains the paper's LSTM on one simulated user's 6 training sequences to early stop, exactly as
/// the native benchmark does (`trainer/benches/shared/simulated_user.rs`). Returns JSON: `epochs`,
/// `secs` (training only, data set-up excluded), `best_val`, `test_mse`, and `val_loss` after
/// each epoch.
#[wasm_bindgen]
pub fn bench_lstm_training() -> Result<String, JsError> {
    let error = |e: Box<dyn std::error::Error>| JsError::new(&format!("{e:#}"));
    let (train, test) = simulated_user::simulated_user().map_err(error)?;
    let (config, plan, initial) = simulated_user::paper_lstm(&train).map_err(error)?;
    let started = performance_now();
    let (lstm, report) = initial.train(&config, &plan, &mut |_| {});
    let secs = (performance_now() - started) / 1e3;
    let val_loss: Vec<String> = report.val_loss.iter().map(f64::to_string).collect();
    Ok(format!(
        r#"{{"epochs":{},"secs":{secs},"best_val":{},"test_mse":{},"val_loss":[{}]}}"#,
        report.val_loss.len(),
        report.best_val_loss(),
        lstm.loss(&test),
        val_loss.join(",")
    ))
}

/// Loads `model` (an LSTM with h/c state inputs taking `n_features` features) with its LSTM nodes
/// run by our fused operator (`fused`) or by tract's own lowering, then times `n_frames`
/// streaming steps and one batch run over `n_frames` frames of the same input the page gives
/// onnxruntime-web (`sin(0.37 · i)`). Returns JSON: `load_ms`, `frame_us`, `batch_ms`.
#[wasm_bindgen]
pub fn bench_tract(
    model: &[u8],
    n_features: usize,
    n_frames: usize,
    fused: bool,
) -> Result<String, JsError> {
    let kernel = if fused {
        LstmKernel::Fused
    } else {
        LstmKernel::Tract
    };
    let clock = web_sys::window()
        .and_then(|window| window.performance())
        .ok_or_else(|| JsError::new("no performance clock"))?;
    let started = clock.now();
    let metadata = ModelMetadata::identity(n_features, 50.0);
    let model = HandStateModel::from_bytes_using(model, Some(metadata), kernel)?;
    let load_ms = clock.now() - started;
    let frames: Vec<f32> = (0..n_frames * n_features)
        .map(|idx| (idx as f32 * 0.37).sin())
        .collect();

    let mut streamer = model.streamer()?;
    for frame in frames.chunks(n_features).take(200) {
        streamer.step(frame)?;
    }
    streamer.reset();
    let started = clock.now();
    for frame in frames.chunks(n_features) {
        streamer.step(frame)?;
    }
    let frame_us = (clock.now() - started) * 1e3 / n_frames as f64;

    model.run_batch(&frames)?;
    let started = clock.now();
    let runs = 3;
    for _ in 0..runs {
        model.run_batch(&frames)?;
    }
    let batch_ms = (clock.now() - started) / f64::from(runs);
    Ok(format!(
        r#"{{"load_ms":{load_ms},"frame_us":{frame_us},"batch_ms":{batch_ms}}}"#
    ))
}
