//! Checks of a model file before tract plans it: the graph's inputs and outputs against what a
//! hand-state model must have, outputs that lead nowhere, dimensions too large to allocate, and
//! operators tract does not know. Each failure is a [`ModelError`] that names the problem.

use tract_onnx::pb;

use super::MAX_MODEL_BYTES;
use crate::error::{GraphProblem, ModelError};

/// The graph's signature as far as a hand-state model needs it.
pub(super) struct Signature {
    /// Features per frame: the data input's last dimension.
    pub(super) width: usize,
    /// The shape of each state input, in the graph's order (none for a stateless model).
    pub(super) state_shapes: Vec<Vec<usize>>,
}

impl Signature {
    pub(super) fn of(graph: &pb::GraphProto) -> Result<Signature, ModelError> {
        let layout = |problem: GraphProblem| ModelError::Graph { problem };
        let inputs = fed_inputs(graph);
        let Some((data, states)) = inputs.split_first() else {
            return Err(layout(GraphProblem::NoInputs));
        };
        let data_shape = dims(data);
        let [_, _, Some(width)] = data_shape[..] else {
            return Err(layout(GraphProblem::DataInput {
                name: data.name.clone(),
                shape: describe(&data_shape),
            }));
        };
        let Some(first_output) = graph.output.first() else {
            return Err(layout(GraphProblem::NoOutputs));
        };
        let output_shape = dims(first_output);
        if output_shape.len() != 3 || output_shape[2].is_some_and(|targets| targets != 2) {
            return Err(layout(GraphProblem::Output {
                name: first_output.name.clone(),
                shape: describe(&output_shape),
            }));
        }
        if graph.output.len() != 1 + states.len() {
            return Err(layout(GraphProblem::StateOutputs {
                n_inputs: states.len(),
                n_outputs: graph.output.len() - 1,
            }));
        }
        let mut state_shapes = Vec::new();
        for (input, output) in states.iter().zip(&graph.output[1..]) {
            let shape: Option<Vec<usize>> = dims(input).into_iter().collect();
            let Some(shape) = shape else {
                return Err(layout(GraphProblem::StateShape {
                    name: input.name.clone(),
                }));
            };
            let out_shape = dims(output);
            if out_shape
                .iter()
                .zip(&shape)
                .any(|(out, dim)| out.is_some_and(|out| out != *dim))
                || out_shape.len() != shape.len()
            {
                return Err(layout(GraphProblem::StateMismatch {
                    name: input.name.clone(),
                    shape: describe(&shape.iter().map(|&d| Some(d)).collect::<Vec<_>>()),
                    output: output.name.clone(),
                    output_shape: describe(&out_shape),
                }));
            }
            state_shapes.push(shape);
        }
        Ok(Signature {
            width,
            state_shapes,
        })
    }
}

/// The graph's inputs that the caller feeds: those that are not initializers (weights that
/// older exporters also list as inputs). The first is the data input, any others LSTM states.
pub(super) fn fed_inputs(graph: &pb::GraphProto) -> Vec<&pb::ValueInfoProto> {
    let initializers: std::collections::HashSet<&str> =
        graph.initializer.iter().map(|t| t.name.as_str()).collect();
    graph
        .input
        .iter()
        .filter(|i| !initializers.contains(i.name.as_str()))
        .collect()
}

/// The dimensions of a graph input or output; `None` for symbolic ones.
fn dims(info: &pb::ValueInfoProto) -> Vec<Option<usize>> {
    use pb::type_proto::Value;
    let Some(pb::TypeProto {
        value: Some(Value::TensorType(tensor)),
        ..
    }) = &info.r#type
    else {
        return Vec::new();
    };
    let Some(shape) = &tensor.shape else {
        return Vec::new();
    };
    shape
        .dim
        .iter()
        .map(|dim| match dim.value {
            Some(pb::tensor_shape_proto::dimension::Value::DimValue(n)) if n > 0 => {
                Some(n as usize)
            }
            _ => None,
        })
        .collect()
}

