//! The stacked LSTM's forward arithmetic over a window of frames for a batch of lanes, keeping
//! what back-propagation ([`super::backward`]) needs.
//!
//! Parameters live in one flat vector (for Adam and the gradient check). Per layer: the input
//! weights transposed, `n_in × 4h`; the recurrent weights transposed, `h × 4h`; the input biases
//! and the recurrent biases, `4h` each; gates in PyTorch's order i, f, g, o. Then the head's
//! weights transposed, `h × 2`, and its 2 biases. Transposed, the gate pre-activations of a block
//! of rows are one row-major product: inputs (`rows × n_in`) times weights (`n_in × 4h`).
//!
//! Buffers are time-major, `[t][lane][unit]`, so one time step of all lanes is one block of rows:
//! a layer projects the inputs of the whole window in one product, then adds each step's
//! recurrent product over all lanes at once, the one part that must wait for the step before.

use super::activation::{gate_scales, gates_in_place, tanh_in_place};
use crate::linalg::{Mat, gemm_blocked, gemm_lstm};
/// The network's sizes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shape {
    /// Inputs per frame.
    pub n_in: usize,
    /// Hidden units per layer.
    pub hidden: usize,
    /// Stacked layers.
    pub n_layers: usize,
}

/// Where one layer's tensors start in the flat parameter vector.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct LayerOffsets {
    pub n_in: usize,
    pub w: usize,
    pub r: usize,
    pub b_ih: usize,
    pub b_hh: usize,
}

impl Shape {
    pub(crate) fn layer_n_in(&self, layer: usize) -> usize {
        if layer == 0 { self.n_in } else { self.hidden }
    }

    fn layer_len(&self, layer: usize) -> usize {
        let g = 4 * self.hidden;
        (self.layer_n_in(layer) + self.hidden) * g + 2 * g
    }

    pub(crate) fn layer(&self, layer: usize) -> LayerOffsets {
        let g = 4 * self.hidden;
        let w = (0..layer).map(|l| self.layer_len(l)).sum::<usize>();
        let n_in = self.layer_n_in(layer);
        let r = w + n_in * g;
        let b_ih = r + self.hidden * g;
        LayerOffsets {
            n_in,
            w,
            r,
            b_ih,
            b_hh: b_ih + g,
        }
    }

    /// Offset of the head's transposed weights (`h × 2`); its biases follow them.
    pub(crate) fn head(&self) -> usize {
        (0..self.n_layers).map(|l| self.layer_len(l)).sum()
    }

    /// Number of parameters, two biases per gate as PyTorch and ONNX count them.
    pub fn n_params(&self) -> usize {
        self.head() + 2 * self.hidden + 2
    }
}

/// The hidden and cell states of every layer for a batch of lanes: `[layer][lane][unit]`.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    /// Hidden states.
    pub h: Vec<f32>,
    /// Cell states.
    pub c: Vec<f32>,
}

impl State {
    /// All zeros, as a sequence starts.
    pub fn zeros(shape: &Shape, n_lanes: usize) -> State {
        let n = shape.n_layers * n_lanes * shape.hidden;
        State {
            h: vec![0.0; n],
            c: vec![0.0; n],
        }
    }
}

/// What the forward pass keeps of one window for the backward pass.
#[derive(Clone, Debug, Default)]
pub(crate) struct Trace {
    pub n_steps: usize,
    pub n_lanes: usize,
    /// Per layer: the states before the window (`lane × h`).
    pub(super) h0: Vec<Vec<f32>>,
    pub(super) c0: Vec<Vec<f32>>,
    /// Per layer: activated gates (`t × lane × 4h`), cell states, their tanh and the outputs.
    pub(super) gates: Vec<Vec<f32>>,
    pub(super) c: Vec<Vec<f32>>,
    pub(super) tanh_c: Vec<Vec<f32>>,
    pub(super) h: Vec<Vec<f32>>,
    /// The head's outputs, `t × lane × 2`.
    pub y: Vec<f32>,
}

