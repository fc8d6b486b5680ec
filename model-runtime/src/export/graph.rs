//! The ONNX graph of each architecture, as `tract_onnx::pb` messages.
//!
//! The layout copies what `torch.onnx.export` writes for the same models (one LSTM node per layer,
//! Squeeze between them, Transpose around the stack), so tract and onnxruntime read it on the
//! paths they already run for PyTorch's files. The architecture has been checked: every tensor
//! has the length its sizes declare.

use tract_onnx::pb;
use tract_onnx::pb::attribute_proto::AttributeType;
use tract_onnx::pb::tensor_proto::DataType;
use tract_onnx::pb::tensor_shape_proto::dimension;

use super::{Architecture, Dense, LstmLayer};

/// The ONNX opset the graph is written in (docs/design.md, The model).
pub(super) const OPSET: i64 = 14;

/// The graph of `architecture` over frames of `n_features` normalised features.
pub(super) fn graph(architecture: &Architecture, n_features: usize) -> pb::GraphProto {
    let mut graph = pb::GraphProto {
        name: "handscope".to_owned(),
        ..pb::GraphProto::default()
    };
    graph.input.push(value_info(
        "x",
        &[Dim::Fixed(1), Dim::Frames, Dim::Fixed(n_features)],
    ));
    graph.output.push(value_info(
        "y",
        &[Dim::Fixed(1), Dim::Frames, Dim::Fixed(2)],
    ));
    match architecture {
        Architecture::Linear(layer) => dense(&mut graph, "linear", layer, "x", "y"),
        Architecture::Mlp(layers) => mlp(&mut graph, layers),
        Architecture::Lstm { layers, head } => lstm(&mut graph, layers, head),
        Architecture::Constant(values) => {
            // A zero-weight dense layer keeps the input in the graph, so `frames` still sets
            // the output's length.
            let layer = Dense {
                n_in: n_features,
                n_out: 2,
                weights: vec![0.0; 2 * n_features],
                bias: values.to_vec(),
            };
            dense(&mut graph, "constant", &layer, "x", "y");
        }
    }
    graph
}

/// Dense layers from `x` to `y` with a ReLU after each but the last.
fn mlp(graph: &mut pb::GraphProto, layers: &[Dense]) {
    let mut input = "x".to_owned();
    for (idx, layer) in layers.iter().enumerate() {
        let prefix = format!("dense_{idx}");
        if idx + 1 == layers.len() {
            dense(graph, &prefix, layer, &input, "y");
        } else {
            let linear = format!("{prefix}.linear");
            let relu = format!("{prefix}.relu");
            dense(graph, &prefix, layer, &input, &linear);
            graph
                .node
                .push(node("Relu", &relu, &[&linear], &[&relu], Vec::new()));
            input = relu;
        }
    }
}

/// `x` to sequence-first, one LSTM node per layer with its state as graph inputs and outputs,
/// Squeeze of the direction axis after each, back to batch-first, and the head to `y`.
fn lstm(graph: &mut pb::GraphProto, layers: &[LstmLayer], head: &Dense) {
    let perm = || vec![ints("perm", &[1, 0, 2])];
    graph.node.push(node(
        "Transpose",
        "x_to_sequence",
        &["x"],
        &["x_sequence"],
        perm(),
    ));
    graph
        .initializer
        .push(int64_tensor("squeeze_axes", &[1], &[1]));
    let mut input = "x_sequence".to_owned();
    for (idx, layer) in layers.iter().enumerate() {
        let prefix = format!("lstm_{idx}");
        let [w, r, b] = ["W", "R", "B"].map(|name| format!("{prefix}.{name}"));
        let gates = 4 * layer.hidden;
        graph.initializer.extend([
            float_tensor(&w, &[1, gates, layer.n_in], &layer.w),
            float_tensor(&r, &[1, gates, layer.hidden], &layer.r),
            float_tensor(&b, &[1, 2 * gates], &layer.bias),
        ]);
        let [h0, c0, hn, cn] = ["h0", "c0", "hn", "cn"].map(|name| format!("{name}_{idx}"));
        let state = [Dim::Fixed(1), Dim::Fixed(1), Dim::Fixed(layer.hidden)];
        graph
            .input
            .extend([value_info(&h0, &state), value_info(&c0, &state)]);
        graph
            .output
            .extend([value_info(&hn, &state), value_info(&cn, &state)]);
        let attributes = vec![
            int("hidden_size", layer.hidden),
            string("direction", "forward"),
            int("layout", 0),
        ];
        // Y is [frames, num_directions = 1, batch = 1, hidden]; "" skips sequence_lens.
        let y = format!("{prefix}.Y");
        let inputs = [input.as_str(), &w, &r, &b, "", &h0, &c0];
        graph
            .node
            .push(node("LSTM", &prefix, &inputs, &[&y, &hn, &cn], attributes));
        let squeezed = format!("{prefix}.squeeze");
        let squeeze_inputs = [y.as_str(), "squeeze_axes"];
        graph.node.push(node(
            "Squeeze",
            &squeezed,
            &squeeze_inputs,
            &[&squeezed],
            Vec::new(),
        ));
        input = squeezed;
    }
    let batch = "head_input";
    graph.node.push(node(
        "Transpose",
        "sequence_to_batch",
        &[&input],
        &[batch],
        perm(),
    ));
    dense(graph, "head", head, batch, "y");
}

