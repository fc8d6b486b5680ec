//! Models exported by `torch.onnx.export` against onnxruntime's outputs on the same input
//! (`scripts/fixtures/pytorch_lstm.py` made `tests/data/`).

use handscope_model_runtime::{HandStateModel, ModelError, ModelMetadata};
use serde_json::Value;

use crate::support::difference::worst_difference;
use crate::support::json::floats;

const STATES: &[u8] = include_bytes!("data/lstm_states.onnx");
const PLAIN: &[u8] = include_bytes!("data/lstm_plain.onnx");

fn reference() -> Value {
    serde_json::from_str(include_str!("data/pytorch_reference.json")).unwrap()
}

fn model(bytes: &[u8]) -> HandStateModel {
    HandStateModel::from_bytes_with(bytes, ModelMetadata::identity(10, 50.0)).unwrap()
}

fn assert_close(got: &[f32], expected: &[f32], what: &str) {
    assert_eq!(got.len(), expected.len(), "{what}: length");
    let worst = worst_difference(got, expected);
    assert!(
        worst < 1e-5,
        "{what}: differs from onnxruntime by up to {worst}"
    );
}

#[test]
fn batch_with_states_reproduces_onnxruntime() {
    let reference = reference();
    let model = model(STATES);
    let state = model
        .state_from(&[floats(&reference["h0"]), floats(&reference["c0"])])
        .unwrap();
    let (estimates, after) = model
        .run_batch_from(&floats(&reference["x"]), &state)
        .unwrap();
    assert_close(
        estimates.as_flattened(),
        &floats(&reference["states"]["y"]),
        "y",
    );
    let values = after.values();
    assert_close(&values[0], &floats(&reference["states"]["hn"]), "hn");
    assert_close(&values[1], &floats(&reference["states"]["cn"]), "cn");
}

#[test]
fn streaming_equals_batch_and_reset_starts_over() {
    let reference = reference();
    let model = model(STATES);
    let x = floats(&reference["x"]);
    let state = model
        .state_from(&[floats(&reference["h0"]), floats(&reference["c0"])])
        .unwrap();
    let mut streamer = model.streamer_from(state).unwrap();
    let streamed: Vec<[f32; 2]> = x
        .chunks(10)
        .map(|frame| streamer.step(frame).unwrap())
        .collect();
    assert_close(
        streamed.as_flattened(),
        &floats(&reference["states"]["y"]),
        "streamed y",
    );
    assert_close(
        &streamer.state().values()[0],
        &floats(&reference["states"]["hn"]),
        "streamed hn",
    );

    streamer.reset();
    let from_zero = model.run_batch(&x).unwrap();
    let restarted: Vec<[f32; 2]> = x
        .chunks(10)
        .map(|frame| streamer.step(frame).unwrap())
        .collect();
    assert_close(
        restarted.as_flattened(),
        from_zero.as_flattened(),
        "after reset",
    );
}

#[test]
fn model_without_state_inputs_runs_in_batch_only() {
    let reference = reference();
    let model = model(PLAIN);
    let estimates = model.run_batch(&floats(&reference["x"])).unwrap();
    assert_close(
        estimates.as_flattened(),
        &floats(&reference["plain"]["y"]),
        "plain y",
    );
    assert!(matches!(model.streamer(), Err(ModelError::Stateless)));
}

#[test]
fn a_non_finite_frame_is_refused_and_the_state_kept() {
    let reference = reference();
    let model = model(STATES);
    let x = floats(&reference["x"]);
    let mut clean = model.streamer().unwrap();
    let mut dirty = model.streamer().unwrap();
    let mut bad = x[..10].to_vec();
    bad[3] = f32::NAN;
    for (frame_idx, frame) in x.chunks(10).enumerate().take(20) {
        if frame_idx == 5 {
            let error = dirty.step(&bad).unwrap_err().to_string();
            assert_eq!(error, "frame 5: feature \"x3\" is NaN, not a finite number");
        }
        assert_eq!(
            clean.step(frame).unwrap(),
            dirty.step(frame).unwrap(),
            "frame {frame_idx}"
        );
    }
}
