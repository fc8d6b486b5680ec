//! Every architecture the trainer exports, loaded back through `HandStateModel` and run against a
//! forward pass written out in plain Rust (and against onnxruntime when Python has it), plus the
//! errors that refuse a model that would not load or run.

use std::io::Write as _;
use std::process::{Command, Stdio};

use handscope_model_runtime::{
    Architecture, Dense, ExportError, ExportInfo, HandStateModel, LstmLayer, ModelMetadata,
    export_onnx, keys,
};
use prost::Message as _;
use serde_json::Value;
use tract_onnx::pb;

use crate::support::lcg::{Lcg, dense, lstm_layer};

/// Agreement asked of tract (f32) with the reference (f64) and with onnxruntime.
const TOLERANCE: f64 = 1e-5;

/// Metadata with means and stds far from 0 and 1, with more digits than an f32 holds.
fn metadata(rng: &mut Lcg, n_features: usize) -> ModelMetadata {
    ModelMetadata {
        features: (0..n_features).map(|idx| format!("f{idx}")).collect(),
        feature_mean: (0..n_features)
            .map(|_| f64::from(rng.next()) * 40.0 + 1.0 / 3.0)
            .collect(),
        feature_std: (0..n_features)
            .map(|_| f64::from(rng.next()) * 2.0 + 2.5 + 1e-9)
            .collect(),
        frame_rate_hz: 50.0,
        targets: vec!["y_o".to_owned(), "y_c".to_owned()],
        // Rates as measured: more digits than the file could keep if written carelessly.
        stream_rates_hz: vec![
            ("emg".to_owned(), 49.987_654_321),
            ("exo".to_owned(), 20.000_001),
        ],
    }
}

/// The paper's LSTM (docs/design.md, The model): 10 features, 2 layers × 32, a head 32 → 2.
fn paper_lstm(rng: &mut Lcg) -> (Architecture, ModelMetadata) {
    let layers = vec![lstm_layer(rng, 10, 32), lstm_layer(rng, 32, 32)];
    let head = dense(rng, 32, 2);
    (Architecture::Lstm { layers, head }, metadata(rng, 10))
}

fn info(architecture: &Architecture) -> ExportInfo {
    let kind = match architecture {
        Architecture::Linear(_) => "linear",
        Architecture::Mlp(_) => "mlp",
        Architecture::Lstm { .. } => "lstm",
        Architecture::Constant(_) => "dummy",
    };
    ExportInfo {
        kind: kind.to_owned(),
        training_summary: "seeded random weights, 3 sessions × 2 min, 50 Hz".to_owned(),
    }
}

/// What the runtime does before the graph: `(x − mean) / std` in f64, rounded to f32.
fn normalise(metadata: &ModelMetadata, raw: &[f32]) -> Vec<f64> {
    let width = metadata.features.len();
    let stats = |idx: usize| {
        (
            metadata.feature_mean[idx % width],
            metadata.feature_std[idx % width],
        )
    };
    let normalised = raw.iter().enumerate().map(|(idx, &x)| {
        let (mean, std) = stats(idx);
        f64::from(((f64::from(x) - mean) / std) as f32)
    });
    normalised.collect()
}

fn affine(layer: &Dense, x: &[f64]) -> Vec<f64> {
    let rows = layer.weights.chunks_exact(layer.n_in).zip(&layer.bias);
    rows.map(|(row, &b)| {
        let dot: f64 = row.iter().zip(x).map(|(&w, &x)| f64::from(w) * x).sum();
        dot + f64::from(b)
    })
    .collect()
}

fn sigmoid(x: f64) -> f64 {
    1.0 / (1.0 + (-x).exp())
}

