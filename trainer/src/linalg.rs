//! The few f32 kernels the models need. The vector ones are written so that LLVM vectorises them
//! (native SIMD, and wasm32's simd128, which the workspace enables): independent accumulators in
//! `dot`, contiguous `axpy`. Matrix–matrix products go to matrixmultiply through ndarray
//! ([`gemm`]): its packed micro-kernels pick AVX2/FMA at run time natively and simd128 in wasm32,
//! which loops of `axpy` cannot. Each time step's products in the LSTM, small in every
//! dimension, go to [`gemm_blocked`] instead, and in wasm32 so do its window-wide ones
//! ([`gemm_lstm`]). A framework would bring no more than this for networks of this size.
//!
//! Kernels that run at every time step are pulp [`WithSimd`](pulp::WithSimd) ops: pulp compiles
//! each for the instruction sets it may meet and picks one at run time, safely (a
//! `#[target_feature]` function would need `unsafe`, which the workspace denies). On x86-64 with
//! AVX2 and FMA their loops run 8 lanes wide, where x86-64's baseline, SSE2, has 4; in wasm32,
//! simd128 is fixed at build time. LLVM applies the instruction set only to code inlined into
//! the op, hence the `#[inline(always)]` on what they call.

mod blocked;

pub use blocked::gemm_blocked;

use handscope_model_runtime::Dense;
use ndarray::ArrayView2;
use ndarray::ShapeBuilder as _;

/// Lanes of independent partial sums in [`dot`]: float addition is not associative, so LLVM
/// vectorises a reduction only when the code itself keeps separate sums.
const LANES: usize = 8;

/// The dot product of two slices of equal length.
pub fn dot(a: &[f32], b: &[f32]) -> f32 {
    let mut acc = [0f32; LANES];
    let (a_chunks, b_chunks) = (a.chunks_exact(LANES), b.chunks_exact(LANES));
    let tail: f32 = a_chunks
        .remainder()
        .iter()
        .zip(b_chunks.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in a_chunks.zip(b_chunks) {
        for lane in 0..LANES {
            acc[lane] += x[lane] * y[lane];
        }
    }
    acc.iter().sum::<f32>() + tail
}

/// `y += alpha · x`.
pub fn axpy(alpha: f32, x: &[f32], y: &mut [f32]) {
    for (y, x) in y.iter_mut().zip(x) {
        *y += alpha * x;
    }
}

/// A matrix borrowed from a slice: row-major, or the transpose of a row-major one.
#[derive(Clone, Copy, Debug)]
pub struct Mat<'a>(ArrayView2<'a, f32>);

impl<'a> Mat<'a> {
    /// The row-major `n_rows × n_cols` matrix in `data`.
    ///
    /// Panics (a bug in the caller) unless `data` holds exactly `n_rows · n_cols` values.
    pub fn new(data: &'a [f32], n_rows: usize, n_cols: usize) -> Mat<'a> {
        assert_eq!(data.len(), n_rows * n_cols, "a {n_rows} × {n_cols} matrix");
        Mat(
            ArrayView2::from_shape((n_rows, n_cols).strides((n_cols, 1)), data)
                .expect("the length is checked above"),
        )
    }

    /// The transpose, without copying.
    pub fn t(self) -> Mat<'a> {
        Mat(self.0.reversed_axes())
    }

    /// The values in row-major order, if that is how they are stored.
    fn row_major(self) -> Option<&'a [f32]> {
        self.0.to_slice()
    }

    /// The rows, in order.
    pub fn rows(self) -> impl Iterator<Item = ndarray::ArrayView1<'a, f32>> {
        self.0.into_outer_iter()
    }
}

/// `c = alpha · a · b + beta · c` for row-major `c`; with `beta` 0, `c` need not be initialised.
///
/// Panics (a bug in the caller) when the shapes do not agree.
pub fn gemm(alpha: f32, a: Mat<'_>, b: Mat<'_>, beta: f32, c: &mut [f32]) {
    let (n_rows, n_cols) = (a.0.nrows(), b.0.ncols());
    let mut c = ndarray::ArrayViewMut2::from_shape((n_rows, n_cols), c)
        .expect("c holds a.n_rows × b.n_cols values");
    ndarray::linalg::general_mat_mul(alpha, &a.0, &b.0, beta, &mut c);
}