/// `output = input · Wᵀ + b` over the last axis, as MatMul then Add.
fn dense(graph: &mut pb::GraphProto, prefix: &str, layer: &Dense, input: &str, output: &str) {
    let (n_in, n_out) = (layer.n_in, layer.n_out);
    let mut transposed = vec![0.0; n_in * n_out];
    for (out_idx, row) in layer.weights.chunks_exact(n_in).enumerate() {
        for (in_idx, &weight) in row.iter().enumerate() {
            transposed[in_idx * n_out + out_idx] = weight;
        }
    }
    let [weight, bias, product] =
        ["weight", "bias", "matmul"].map(|name| format!("{prefix}.{name}"));
    graph.initializer.extend([
        float_tensor(&weight, &[n_in, n_out], &transposed),
        float_tensor(&bias, &[n_out], &layer.bias),
    ]);
    graph.node.push(node(
        "MatMul",
        &product,
        &[input, &weight],
        &[&product],
        Vec::new(),
    ));
    let add = format!("{prefix}.add");
    graph
        .node
        .push(node("Add", &add, &[&product, &bias], &[output], Vec::new()));
}

/// A dimension of a graph input or output.
enum Dim {
    Fixed(usize),
    /// The symbolic frame count, `frames`.
    Frames,
}

fn value_info(name: &str, dims: &[Dim]) -> pb::ValueInfoProto {
    let dim = dims.iter().map(|dim| pb::tensor_shape_proto::Dimension {
        value: Some(match dim {
            Dim::Fixed(n) => dimension::Value::DimValue(*n as i64),
            Dim::Frames => dimension::Value::DimParam("frames".to_owned()),
        }),
        ..pb::tensor_shape_proto::Dimension::default()
    });
    let tensor = pb::type_proto::Tensor {
        elem_type: DataType::Float as i32,
        shape: Some(pb::TensorShapeProto { dim: dim.collect() }),
    };
    pb::ValueInfoProto {
        name: name.to_owned(),
        r#type: Some(pb::TypeProto {
            value: Some(pb::type_proto::Value::TensorType(tensor)),
            ..pb::TypeProto::default()
        }),
        ..pb::ValueInfoProto::default()
    }
}

fn node(
    op_type: &str,
    name: &str,
    inputs: &[&str],
    outputs: &[&str],
    attribute: Vec<pb::AttributeProto>,
) -> pb::NodeProto {
    pb::NodeProto {
        input: inputs.iter().map(|&input| input.to_owned()).collect(),
        output: outputs.iter().map(|&output| output.to_owned()).collect(),
        name: name.to_owned(),
        op_type: op_type.to_owned(),
        attribute,
        ..pb::NodeProto::default()
    }
}

fn int(name: &str, value: usize) -> pb::AttributeProto {
    pb::AttributeProto {
        name: name.to_owned(),
        r#type: AttributeType::Int as i32,
        i: value as i64,
        ..pb::AttributeProto::default()
    }
}

fn ints(name: &str, values: &[i64]) -> pb::AttributeProto {
    pb::AttributeProto {
        name: name.to_owned(),
        r#type: AttributeType::Ints as i32,
        ints: values.to_vec(),
        ..pb::AttributeProto::default()
    }
}

fn string(name: &str, value: &str) -> pb::AttributeProto {
    pb::AttributeProto {
        name: name.to_owned(),
        r#type: AttributeType::String as i32,
        s: value.as_bytes().to_vec(),
        ..pb::AttributeProto::default()
    }
}

fn float_tensor(name: &str, dims: &[usize], values: &[f32]) -> pb::TensorProto {
    pb::TensorProto {
        dims: dims.iter().map(|&dim| dim as i64).collect(),
        data_type: DataType::Float as i32,
        float_data: values.to_vec(),
        name: name.to_owned(),
        ..pb::TensorProto::default()
    }
}

fn int64_tensor(name: &str, dims: &[usize], values: &[i64]) -> pb::TensorProto {
    pb::TensorProto {
        dims: dims.iter().map(|&dim| dim as i64).collect(),
        data_type: DataType::Int64 as i32,
        int64_data: values.to_vec(),
        name: name.to_owned(),
        ..pb::TensorProto::default()
    }
}