/// One step of the ONNX LSTM equations, gate order i, o, f, c; updates `h` and `c`.
fn lstm_step(layer: &LstmLayer, x: &[f64], h: &mut [f64], c: &mut [f64]) {
    let hidden = layer.hidden;
    let gates: Vec<f64> = (0..4 * hidden)
        .map(|row| {
            let w = &layer.w[row * layer.n_in..(row + 1) * layer.n_in];
            let r = &layer.r[row * hidden..(row + 1) * hidden];
            let wx: f64 = w.iter().zip(x).map(|(&w, &x)| f64::from(w) * x).sum();
            let rh: f64 = r.iter().zip(&*h).map(|(&r, &h)| f64::from(r) * h).sum();
            let bias = f64::from(layer.bias[row]) + f64::from(layer.bias[4 * hidden + row]);
            wx + rh + bias
        })
        .collect();
    for k in 0..hidden {
        let i = sigmoid(gates[k]);
        let o = sigmoid(gates[hidden + k]);
        let f = sigmoid(gates[2 * hidden + k]);
        let candidate = gates[3 * hidden + k].tanh();
        c[k] = f * c[k] + i * candidate;
        h[k] = o * c[k].tanh();
    }
}

/// The graph's output for normalised frames from `state` (h0_0, c0_0, h0_1, …), and the state
/// after.
fn reference(
    architecture: &Architecture,
    frames: &[f64],
    width: usize,
    state: &[Vec<f64>],
) -> (Vec<[f64; 2]>, Vec<Vec<f64>>) {
    let mut state = state.to_vec();
    let mut frame_output = |x: &[f64]| -> Vec<f64> {
        match architecture {
            Architecture::Linear(layer) => affine(layer, x),
            Architecture::Mlp(layers) => {
                layers
                    .iter()
                    .enumerate()
                    .fold(x.to_vec(), |x, (idx, layer)| {
                        let y = affine(layer, &x);
                        let last = idx + 1 == layers.len();
                        y.into_iter()
                            .map(|y| if last { y } else { y.max(0.0) })
                            .collect()
                    })
            }
            Architecture::Lstm { layers, head } => {
                let mut x = x.to_vec();
                for (layer, hc) in layers.iter().zip(state.chunks_exact_mut(2)) {
                    let [h, c] = hc else { unreachable!() };
                    lstm_step(layer, &x, h, c);
                    x.clone_from(&*h);
                }
                affine(head, &x)
            }
            Architecture::Constant(values) => values.map(f64::from).to_vec(),
        }
    };
    let outputs = frames
        .chunks_exact(width)
        .map(|x| <[f64; 2]>::try_from(frame_output(x)).unwrap())
        .collect();
    (outputs, state)
}

fn worst(got: &[f32], expected: &[f64]) -> f64 {
    assert_eq!(got.len(), expected.len());
    let diffs = got
        .iter()
        .zip(expected)
        .map(|(&a, &b)| (f64::from(a) - b).abs());
    diffs.fold(0.0, f64::max)
}

fn flat(values: &[Vec<f64>]) -> Vec<f64> {
    values.concat()
}

/// Exports `architecture`, loads it back with the metadata from the file, runs `n_frames` random
/// raw frames from a random state in batch and (if it has state) streaming, and asserts that
/// everything agrees with [`reference`]. Returns the worst difference seen.
fn check(architecture: &Architecture, metadata: &ModelMetadata, n_frames: usize) -> f64 {
    let bytes = export_onnx(architecture, metadata, &info(architecture)).unwrap();
    let model = HandStateModel::from_bytes(&bytes).unwrap();
    assert_eq!(model.metadata(), metadata, "metadata read back");
    let streams = matches!(architecture, Architecture::Lstm { .. });
    assert_eq!(model.can_stream(), streams);

    let width = metadata.features.len();
    let mut rng = Lcg(n_frames as u64);
    let raw: Vec<f32> = (0..n_frames * width)
        .map(|idx| {
            let (mean, std) = (
                metadata.feature_mean[idx % width],
                metadata.feature_std[idx % width],
            );
            (mean + std * 1.5 * f64::from(rng.next())) as f32
        })
        .collect();
    let state_values: Vec<Vec<f32>> = match architecture {
        Architecture::Lstm { layers, .. } => layers
            .iter()
            .flat_map(|layer| [rng.vec(layer.hidden, 0.8), rng.vec(layer.hidden, 0.8)])
            .collect(),
        _ => Vec::new(),
    };
    let state = model.state_from(&state_values).unwrap();
    let state_f64: Vec<Vec<f64>> = state_values
        .iter()
        .map(|v| v.iter().copied().map(f64::from).collect())
        .collect();
    let (expected, expected_after) =
        reference(architecture, &normalise(metadata, &raw), width, &state_f64);
    let expected_flat: Vec<f64> = expected.as_flattened().to_vec();

    let (batch, after) = model.run_batch_from(&raw, &state).unwrap();
    let batch_diff = worst(batch.as_flattened(), &expected_flat);
    let state_diff = worst(&after.values().concat(), &flat(&expected_after));
    let mut streamed_diff = 0.0;
    if streams {
        let mut streamer = model.streamer_from(state).unwrap();
        let streamed: Vec<[f32; 2]> = raw
            .chunks_exact(width)
            .map(|frame| streamer.step(frame).unwrap())
            .collect();
        streamed_diff = worst(streamed.as_flattened(), &expected_flat).max(worst(
            &streamer.state().values().concat(),
            &flat(&expected_after),
        ));
    }
    println!(
        "{}: worst |tract − reference| batch {batch_diff:.2e}, state {state_diff:.2e}, streamed {streamed_diff:.2e}",
        info(architecture).kind
    );
    let worst = batch_diff.max(state_diff).max(streamed_diff);
    assert!(
        worst < TOLERANCE,
        "differs from the reference by up to {worst}"
    );
    worst
}