/// The LSTM's window-wide products: matrixmultiply natively, whose packed AVX2/FMA kernels edge
/// out [`gemm_blocked`] once a product spans a whole window (`cargo bench -p handscope-trainer`:
/// 0.040 s per epoch with every product blocked, 0.038 s this way); [`gemm_blocked`] in wasm32,
/// where matrixmultiply's kernel is no wider than ours and its packing and masked edge tiles
/// are pure overhead (under Node 0.09 s per epoch against 0.125 s).
pub fn gemm_lstm(a: Mat<'_>, b: Mat<'_>, beta: f32, c: &mut [f32]) {
    if cfg!(target_arch = "wasm32") {
        gemm_blocked(a, b, beta, c);
    } else {
        gemm(1.0, a, b, beta, c);
    }
}

/// `out = W x + b` for one input row `x` of `layer`.
pub fn apply_dense(layer: &Dense, x: &[f32], out: &mut [f32]) {
    for ((out, row), bias) in out
        .iter_mut()
        .zip(layer.weights.chunks_exact(layer.n_in))
        .zip(&layer.bias)
    {
        *out = bias + dot(row, x);
    }
}

/// `out[r, :] = a[r, :] · Wᵀ + bias` for row-major `a` (`rows × n_in`) and `w` (`n_out × n_in`).
pub fn dense_forward(a: &[f32], n_in: usize, w: &[f32], bias: &[f32], out: &mut [f32]) {
    let n_out = bias.len();
    let n_rows = a.len() / n_in;
    for out_row in out.chunks_exact_mut(n_out) {
        out_row.copy_from_slice(bias);
    }
    gemm(
        1.0,
        Mat::new(a, n_rows, n_in),
        Mat::new(w, n_out, n_in).t(),
        1.0,
        out,
    );
}

/// Gradients of [`dense_forward`]: adds `deltaᵀ · a` to `grad_w` and the column sums of `delta`
/// to `grad_b`; if `grad_a` is given, sets it to `delta · W`.
pub fn dense_backward(
    a: &[f32],
    w: &[f32],
    delta: &[f32],
    grads: (&mut [f32], &mut [f32]),
    grad_a: Option<&mut [f32]>,
) {
    let (grad_w, grad_b) = grads;
    let n_out = grad_b.len();
    let n_in = w.len() / n_out;
    let n_rows = delta.len() / n_out;
    let delta = Mat::new(delta, n_rows, n_out);
    gemm(1.0, delta.t(), Mat::new(a, n_rows, n_in), 1.0, grad_w);
    for d_row in delta.rows() {
        for (gb, d) in grad_b.iter_mut().zip(d_row) {
            *gb += d;
        }
    }
    if let Some(grad_a) = grad_a {
        gemm(1.0, delta, Mat::new(w, n_out, n_in), 0.0, grad_a);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dot_handles_remainders_and_dense_agrees_with_hand_sums() {
        let a: Vec<f32> = (0..11).map(|i| i as f32).collect();
        assert_eq!(dot(&a, &a), (0..11).map(|i| (i * i) as f32).sum::<f32>());
        let mut out = [0.0; 2];
        dense_forward(
            &[1.0, 2.0],
            2,
            &[1.0, 0.0, 3.0, -1.0],
            &[0.5, 0.0],
            &mut out,
        );
        assert_eq!(out, [1.5, 1.0]);
        let (mut gw, mut gb, mut ga) = ([0.0; 4], [0.0; 2], [0.0; 2]);
        let w = [1.0, 0.0, 3.0, -1.0];
        dense_backward(
            &[1.0, 2.0],
            &w,
            &[1.0, 2.0],
            (&mut gw, &mut gb),
            Some(&mut ga),
        );
        assert_eq!(
            (gw, gb, ga),
            ([1.0, 2.0, 2.0, 4.0], [1.0, 2.0], [7.0, -2.0])
        );
    }

    #[test]
    fn gemm_agrees_with_hand_sums_through_transposes() {
        // a = [[1, 2, 3], [4, 5, 6]], b = aᵀ.
        let a = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let mut c = [1.0; 4];
        gemm(1.0, Mat::new(&a, 2, 3), Mat::new(&a, 2, 3).t(), 1.0, &mut c);
        assert_eq!(c, [15.0, 33.0, 33.0, 78.0]);
        let mut c = [f32::NAN; 9];
        gemm(2.0, Mat::new(&a, 2, 3).t(), Mat::new(&a, 2, 3), 0.0, &mut c);
        assert_eq!(c, [34.0, 44.0, 54.0, 44.0, 58.0, 72.0, 54.0, 72.0, 90.0]);
    }
}
