//! Support vector regression with scikit-learn's defaults, fitted by smartcore, one per target.
//!
//! scikit-learn's `SVR()`: RBF kernel, C = 1, ε = 0.1, tol = 1e-3, gamma = 'scale', i.e.
//! 1 / (n_features · X.var()) with the variance over every value of the training matrix. smartcore
//! reproduces it (docs/design.md, Toolchain) and builds for wasm32 (linfa-svm pulls rand 0.8, whose getrandom 0.2
//! does not). Its solver keeps a kernel cache of full rows, so time and memory grow with the
//! square of the rows: minutes and gigabytes at 18,000 frames. We therefore fit on at most
//! `max_rows` rows (3,000 by default), evenly spaced over the labelled frames, and say so in the
//! report.
//!
//! smartcore's fitted `SVR` borrows its parameters and training matrix, so it cannot be kept in a
//! model; we read its support vectors, dual weights and intercept out through its serde
//! serialisation and predict with our own copy of the decision function,
//! `b + Σ wᵢ·exp(-γ‖x - svᵢ‖²)`, checked against smartcore's `predict` in a test.

use serde_json::Value;
use smartcore::linalg::basic::matrix::DenseMatrix;
use smartcore::svm::Kernels;
use smartcore::svm::svr::{SVR, SVRParameters};

use crate::TrainError;
use crate::dataset::Rows;

/// The SVR's settings; the default is scikit-learn's plus our row limit.
#[derive(Clone, Debug, PartialEq)]
pub struct SvrConfig {
    /// Regularisation.
    pub c: f64,
    /// Width of the insensitive tube.
    pub epsilon: f64,
    /// The solver's stopping tolerance.
    pub tol: f64,
    /// Most training rows; more are subsampled evenly.
    pub max_rows: usize,
}

impl Default for SvrConfig {
    fn default() -> SvrConfig {
        SvrConfig {
            c: 1.0,
            epsilon: 0.1,
            tol: 1e-3,
            max_rows: 3000,
        }
    }
}

/// A fitted pair of SVRs, one per target.
#[derive(Clone, Debug, PartialEq)]
pub struct Svr {
    n_features: usize,
    gamma: f64,
    targets: [Decision; 2],
}

/// One target's decision function.
#[derive(Clone, Debug, PartialEq)]
struct Decision {
    /// Support vectors, row-major.
    support: Vec<f64>,
    weights: Vec<f64>,
    bias: f64,
}

/// What the SVR was trained on.
#[derive(Clone, Debug, PartialEq)]
pub struct SvrReport {
    /// Rows the SVRs were fitted on.
    pub n_rows_used: usize,
    /// Labelled rows available.
    pub n_rows_available: usize,
    /// The RBF kernel's gamma ('scale').
    pub gamma: f64,
    /// Support vectors of each target's SVR.
    pub n_support: [usize; 2],
}

impl Svr {
    /// Fits one SVR per target to (a subsample of) the labelled rows.
    ///
    /// Errors with fewer than 2 rows, constant features, or when smartcore fails.
    pub fn fit(config: &SvrConfig, rows: &Rows) -> Result<(Svr, SvrReport), TrainError> {
        let n_available = rows.len();
        if n_available < 2 {
            return Err(TrainError::TooFewFrames {
                model: "SVR",
                needed: 2,
                found: n_available,
            });
        }
        let n_used = n_available.min(config.max_rows.max(2));
        let picked: Vec<usize> = (0..n_used).map(|i| i * n_available / n_used).collect();
        let p = rows.n_features;
        let x: Vec<f64> = picked
            .iter()
            .flat_map(|&i| rows.row(i).iter().map(|&v| f64::from(v)))
            .collect();
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        let variance = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64;
        if variance <= 0.0 {
            return Err(TrainError::Collinear { feature_idx: 0 });
        }
        let gamma = 1.0 / (p as f64 * variance);
        let matrix = DenseMatrix::new(n_used, p, x, false).map_err(|e| svr_error(0, e))?;
        let mut targets = Vec::with_capacity(2);
        for target in 0..2 {
            let y: Vec<f64> = picked
                .iter()
                .map(|&i| f64::from(rows.y[i][target]))
                .collect();
            targets.push(fit_one(config, gamma, &matrix, &y, target)?);
        }
        let [opening, compliance]: [Decision; 2] = targets
            .try_into()
            .map_err(|_| svr_error(0, "two targets expected"))?;
        let report = SvrReport {
            n_rows_used: n_used,
            n_rows_available: n_available,
            gamma,
            n_support: [opening.weights.len(), compliance.weights.len()],
        };
        let svr = Svr {
            n_features: p,
            gamma,
            targets: [opening, compliance],
        };
        Ok((svr, report))
    }

