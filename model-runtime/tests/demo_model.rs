//! A model exported by our trainer (the bundled demo model, `scripts/make-demo.sh`) against
//! onnxruntime's estimates on the same frames (`scripts/fixtures/demo_model.py`), natively and in
//! headless Chromium: both runs must come within 1e-5 of the reference, in batch and streaming.
//! If the demo model is retrained, rerun the script.

use handscope_model_runtime::HandStateModel;
use serde_json::Value;

use crate::support::difference::worst_difference;
use crate::support::json::floats;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

const MODEL: &[u8] = include_bytes!("../../assets/demo/model.onnx");

fn reference() -> (Vec<f32>, Vec<f32>) {
    let json: Value = serde_json::from_str(include_str!("data/demo_reference.json")).unwrap();
    (floats(&json["raw"]), floats(&json["y"]))
}

#[test]
fn the_trainers_demo_model_matches_onnxruntime_in_batch_and_streaming() {
    let model = HandStateModel::from_bytes(MODEL).unwrap();
    assert_eq!(model.width(), 10);
    assert_eq!(model.metadata().features[0], "motor_position_rad");
    let (raw, expected) = reference();

    let batch = model.run_batch(&raw).unwrap();
    let worst = worst_difference(batch.as_flattened(), &expected);
    assert!(worst < 1e-5, "batch differs from onnxruntime by {worst}");

    let mut streamer = model.streamer().unwrap();
    let streamed: Vec<[f32; 2]> = raw
        .chunks(model.width())
        .map(|frame| streamer.step(frame).unwrap())
        .collect();
    let worst = worst_difference(streamed.as_flattened(), &expected);
    assert!(
        worst < 1e-5,
        "streaming differs from onnxruntime by {worst}"
    );
}
