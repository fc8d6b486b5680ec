//! A register-blocked matrix product for the LSTM's products, which are small in at least one
//! dimension: each time step's `lanes × hidden` times `hidden × 4·hidden`, and the window-wide
//! ones whose inner or outer side is a layer's width.
//!
//! Hand-written rather than matrixmultiply (which [`super::gemm`] uses): matrixmultiply packs
//! both operands into its own layout on every call and computes in fixed tiles, masking the
//! partial ones, which for a 16 × 32 × 128 product costs as much as the arithmetic. Here the
//! right operand is read in place, row by row, and two output rows are built a block of
//! [`VECTORS`] SIMD vectors at a time in accumulators kept in registers; each load of the right
//! operand serves both rows.
//!
//! The vectors are pulp's: one kernel, compiled for AVX2 and FMA (8 lanes, fused multiply-add)
//! when the CPU has them, found at run time, and for simd128 (4 lanes, multiply then add) in
//! wasm32; other CPUs get pulp's scalar fallback. pulp's dispatch is safe Rust, where
//! `#[target_feature]` would need `unsafe`, which the workspace denies.

use pulp::Simd;

use super::Mat;

/// SIMD vectors of an output row one block holds; two rows are built together, so 8
/// accumulators, which hide the multiply-add's latency and leave registers for the operands.
/// Under Node, blocks of 16 columns (4 vectors of simd128) beat 32 and 64.
const VECTORS: usize = 4;

/// Rows of the right operand per pass over the output: a pass reads `K_CHUNK × n` of it for
/// every output row, so it should stay in the first-level cache (64 × 128 floats is 32 KiB).
const K_CHUNK: usize = 64;

/// `c = a · b + beta · c` for row-major `c` (`m × n`); with `beta` 0, `c` need not be
/// initialised. `a` may be either layout; `b` is read in place when row-major and copied into
/// row-major order first when it is a transpose.
///
/// Panics (a bug in the caller) when the shapes do not agree.
pub fn gemm_blocked(a: Mat<'_>, b: Mat<'_>, beta: f32, c: &mut [f32]) {
    pulp::Arch::new().dispatch(Product { a, b, beta, c });
}

/// [`gemm_blocked`]'s arguments, as the kernel pulp compiles once per instruction set.
struct Product<'a, 'b, 'c> {
    a: Mat<'a>,
    b: Mat<'b>,
    beta: f32,
    c: &'c mut [f32],
}

impl pulp::WithSimd for Product<'_, '_, '_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) {
        let Product { a, b, beta, c } = self;
        multiply(simd, a, b, beta, c);
    }
}

/// The body of [`gemm_blocked`] for the instruction set `simd`.
#[inline(always)]
fn multiply<S: Simd>(simd: S, a: Mat<'_>, b: Mat<'_>, beta: f32, c: &mut [f32]) {
    let (m, k) = a.0.dim();
    let (k_b, n) = b.0.dim();
    assert!(
        k == k_b && c.len() == m * n,
        "({m} × {k}) · ({k_b} × {n}) into {} values",
        c.len()
    );
    if beta == 0.0 {
        c.fill(0.0);
    } else if beta != 1.0 {
        c.iter_mut().for_each(|v| *v *= beta);
    }
    if m == 0 || n == 0 || k == 0 {
        return;
    }
    let packed;
    let b_rows = match b.row_major() {
        Some(rows) => rows,
        None => {
            packed = b.0.iter().copied().collect::<Vec<f32>>();
            &packed[..]
        }
    };
    let (a_data, a_strides) = strided(a);
    let a_at = |i: usize, r: usize| a_data[i * a_strides[0] + r * a_strides[1]];
    let mut a_pairs = [[0.0; 2]; K_CHUNK];
    for k0 in (0..k).step_by(K_CHUNK) {
        let k1 = (k0 + K_CHUNK).min(k);
        let b_chunk = &b_rows[k0 * n..k1 * n];
        let a_pairs = &mut a_pairs[..k1 - k0];
        let mut row_pairs = c.chunks_exact_mut(2 * n);
        for (pair, c_rows) in (&mut row_pairs).enumerate() {
            // Gathered first, so that the product's loop reads both operands in order.
            for (r, values) in (k0..k1).zip(a_pairs.iter_mut()) {
                *values = [a_at(2 * pair, r), a_at(2 * pair + 1, r)];
            }
            let (c0, c1) = c_rows.split_at_mut(n);
            multiply_add_rows(simd, a_pairs, b_chunk, n, (c0, c1));
        }
        // An odd last row goes with a row of zeros into scratch space.
        let last = row_pairs.into_remainder();
        if !last.is_empty() {
            for (r, values) in (k0..k1).zip(a_pairs.iter_mut()) {
                *values = [a_at(m - 1, r), 0.0];
            }
            multiply_add_rows(simd, a_pairs, b_chunk, n, (last, &mut vec![0.0; n]));
        }
    }
}