    /// Features per row the model takes.
    pub fn n_features(&self) -> usize {
        self.n_features
    }

    /// The estimate for one row of features.
    pub fn predict_row(&self, x: &[f32]) -> [f32; 2] {
        let x: Vec<f64> = x.iter().map(|&v| f64::from(v)).collect();
        let mut out = [0.0; 2];
        for (out, decision) in out.iter_mut().zip(&self.targets) {
            let sum: f64 = decision
                .support
                .chunks_exact(self.n_features)
                .zip(&decision.weights)
                .map(|(sv, w)| {
                    let d2: f64 = sv.iter().zip(&x).map(|(a, b)| (a - b).powi(2)).sum();
                    w * (-self.gamma * d2).exp()
                })
                .sum();
            *out = (decision.bias + sum) as f32;
        }
        out
    }
}

fn fit_one(
    config: &SvrConfig,
    gamma: f64,
    x: &DenseMatrix<f64>,
    y: &Vec<f64>,
    target: usize,
) -> Result<Decision, TrainError> {
    let params = SVRParameters::default()
        .with_c(config.c)
        .with_eps(config.epsilon)
        .with_tol(config.tol)
        .with_kernel(Kernels::rbf().with_gamma(gamma));
    let svr = SVR::fit(x, y, &params).map_err(|e| svr_error(target, e))?;
    let value = serde_json::to_value(&svr).map_err(|e| svr_error(target, e))?;
    decision_from(&value).ok_or_else(|| svr_error(target, "unexpected serialisation of the fit"))
}

/// Reads smartcore's `instances`, `w` and `b` fields.
fn decision_from(value: &Value) -> Option<Decision> {
    let numbers =
        |v: &Value| -> Option<Vec<f64>> { v.as_array()?.iter().map(Value::as_f64).collect() };
    let mut support = Vec::new();
    for instance in value.get("instances")?.as_array()? {
        support.extend(numbers(instance)?);
    }
    let weights = numbers(value.get("w")?)?;
    let bias = value.get("b")?.as_f64()?;
    Some(Decision {
        support,
        weights,
        bias,
    })
}

fn svr_error(target: usize, error: impl std::fmt::Display) -> TrainError {
    TrainError::Svr {
        target,
        message: error.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn our_decision_function_reproduces_smartcores_predictions() {
        let x: Vec<f32> = (0..120)
            .map(|i| ((i * 29 % 61) as f32 / 30.0) - 1.0)
            .collect();
        let y: Vec<[f32; 2]> = x.chunks(2).map(|r| [r[0].sin(), r[0] * r[1]]).collect();
        let rows = Rows {
            n_features: 2,
            n_frames_total: 60,
            x,
            y,
        };
        let config = SvrConfig {
            max_rows: 40,
            ..SvrConfig::default()
        };
        let (svr, report) = Svr::fit(&config, &rows).unwrap();
        assert_eq!((report.n_rows_used, report.n_rows_available), (40, 60));
        let matrix =
            DenseMatrix::new(60, 2, rows.x.iter().map(|&v| f64::from(v)).collect(), false).unwrap();
        let picked: Vec<usize> = (0..40).map(|i| i * 60 / 40).collect();
        let sub = DenseMatrix::new(
            40,
            2,
            picked
                .iter()
                .flat_map(|&i| rows.row(i).iter().map(|&v| f64::from(v)))
                .collect(),
            false,
        )
        .unwrap();
        let y0: Vec<f64> = picked.iter().map(|&i| f64::from(rows.y[i][0])).collect();
        let params = SVRParameters::default()
            .with_c(1.0)
            .with_eps(0.1)
            .with_kernel(Kernels::rbf().with_gamma(report.gamma));
        let reference = SVR::fit(&sub, &y0, &params)
            .unwrap()
            .predict(&matrix)
            .unwrap();
        for (row_idx, want) in reference.iter().enumerate() {
            let got = f64::from(svr.predict_row(rows.row(row_idx))[0]);
            assert!((got - want).abs() < 1e-5, "row {row_idx}: {got} vs {want}");
        }
    }
}
