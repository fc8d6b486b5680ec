//! Back-propagation through one window recorded by [`super::cell::forward`].
//!
//! Per layer, from the top: a backward sweep over time turns the gradient with respect to the
//! layer's outputs into the gradients of its gate pre-activations for every frame
//! ([`gate_gradients`]); the one product in that sweep is each step's recurrent one over all
//! lanes. The weight gradients and the gradient passed to the layer below are then one product
//! each over the whole window ([`weight_gradients`]), e.g. `dW += Xᵀ · dZ`. Buffers are
//! time-major, `[t][lane][unit]`, as in the forward pass.

use super::cell::{LayerOffsets, Shape, Trace};
use crate::linalg::{Mat, gemm_blocked, gemm_lstm};

/// Adds to `grads` the gradient of the loss whose gradient with respect to the head's outputs is
/// `dy` (`t × lane × 2`), through the window `trace` recorded from input `x`. Gradients stop at
/// the window's start: the states carried in are constants (truncated back-propagation).
pub(crate) fn backward(
    shape: &Shape,
    params: &[f32],
    x: &[f32],
    trace: &Trace,
    dy: &[f32],
    grads: &mut [f32],
) {
    let n_rows = trace.n_steps * trace.n_lanes;
    if n_rows == 0 {
        return;
    }
    let mut dh_out = head_backward(shape, params, &trace.h[shape.n_layers - 1], dy, grads);
    let mut dz = vec![0.0; n_rows * 4 * shape.hidden];
    for layer in (0..shape.n_layers).rev() {
        let off = shape.layer(layer);
        gate_gradients(
            shape,
            &params[off.r..off.b_ih],
            trace,
            layer,
            &dh_out,
            &mut dz,
        );
        let input: &[f32] = if layer == 0 { x } else { &trace.h[layer - 1] };
        // The layer below's output gradient replaces this layer's, in the same buffer.
        let dx = if layer > 0 {
            dh_out.resize(n_rows * off.n_in, 0.0);
            Some(&mut dh_out[..])
        } else {
            None
        };
        weight_gradients(shape, params, &off, (input, trace, layer), &dz, grads, dx);
    }
}

/// Adds the head's gradients to `grads` and returns the gradient with respect to the top layer's
/// outputs `top` (`t × lane × h`).
fn head_backward(
    shape: &Shape,
    params: &[f32],
    top: &[f32],
    dy: &[f32],
    grads: &mut [f32],
) -> Vec<f32> {
    let h_units = shape.hidden;
    let head = shape.head();
    let head_w = &params[head..head + 2 * h_units];
    let mut dh_out = vec![0.0; top.len()];
    let (gw, gb) = grads[head..head + 2 * h_units + 2].split_at_mut(2 * h_units);
    for ((d, h_row), dh_row) in dy
        .chunks_exact(2)
        .zip(top.chunks_exact(h_units))
        .zip(dh_out.chunks_exact_mut(h_units))
    {
        gb[0] += d[0];
        gb[1] += d[1];
        for ((gw_row, w_row), (&hj, dh)) in gw
            .chunks_exact_mut(2)
            .zip(head_w.chunks_exact(2))
            .zip(h_row.iter().zip(dh_row.iter_mut()))
        {
            gw_row[0] += d[0] * hj;
            gw_row[1] += d[1] * hj;
            *dh = d[0] * w_row[0] + d[1] * w_row[1];
        }
    }
    dh_out
}

/// The backward sweep over time of one layer: from the gradient with respect to its outputs
/// `dh_out` (`t × lane × h`), the gradients of its gate pre-activations `dz` (`t × lane × 4h`).
/// `r` is the layer's transposed recurrent weights (`h × 4h`).
fn gate_gradients(
    shape: &Shape,
    r: &[f32],
    trace: &Trace,
    layer: usize,
    dh_out: &[f32],
    dz: &mut [f32],
) {
    let (h_units, g, n_lanes) = (shape.hidden, 4 * shape.hidden, trace.n_lanes);
    let step_units = n_lanes * h_units;
    let c = &trace.c[layer];
    // The recurrent weights untransposed (`4h × h`), so the product of every step reads them
    // contiguously.
    let r_rows: Vec<f32> = (0..g)
        .flat_map(|gate| r.chunks_exact(g).map(move |row| row[gate]))
        .collect();
    let r = Mat::new(&r_rows, g, h_units);
    // The gradients flowing back into the step before, through h and through c.
    let (mut dh_next, mut dc_next) = (vec![0.0; step_units], vec![0.0; step_units]);
    let arch = pulp::Arch::new();
    for t in (0..trace.n_steps).rev() {
        let units = t * step_units..(t + 1) * step_units;
        let c_prev = if t == 0 {
            &trace.c0[layer][..]
        } else {
            &c[units.start - step_units..units.start]
        };
        let dz_t = &mut dz[t * n_lanes * g..(t + 1) * n_lanes * g];
        let step = StepTrace {
            gates: &trace.gates[layer][t * n_lanes * g..(t + 1) * n_lanes * g],
            c_prev,
            tanh_c: &trace.tanh_c[layer][units.clone()],
        };
        arch.dispatch(StepGradients {
            h_units,
            step: &step,
            dh_out: &dh_out[units],
            dh_next: &dh_next,
            dc_next: &mut dc_next,
            dz: &mut *dz_t,
        });
        if t > 0 {
            gemm_blocked(Mat::new(dz_t, n_lanes, g), r, 0.0, &mut dh_next);
        }
    }
}

