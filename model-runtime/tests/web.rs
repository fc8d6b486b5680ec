//! The PyTorch fixtures in headless Chromium: the same numbers as onnxruntime, to 1e-5, from the
//! runtime compiled to wasm32 (`make test` runs it; see the README for the command).

use handscope_model_runtime::{HandStateModel, ModelMetadata};
use serde_json::Value;
use wasm_bindgen_test::*;

use crate::support::difference::worst_difference;
use crate::support::json::floats;
use crate::support::streaming::streamed;

fn reference() -> Value {
    serde_json::from_str(include_str!("data/pytorch_reference.json")).unwrap()
}

#[wasm_bindgen_test]
fn pytorch_lstm_with_states_matches_onnxruntime_in_batch_and_streaming() {
    let reference = reference();
    let bytes = include_bytes!("data/lstm_states.onnx");
    let model = HandStateModel::from_bytes_with(bytes, ModelMetadata::identity(10, 50.0)).unwrap();
    let state = model
        .state_from(&[floats(&reference["h0"]), floats(&reference["c0"])])
        .unwrap();
    let x = floats(&reference["x"]);
    let expected = floats(&reference["states"]["y"]);

    let (batch, after) = model.run_batch_from(&x, &state).unwrap();
    assert!(worst_difference(batch.as_flattened(), &expected) < 1e-5);
    assert!(worst_difference(&after.values()[1], &floats(&reference["states"]["cn"])) < 1e-5);

    assert!(worst_difference(&streamed(&model, state, &x), &expected) < 1e-5);
}

#[wasm_bindgen_test]
fn pytorch_lstm_without_states_matches_onnxruntime() {
    let reference = reference();
    let bytes = include_bytes!("data/lstm_plain.onnx");
    let model = HandStateModel::from_bytes_with(bytes, ModelMetadata::identity(10, 50.0)).unwrap();
    let batch = model.run_batch(&floats(&reference["x"])).unwrap();
    assert!(worst_difference(batch.as_flattened(), &floats(&reference["plain"]["y"])) < 1e-5);
}

#[wasm_bindgen_test]
fn garbage_is_an_error_not_a_panic() {
    let error = HandStateModel::from_bytes(b"\x08\x07garbage")
        .unwrap_err()
        .to_string();
    assert!(error.starts_with("not"), "{error}");
}
