//! The LSTM one frame at a time over the ONNX operator's layout, with the state carried by the
//! caller's runner: what the exported model computes per `run`. Written from the operator's
//! equations, independently of the training code, so the two checking each other also checks the
//! layout conversion.

use crate::linalg::dot;
use handscope_model_runtime::{Dense, LstmLayer};

/// A streaming LSTM: the ONNX-layout weights and the current state.
#[derive(Clone, Debug, PartialEq)]
pub struct LstmStream {
    layers: Vec<LstmLayer>,
    head: Dense,
    /// Per layer the hidden state, then the cell state.
    state: Vec<(Vec<f32>, Vec<f32>)>,
}

impl LstmStream {
    /// A runner from zero state.
    pub fn new(layers: Vec<LstmLayer>, head: Dense) -> LstmStream {
        let state = layers
            .iter()
            .map(|l| (vec![0.0; l.hidden], vec![0.0; l.hidden]))
            .collect();
        LstmStream {
            layers,
            head,
            state,
        }
    }

    /// Feeds one frame (missing values already imputed) and returns the estimate `[y_o, y_c]`.
    pub fn step(&mut self, x: &[f32]) -> [f32; 2] {
        let mut input = x.to_vec();
        for (layer, (h, c)) in self.layers.iter().zip(&mut self.state) {
            let n = layer.hidden;
            // Gate pre-activation of ONNX gate `gate` (0 i, 1 o, 2 f, 3 c) for unit `unit`.
            let pre = |gate: usize, unit: usize| {
                let row = gate * n + unit;
                dot(&layer.w[row * layer.n_in..(row + 1) * layer.n_in], &input)
                    + dot(&layer.r[row * n..(row + 1) * n], h)
                    + layer.bias[row]
                    + layer.bias[4 * n + row]
            };
            let sigmoid = |v: f32| 1.0 / (1.0 + (-v).exp());
            let gates: Vec<[f32; 4]> = (0..n)
                .map(|unit| {
                    [
                        sigmoid(pre(0, unit)),
                        sigmoid(pre(1, unit)),
                        sigmoid(pre(2, unit)),
                        pre(3, unit).tanh(),
                    ]
                })
                .collect();
            for (unit, [i, o, f, cand]) in gates.into_iter().enumerate() {
                c[unit] = f * c[unit] + i * cand;
                h[unit] = o * c[unit].tanh();
            }
            input.clone_from(h);
        }
        let mut out = [0.0; 2];
        crate::linalg::apply_dense(&self.head, &input, &mut out);
        out
    }

    /// Back to zero state, as at the start of a sequence.
    pub fn reset(&mut self) {
        for (h, c) in &mut self.state {
            h.fill(0.0);
            c.fill(0.0);
        }
    }
}