pub(super) fn describe(shape: &[Option<usize>]) -> String {
    let dims: Vec<String> = shape
        .iter()
        .map(|d| d.map_or("?".to_owned(), |d| d.to_string()))
        .collect();
    format!("[{}]", dims.join(", "))
}

/// A graph output (in the graph or any subgraph) that no input, initializer or node produces:
/// tract indexes its names without checking, so such a file would panic instead of failing.
pub(super) fn dangling_output(graph: &pb::GraphProto) -> Option<GraphProblem> {
    let produced: std::collections::HashSet<&str> = graph
        .input
        .iter()
        .map(|input| input.name.as_str())
        .chain(graph.initializer.iter().map(|t| t.name.as_str()))
        .chain(
            graph
                .node
                .iter()
                .flat_map(|n| n.output.iter().map(String::as_str)),
        )
        .collect();
    if let Some(output) = graph
        .output
        .iter()
        .find(|output| !produced.contains(output.name.as_str()))
    {
        return Some(GraphProblem::DanglingOutput {
            name: output.name.clone(),
        });
    }
    graph
        .node
        .iter()
        .flat_map(|node| &node.attribute)
        .flat_map(|attribute| attribute.g.iter().chain(&attribute.graphs))
        .find_map(dangling_output)
}

/// The largest fixed dimension a graph input or output may declare: far above any hand-state
/// model's (a hidden size, a feature count, a fixed frame count), far below what would exhaust
/// memory when the runtime allocates a state of that shape.
const MAX_DIM: i64 = 1 << 16;

/// A tensor or shape that declares more values than a model file can hold: a damaged file would
/// otherwise make the runtime try to allocate it (and the tab run out of memory).
pub(super) fn oversized(graph: &pb::GraphProto) -> Option<GraphProblem> {
    use pb::type_proto::Value;
    let declared = graph.input.iter().chain(&graph.output).find_map(|info| {
        let Some(pb::TypeProto {
            value: Some(Value::TensorType(tensor)),
            ..
        }) = &info.r#type
        else {
            return None;
        };
        let dims = tensor.shape.as_ref()?.dim.iter();
        dims.filter_map(|dim| match dim.value {
            Some(pb::tensor_shape_proto::dimension::Value::DimValue(n)) => Some(n),
            _ => None,
        })
        .find(|&n| n > MAX_DIM)
        .map(|n| (info.name.clone(), n))
    });
    if let Some((name, n)) = declared {
        return Some(GraphProblem::LargeDimension {
            name,
            n,
            max: MAX_DIM,
        });
    }
    let attribute_tensors = graph
        .node
        .iter()
        .flat_map(|node| &node.attribute)
        .flat_map(|attribute| attribute.t.iter().chain(&attribute.tensors));
    let too_big = graph
        .initializer
        .iter()
        .chain(attribute_tensors)
        .find(|tensor| {
            let n = tensor
                .dims
                .iter()
                .try_fold(1_u64, |n, &d| n.checked_mul(u64::try_from(d).ok()?));
            n.is_none_or(|n| n > MAX_MODEL_BYTES as u64)
        });
    if let Some(tensor) = too_big {
        return Some(GraphProblem::LargeTensor {
            name: tensor.name.clone(),
            dims: tensor.dims.clone(),
            max_bytes: MAX_MODEL_BYTES,
        });
    }
    graph
        .node
        .iter()
        .flat_map(|node| &node.attribute)
        .flat_map(|attribute| attribute.g.iter().chain(&attribute.graphs))
        .find_map(oversized)
}

pub(super) fn unsupported_ops(onnx: &tract_onnx::Onnx, graph: &pb::GraphProto) -> Vec<String> {
    let mut ops: Vec<String> = graph
        .node
        .iter()
        .filter(|node| !onnx.op_register.0.contains_key(&node.op_type))
        .map(|node| node.op_type.clone())
        .collect();
    ops.sort();
    ops.dedup();
    ops
}
