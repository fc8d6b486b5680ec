//! The fused LSTM operator against tract's own step-by-step lowering, on every model we ship or
//! import: the same estimates and final states over a recording, to 1e-5. (Streaming runs one
//! frame per call, where both use tract's cell: `lstm::tests` checks that.)

use handscope_model_runtime::{HandStateModel, LstmKernel, ModelMetadata};

use crate::support::difference::worst_difference;

/// `(name, file, metadata given by the caller for files without ours)`.
fn models() -> Vec<(&'static str, &'static [u8], Option<ModelMetadata>)> {
    vec![
        (
            "PyTorch with states",
            include_bytes!("data/lstm_states.onnx"),
            Some(ModelMetadata::identity(10, 50.0)),
        ),
        (
            "PyTorch without states",
            include_bytes!("data/lstm_plain.onnx"),
            Some(ModelMetadata::identity(10, 50.0)),
        ),
        (
            "the demo model",
            include_bytes!("../../assets/demo/model.onnx"),
            None,
        ),
    ]
}

/// Frames that move through the features' range, with a burst far outside it.
fn frames(model: &HandStateModel, n_frames: usize) -> Vec<f32> {
    let width = model.width();
    (0..n_frames * width)
        .map(|idx| {
            let (frame, feature) = (idx / width, idx % width);
            let mean = model.metadata().feature_mean[feature] as f32;
            let std = model.metadata().feature_std[feature] as f32;
            let burst = if (200..220).contains(&frame) {
                6.0
            } else {
                1.0
            };
            mean + std * burst * ((frame as f32) * 0.05 + feature as f32).sin()
        })
        .collect()
}

#[test]
fn fused_lstm_gives_tracts_numbers_in_batch() {
    for (name, bytes, metadata) in models() {
        let fused =
            HandStateModel::from_bytes_using(bytes, metadata.clone(), LstmKernel::Fused).unwrap();
        let tract = HandStateModel::from_bytes_using(bytes, metadata, LstmKernel::Tract).unwrap();
        let frames = frames(&fused, 1_000);
        let (ours, our_state) = fused.run_batch_from(&frames, &fused.zero_state()).unwrap();
        let (theirs, their_state) = tract.run_batch_from(&frames, &tract.zero_state()).unwrap();
        let worst = worst_difference(ours.as_flattened(), theirs.as_flattened());
        assert!(worst < 1e-5, "{name}: estimates differ by up to {worst:e}");
        for (ours, theirs) in our_state.values().iter().zip(&their_state.values()) {
            let worst = worst_difference(ours, theirs);
            assert!(
                worst < 1e-5,
                "{name}: final state differs by up to {worst:e}"
            );
        }
    }
}