#[test]
fn linear_model_matches_the_reference() {
    let mut rng = Lcg(1);
    let architecture = Architecture::Linear(dense(&mut rng, 7, 2));
    check(&architecture, &metadata(&mut rng, 7), 40);
}

#[test]
fn mlp_model_matches_the_reference() {
    let mut rng = Lcg(2);
    let layers = vec![
        dense(&mut rng, 6, 16),
        dense(&mut rng, 16, 9),
        dense(&mut rng, 9, 2),
    ];
    check(&Architecture::Mlp(layers), &metadata(&mut rng, 6), 40);
}

#[test]
fn lstm_of_unequal_layers_matches_the_reference_in_batch_and_streaming() {
    // Three layers of different sizes: a state fed to the wrong layer cannot go unnoticed.
    let mut rng = Lcg(3);
    let layers = vec![
        lstm_layer(&mut rng, 5, 12),
        lstm_layer(&mut rng, 12, 7),
        lstm_layer(&mut rng, 7, 9),
    ];
    let head = dense(&mut rng, 9, 2);
    check(
        &Architecture::Lstm { layers, head },
        &metadata(&mut rng, 5),
        60,
    );
}

#[test]
fn constant_model_returns_its_values_for_every_frame() {
    let mut rng = Lcg(4);
    let metadata = metadata(&mut rng, 4);
    let architecture = Architecture::Constant([0.31, 0.72]);
    check(&architecture, &metadata, 25);
    let bytes = export_onnx(&architecture, &metadata, &info(&architecture)).unwrap();
    let model = HandStateModel::from_bytes(&bytes).unwrap();
    let estimates = model.run_batch(&rng.vec(3 * 4, 100.0)).unwrap();
    assert_eq!(estimates, [[0.31, 0.72]; 3]);
}

#[test]
fn the_papers_lstm_has_14146_parameters_and_runs() {
    let (architecture, metadata) = paper_lstm(&mut Lcg(5));
    let Architecture::Lstm { layers, head } = &architecture else {
        unreachable!()
    };
    let lengths: usize = layers
        .iter()
        .map(|l| l.w.len() + l.r.len() + l.bias.len())
        .sum::<usize>()
        + head.weights.len()
        + head.bias.len();
    assert_eq!(lengths, 14_146);
    assert_eq!(architecture.n_parameters(), 14_146);
    check(&architecture, &metadata, 200);
    let bytes = export_onnx(&architecture, &metadata, &info(&architecture)).unwrap();
    println!("the paper's LSTM: {} bytes", bytes.len());
    assert!(bytes.len() < 60_000, "{} bytes", bytes.len());
}

fn names(values: &[pb::ValueInfoProto]) -> Vec<&str> {
    values.iter().map(|v| v.name.as_str()).collect()
}

