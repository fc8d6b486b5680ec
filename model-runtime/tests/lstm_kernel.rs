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

/// The fused operator over the shapes users train and export (1 or 2 layers, any width and
/// hidden size, short and long recordings) and both ways of starting: from zero, and from a
/// given state (the optional initial-state inputs), as tract tests its own operators.
#[cfg(not(target_arch = "wasm32"))]
mod shapes {
    use handscope_model_runtime::{
        Architecture, ExportInfo, HandStateModel, LstmKernel, ModelMetadata, export_onnx,
    };
    use proptest::prelude::*;

    use crate::support::difference::worst_difference;
    use crate::support::lcg::{Lcg, dense, lstm_layer};

    fn lstm(rng: &mut Lcg, n_in: usize, hidden: usize, n_layers: usize) -> Vec<u8> {
        let layers = (0..n_layers)
            .map(|idx| lstm_layer(rng, if idx == 0 { n_in } else { hidden }, hidden))
            .collect();
        let head = dense(rng, hidden, 2);
        let info = ExportInfo {
            kind: "lstm".to_owned(),
            training_summary: "property test".to_owned(),
        };
        export_onnx(
            &Architecture::Lstm { layers, head },
            &ModelMetadata::identity(n_in, 50.0),
            &info,
        )
        .unwrap()
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(24))]

        #[test]
        fn fused_lstm_matches_tracts_lowering(
            n_in in 1usize..=12,
            hidden in 1usize..=48,
            n_layers in 1usize..=2,
            n_frames in 1usize..=300,
            from_zero in any::<bool>(),
            seed in any::<u64>(),
        ) {
            let mut rng = Lcg(seed);
            let bytes = lstm(&mut rng, n_in, hidden, n_layers);
            let fused = HandStateModel::from_bytes_using(&bytes, None, LstmKernel::Fused).unwrap();
            let tract = HandStateModel::from_bytes_using(&bytes, None, LstmKernel::Tract).unwrap();
            let frames = rng.vec(n_frames * n_in, 2.0);
            let start: Vec<Vec<f32>> = fused
                .zero_state()
                .values()
                .iter()
                .map(|zeros| if from_zero { zeros.clone() } else { rng.vec(zeros.len(), 1.0) })
                .collect();
            let (ours, our_state) = fused
                .run_batch_from(&frames, &fused.state_from(&start).unwrap())
                .unwrap();
            let (theirs, their_state) = tract
                .run_batch_from(&frames, &tract.state_from(&start).unwrap())
                .unwrap();
            let worst = worst_difference(ours.as_flattened(), theirs.as_flattened());
            prop_assert!(worst < 1e-5, "estimates differ by up to {worst:e}");
            for (ours, theirs) in our_state.values().iter().zip(&their_state.values()) {
                let worst = worst_difference(ours, theirs);
                prop_assert!(worst < 1e-5, "final state differs by up to {worst:e}");
            }
        }
    }
}
