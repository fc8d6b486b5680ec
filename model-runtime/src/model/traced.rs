//! Graphs traced at one length, made to run at any number of frames.
//!
//! PyTorch's dynamo exporter (`torch.onnx.export(..., dynamo=True)`, the default since PyTorch
//! 2.9) traces the model with `torch.export`, which specialises `nn.LSTM` to the example input's
//! frame count: asking for a dynamic frame axis fails ("your code specialized it to be a
//! constant"), and `Dim.AUTO` quietly keeps the count. The file then says that count in three
//! places:
//!
//! 1. the declared shapes of the graph's values (`value_info`, and the outputs): tract takes them
//!    as facts, so any other frame count contradicts them, which is the `Failed analyse for node
//!    … PermuteAxes` a user sees. They are only hints; tract's own inference finds every shape
//!    from the inputs, so the loader tells tract to ignore them ([`tract_onnx::Onnx::with_ignore_value_info`]).
//! 2. the constant shapes of `Reshape` nodes, e.g. `[60, 1, 32]` after each LSTM layer (the
//!    sequence-first output flattened) or `[60, 32]` before the head: [`lift`] writes `-1` for
//!    the traced count, which ONNX's `Reshape` reads as "whatever the other dimensions leave".
//!    At the traced length that is the same shape, so nothing changes there; at any other length
//!    it is the frame count, the only dimension that varies. A shape that holds the count twice
//!    (`[60, 60]`) is left as it is, since which of the two is the frame axis cannot be known.
//! 3. anywhere else (no such node in the exports of the networks users train, but a graph may
//!    have one): planning then fails, and the loader says the model was traced at a fixed
//!    length, with what to change.
//!
//! onnxruntime fails on the same files at any other length ("The input tensor cannot be
//! reshaped to the requested shape"), for the second reason.

use tract_onnx::pb;

/// The `elem_type` of 64-bit integers, the type of `Reshape`'s shape input.
const INT64: i32 = pb::tensor_proto::DataType::Int64 as i32;

/// What [`lift`] found and did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(super) struct Traced {
    /// The frame count the graph was traced with.
    pub(super) frames: usize,
    /// The `Reshape` nodes whose constant shape now says `-1` for it.
    pub(super) lifted: Vec<String>,
}

/// The frame count a graph was traced with: the data input's second dimension when the file
/// gives it as a number (dynamo writes `60` as a value, or as the name `"60"` under `Dim.AUTO`),
/// else the first output's. `None` when the file names the axis symbolically (`frames`), as the
/// TorchScript exporter does with `dynamic_axes`.
pub(super) fn traced_frames(graph: &pb::GraphProto) -> Option<usize> {
    use pb::tensor_shape_proto::dimension::Value;
    let frames_dim = |info: &pb::ValueInfoProto| -> Option<usize> {
        let Some(pb::type_proto::Value::TensorType(tensor)) = info.r#type.as_ref()?.value.as_ref()
        else {
            return None;
        };
        match tensor.shape.as_ref()?.dim.get(1)?.value.as_ref()? {
            Value::DimValue(n) => usize::try_from(*n).ok().filter(|&n| n > 0),
            Value::DimParam(name) => name.parse().ok().filter(|&n| n > 0),
        }
    };
    let data = *super::check::fed_inputs(graph).first()?;
    frames_dim(data).or_else(|| frames_dim(graph.output.first()?))
}

/// Finds the traced frame count and writes `-1` for it into every `Reshape` shape that holds it
/// once; `None` when the graph has no traced count.
pub(super) fn lift(graph: &mut pb::GraphProto) -> Option<Traced> {
    let frames = traced_frames(graph)?;
    let mut traced = Traced {
        frames,
        lifted: Vec::new(),
    };
    // At one frame every batch and direction dimension of 1 would look like the frame axis.
    if frames == 1 {
        return Some(traced);
    }
    let Ok(target) = i64::try_from(frames) else {
        return Some(traced);
    };
    let reshapes: Vec<(String, String)> = graph
        .node
        .iter()
        .filter(|node| node.op_type == "Reshape" && node.input.len() == 2)
        .map(|node| (node.name.clone(), node.input[1].clone()))
        .collect();
    for (node, shape_name) in reshapes {
        let Some(tensor) = graph.initializer.iter_mut().find(|t| t.name == shape_name) else {
            continue;
        };
        let Some(mut shape) = int64_values(tensor) else {
            continue;
        };
        let n_frames = shape.iter().filter(|&&d| d == target).count();
        if n_frames != 1 || shape.contains(&-1) {
            continue;
        }
        for dim in &mut shape {
            if *dim == target {
                *dim = -1;
            }
        }
        tensor.raw_data = shape.iter().flat_map(|d| d.to_le_bytes()).collect();
        tensor.int64_data.clear();
        traced.lifted.push(node);
    }
    Some(traced)
}