/// What [`StepGradients`] reads of one time step's forward pass, for all lanes.
struct StepTrace<'a> {
    /// Activated gates, `lane × 4h`.
    gates: &'a [f32],
    /// The cell states entering the step, `lane × h`.
    c_prev: &'a [f32],
    /// tanh of the cell states leaving it, `lane × h`.
    tanh_c: &'a [f32],
}

/// The gate pre-activations' gradients `dz` (`lane × 4h`) of one step, a kernel pulp compiles for
/// each instruction set (see [`crate::linalg`]).
struct StepGradients<'a, 's> {
    h_units: usize,
    step: &'a StepTrace<'s>,
    /// The gradient with respect to the step's outputs from above, `lane × h`.
    dh_out: &'a [f32],
    /// The gradient with respect to the outputs from the step after, `lane × h`.
    dh_next: &'a [f32],
    /// Comes in as the cell-state gradient from the step after and leaves as the one for the
    /// step before, `lane × h`.
    dc_next: &'a mut [f32],
    dz: &'a mut [f32],
}

impl pulp::WithSimd for StepGradients<'_, '_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        let StepGradients {
            h_units,
            step,
            dh_out,
            dh_next,
            dc_next,
            dz,
        } = self;
        let n = h_units;
        for (lane, (z, dz)) in step
            .gates
            .chunks_exact(4 * n)
            .zip(dz.chunks_exact_mut(4 * n))
            .enumerate()
        {
            let units = lane * n..(lane + 1) * n;
            // Every slice cut to exactly `n` values, so that LLVM drops the bounds checks and
            // vectorises the loop.
            let (i, f, gg, o) = (&z[..n], &z[n..2 * n], &z[2 * n..3 * n], &z[3 * n..4 * n]);
            let (dzi, rest) = dz.split_at_mut(n);
            let (dzf, rest) = rest.split_at_mut(n);
            let (dzg, dzo) = rest.split_at_mut(n);
            let (dzo, c_prev, tanh_c) = (
                &mut dzo[..n],
                &step.c_prev[units.clone()],
                &step.tanh_c[units.clone()],
            );
            let (dh_out, dh_next) = (&dh_out[units.clone()], &dh_next[units.clone()]);
            let dc_next = &mut dc_next[units];
            for k in 0..n {
                let dh = dh_out[k] + dh_next[k];
                let tc = tanh_c[k];
                let dc = dc_next[k] + dh * o[k] * (1.0 - tc * tc);
                dzi[k] = dc * gg[k] * i[k] * (1.0 - i[k]);
                dzf[k] = dc * c_prev[k] * f[k] * (1.0 - f[k]);
                dzg[k] = dc * i[k] * (1.0 - gg[k] * gg[k]);
                dzo[k] = dh * tc * o[k] * (1.0 - o[k]);
                dc_next[k] = dc * f[k];
            }
        }
    }
}

/// Adds one layer's weight and bias gradients to `grads`, each one product over the window, and
/// if asked sets `dx` (`t × lane × n_in`) to the gradient with respect to the layer's input.
/// `inputs` is the layer's input (`t × lane × n_in`), the trace and the layer's index.
fn weight_gradients(
    shape: &Shape,
    params: &[f32],
    off: &LayerOffsets,
    inputs: (&[f32], &Trace, usize),
    dz: &[f32],
    grads: &mut [f32],
    dx: Option<&mut [f32]>,
) {
    let (input, trace, layer) = inputs;
    let (h_units, g) = (shape.hidden, 4 * shape.hidden);
    let (n_rows, step_rows) = (trace.n_steps * trace.n_lanes, trace.n_lanes);
    let (gw, rest) = grads[off.w..].split_at_mut(off.r - off.w);
    let (gr, rest) = rest.split_at_mut(off.b_ih - off.r);
    let (gb_ih, rest) = rest.split_at_mut(g);
    let gb_hh = &mut rest[..g];
    for dz_row in dz.chunks_exact(g) {
        for ((a, b), d) in gb_ih.iter_mut().zip(gb_hh.iter_mut()).zip(dz_row) {
            *a += d;
            *b += d;
        }
    }
    gemm_lstm(
        Mat::new(input, n_rows, off.n_in).t(),
        Mat::new(dz, n_rows, g),
        1.0,
        gw,
    );
    // The recurrent weights saw the states before each step: h0, then the layer's own outputs.
    let (dz_first, dz_rest) = dz.split_at(step_rows * g);
    let h = &trace.h[layer];
    gemm_lstm(
        Mat::new(&trace.h0[layer], step_rows, h_units).t(),
        Mat::new(dz_first, step_rows, g),
        1.0,
        gr,
    );
    gemm_lstm(
        Mat::new(
            &h[..h.len() - step_rows * h_units],
            n_rows - step_rows,
            h_units,
        )
        .t(),
        Mat::new(dz_rest, n_rows - step_rows, g),
        1.0,
        gr,
    );
    if let Some(dx) = dx {
        let w = Mat::new(&params[off.w..off.r], off.n_in, g);
        gemm_lstm(Mat::new(dz, n_rows, g), w.t(), 0.0, dx);
    }
}