#[test]
fn the_file_has_the_documented_layout() {
    let (architecture, metadata) = paper_lstm(&mut Lcg(6));
    let bytes = export_onnx(&architecture, &metadata, &info(&architecture)).unwrap();
    let proto = pb::ModelProto::decode(&bytes[..]).unwrap();
    assert_eq!(proto.ir_version, 8);
    let opsets: Vec<(&str, i64)> = proto
        .opset_import
        .iter()
        .map(|o| (o.domain.as_str(), o.version))
        .collect();
    assert_eq!(opsets, [("", 14)]);
    assert_eq!(proto.producer_name, "handscope");
    let graph = proto.graph.unwrap();
    assert_eq!(names(&graph.input), ["x", "h0_0", "c0_0", "h0_1", "c0_1"]);
    assert_eq!(names(&graph.output), ["y", "hn_0", "cn_0", "hn_1", "cn_1"]);
    let ops: Vec<&str> = graph.node.iter().map(|n| n.op_type.as_str()).collect();
    assert_eq!(
        ops,
        [
            "Transpose",
            "LSTM",
            "Squeeze",
            "LSTM",
            "Squeeze",
            "Transpose",
            "MatMul",
            "Add"
        ]
    );
    let dims = |info: &pb::ValueInfoProto| {
        let Some(pb::type_proto::Value::TensorType(tensor)) = &info.r#type.as_ref().unwrap().value
        else {
            unreachable!()
        };
        let shape = tensor.shape.as_ref().unwrap();
        let dims = shape.dim.iter().map(|d| match d.value.as_ref().unwrap() {
            pb::tensor_shape_proto::dimension::Value::DimValue(n) => n.to_string(),
            pb::tensor_shape_proto::dimension::Value::DimParam(name) => name.clone(),
        });
        dims.collect::<Vec<_>>().join(",")
    };
    assert_eq!(dims(&graph.input[0]), "1,frames,10");
    assert_eq!(dims(&graph.input[3]), "1,1,32");
    assert_eq!(dims(&graph.output[0]), "1,frames,2");
    assert_eq!(dims(&graph.output[4]), "1,1,32");
    let prop = |key: &str| {
        let entry = proto.metadata_props.iter().find(|p| p.key == key).unwrap();
        entry.value.clone()
    };
    assert_eq!(prop(ExportInfo::KIND_KEY), "lstm");
    assert_eq!(
        prop(ExportInfo::TRAINING_SUMMARY_KEY),
        info(&architecture).training_summary
    );
    assert_eq!(prop(keys::FEATURES), "f0,f1,f2,f3,f4,f5,f6,f7,f8,f9");
    let first_mean: f64 = prop(keys::FEATURE_MEAN)
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(first_mean, metadata.feature_mean[0]);

    let linear = Architecture::Linear(dense(&mut Lcg(7), 10, 2));
    let bytes = export_onnx(&linear, &metadata, &info(&linear)).unwrap();
    let graph = pb::ModelProto::decode(&bytes[..]).unwrap().graph.unwrap();
    assert_eq!(names(&graph.input), ["x"]);
    assert_eq!(names(&graph.output), ["y"]);
}

/// Exports after `change` to the paper's LSTM and its metadata, and returns the error message.
fn refused(change: impl FnOnce(&mut Architecture, &mut ModelMetadata)) -> String {
    let (mut architecture, mut metadata) = paper_lstm(&mut Lcg(8));
    change(&mut architecture, &mut metadata);
    let error = export_onnx(&architecture, &metadata, &info(&architecture)).unwrap_err();
    error.to_string()
}

fn lstm_parts(architecture: &mut Architecture) -> (&mut Vec<LstmLayer>, &mut Dense) {
    let Architecture::Lstm { layers, head } = architecture else {
        unreachable!()
    };
    (layers, head)
}

