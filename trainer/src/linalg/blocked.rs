//! A register-blocked matrix product for the LSTM's products, which are small in at least one
//! dimension: each time step's `lanes × hidden` times `hidden × 4·hidden`, and the window-wide
//! ones whose inner or outer side is a layer's width.
//!
//! Hand-written rather than matrixmultiply (which [`super::gemm`] uses): matrixmultiply packs
//! both operands into its own layout on every call and computes in fixed tiles, masking the
//! partial ones, which for a 16 × 32 × 128 product costs as much as the arithmetic. Its wasm32
//! kernel is 4 lanes wide without FMA, so there it has no edge to pay for that; under Node it
//! took two thirds of the LSTM's training time. Here the right operand is read in place, row by
//! row, and each output row is built [`BLOCK`] columns at a time in an accumulator array that
//! LLVM keeps in SIMD registers (8 of simd128's 16 bytes, 8 of SSE2's), the pattern
//! model-runtime's LSTM cell uses. No unsafe: the blocks are borrowed as fixed-size arrays, so
//! the inner loop has no bounds checks.

use super::Mat;

/// Columns of the output one accumulator array holds.
const BLOCK: usize = 32;

/// Rows of the right operand per pass over the output: a pass reads `K_CHUNK × n` of it for
/// every output row, so it should stay in the first-level cache (64 × 128 floats is 32 KiB).
const K_CHUNK: usize = 64;

/// `c = a · b + beta · c` for row-major `c` (`m × n`); with `beta` 0, `c` need not be
/// initialised. `a` may be either layout; `b` is read in place when row-major and copied into
/// row-major order first when it is a transpose.
///
/// Panics (a bug in the caller) when the shapes do not agree.
pub fn gemm_blocked(a: Mat<'_>, b: Mat<'_>, beta: f32, c: &mut [f32]) {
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
    let mut a_values = [0.0; K_CHUNK];
    for k0 in (0..k).step_by(K_CHUNK) {
        let k1 = (k0 + K_CHUNK).min(k);
        let b_chunk = &b_rows[k0 * n..k1 * n];
        let a_values = &mut a_values[..k1 - k0];
        for (i, c_row) in c.chunks_exact_mut(n).enumerate() {
            // Gathered first, so that the product's loop reads both operands in order.
            for (r, value) in (k0..k1).zip(a_values.iter_mut()) {
                *value = a_data[i * a_strides[0] + r * a_strides[1]];
            }
            multiply_add_row(a_values, b_chunk, n, c_row);
        }
    }
}

/// `a`'s values in memory order and its row and column strides.
fn strided(a: Mat<'_>) -> (&[f32], [usize; 2]) {
    let data =
        a.0.to_slice_memory_order()
            .expect("a Mat borrows a contiguous slice");
    let strides = [0, 1].map(|axis| {
        usize::try_from(a.0.stride_of(ndarray::Axis(axis))).expect("a Mat has positive strides")
    });
    (data, strides)
}

/// `c_row += Σ_r a_row[r] · b_rows[r]`, for the rows of `b_rows` (`n` values each).
#[inline(always)]
fn multiply_add_row(a_row: &[f32], b_rows: &[f32], n: usize, c_row: &mut [f32]) {
    let mut blocks = c_row.chunks_exact_mut(BLOCK);
    for (block_idx, c_block) in (&mut blocks).enumerate() {
        let c_block: &mut [f32; BLOCK] = c_block.try_into().expect("chunks of BLOCK");
        let mut acc = *c_block;
        let start = block_idx * BLOCK;
        for (&value, b_row) in a_row.iter().zip(b_rows.chunks_exact(n)) {
            let b_block: &[f32; BLOCK] = b_row[start..start + BLOCK]
                .try_into()
                .expect("a block of BLOCK");
            for (acc, &weight) in acc.iter_mut().zip(b_block) {
                *acc += value * weight;
            }
        }
        *c_block = acc;
    }
    let tail = blocks.into_remainder();
    let start = n - tail.len();
    for (&value, b_row) in a_row.iter().zip(b_rows.chunks_exact(n)) {
        for (c, &weight) in tail.iter_mut().zip(&b_row[start..]) {
            *c += value * weight;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linalg::gemm;

    /// Compares with matrixmultiply over every layout, sizes around the block and chunk edges.
    #[test]
    fn agrees_with_gemm_in_every_layout() {
        for (m, k, n) in [
            (1, 1, 1),
            (3, 5, 7),
            (16, 32, 128),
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
                        let (mut want, mut got) = (c0.clone(), c0.clone());
                        gemm(1.0, a, b, beta, &mut want);
                        gemm_blocked(a, b, beta, &mut got);
                        for (w, g) in want.iter().zip(&got) {
                            assert!((w - g).abs() <= 1e-4 * w.abs().max(1.0), "{w} vs {g}");
                        }
                    }
                }
            }
        }
    }
}
