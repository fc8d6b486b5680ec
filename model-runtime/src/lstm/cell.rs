//! The arithmetic of one LSTM layer, step by step over plain slices.
//!
//! ONNX orders the gates i, o, f, c. Each step computes all four pre-activations at once,
//! `gates = b + W·x + R·h`, then `i, o, f = σ(…)`, `c̃ = tanh(…)`, `c = f⊙c + i⊙c̃` and
//! `h = o⊙tanh(c)`. The weights are packed once so that the product is a run of multiply-adds
//! over contiguous blocks of gates that the compiler vectorises (SSE natively, simd128 in wasm32).

use tract_onnx::prelude::{Tensor, TractResult};
use tract_onnx::tract_core::tract_linalg::element_wise::ElementWise;
use tract_onnx::tract_core::tract_linalg::routines::Func;

/// Gates computed together: their accumulators stay in registers across the whole product.
const BLOCK: usize = 32;

/// One layer's weights, packed for the step.
///
/// `packed` holds, for each block of [`BLOCK`] gates, the rows of `W` then `R` restricted to
/// that block, `(n_in + hidden) × BLOCK` values, so the product reads memory in order. Gates
/// beyond `4 × hidden` (padding up to a whole block) have zero weights.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct LstmWeights {
    n_in: usize,
    hidden: usize,
    packed: Vec<f32>,
    /// Input and recurrent biases summed, padded like the gates.
    bias: Vec<f32>,
}

impl LstmWeights {
    /// Packs ONNX's `W` (`[4h, n_in]`), `R` (`[4h, h]`) and `B` (`[8h]`: `Wb` then `Rb`) of
    /// one direction.
    pub(crate) fn from_onnx(
        n_in: usize,
        hidden: usize,
        w: &[f32],
        r: &[f32],
        b: Option<&[f32]>,
    ) -> LstmWeights {
        let n_gates = 4 * hidden;
        let n_blocks = n_gates.div_ceil(BLOCK);
        let n_rows = n_in + hidden;
        let mut packed = vec![0.0; n_blocks * n_rows * BLOCK];
        for (block_idx, block) in packed.chunks_exact_mut(n_rows * BLOCK).enumerate() {
            for (row_idx, row) in block.chunks_exact_mut(BLOCK).enumerate() {
                for (lane, value) in row.iter_mut().enumerate() {
                    let gate = block_idx * BLOCK + lane;
                    if gate < n_gates {
                        *value = if row_idx < n_in {
                            w[gate * n_in + row_idx]
                        } else {
                            r[gate * hidden + row_idx - n_in]
                        };
                    }
                }
            }
        }
        let mut bias = vec![0.0; n_blocks * BLOCK];
        if let Some(b) = b {
            for (gate, sum) in bias.iter_mut().take(n_gates).enumerate() {
                *sum = b[gate] + b[n_gates + gate];
            }
        }
        LstmWeights {
            n_in,
            hidden,
            packed,
            bias,
        }
    }

    pub(crate) fn n_in(&self) -> usize {
        self.n_in
    }

    pub(crate) fn hidden(&self) -> usize {
        self.hidden
    }

    /// `gates = bias + W·x + R·h`, into `gates` of the padded length.
    fn pre_activations(&self, x: &[f32], h: &[f32], gates: &mut [f32]) {
        let n_rows = self.n_in + self.hidden;
        let blocks = self.packed.chunks_exact(n_rows * BLOCK);
        let outputs = gates.chunks_exact_mut(BLOCK);
        for ((block, out), bias) in blocks.zip(outputs).zip(self.bias.chunks_exact(BLOCK)) {
            let mut acc = [0.0_f32; BLOCK];
            acc.copy_from_slice(bias);
            let (w, r) = block.split_at(self.n_in * BLOCK);
            multiply_add(&mut acc, w, x);
            multiply_add(&mut acc, r, h);
            out.copy_from_slice(&acc);
        }
    }
}

/// `acc += Σ_k values[k] · rows[k]`, rows of [`BLOCK`] weights one after the other.
#[inline(always)]
fn multiply_add(acc: &mut [f32; BLOCK], rows: &[f32], values: &[f32]) {
    for (row, &value) in rows.chunks_exact(BLOCK).zip(values) {
        for (acc, weight) in acc.iter_mut().zip(row) {
            *acc += value * weight;
        }
    }
}

/// The buffers and activation kernels a layer's steps reuse.
pub(crate) struct Cell {
    /// tract's own vectorised kernels, the ones its step-by-step LSTM uses.
    sigmoid: Box<dyn ElementWise<f32>>,
    tanh: Box<dyn ElementWise<f32>>,
    /// Tensors, not `Vec`s, for their alignment: the kernels run aligned blocks in place and
    /// copy any unaligned head or tail through a buffer of their own.
    gates: Tensor,
    tanh_c: Tensor,
}

/// Alignment of the scratch buffers: the widest SIMD register tract's kernels use (AVX-512).
const ALIGNMENT: usize = 64;

