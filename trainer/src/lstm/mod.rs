//! The paper's stateful LSTM: 2 stacked layers of 32 units and a linear head to `(y_o, y_c)`.
//!
//! Written here rather than with burn or candle: no Rust framework exports ONNX (docs/design.md, The model), and
//! both are large to build for wasm32 and slow to compile on 2 cores. The network is small
//! (14,146 parameters), so a compact f32 implementation ([`cell`] forward, [`backward`]) trains
//! it in 0.83–0.92× single-threaded PyTorch's time per epoch (`cargo bench -p
//! handscope-trainer`): each time step's products run over all lanes at once, in SIMD kernels
//! picked for the CPU ([`crate::linalg`]), and everything that need not wait for the step before
//! is one product over the whole window.
//!
//! Weights are stored in PyTorch's gate order (i, f, g, o), transposed for the inner loops;
//! [`Lstm::to_onnx_layout`] gives them in the ONNX operator's layout (i, o, f, c) and
//! [`LstmStream`] runs that layout one frame at a time, as the exported model streams.
//! Training is in [`train`].

mod activation;
mod backward;
mod cell;
mod stream;
mod train;

use rand::Rng as _;
use rand::SeedableRng as _;
use rand_chacha::ChaCha8Rng;

pub use cell::{Shape, State};
pub use stream::LstmStream;
pub use train::{Batch, LstmConfig, LstmReport, TbpttPlan};

use crate::dataset::Sequence;
use handscope_model_runtime::{Dense, LstmLayer};

/// A stateful LSTM regressor.
#[derive(Clone, Debug, PartialEq)]
pub struct Lstm {
    shape: Shape,
    params: Vec<f32>,
}

/// PyTorch's gate order within the 4h rows, as positions in ONNX's order (i, o, f, c): PyTorch's
/// i, f, g, o go to ONNX rows 0, 2, 3, 1.
const PYTORCH_TO_ONNX_GATE: [usize; 4] = [0, 2, 3, 1];

impl Lstm {
    /// A network with PyTorch's initialisation: every weight and bias uniform in ±1/√hidden
    /// (the head's bound 1/√fan_in is the same number).
    pub fn init(shape: Shape, seed: u64) -> Lstm {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let bound = 1.0 / (shape.hidden as f32).sqrt();
        let params = (0..shape.n_params())
            .map(|_| rng.random_range(-bound..bound))
            .collect();
        Lstm { shape, params }
    }

    /// The network's sizes.
    pub fn shape(&self) -> Shape {
        self.shape
    }

    /// Number of trainable parameters (two biases per gate).
    pub fn n_params(&self) -> usize {
        self.params.len()
    }

    /// The estimates for a whole sequence (row-major features, `n_in` per frame, missing values
    /// already imputed), starting from zero state.
    pub fn predict(&self, features: &[f32]) -> Vec<[f32; 2]> {
        cell::outputs(&self.shape, &self.params, features, 1)
            .chunks_exact(2)
            .map(|y| [y[0], y[1]])
            .collect()
    }

    /// A streaming runner over the ONNX layout, starting from zero state.
    pub fn stream(&self) -> LstmStream {
        let (layers, head) = self.to_onnx_layout();
        LstmStream::new(layers, head)
    }

    /// The layers in the ONNX LSTM operator's layout and the head as a dense layer.
    pub fn to_onnx_layout(&self) -> (Vec<LstmLayer>, Dense) {
        let h = self.shape.hidden;
        let g = 4 * h;
        let layers = (0..self.shape.n_layers)
            .map(|layer| {
                let off = self.shape.layer(layer);
                let reorder = |transposed: &[f32], n_cols: usize| -> Vec<f32> {
                    let mut out = vec![0.0; g * n_cols];
                    for (col, row_t) in transposed.chunks_exact(g).enumerate() {
                        for (unit, &value) in row_t.iter().enumerate() {
                            let onnx_row = PYTORCH_TO_ONNX_GATE[unit / h] * h + unit % h;
                            out[onnx_row * n_cols + col] = value;
                        }
                    }
                    out
                };
                let bias = [off.b_ih, off.b_hh]
                    .iter()
                    .flat_map(|&start| reorder(&self.params[start..start + g], 1))
                    .collect();
                LstmLayer {
                    n_in: off.n_in,
                    hidden: h,
                    w: reorder(&self.params[off.w..off.r], off.n_in),
                    r: reorder(&self.params[off.r..off.b_ih], h),
                    bias,
                }
            })
            .collect();
        let head = self.shape.head();
        let head_t = &self.params[head..head + 2 * h];
        let head = Dense {
            n_in: h,
            n_out: 2,
            weights: (0..2)
                .flat_map(|out| head_t.chunks_exact(2).map(move |row| row[out]))
                .collect(),
            bias: self.params[head + 2 * h..].to_vec(),
        };
        (layers, head)
    }

    /// The parameters as PyTorch's `state_dict` of `nn.LSTM(n_in, hidden, n_layers)` followed by
    /// `nn.Linear(hidden, 2)` names them (`weight_ih_l0`, …, `head.weight`, `head.bias`), each
    /// row-major in PyTorch's shape.
    pub fn to_pytorch_layout(&self) -> Vec<(String, Vec<f32>)> {
        let g = 4 * self.shape.hidden;
        let transpose = |t: &[f32], n_cols: usize| -> Vec<f32> {
            (0..n_cols)
                .flat_map(|out_col| t.chunks_exact(n_cols).map(move |row| row[out_col]))
                .collect()
        };
        let mut named = Vec::new();
        for layer in 0..self.shape.n_layers {
            let off = self.shape.layer(layer);
            let p = &self.params;
            named.push((
                format!("lstm.weight_ih_l{layer}"),
                transpose(&p[off.w..off.r], g),
            ));
            named.push((
                format!("lstm.weight_hh_l{layer}"),
                transpose(&p[off.r..off.b_ih], g),
            ));
            named.push((
                format!("lstm.bias_ih_l{layer}"),
                p[off.b_ih..off.b_hh].to_vec(),
            ));
            named.push((
                format!("lstm.bias_hh_l{layer}"),
                p[off.b_hh..off.b_hh + g].to_vec(),
            ));
        }
        let head = self.shape.head();
        let h = self.shape.hidden;
        named.push((
            "head.weight".into(),
            transpose(&self.params[head..head + 2 * h], 2),
        ));
        named.push(("head.bias".into(), self.params[head + 2 * h..].to_vec()));
        named
    }

    /// The masked mean squared error of the model over `sequences`, each from zero state.
    pub fn loss(&self, sequences: &[Sequence]) -> f64 {
        let batch = Batch::from_sequences(sequences);
        train::batch_loss(self, &batch)
    }
}

#[cfg(test)]
mod tests;
