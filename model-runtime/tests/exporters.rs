//! LSTMs exported by both of PyTorch's exporters (`scripts/fixtures/pytorch_exporters.py` made
//! `tests/data/exporters/`), natively and in headless Chromium: every file runs, in batch and
//! streaming, with onnxruntime's numbers to 1e-5 at the length it was traced with, and at any
//! other length with the numbers of the TorchScript export of the same network; the files that
//! cannot are refused with a message that says what to change.

use handscope_model_runtime::{HandStateModel, ModelError, ModelMetadata};
use serde_json::Value;

use crate::support::difference::worst_difference;
use crate::support::json::floats;
use crate::support::streaming::streamed;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

/// One exported file, with its weights file when the export wrote one.
struct Fixture {
    file: &'static str,
    onnx: &'static [u8],
    weights: &'static [(&'static str, &'static [u8])],
}

macro_rules! fixture {
    ($file:literal) => {
        Fixture {
            file: $file,
            onnx: include_bytes!(concat!("data/exporters/", $file)),
            weights: &[],
        }
    };
    ($file:literal with its data) => {
        Fixture {
            file: $file,
            onnx: include_bytes!(concat!("data/exporters/", $file)),
            weights: &[(
                concat!($file, ".data"),
                include_bytes!(concat!("data/exporters/", $file, ".data")),
            )],
        }
    };
}

/// Every file that runs at any length.
const RUNNING: &[Fixture] = &[
    fixture!("torchscript_l2_h32_bf_states.onnx"),
    fixture!("dynamo_l2_h32_bf_states.onnx" with its data),
    fixture!("dynamo_inline_l2_h32_bf_states.onnx"),
    fixture!("dynamo_fixed_l2_h32_bf_states.onnx" with its data),
    fixture!("torchscript_l2_h32_bf_plain.onnx"),
    fixture!("dynamo_l2_h32_bf_plain.onnx" with its data),
    fixture!("torchscript_l1_h16_sf_states.onnx"),
    fixture!("dynamo_l1_h16_sf_states.onnx" with its data),
    fixture!("torchscript_l1_h128_bf_states.onnx"),
    fixture!("dynamo_l1_h128_bf_states.onnx" with its data),
    fixture!("torchscript_l2_h64_sf_plain.onnx"),
    fixture!("dynamo_l2_h64_sf_plain.onnx" with its data),
];

const ONE_FRAME: Fixture = fixture!("dynamo_one_frame_l2_h32_bf_states.onnx" with its data);

fn reference() -> Value {
    serde_json::from_str(include_str!("data/exporters/reference.json")).unwrap()
}

/// The network a file was exported from: the part of its name after the exporter's.
fn network<'r>(reference: &'r Value, file: &str) -> &'r Value {
    let name = file.trim_end_matches(".onnx");
    let (_, network) = reference["networks"]
        .as_object()
        .unwrap()
        .iter()
        .find(|(network, _)| name.ends_with(network.as_str()))
        .unwrap_or_else(|| panic!("no network for {file}"));
    network
}

fn load(fixture: &Fixture) -> HandStateModel {
    HandStateModel::from_files_using(
        fixture.onnx,
        fixture.weights,
        Some(ModelMetadata::identity(10, 50.0)),
        Default::default(),
    )
    .unwrap_or_else(|error| panic!("{}: {error}", fixture.file))
}

fn assert_close(got: &[f32], expected: &[f32], what: &str) {
    assert_eq!(got.len(), expected.len(), "{what}: length");
    let worst = worst_difference(got, expected);
    assert!(worst < 1e-5, "{what}: differs by up to {worst}");
}

/// The model's estimates and state after `frames` frames of the reference input.
fn run(
    model: &HandStateModel,
    network: &Value,
    x: &[f32],
    frames: usize,
) -> (Vec<f32>, Vec<Vec<f32>>) {
    let state = if network["states"].as_bool().unwrap() {
        model
            .state_from(&[floats(&network["h0"]), floats(&network["c0"])])
            .unwrap()
    } else {
        model.zero_state()
    };
    let (estimates, after) = model.run_batch_from(&x[..frames * 10], &state).unwrap();
    (estimates.as_flattened().to_vec(), after.values())
}

#[test]
fn every_export_matches_onnxruntime_at_its_traced_length() {
    let reference = reference();
    let x = floats(&reference["x"]);
    for fixture in RUNNING {
        let network = network(&reference, fixture.file);
        let expected = &network["files"][fixture.file]["full"];
        let model = load(fixture);
        let (y, state) = run(&model, network, &x, 60);
        assert_close(&y, &floats(&expected["y"]), &format!("{} y", fixture.file));
        if network["states"].as_bool().unwrap() {
            assert_close(
                &state[0],
                &floats(&expected["hn"]),
                &format!("{} hn", fixture.file),
            );
            assert_close(
                &state[1],
                &floats(&expected["cn"]),
                &format!("{} cn", fixture.file),
            );
        }
    }
}

