//! The gates' σ and tanh over slices, branch-free so that LLVM vectorises them.
//!
//! `f32::exp` and `f32::tanh` are calls into libm, one value at a time; in training they took
//! about a third of the time once the products were batched. Here eˣ follows Cephes' `expf`, with
//! the rounding and the scaling by 2ⁿ done in integer arithmetic so every step maps onto SIMD
//! lanes (SSE2 or simd128), and tanh is `2σ(2x) - 1`, so that one loop over a row of all four
//! gates activates them all. σ keeps a relative error of a few units in the last place; tanh's
//! error is absolute, about 1e-7, as `1 - 2 / (e²ˣ + 1)` has near 0. The tests hold both to
//! `f32::exp` and `f32::tanh`.

/// Adds the biases to one row of gate pre-activations and activates it in place,
/// `z ← t · σ(t · (z + b)) + 1 - t`, where `t` is [`gate_scales`]: 1 gives σ (gates i, f, o), 2
/// gives tanh (gate g).
#[inline(always)]
pub(super) fn gates_in_place(z: &mut [f32], bias: &[f32], scales: &[f32]) {
    for ((z, &b), &t) in z.iter_mut().zip(bias).zip(scales) {
        *z = t * sigmoid(t * (*z + b)) + (1.0 - t);
    }
}

/// The per-gate `t` of [`gates_in_place`] for gates i, f, g, o of `h_units` units each.
pub(super) fn gate_scales(h_units: usize) -> Vec<f32> {
    (0..4 * h_units)
        .map(|unit| if unit / h_units == 2 { 2.0 } else { 1.0 })
        .collect()
}

/// `v ← tanh(v)` for every value.
#[inline(always)]
pub(super) fn tanh_in_place(values: &mut [f32]) {
    for v in values {
        *v = 2.0 * sigmoid(2.0 * *v) - 1.0;
    }
}

/// σ(x) = 1 / (1 + e⁻ˣ).
#[inline(always)]
fn sigmoid(x: f32) -> f32 {
    1.0 / (1.0 + exp(-x))
}

/// `1.5 · 2²³`: adding it rounds a float of magnitude below 2²² to an integer, which then sits in
/// the low mantissa bits.
const ROUNDER: f32 = 12_582_912.0;

/// eˣ, with `x` clamped to where the result is a normal float.
#[inline(always)]
fn exp(x: f32) -> f32 {
    // Cody–Waite: ln 2 in a part exact in few bits and a correction.
    const LN2_HI: f32 = 0.693_359_4;
    const LN2_LO: f32 = -2.121_944_4e-4;
    let x = x.clamp(-87.3, 88.3);
    let shifted = x * std::f32::consts::LOG2_E + ROUNDER;
    let n = shifted - ROUNDER;
    let r = x - n * LN2_HI - n * LN2_LO;
    let p = ((((1.987_569_1e-4 * r + 1.398_199_9e-3) * r + 8.333_452e-3) * r + 4.166_579_6e-2) * r
        + 1.666_666_5e-1)
        * r
        + 0.5;
    let e_r = p * r * r + r + 1.0;
    let n_bits = shifted.to_bits().wrapping_sub(ROUNDER.to_bits());
    e_r * f32::from_bits(n_bits.wrapping_add(127) << 23)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sigmoid_and_tanh_match_libm() {
        let scales = gate_scales(1);
        let (mut worst_sigmoid, mut worst_tanh) = (0f32, 0f32);
        for step in -40_000..=40_000 {
            let x = step as f32 * 1e-3;
            let mut gates = [x; 4];
            gates_in_place(&mut gates, &[0.0; 4], &scales);
            let mut tanh = [x];
            tanh_in_place(&mut tanh);
            let sigmoid = 1.0 / (1.0 + (-x).exp());
            for got in [gates[0], gates[1], gates[3]] {
                worst_sigmoid = worst_sigmoid.max((got - sigmoid).abs() / sigmoid);
            }
            for got in [gates[2], tanh[0]] {
                worst_tanh = worst_tanh.max((got - x.tanh()).abs());
            }
        }
        assert!(worst_sigmoid < 1e-6, "σ: relative error {worst_sigmoid:e}");
        assert!(worst_tanh < 2e-7, "tanh: absolute error {worst_tanh:e}");
        let mut extremes = [-1e4, -100.0, 100.0, 1e4, 0.0];
        tanh_in_place(&mut extremes);
        assert_eq!(extremes, [-1.0, -1.0, 1.0, 1.0, 0.0]);
        let mut extremes = [-1e4, 1e4, -1e4, 1e4];
        gates_in_place(&mut extremes, &[0.0; 4], &scales);
        assert!(extremes[0] < 1e-37 && extremes[1] == 1.0, "{extremes:?}");
        assert_eq!(extremes[2..], [-1.0, 1.0]);
    }
}