/// The values of a 1-D `int64` tensor stored in the file (raw or typed); `None` otherwise.
fn int64_values(tensor: &pb::TensorProto) -> Option<Vec<i64>> {
    if tensor.data_type != INT64 || tensor.dims.len() != 1 {
        return None;
    }
    if !tensor.int64_data.is_empty() {
        return Some(tensor.int64_data.clone());
    }
    let raw = &tensor.raw_data;
    if !raw.len().is_multiple_of(8) || raw.len() / 8 != usize::try_from(tensor.dims[0]).ok()? {
        return None;
    }
    Some(
        raw.chunks_exact(8)
            .map(|b| i64::from_le_bytes(b.try_into().expect("8 bytes")))
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shape_tensor(name: &str, values: &[i64]) -> pb::TensorProto {
        pb::TensorProto {
            name: name.to_owned(),
            data_type: INT64,
            dims: vec![values.len() as i64],
            raw_data: values.iter().flat_map(|d| d.to_le_bytes()).collect(),
            ..pb::TensorProto::default()
        }
    }

    fn input(frames: pb::tensor_shape_proto::dimension::Value) -> pb::ValueInfoProto {
        use pb::tensor_shape_proto::{Dimension, dimension::Value};
        let dim = |value| Dimension {
            value: Some(value),
            ..Dimension::default()
        };
        pb::ValueInfoProto {
            name: "x".to_owned(),
            r#type: Some(pb::TypeProto {
                value: Some(pb::type_proto::Value::TensorType(pb::type_proto::Tensor {
                    elem_type: 1,
                    shape: Some(pb::TensorShapeProto {
                        dim: vec![
                            dim(Value::DimValue(1)),
                            dim(frames),
                            dim(Value::DimValue(10)),
                        ],
                    }),
                })),
                ..pb::TypeProto::default()
            }),
            ..pb::ValueInfoProto::default()
        }
    }

    fn graph(
        frames: pb::tensor_shape_proto::dimension::Value,
        shapes: &[&[i64]],
    ) -> pb::GraphProto {
        let mut graph = pb::GraphProto {
            input: vec![input(frames)],
            ..pb::GraphProto::default()
        };
        for (idx, shape) in shapes.iter().enumerate() {
            let name = format!("shape{idx}");
            graph.initializer.push(shape_tensor(&name, shape));
            graph.node.push(pb::NodeProto {
                name: format!("reshape{idx}"),
                op_type: "Reshape".to_owned(),
                input: vec![format!("in{idx}"), name],
                ..pb::NodeProto::default()
            });
        }
        graph
    }

    fn shapes(graph: &pb::GraphProto) -> Vec<Vec<i64>> {
        graph
            .initializer
            .iter()
            .map(|t| int64_values(t).unwrap())
            .collect()
    }

    #[test]
    fn the_traced_count_becomes_minus_one_where_it_is_unambiguous() {
        use pb::tensor_shape_proto::dimension::Value;
        let mut graph = graph(
            Value::DimValue(60),
            &[&[60, 1, 32], &[60, 32], &[60, 60], &[-1], &[1, -1, 60]],
        );
        let traced = lift(&mut graph).unwrap();
        assert_eq!(traced.frames, 60);
        assert_eq!(traced.lifted, ["reshape0", "reshape1"]);
        assert_eq!(
            shapes(&graph),
            [
                vec![-1, 1, 32],
                vec![-1, 32],
                vec![60, 60],
                vec![-1],
                vec![1, -1, 60]
            ]
        );
    }

    #[test]
    fn the_count_is_read_from_a_named_dimension_and_a_symbolic_axis_has_none() {
        use pb::tensor_shape_proto::dimension::Value;
        let mut named = graph(Value::DimParam("60".to_owned()), &[&[60, 1, 32]]);
        assert_eq!(lift(&mut named).unwrap().lifted, ["reshape0"]);
        let mut symbolic = graph(Value::DimParam("frames".to_owned()), &[&[60, 1, 32]]);
        assert_eq!(lift(&mut symbolic), None);
        assert_eq!(shapes(&symbolic), [vec![60, 1, 32]]);
    }

    #[test]
    fn one_traced_frame_is_left_as_it_is() {
        use pb::tensor_shape_proto::dimension::Value;
        let mut graph = graph(Value::DimValue(1), &[&[1, 1, 32]]);
        let traced = lift(&mut graph).unwrap();
        assert_eq!((traced.frames, traced.lifted.len()), (1, 0));
        assert_eq!(shapes(&graph), [vec![1, 1, 32]]);
    }
}