impl Cell {
    pub(crate) fn new() -> TractResult<Cell> {
        Ok(Cell {
            sigmoid: Func::Sigmoid.ew_f32()?,
            tanh: Func::Tanh.ew_f32()?,
            gates: Tensor::zero_aligned::<f32>(&[0], ALIGNMENT)?,
            tanh_c: Tensor::zero_aligned::<f32>(&[0], ALIGNMENT)?,
        })
    }

    /// One step of the layer with `weights`: reads `x` and updates `h` and `c` in place.
    pub(crate) fn step(
        &mut self,
        weights: &LstmWeights,
        x: &[f32],
        h: &mut [f32],
        c: &mut [f32],
    ) -> TractResult<()> {
        let hidden = weights.hidden;
        if self.gates.len() != weights.bias.len() {
            self.gates = Tensor::zero_aligned::<f32>(&[weights.bias.len()], ALIGNMENT)?;
            self.tanh_c = Tensor::zero_aligned::<f32>(&[hidden], ALIGNMENT)?;
        }
        let mut gates = self.gates.try_as_plain_ram_mut()?;
        let gates = gates.as_slice_mut::<f32>()?;
        let mut tanh_c = self.tanh_c.try_as_plain_ram_mut()?;
        let tanh_c = tanh_c.as_slice_mut::<f32>()?;
        weights.pre_activations(x, h, gates);
        let (sigmoid_gates, candidate) = gates[..4 * hidden].split_at_mut(3 * hidden);
        self.sigmoid.run(sigmoid_gates)?;
        self.tanh.run(candidate)?;
        let (input, rest) = sigmoid_gates.split_at(hidden);
        let (output, forget) = rest.split_at(hidden);
        for ((((c, f), i), g), tanh_c) in c
            .iter_mut()
            .zip(forget)
            .zip(input)
            .zip(&*candidate)
            .zip(tanh_c.iter_mut())
        {
            *c = f * *c + i * g;
            *tanh_c = *c;
        }
        self.tanh.run(tanh_c)?;
        for ((h, o), tanh_c) in h.iter_mut().zip(output).zip(&*tanh_c) {
            *h = o * tanh_c;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The textbook LSTM step in f64 with exact activations.
    fn reference_step(
        n_in: usize,
        hidden: usize,
        (w, r, b): (&[f32], &[f32], &[f32]),
        x: &[f32],
        h: &mut [f64],
        c: &mut [f64],
    ) {
        let sigmoid = |v: f64| 1.0 / (1.0 + (-v).exp());
        let gate = |g: usize| -> f64 {
            let mut sum = f64::from(b[g]) + f64::from(b[4 * hidden + g]);
            sum += (0..n_in)
                .map(|k| f64::from(w[g * n_in + k]) * f64::from(x[k]))
                .sum::<f64>();
            sum += (0..hidden)
                .map(|k| f64::from(r[g * hidden + k]) * h[k])
                .sum::<f64>();
            sum
        };
        let pre: Vec<f64> = (0..4 * hidden).map(gate).collect();
        for j in 0..hidden {
            let (i, o, f) = (
                sigmoid(pre[j]),
                sigmoid(pre[hidden + j]),
                sigmoid(pre[2 * hidden + j]),
            );
            c[j] = f * c[j] + i * pre[3 * hidden + j].tanh();
            h[j] = o * c[j].tanh();
        }
    }

    fn values(n: usize, scale: f32) -> Vec<f32> {
        (0..n).map(|i| ((i as f32) * scale).sin() * 0.4).collect()
    }

    /// Hidden sizes whose gates fill whole blocks and ones that need padding.
    #[test]
    fn steps_follow_the_textbook_recurrence() {
        for (n_in, hidden) in [(10, 32), (3, 5), (7, 1), (32, 32)] {
            let w = values(4 * hidden * n_in, 0.37);
            let r = values(4 * hidden * hidden, 0.23);
            let b = values(8 * hidden, 0.71);
            let weights = LstmWeights::from_onnx(n_in, hidden, &w, &r, Some(&b));
            let mut cell = Cell::new().unwrap();
            let (mut h, mut c) = (vec![0.0_f32; hidden], vec![0.0_f32; hidden]);
            let (mut h_ref, mut c_ref) = (vec![0.0_f64; hidden], vec![0.0_f64; hidden]);
            for t in 0..50 {
                let x = values(n_in, 0.13 * (t + 1) as f32);
                cell.step(&weights, &x, &mut h, &mut c).unwrap();
                reference_step(n_in, hidden, (&w, &r, &b), &x, &mut h_ref, &mut c_ref);
            }
            let worst = h
                .iter()
                .zip(&h_ref)
                .chain(c.iter().zip(&c_ref))
                .map(|(got, want)| (f64::from(*got) - want).abs())
                .fold(0.0, f64::max);
            assert!(
                worst < 1e-5,
                "n_in {n_in}, hidden {hidden}: worst {worst:e}"
            );
        }
    }
}
