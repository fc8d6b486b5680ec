//! Ordinary least squares with an intercept, as scikit-learn's `LinearRegression`.
//!
//! scikit-learn centres `X` and `y` and solves the centred problem with LAPACK's least squares;
//! we centre the same way in f64 and solve with a Householder QR written here (about 40 lines).
//! QR rather than the normal equations because it does not square the condition number; our own
//! rather than `nalgebra` because one small solve does not justify a large dependency to build for
//! wasm32. Agrees with scikit-learn to 1e-6 on `tests/data/linear.json`.

use crate::TrainError;
use crate::dataset::Rows;
use handscope_model_runtime::Dense;

/// A fitted linear model `y = coef · x + intercept`, one row of coefficients per target.
#[derive(Clone, Debug, PartialEq)]
pub struct Linear {
    coef: [Vec<f64>; 2],
    intercept: [f64; 2],
}

/// Relative size of a pivot below which its column counts as dependent on the ones before it.
const RANK_TOLERANCE: f64 = 1e-10;

impl Linear {
    /// Fits to the labelled rows.
    ///
    /// Errors with fewer rows than coefficients, or when a feature is constant or collinear.
    pub fn fit(rows: &Rows) -> Result<Linear, TrainError> {
        let (n, p) = (rows.len(), rows.n_features);
        if n < p + 1 {
            return Err(TrainError::TooFewFrames {
                model: "linear regression",
                needed: p + 1,
                found: n,
            });
        }
        let x_mean: Vec<f64> = (0..p)
            .map(|j| (0..n).map(|i| f64::from(rows.row(i)[j])).sum::<f64>() / n as f64)
            .collect();
        let y_mean = [0, 1].map(|k| rows.y.iter().map(|y| f64::from(y[k])).sum::<f64>() / n as f64);
        // Column-major centred design, so that Householder reflections run down contiguous columns.
        let mut a: Vec<f64> = (0..p)
            .flat_map(|j| (0..n).map(move |i| (j, i)))
            .map(|(j, i)| f64::from(rows.row(i)[j]) - x_mean[j])
            .collect();
        let mut b: [Vec<f64>; 2] =
            [0, 1].map(|k| rows.y.iter().map(|y| f64::from(y[k]) - y_mean[k]).collect());
        householder_qr(&mut a, &mut b, n, p)?;
        let coef = [0, 1].map(|k| back_substitute(&a, &b[k], n, p));
        let intercept = [0, 1]
            .map(|k| y_mean[k] - coef[k].iter().zip(&x_mean).map(|(c, m)| c * m).sum::<f64>());
        Ok(Linear { coef, intercept })
    }

    /// The coefficients of target `target` (0 opening, 1 compliance), one per feature.
    pub fn coef(&self, target: usize) -> &[f64] {
        &self.coef[target]
    }

    /// The intercepts `[y_o, y_c]`.
    pub fn intercept(&self) -> [f64; 2] {
        self.intercept
    }

    /// The estimate for one row of features.
    pub fn predict_row(&self, x: &[f32]) -> [f32; 2] {
        [0, 1].map(|k| {
            let sum: f64 = self.coef[k]
                .iter()
                .zip(x)
                .map(|(c, &x)| c * f64::from(x))
                .sum();
            (sum + self.intercept[k]) as f32
        })
    }

    /// The model as one dense layer to the two targets, in f32.
    pub fn to_onnx_layout(&self) -> Dense {
        Dense {
            n_in: self.coef[0].len(),
            n_out: 2,
            weights: self.coef.iter().flatten().map(|&c| c as f32).collect(),
            bias: self.intercept.iter().map(|&b| b as f32).collect(),
        }
    }
}

/// Reduces column-major `a` (`n × p`) to R in its upper triangle, applying the same reflections to
/// both columns of `b`. Errors when a column has (almost) nothing left after the ones before it.
fn householder_qr(
    a: &mut [f64],
    b: &mut [Vec<f64>; 2],
    n: usize,
    p: usize,
) -> Result<(), TrainError> {
    let scale = (0..p)
        .map(|j| {
            a[j * n..(j + 1) * n]
                .iter()
                .map(|v| v * v)
                .sum::<f64>()
                .sqrt()
        })
        .fold(0.0, f64::max);
    for j in 0..p {
        let (done, rest) = a.split_at_mut((j + 1) * n);
        let column = &mut done[j * n..];
        let norm = column[j..].iter().map(|v| v * v).sum::<f64>().sqrt();
        if norm <= RANK_TOLERANCE * scale {
            return Err(TrainError::Collinear { feature_idx: j });
        }
        let alpha = if column[j] > 0.0 { -norm } else { norm };
        // The reflector v = x - alpha e_j, kept in place of the column; then R_jj = alpha.
        column[j] -= alpha;
        let v = &column[j..];
        let v_norm_sq: f64 = v.iter().map(|v| v * v).sum();
        for target in rest
            .chunks_exact_mut(n)
            .chain(b.iter_mut().map(Vec::as_mut_slice))
        {
            reflect(v, v_norm_sq, &mut target[j..]);
        }
        column[j] = alpha;
    }
    Ok(())
}

/// Applies `I - 2 v vᵀ / (vᵀ v)` to `target`.
fn reflect(v: &[f64], v_norm_sq: f64, target: &mut [f64]) {
    let factor = 2.0 * v.iter().zip(&*target).map(|(v, t)| v * t).sum::<f64>() / v_norm_sq;
    for (t, v) in target.iter_mut().zip(v) {
        *t -= factor * v;
    }
}

/// Solves `R β = (Qᵀ b)[..p]`; R's diagonal is on the diagonal of `a` and its upper part above it
/// (the reflectors below the diagonal are ignored).
fn back_substitute(a: &[f64], b: &[f64], n: usize, p: usize) -> Vec<f64> {
    let mut beta = vec![0.0; p];
    for j in (0..p).rev() {
        let known: f64 = (j + 1..p).map(|l| a[l * n + j] * beta[l]).sum();
        beta[j] = (b[j] - known) / a[j * n + j];
    }
    beta
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(x: Vec<f32>, n_features: usize, y: Vec<[f32; 2]>) -> Rows {
        Rows {
            n_features,
            n_frames_total: y.len(),
            x,
            y,
        }
    }

    #[test]
    fn recovers_an_exact_plane_and_names_a_constant_feature() {
        let x: Vec<f32> = vec![0.0, 1.0, 1.0, 0.0, 2.0, 3.0, 5.0, -1.0];
        let y: Vec<[f32; 2]> = x
            .chunks(2)
            .map(|r| [2.0 * r[0] - r[1] + 0.5, -r[0] + 4.0 * r[1] - 1.0])
            .collect();
        let model = Linear::fit(&rows(x, 2, y)).unwrap();
        for (got, want) in model
            .coef(0)
            .iter()
            .chain(model.coef(1))
            .zip([2.0, -1.0, -1.0, 4.0])
        {
            assert!((got - want).abs() < 1e-9, "{got} vs {want}");
        }
        assert!((model.intercept()[0] - 0.5).abs() < 1e-9);
        assert_eq!(model.predict_row(&[1.0, 1.0]), [1.5, 2.0]);
        let constant = rows(vec![1.0, 3.0, 2.0, 3.0, 4.0, 3.0], 2, vec![[0.0; 2]; 3]);
        assert_eq!(
            Linear::fit(&constant),
            Err(TrainError::Collinear { feature_idx: 1 })
        );
    }
}
