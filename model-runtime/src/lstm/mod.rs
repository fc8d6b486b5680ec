//! ONNX's LSTM as one operator over the whole sequence, in place of tract's own.
//!
//! tract 0.23 turns each LSTM node into a `Scan` whose body (two products, four gate slices,
//! five activations, the cell update) it dispatches node by node at every frame: about 8 µs a
//! frame natively and in Chromium, so a one-hour recording took 3 s in the Review page. tract
//! already fuses GRUs this way (`GruSeq`) but not LSTMs, so this module registers, for the
//! `LSTM` operator, an expansion that wires [`op::LstmSequence`] when the node is the common
//! case every hand-state model uses (one forward direction, default activations, no peepholes,
//! no clip, constant weights) over more than one frame, and tract's own lowering otherwise. tract still reads, checks,
//! optimises and runs the whole graph; only the recurrence is ours. Tests hold it to tract's own
//! LSTM and to onnxruntime.

mod cell;
mod op;

use std::sync::Arc;

use tract_onnx::model::ParsingContext;
use tract_onnx::ops::rec::common::CommonRec;
use tract_onnx::pb::NodeProto;
use tract_onnx::tract_hir::internal::*;

use cell::LstmWeights;
use op::LstmSequence;

/// tract's ONNX front end with the LSTM operator of this module.
pub(crate) fn onnx() -> tract_onnx::Onnx {
    let mut onnx = tract_onnx::onnx();
    onnx.op_register.insert("LSTM", parse);
    onnx
}

fn parse(
    _ctx: &ParsingContext,
    node: &NodeProto,
) -> TractResult<(Box<dyn InferenceOp>, Vec<String>)> {
    // What tract's own parser builds (`tract_onnx::ops::rec::lstm::lstm`): the node's optional
    // inputs and outputs, its shape rules and its step-by-step lowering.
    let body = tract_onnx::ops::rec::lstm::LSTM {
        f: Box::new(tract_onnx::tract_hir::ops::nn::sigmoid()),
        g: Box::new(tract_onnx::tract_hir::ops::math::tanh()),
        h: Box::new(tract_onnx::tract_hir::ops::math::tanh()),
    };
    let common = CommonRec::from_node_and_options(node, 3, 0, Box::new(body))?;
    let fusable = common_case(node);
    Ok((expand(FusedLstm { common, fusable }), vec![]))
}

/// Whether the node's attributes are ONNX's defaults apart from the hidden size: forward,
/// sequence-first, sigmoid/tanh/tanh, no clip, no coupled input and forget gates.
fn common_case(node: &NodeProto) -> bool {
    node.attribute
        .iter()
        .all(|attribute| match attribute.name.as_str() {
            "hidden_size" => true,
            "direction" => attribute.s == b"forward",
            "layout" | "input_forget" => attribute.i == 0,
            "activations" => {
                let names: Vec<&[u8]> = attribute.strings.iter().map(Vec::as_slice).collect();
                names == [b"Sigmoid".as_slice(), b"Tanh", b"Tanh"]
            }
            _ => false,
        })
}

#[derive(Debug, Clone)]
struct FusedLstm {
    /// tract's own LSTM: the node's optional inputs and outputs, the shape rules, and the
    /// lowering wired where this module's operator does not apply.
    common: CommonRec,
    /// The node's attributes are the common case [`LstmSequence`] computes.
    fusable: bool,
}

impl FusedLstm {
    /// The fused operator and its inputs, when the node and its weights allow it.
    fn fused(
        &self,
        target: &TypedModel,
        inputs: &[OutletId],
    ) -> TractResult<Option<(LstmSequence, TVec<OutletId>)>> {
        let common = &self.common;
        if !self.fusable
            || common.optional_p_input.is_some()
            || common.optional_sequence_lens_input.is_some()
        {
            return Ok(None);
        }
        let konst = |slot: usize| -> TractResult<Option<Arc<Tensor>>> {
            let fact = target.outlet_fact(inputs[slot])?;
            Ok(fact
                .konst
                .clone()
                .filter(|t| t.datum_type() == f32::datum_type()))
        };
        let (Some(w), Some(r)) = (konst(1)?, konst(2)?) else {
            return Ok(None);
        };
        let b = match common.optional_bias_input {
            Some(slot) => match konst(slot)? {
                Some(b) => Some(b),
                None => return Ok(None),
            },
            None => None,
        };
        let (&[1, n_gates, n_in], &[1, r_gates, hidden]) = (w.shape(), r.shape()) else {
            return Ok(None);
        };
        if n_gates != 4 * hidden || r_gates != n_gates {
            return Ok(None);
        }
        if b.as_ref().is_some_and(|b| b.shape() != [1, 2 * n_gates]) {
            return Ok(None);
        }
        let x = target.outlet_fact(inputs[0])?;
        if x.datum_type != f32::datum_type() || x.rank() != 3 {
            return Ok(None);
        }
        // For exactly one frame (a streaming plan) tract collapses its loop into a plain cell
        // (`LstmEpilogue`) that measured faster in Chromium than this operator (13.4 against
        // 17.2 µs a frame): keep it there, as tract does for its fused GRU.
        if x.shape[0] == 1.to_dim() {
            return Ok(None);
        }
        let plain = |t: &Tensor| -> TractResult<Vec<f32>> {
            Ok(t.to_plain_array_view::<f32>()?.iter().copied().collect())
        };
        let (w, r) = (plain(&w)?, plain(&r)?);
        let b = b.as_deref().map(plain).transpose()?;
        let weights = LstmWeights::from_onnx(n_in, hidden, &w, &r, b.as_deref());
        let op = LstmSequence {
            weights: Arc::new(weights),
            has_initial_h: common.optional_initial_h_input.is_some(),
            has_initial_c: common.optional_initial_c_input.is_some(),
            emit_y: common.optional_y_output.is_some(),
            emit_h: common.optional_y_h_output.is_some(),
            emit_c: common.optional_y_c_output.is_some(),
        };
        let mut op_inputs = tvec![inputs[0]];
        op_inputs.extend(common.optional_initial_h_input.map(|slot| inputs[slot]));
        op_inputs.extend(common.optional_initial_c_input.map(|slot| inputs[slot]));
        Ok(Some((op, op_inputs)))
    }
}