/// Runs the window `x` (`n_steps × n_lanes × n_in`) from `state`, leaving the final states in
/// `state` and everything else in `trace`.
pub(crate) fn forward(
    shape: &Shape,
    params: &[f32],
    x: &[f32],
    n_lanes: usize,
    state: &mut State,
    trace: &mut Trace,
) {
    trace.n_steps = x.len() / (n_lanes * shape.n_in);
    trace.n_lanes = n_lanes;
    for buffers in [
        &mut trace.h0,
        &mut trace.c0,
        &mut trace.gates,
        &mut trace.c,
        &mut trace.tanh_c,
        &mut trace.h,
    ] {
        buffers.resize(shape.n_layers, Vec::new());
    }
    for layer in 0..shape.n_layers {
        let span = layer * n_lanes * shape.hidden..(layer + 1) * n_lanes * shape.hidden;
        copy_into(&mut trace.h0[layer], &state.h[span.clone()]);
        copy_into(&mut trace.c0[layer], &state.c[span.clone()]);
        let (below, rest) = trace.h.split_at_mut(layer);
        let input: &[f32] = if layer == 0 { x } else { &below[layer - 1] };
        let out = LayerTrace {
            gates: &mut trace.gates[layer],
            c: &mut trace.c[layer],
            tanh_c: &mut trace.tanh_c[layer],
            h: &mut rest[0],
        };
        let states = (&mut state.h[span.clone()], &mut state.c[span]);
        layer_forward(shape, params, layer, input, states, out);
    }
    head_forward(shape, params, &trace.h[shape.n_layers - 1], &mut trace.y);
}

/// Steps per window when only the outputs are wanted ([`outputs`]): long enough for large
/// products, short enough that the trace stays in cache.
const OUTPUT_WINDOW: usize = 100;

/// The head's outputs (`n_steps × n_lanes × 2`) for `x` (`n_steps × n_lanes × n_in`) from zero
/// state, run window by window through one reused trace.
pub(crate) fn outputs(shape: &Shape, params: &[f32], x: &[f32], n_lanes: usize) -> Vec<f32> {
    let mut state = State::zeros(shape, n_lanes);
    let mut trace = Trace::default();
    let mut y = Vec::with_capacity(x.len() / shape.n_in.max(1) * 2);
    for window in x.chunks(OUTPUT_WINDOW * n_lanes * shape.n_in) {
        forward(shape, params, window, n_lanes, &mut state, &mut trace);
        y.extend_from_slice(&trace.y);
    }
    y
}

/// Copies `from` into a reused buffer, reallocating only when it grows.
fn copy_into(buffer: &mut Vec<f32>, from: &[f32]) {
    buffer.clear();
    buffer.extend_from_slice(from);
}

/// One layer's buffers in a [`Trace`].
struct LayerTrace<'a> {
    gates: &'a mut Vec<f32>,
    c: &'a mut Vec<f32>,
    tanh_c: &'a mut Vec<f32>,
    h: &'a mut Vec<f32>,
}

