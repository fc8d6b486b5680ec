//! Files that are not hand-state models: each refused with a message that says what is wrong.

use handscope_model_runtime::{HandStateModel, MAX_MODEL_BYTES, ModelError, ModelMetadata, keys};
use proptest::prelude::*;
use prost::Message as _;
use tract_onnx::pb;

const STATES: &[u8] = include_bytes!("data/lstm_states.onnx");

fn proto() -> pb::ModelProto {
    pb::ModelProto::decode(STATES).unwrap()
}

fn load(proto: &pb::ModelProto) -> Result<HandStateModel, ModelError> {
    HandStateModel::from_bytes(&proto.encode_to_vec())
}

fn with_metadata(n_features: usize) -> pb::ModelProto {
    let names: Vec<String> = (0..n_features).map(|idx| format!("f{idx}")).collect();
    let ones = vec!["1"; n_features].join(",");
    let mut proto = proto();
    for (key, value) in [
        (keys::FEATURES, names.join(",")),
        (keys::FEATURE_MEAN, vec!["0"; n_features].join(",")),
        (keys::FEATURE_STD, ones),
        (keys::FRAME_RATE_HZ, "50".to_owned()),
        (keys::TARGETS, "y_o,y_c".to_owned()),
    ] {
        proto.metadata_props.push(pb::StringStringEntryProto {
            key: key.to_owned(),
            value,
        });
    }
    proto
}

fn message(result: Result<HandStateModel, ModelError>) -> String {
    result.unwrap_err().to_string()
}

#[test]
fn metadata_in_the_file_is_used_and_checked_against_the_input_width() {
    let model = load(&with_metadata(10)).unwrap();
    assert_eq!(model.metadata().features[9], "f9");
    assert_eq!(
        message(load(&with_metadata(12))),
        "the model's input has width 10, but its feature list names 12 features"
    );
    assert_eq!(
        message(HandStateModel::from_bytes(STATES)),
        "model metadata lacks the key \"handscope.features\""
    );
}

#[test]
fn truncated_foreign_and_huge_files_are_refused() {
    for cut in [1, 100, STATES.len() / 2, STATES.len() - 1] {
        let error = message(HandStateModel::from_bytes_with(
            &STATES[..cut],
            ModelMetadata::identity(10, 50.0),
        ));
        assert!(
            error.starts_with("not an ONNX model (or a truncated one)")
                || error.starts_with("not a hand-state model"),
            "{cut}: {error}"
        );
    }
    let error = message(HandStateModel::from_bytes(b"time_s,emg_1\n0,1\n"));
    assert!(error.starts_with("not an ONNX model"), "{error}");
    let huge = vec![0u8; MAX_MODEL_BYTES + 1];
    assert_eq!(
        message(HandStateModel::from_bytes(&huge)),
        format!(
            "the model file has {} bytes, more than the {MAX_MODEL_BYTES} a hand-state model may have",
            MAX_MODEL_BYTES + 1
        )
    );
}

/// A file every check passes but that makes tract panic while building the model
/// (`scripts/fixtures/damaged_model.py`): reported as damaged, not a crash.
#[test]
fn a_file_that_makes_tract_panic_is_reported_as_damaged() {
    let bytes = include_bytes!("data/damaged_transpose.onnx");
    assert_eq!(
        message(HandStateModel::from_bytes(bytes)),
        "the runtime could not read this model file (it is probably damaged): index out of bounds: the len is 3 but the index is 34"
    );
}

#[test]
fn unsupported_operators_are_named() {
    let mut proto = with_metadata(10);
    let graph = proto.graph.as_mut().unwrap();
    graph.node[0].op_type = "FluxCapacitor".to_owned();
    assert_eq!(
        message(load(&proto)),
        "the model uses operators this runtime does not support: [\"FluxCapacitor\"]"
    );
}

#[test]
fn wrong_signatures_are_explained() {
    let mut proto = with_metadata(10);
    proto.graph.as_mut().unwrap().output.truncate(2);
    assert_eq!(
        message(load(&proto)),
        "not a hand-state model: 2 state inputs but 1 state outputs: each state input needs its updated output"
    );
}

proptest! {
    // A fixed seed, so CI runs the same cases every time. An earlier loader let a mutated file
    // make tract allocate until the process was killed (no panic, so proptest could not save the
    // case); with the fused LSTM and the loader's size checks, 4,000 cases on random seeds under
    // a 6 GB memory limit (`ulimit -v`) and 20,000 further mutations of the demo model all ended
    // in a result.
    #![proptest_config(ProptestConfig {
        cases: 1000,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x4841_4e44),
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..2048)) {
        let _ = HandStateModel::from_bytes_with(&bytes, ModelMetadata::identity(10, 50.0));
    }

    #[test]
    fn mutated_models_never_panic(flips in proptest::collection::vec((0..STATES.len(), any::<u8>()), 1..8)) {
        let mut bytes = STATES.to_vec();
        for (at, value) in flips {
            bytes[at] = value;
        }
        let _ = HandStateModel::from_bytes_with(&bytes, ModelMetadata::identity(10, 50.0));
    }
}