impl Expansion for FusedLstm {
    fn name(&self) -> StaticName {
        "LSTM".into()
    }

    fn validation(&self) -> Validation {
        Validation::Rounding
    }

    fn nboutputs(&self) -> TractResult<usize> {
        self.common.nboutputs()
    }

    fn rules<'r, 'p: 'r, 's: 'r>(
        &'s self,
        s: &mut Solver<'r>,
        inputs: &'p [TensorProxy],
        outputs: &'p [TensorProxy],
    ) -> InferenceResult {
        self.common.rules(s, inputs, outputs)
    }

    fn wire(
        &self,
        prefix: &str,
        target: &mut TypedModel,
        inputs: &[OutletId],
    ) -> TractResult<TVec<OutletId>> {
        match self.fused(target, inputs)? {
            Some((op, op_inputs)) => target.wire_node(prefix, op, &op_inputs),
            None => self.common.wire(prefix, target, inputs),
        }
    }
}

#[cfg(test)]
mod tests {
    use prost::Message;
    use tract_onnx::pb;
    use tract_onnx::prelude::*;

    const DEMO: &[u8] = include_bytes!("../../../assets/demo/model.onnx");

    /// The names of the operators tract runs for `proto`, over `frames` frames.
    fn planned_ops(proto: &pb::ModelProto, frames: usize) -> Vec<String> {
        let mut model = super::onnx().model_for_proto_model(proto).unwrap();
        model
            .set_input_fact(0, f32::fact([1, frames, 10]).into())
            .unwrap();
        let model = model.into_optimized().unwrap();
        model
            .nodes
            .iter()
            .map(|n| n.op.name().to_string())
            .collect()
    }

    fn demo() -> pb::ModelProto {
        pb::ModelProto::decode(DEMO).unwrap()
    }

    #[test]
    fn each_lstm_node_over_many_frames_becomes_one_fused_operator() {
        let ops = planned_ops(&demo(), 500);
        let fused = ops
            .iter()
            .filter(|op| *op == "HandscopeLstmSequence")
            .count();
        assert_eq!(fused, 2, "{ops:?}");
        assert!(
            !ops.iter().any(|op| op == "Scan" || op == "LstmEpilogue"),
            "tract's own LSTM remains in {ops:?}"
        );
    }

    #[test]
    fn one_frame_keeps_tracts_collapsed_cell() {
        let ops = planned_ops(&demo(), 1);
        assert!(
            !ops.iter().any(|op| op == "HandscopeLstmSequence"),
            "{ops:?}"
        );
        assert_eq!(
            ops.iter().filter(|op| *op == "LstmEpilogue").count(),
            2,
            "{ops:?}"
        );
    }

    #[test]
    fn a_node_outside_the_common_case_keeps_tracts_lowering() {
        let mut proto = demo();
        let graph = proto.graph.as_mut().unwrap();
        for node in graph.node.iter_mut().filter(|n| n.op_type == "LSTM") {
            node.attribute.push(pb::AttributeProto {
                name: "clip".to_owned(),
                f: 1e9,
                r#type: pb::attribute_proto::AttributeType::Float as i32,
                ..pb::AttributeProto::default()
            });
        }
        let ops = planned_ops(&proto, 500);
        assert!(
            !ops.iter().any(|op| op == "HandscopeLstmSequence"),
            "{ops:?}"
        );
        assert!(ops.iter().any(|op| op == "Scan"), "{ops:?}");
    }
}