/// Runs one layer over the window; `states` (`lane × h` each) go in and come out updated.
fn layer_forward(
    shape: &Shape,
    params: &[f32],
    layer: usize,
    input: &[f32],
    states: (&mut [f32], &mut [f32]),
    out: LayerTrace<'_>,
) {
    let (h_units, g) = (shape.hidden, 4 * shape.hidden);
    let off = shape.layer(layer);
    let (h_state, c_state) = states;
    let n_lanes = h_state.len() / h_units;
    let n_rows = input.len() / off.n_in;
    out.gates.resize(n_rows * g, 0.0);
    for buffer in [&mut *out.c, &mut *out.tanh_c, &mut *out.h] {
        buffer.resize(n_rows * h_units, 0.0);
    }
    let (w, r) = (&params[off.w..off.r], &params[off.r..off.b_ih]);
    let (b_ih, b_hh) = (&params[off.b_ih..off.b_hh], &params[off.b_hh..off.b_hh + g]);
    // The biases join in the activation pass, which reads every pre-activation anyway.
    let bias: Vec<f32> = b_ih.iter().zip(b_hh).map(|(bi, bh)| bi + bh).collect();
    gemm_lstm(
        Mat::new(input, n_rows, off.n_in),
        Mat::new(w, off.n_in, g),
        0.0,
        out.gates,
    );
    let r = Mat::new(r, h_units, g);
    let scales = gate_scales(h_units);
    let step_units = n_lanes * h_units;
    let arch = pulp::Arch::new();
    for (t, z) in out.gates.chunks_exact_mut(n_lanes * g).enumerate() {
        gemm_blocked(Mat::new(h_state, n_lanes, h_units), r, 1.0, z);
        let units = t * step_units..(t + 1) * step_units;
        arch.dispatch(CellStep {
            bias: &bias,
            scales: &scales,
            z,
            c_state: &mut *c_state,
            c: &mut out.c[units.clone()],
            tanh_c: &mut out.tanh_c[units.clone()],
            h: &mut out.h[units.clone()],
        });
        h_state.copy_from_slice(&out.h[units]);
    }
}

/// One time step of every lane, a kernel pulp compiles for each instruction set (see
/// [`crate::linalg`]): adds the summed biases to the pre-activations `z` and activates them in
/// place (σ, σ, tanh, σ for i, f, g, o, as `scales` says), updates the cell states `c_state` and
/// writes the new cell states, their tanh and the outputs.
struct CellStep<'a> {
    /// The two biases summed and [`gate_scales`], `4h` each.
    bias: &'a [f32],
    scales: &'a [f32],
    /// Pre-activations, `lane × 4h`.
    z: &'a mut [f32],
    /// The cell states carried from step to step, `lane × h`.
    c_state: &'a mut [f32],
    /// This step's cell states, their tanh and the outputs in the trace, `lane × h` each.
    c: &'a mut [f32],
    tanh_c: &'a mut [f32],
    h: &'a mut [f32],
}

impl pulp::WithSimd for CellStep<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let CellStep {
            bias,
            scales,
            z,
            c_state,
            c,
            tanh_c,
            h,
        } = self;
        let h_units = scales.len() / 4;
        for (lane, z) in z.chunks_exact_mut(4 * h_units).enumerate() {
            gates_in_place(z, bias, scales);
            let (i, rest) = z.split_at(h_units);
            let (f, rest) = rest.split_at(h_units);
            let gg = &rest[..h_units];
            for (((c, &i), &f), &gg) in c_state[lane * h_units..(lane + 1) * h_units]
                .iter_mut()
                .zip(i)
                .zip(f)
                .zip(gg)
            {
                *c = f * *c + i * gg;
            }
        }
        c.copy_from_slice(c_state);
        tanh_c.copy_from_slice(c_state);
        tanh_in_place(tanh_c);
        for (lane, (h, tanh_c)) in h
            .chunks_exact_mut(h_units)
            .zip(tanh_c.chunks_exact(h_units))
            .enumerate()
        {
            let o = &z[lane * 4 * h_units + 3 * h_units..(lane + 1) * 4 * h_units];
            for ((h, &o), &tc) in h.iter_mut().zip(o).zip(tanh_c.iter()) {
                *h = o * tc;
            }
        }
    }
}

fn head_forward(shape: &Shape, params: &[f32], top: &[f32], y: &mut Vec<f32>) {
    let head = shape.head();
    let (w, b) = (
        &params[head..head + 2 * shape.hidden],
        &params[head + 2 * shape.hidden..head + 2 * shape.hidden + 2],
    );
    y.clear();
    for h_row in top.chunks_exact(shape.hidden) {
        let mut out = [b[0], b[1]];
        for (&hj, w_row) in h_row.iter().zip(w.chunks_exact(2)) {
            out[0] += hj * w_row[0];
            out[1] += hj * w_row[1];
        }
        y.extend_from_slice(&out);
    }
}
