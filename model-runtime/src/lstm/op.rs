//! The whole-sequence LSTM as a tract operator.

use std::sync::Arc;

use tract_onnx::tract_core::internal::*;

use super::cell::{Cell, LstmWeights};

/// ONNX's LSTM (one forward direction, default activations, no peepholes) over a whole
/// sequence in one call, with constant weights packed once when the model is built.
///
/// Inputs: `X` `[frames, batch, n_in]`, then `initial_h` and `initial_c` `[1, batch, hidden]`
/// where the node has them (zeros otherwise). Outputs: those of `Y` `[frames, 1, batch, hidden]`,
/// `Y_h` and `Y_c` `[1, batch, hidden]` the node asks for, in that order. Stateless, as ONNX
/// defines it: the caller carries the state through `initial_h`/`initial_c` and `Y_h`/`Y_c`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct LstmSequence {
    pub(crate) weights: Arc<LstmWeights>,
    pub(crate) has_initial_h: bool,
    pub(crate) has_initial_c: bool,
    pub(crate) emit_y: bool,
    pub(crate) emit_h: bool,
    pub(crate) emit_c: bool,
}

// f32 weights have no total order, but two ops are the same op only if every weight is the
// same value, which `PartialEq` checks.
impl Eq for LstmSequence {}

impl Op for LstmSequence {
    fn name(&self) -> StaticName {
        "HandscopeLstmSequence".into()
    }

    fn info(&self) -> TractResult<Vec<String>> {
        Ok(vec![format!(
            "n_in={} hidden={}",
            self.weights.n_in(),
            self.weights.hidden()
        )])
    }

    op_as_typed_op!();
}

impl EvalOp for LstmSequence {
    op_out_of_plan!();

    fn eval(&self, _ctx: &EvalContext, inputs: TVec<TValue>) -> TractResult<TVec<TValue>> {
        self.run(&mut Cell::new()?, &inputs)
    }
}

impl LstmSequence {
    fn run(&self, cell: &mut Cell, inputs: &[TValue]) -> TractResult<TVec<TValue>> {
        let (n_in, hidden) = (self.weights.n_in(), self.weights.hidden());
        let x = inputs[0].to_plain_array_view::<f32>()?;
        let &[n_frames, batch, width] = x.shape() else {
            bail!(
                "LSTM input X should be [frames, batch, {n_in}], is {:?}",
                x.shape()
            );
        };
        ensure!(
            width == n_in,
            "LSTM input X has {width} features, W expects {n_in}"
        );
        let x = x.as_standard_layout();
        let x = x.as_slice().context("LSTM input X is not contiguous")?;
        let mut next_input = 1;
        let mut initial = |present: bool| -> TractResult<Tensor> {
            let shape = [1, batch, hidden];
            if !present {
                return Tensor::zero::<f32>(&shape);
            }
            let mut values = inputs[next_input].clone().into_tensor();
            next_input += 1;
            ensure!(
                values.len() == batch * hidden,
                "LSTM initial state has {} values, expected batch {batch} × hidden {hidden}",
                values.len()
            );
            values.set_shape(&shape)?;
            Ok(values)
        };
        let mut h = initial(self.has_initial_h)?;
        let mut c = initial(self.has_initial_c)?;
        let mut y = Tensor::zero::<f32>(&if self.emit_y {
            [n_frames, 1, batch, hidden]
        } else {
            [0, 1, batch, hidden]
        })?;
        {
            let (mut h, mut c, mut y) = (
                h.try_as_plain_ram_mut()?,
                c.try_as_plain_ram_mut()?,
                y.try_as_plain_ram_mut()?,
            );
            let (h, c, y) = (
                h.as_slice_mut::<f32>()?,
                c.as_slice_mut::<f32>()?,
                y.as_slice_mut::<f32>()?,
            );
            for lane in 0..batch {
                let h = &mut h[lane * hidden..][..hidden];
                let c = &mut c[lane * hidden..][..hidden];
                for frame in 0..n_frames {
                    let x = &x[(frame * batch + lane) * n_in..][..n_in];
                    cell.step(&self.weights, x, h, c)?;
                    if self.emit_y {
                        y[(frame * batch + lane) * hidden..][..hidden].copy_from_slice(h);
                    }
                }
            }
        }
        let mut outputs = tvec![];
        for (emit, tensor) in [(self.emit_y, y), (self.emit_h, h), (self.emit_c, c)] {
            if emit {
                outputs.push(tensor.into_tvalue());
            }
        }
        Ok(outputs)
    }
}

impl TypedOp for LstmSequence {
    fn output_facts(&self, inputs: &[&TypedFact]) -> TractResult<TVec<TypedFact>> {
        let x = inputs[0];
        ensure!(
            x.rank() == 3,
            "LSTM input X should have rank 3, has {}",
            x.rank()
        );
        let (frames, batch) = (x.shape[0].clone(), x.shape[1].clone());
        let hidden = self.weights.hidden().to_dim();
        let state = || f32::fact([1.to_dim(), batch.clone(), hidden.clone()]);
        let mut facts = tvec![];
        if self.emit_y {
            facts.push(f32::fact([
                frames.clone(),
                1.to_dim(),
                batch.clone(),
                hidden.clone(),
            ]));
        }
        for emit in [self.emit_h, self.emit_c] {
            if emit {
                facts.push(state());
            }
        }
        Ok(facts)
    }

    as_op!();
}