#[test]
fn each_error_names_the_layer_tensor_or_key() {
    let cases: Vec<(String, &str)> = vec![
        (
            refused(|a, _| lstm_parts(a).0[1].r.truncate(4095)),
            "LSTM layer 1: r has 4095 values, but its shape [128 × 32] needs 4096",
        ),
        (
            refused(|a, _| lstm_parts(a).0[0].bias.truncate(128)),
            "LSTM layer 0: bias has 128 values, but its shape [256] needs 256",
        ),
        (
            refused(|a, _| lstm_parts(a).0[1] = lstm_layer(&mut Lcg(9), 16, 32)),
            "LSTM layer 1 takes 16 inputs, but LSTM layer 0 returns 32 values per frame",
        ),
        (
            refused(|_, m| *m = metadata(&mut Lcg(9), 12)),
            "the metadata names 12 features, but LSTM layer 0 takes 10 inputs",
        ),
        (
            refused(|a, _| *lstm_parts(a).1 = dense(&mut Lcg(9), 32, 3)),
            "the head returns 3 values per frame, but a hand-state model returns 2 (opening, compliance)",
        ),
        (
            refused(|a, _| *lstm_parts(a).1 = dense(&mut Lcg(9), 16, 2)),
            "the head takes 16 inputs, but LSTM layer 1 returns 32 values per frame",
        ),
        (
            refused(|a, _| lstm_parts(a).0[0].w[17] = f32::NAN),
            "LSTM layer 0: w[17] is NaN, not a finite number",
        ),
        (
            refused(|a, _| lstm_parts(a).0.clear()),
            "the LSTM has no layers",
        ),
        (
            refused(|a, _| {
                lstm_parts(a).0[0] = LstmLayer {
                    n_in: 10,
                    hidden: 0,
                    w: vec![],
                    r: vec![],
                    bias: vec![],
                }
            }),
            "LSTM layer 0: hidden is 0",
        ),
        (
            refused(|a, _| {
                *a = Architecture::Linear(Dense {
                    n_in: 10,
                    n_out: 2,
                    weights: vec![0.0; 19],
                    bias: vec![0.0; 2],
                })
            }),
            "the linear layer: weights has 19 values, but its shape [2 × 10] needs 20",
        ),
        (
            refused(|a, _| {
                *a = Architecture::Mlp(vec![dense(&mut Lcg(9), 4, 8), dense(&mut Lcg(9), 8, 2)])
            }),
            "the metadata names 10 features, but dense layer 0 takes 4 inputs",
        ),
        (
            refused(|a, _| {
                *a = Architecture::Mlp(vec![dense(&mut Lcg(9), 10, 8), dense(&mut Lcg(9), 7, 2)])
            }),
            "dense layer 1 takes 7 inputs, but dense layer 0 returns 8 values per frame",
        ),
        (
            refused(|a, _| *a = Architecture::Mlp(Vec::new())),
            "the MLP has no layers",
        ),
        (
            refused(|a, _| *a = Architecture::Constant([0.5, f32::INFINITY])),
            "the constant model: values[1] is inf, not a finite number",
        ),
        (
            refused(|_, m| m.features[2] = "emg,3".to_owned()),
            "model metadata \"handscope.features\": the name \"emg,3\" is empty, contains a comma or has surrounding spaces",
        ),
        (
            refused(|_, m| m.targets.push("z".to_owned())),
            "the metadata names the targets [\"y_o\", \"y_c\", \"z\"], but a hand-state model returns 2 (opening, compliance)",
        ),
        (
            refused(|_, m| m.feature_std[4] = 0.0),
            "model metadata \"handscope.feature_std\": \"0\" is not a comma-separated list of finite numbers (std > 0)",
        ),
        (
            refused(|_, m| m.feature_mean.truncate(9)),
            "model metadata lists 10 features but 9 values in \"handscope.feature_mean\"",
        ),
        (
            refused(|a, m| {
                *a = Architecture::Constant([0.0, 0.0]);
                *m = ModelMetadata::identity(0, 50.0);
            }),
            "the metadata names no features",
        ),
    ];
    for (got, expected) in &cases {
        assert_eq!(got, expected);
    }
    let (mut architecture, metadata) = paper_lstm(&mut Lcg(8));
    lstm_parts(&mut architecture).0[1].w.push(0.0);
    assert_eq!(
        export_onnx(&architecture, &metadata, &info(&architecture)),
        Err(ExportError::WeightLength {
            layer: "LSTM layer 1".to_owned(),
            tensor: "w",
            shape: vec![128, 32],
            expected: 4096,
            found: 4097,
        })
    );
}

/// Runs the file at argv[1] in onnxruntime on the inputs in stdin (a JSON object of flat lists,
/// one per graph input), after onnx's checker if that is installed; prints the outputs as JSON.
const ONNXRUNTIME_SCRIPT: &str = r#"
import json, sys
import numpy as np
import onnxruntime as ort
try:
    import onnx
