//! Every exportable model, written as ONNX and loaded back through model-runtime, gives the
//! trainer's own estimates (docs/design.md, Tests: every file the trainer writes is loaded back in a test).

use handscope_domain::features::FeatureSet;
use handscope_model_runtime::{HandStateModel, ModelMetadata};
use handscope_trainer::{FitConfig, Model, ModelKind, OnnxError, to_onnx};

use crate::util::{quick, simulated_user};

/// Feature names of f, fed as they are: the sequences are normalised already.
fn metadata() -> ModelMetadata {
    let features: Vec<String> = FeatureSet::All
        .feature_names()
        .into_iter()
        .map(str::to_owned)
        .collect();
    ModelMetadata {
        features,
        ..ModelMetadata::identity(10, 50.0)
    }
}

fn worst(a: &[[f32; 2]], b: &[[f32; 2]]) -> f32 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .flatten()
        .zip(b.iter().flatten())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f32::max)
}

#[test]
fn exported_models_match_the_trainers_predictions() {
    let (train, test) = simulated_user(8.0);
    let x = test[0].imputed_features();
    for kind in [
        ModelKind::Dummy,
        ModelKind::Linear,
        ModelKind::Mlp,
        ModelKind::Lstm,
    ] {
        let (model, _) = Model::fit(&quick(kind), &train, 3).unwrap();
        let expected = model.predict(&test[0]).unwrap();
        let bytes = to_onnx(&model, &metadata(), "a test").unwrap();
        let loaded = HandStateModel::from_bytes(&bytes).unwrap();
        assert_eq!(loaded.metadata(), &metadata(), "{kind:?}");
        let batch = loaded.run_batch(&x).unwrap();
        assert!(
            worst(&batch, &expected) < 1e-5,
            "{kind:?}: {}",
            worst(&batch, &expected)
        );
        assert_eq!(loaded.can_stream(), kind == ModelKind::Lstm, "{kind:?}");
        if loaded.can_stream() {
            let mut streamer = loaded.streamer().unwrap();
            let streamed: Vec<[f32; 2]> = x
                .chunks(10)
                .map(|row| streamer.step(row).unwrap())
                .collect();
            assert!(
                worst(&streamed, &expected) < 1e-5,
                "{}",
                worst(&streamed, &expected)
            );
        }
    }
}

#[test]
fn svr_models_are_refused_with_the_alternatives() {
    let (train, _) = simulated_user(4.0);
    let (model, _) = Model::fit(&quick(ModelKind::Svr), &train, 0).unwrap();
    let error = to_onnx(&model, &metadata(), "").unwrap_err();
    assert_eq!(error, OnnxError::Svr);
    assert_eq!(
        error.to_string(),
        "SVR models cannot be exported to ONNX: use lstm, mlp, linear or dummy"
    );
    // The paper's settings are what `quick` shortens.
    assert_eq!(FitConfig::new(ModelKind::Lstm).lstm.hidden, 32);
}