/// onnxruntime runs the dynamo exports only at their traced length; the TorchScript export of the
/// same network (same weights), which onnxruntime runs at 37 frames, is the reference there.
#[test]
fn every_export_runs_another_length_as_onnxruntime_runs_the_torchscript_export() {
    let reference = reference();
    let x = floats(&reference["x"]);
    for fixture in RUNNING {
        let network = network(&reference, fixture.file);
        let torchscript = network["files"]
            .as_object()
            .unwrap()
            .iter()
            .find(|(file, _)| file.starts_with("torchscript_"))
            .map(|(_, entry)| &entry["short"])
            .unwrap();
        let (y, _) = run(&load(fixture), network, &x, 37);
        assert_close(
            &y,
            &floats(&torchscript["y"]),
            &format!("{} over 37 frames", fixture.file),
        );
    }
}

#[test]
fn exports_with_states_stream_as_they_run_in_batch() {
    let reference = reference();
    let x = floats(&reference["x"]);
    for fixture in RUNNING {
        let network = network(&reference, fixture.file);
        let model = load(fixture);
        if !network["states"].as_bool().unwrap() {
            assert!(
                matches!(model.streamer(), Err(ModelError::Stateless)),
                "{}",
                fixture.file
            );
            continue;
        }
        let state = model
            .state_from(&[floats(&network["h0"]), floats(&network["c0"])])
            .unwrap();
        let expected = floats(&network["files"][fixture.file]["full"]["y"]);
        assert_close(
            &streamed(&model, state, &x),
            &expected,
            &format!("{} streamed", fixture.file),
        );
    }
}

#[test]
fn a_dynamo_export_without_its_weights_file_names_it_and_the_option_that_avoids_it() {
    let fixture = &RUNNING[1];
    let error = HandStateModel::from_files_using(
        fixture.onnx,
        &[],
        Some(ModelMetadata::identity(10, 50.0)),
        Default::default(),
    )
    .unwrap_err();
    assert_eq!(
        error.to_string(),
        "the model keeps its weights in a separate file: \"dynamo_l2_h32_bf_states.onnx.data\" \
         (holding 7 of its tensors) was not given. Put it beside the model (the command line reads \
         it from the model's folder; on the page, pick or drop both files together), or export \
         with torch.onnx.export(..., external_data=False) to keep the weights inside the .onnx file"
    );
}

#[test]
fn a_weights_file_of_another_export_is_refused() {
    let paper = &RUNNING[1];
    let small = &RUNNING[7];
    let error = HandStateModel::from_files_using(
        paper.onnx,
        &[(paper.weights[0].0, small.weights[0].1)],
        Some(ModelMetadata::identity(10, 50.0)),
        Default::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        error.contains(
            "the weights file \"dynamo_l2_h32_bf_states.onnx.data\" has 7168 bytes, but a tensor \
             is at"
        ),
        "{error}"
    );
}

#[test]
fn an_export_traced_at_one_frame_is_refused_with_what_to_change() {
    let error = HandStateModel::from_files_using(
        ONE_FRAME.onnx,
        ONE_FRAME.weights,
        Some(ModelMetadata::identity(10, 50.0)),
        Default::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        error.starts_with("the model was exported for exactly 1 frame(s)"),
        "{error}"
    );
    assert!(
        error.contains("with an example input of several frames"),
        "{error}"
    );
}

/// What the page stores for a model dropped with its weights file: one file, the same numbers.
#[test]
fn a_dynamo_export_made_self_contained_runs_as_before() {
    let reference = reference();
    let x = floats(&reference["x"]);
    let fixture = &RUNNING[1];
    let bytes = HandStateModel::self_contained(fixture.onnx, fixture.weights).unwrap();
    assert_eq!(
        HandStateModel::weights_files(&bytes).unwrap(),
        Vec::<String>::new()
    );
    assert_eq!(
        HandStateModel::weights_files(fixture.onnx).unwrap(),
        ["dynamo_l2_h32_bf_states.onnx.data"]
    );
    let alone = Fixture {
        file: fixture.file,
        onnx: bytes.leak(),
        weights: &[],
    };
    let network = network(&reference, fixture.file);
    let (y, _) = run(&load(&alone), network, &x, 60);
    let expected = floats(&network["files"][fixture.file]["full"]["y"]);
    assert_close(&y, &expected, "self-contained y");
}