except ImportError:
    onnx = None
if onnx is not None:
    onnx.checker.check_model(onnx.load(sys.argv[1]), full_check=True)
inputs = json.load(sys.stdin)
session = ort.InferenceSession(sys.argv[1], providers=["CPUExecutionProvider"])
feed = {}
for info in session.get_inputs():
    shape = [d if isinstance(d, int) else -1 for d in info.shape]
    feed[info.name] = np.asarray(inputs[info.name], dtype=np.float32).reshape(shape)
names = [o.name for o in session.get_outputs()]
outputs = session.run(None, feed)
json.dump({"checked": onnx is not None,
           "outputs": {n: v.ravel().tolist() for n, v in zip(names, outputs)}}, sys.stdout)
"#;

fn onnxruntime_available() -> bool {
    let import = Command::new("python3")
        .args(["-c", "import onnxruntime"])
        .output();
    import.is_ok_and(|output| output.status.success())
}

/// Runs `architecture` in onnxruntime on normalised frames from a random state and returns the
/// worst difference from [`reference`] over y and the state after.
fn worst_against_onnxruntime(architecture: &Architecture, metadata: &ModelMetadata) -> f64 {
    let kind = info(architecture).kind;
    let bytes = export_onnx(architecture, metadata, &info(architecture)).unwrap();
    let path = std::env::temp_dir().join(format!(
        "handscope-export-{}-{kind}.onnx",
        std::process::id()
    ));
    std::fs::write(&path, &bytes).unwrap();

    let width = metadata.features.len();
    let mut rng = Lcg(10);
    let x = rng.vec(30 * width, 1.5);
    let mut inputs = serde_json::Map::new();
    inputs.insert("x".to_owned(), x.clone().into());
    let mut state = Vec::new();
    if let Architecture::Lstm { layers, .. } = architecture {
        for (idx, layer) in layers.iter().enumerate() {
            for name in ["h0", "c0"] {
                let values = rng.vec(layer.hidden, 0.8);
                inputs.insert(format!("{name}_{idx}"), values.clone().into());
                state.push(values.into_iter().map(f64::from).collect::<Vec<_>>());
            }
        }
    }
    let x: Vec<f64> = x.into_iter().map(f64::from).collect();
    let (expected, after) = reference(architecture, &x, width, &state);

    let mut child = Command::new("python3")
        .args(["-c", ONNXRUNTIME_SCRIPT])
        .arg(&path)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let json = Value::Object(inputs).to_string();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(json.as_bytes())
        .unwrap();
    let output = child.wait_with_output().unwrap();
    std::fs::remove_file(&path).ok();
    assert!(
        output.status.success(),
        "{kind}: onnxruntime failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let result: Value = serde_json::from_slice(&output.stdout).unwrap();
    let floats = |name: &str| -> Vec<f32> {
        let list = result["outputs"][name].as_array().unwrap();
        list.iter().map(|v| v.as_f64().unwrap() as f32).collect()
    };
    let mut worst_diff = worst(&floats("y"), expected.as_flattened());
    for (idx, values) in after.iter().enumerate() {
        let name = format!("{}_{}", ["hn", "cn"][idx % 2], idx / 2);
        worst_diff = worst_diff.max(worst(&floats(&name), values));
    }
    println!(
        "{kind}: worst |onnxruntime − reference| {worst_diff:.2e} (onnx checker run: {})",
        result["checked"]
    );
    worst_diff
}

#[test]
fn exported_files_run_in_onnxruntime() {
    if !onnxruntime_available() {
        println!("skipped: python3 cannot import onnxruntime");
        return;
    }
    let mut rng = Lcg(11);
    let (lstm, metadata) = paper_lstm(&mut rng);
    let mlp = Architecture::Mlp(vec![dense(&mut rng, 10, 12), dense(&mut rng, 12, 2)]);
    let linear = Architecture::Linear(dense(&mut rng, 10, 2));
    let constant = Architecture::Constant([0.25, -0.5]);
    for architecture in [lstm, mlp, linear, constant] {
        let worst = worst_against_onnxruntime(&architecture, &metadata);
        assert!(
            worst < TOLERANCE,
            "{}: differs by up to {worst}",
            info(&architecture).kind
        );
    }
}