/// `a`'s values in memory order and its row and column strides.
#[inline(always)]
fn strided(a: Mat<'_>) -> (&[f32], [usize; 2]) {
    let data =
        a.0.to_slice_memory_order()
            .expect("a Mat borrows a contiguous slice");
    let strides = [0, 1].map(|axis| {
        usize::try_from(a.0.stride_of(ndarray::Axis(axis))).expect("a Mat has positive strides")
    });
    (data, strides)
}

/// `c0 += Σ_r a_pairs[r][0] · b_rows[r]` and `c1 += Σ_r a_pairs[r][1] · b_rows[r]`, for the
/// rows of `b_rows` (`n` values each), in blocks of [`VECTORS`] SIMD vectors: each vector of
/// `b_rows` is loaded once for both rows (in wasm32 a sixth off the training time against one
/// row at a time), and the block's 8 accumulators hide the latency of the multiply-adds, fused
/// where the CPU has FMA.
#[inline(always)]
fn multiply_add_rows<S: Simd>(
    simd: S,
    a_pairs: &[[f32; 2]],
    b_rows: &[f32],
    n: usize,
    c: (&mut [f32], &mut [f32]),
) {
    let block = VECTORS * S::F32_LANES;
    let (mut blocks0, mut blocks1) = (c.0.chunks_exact_mut(block), c.1.chunks_exact_mut(block));
    for (block_idx, (c0, c1)) in (&mut blocks0).zip(&mut blocks1).enumerate() {
        let (c0, c1) = (vectors_mut::<S>(c0), vectors_mut::<S>(c1));
        let (mut acc0, mut acc1) = (*c0, *c1);
        let start = block_idx * block;
        for (&[v0, v1], b_row) in a_pairs.iter().zip(b_rows.chunks_exact(n)) {
            let (weights, _) = S::as_simd_f32s(&b_row[start..start + block]);
            let weights: &[S::f32s; VECTORS] = weights.try_into().expect("a block of VECTORS");
            let (v0, v1) = (simd.splat_f32s(v0), simd.splat_f32s(v1));
            for ((acc0, acc1), &weight) in acc0.iter_mut().zip(&mut acc1).zip(weights) {
                *acc0 = simd.mul_add_e_f32s(v0, weight, *acc0);
                *acc1 = simd.mul_add_e_f32s(v1, weight, *acc1);
            }
        }
        (*c0, *c1) = (acc0, acc1);
    }
    let (tail0, tail1) = (blocks0.into_remainder(), blocks1.into_remainder());
    let start = n - tail0.len();
    for (&[v0, v1], b_row) in a_pairs.iter().zip(b_rows.chunks_exact(n)) {
        for ((c0, c1), &weight) in tail0.iter_mut().zip(tail1.iter_mut()).zip(&b_row[start..]) {
            *c0 += v0 * weight;
            *c1 += v1 * weight;
        }
    }
}

/// One block of a row (`VECTORS` vectors' worth of values) as vectors.
#[inline(always)]
fn vectors_mut<S: Simd>(block: &mut [f32]) -> &mut [S::f32s; VECTORS] {
    let (vectors, _) = S::as_mut_simd_f32s(block);
    vectors.try_into().expect("a block of VECTORS")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::gemm;

    /// Compares with matrixmultiply over every layout, sizes around the block and chunk edges, on
    /// this CPU's instruction set (AVX2 and FMA where it has them) and on pulp's scalar fallback.
    #[test]
    fn agrees_with_gemm_in_every_layout() {
        for (m, k, n) in [
            (1, 1, 1),
            (3, 5, 7),
            (16, 32, 128),
            (5, 128, 32),
            (6, 130, 40),
            (2, 64, 33),
        ] {
            let a: Vec<f32> = (0..m * k).map(|v| (v % 13) as f32 * 0.25 - 1.0).collect();
            let b: Vec<f32> = (0..k * n).map(|v| (v % 7) as f32 * 0.5 - 1.5).collect();
            let c0: Vec<f32> = (0..m * n).map(|v| (v % 5) as f32).collect();
            let a_layouts = [Mat::new(&a, m, k), Mat::new(&a, k, m).t()];
            let b_layouts = [Mat::new(&b, k, n), Mat::new(&b, n, k).t()];
            for a in a_layouts {
                for b in b_layouts {
                    for beta in [0.0, 1.0, 0.5] {
                        let (mut want, mut got, mut scalar) = (c0.clone(), c0.clone(), c0.clone());
                        gemm(1.0, a, b, beta, &mut want);
                        gemm_blocked(a, b, beta, &mut got);
                        multiply(pulp::Scalar::new(), a, b, beta, &mut scalar);
                        for ((w, g), s) in want.iter().zip(&got).zip(&scalar) {
                            assert!((w - g).abs() <= 1e-4 * w.abs().max(1.0), "{w} vs {g}");
                            assert!((w - s).abs() <= 1e-4 * w.abs().max(1.0), "{w} vs {s}");
                        }
                    }
                }
            }
        }
    }
}
