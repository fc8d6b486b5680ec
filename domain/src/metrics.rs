//! The paper's metrics: R² and RMSE per target, and their mean over users with a Student-t
//! confidence interval. R² and RMSE follow scikit-learn's `r2_score` and the square root of its
//! `mean_squared_error`, conventions included (tested against its output to 1e-9).

use handscope_locale::{Locale, Localize, Message};
use statrs::distribution::{ContinuousCDF as _, StudentsT};

use crate::format::args;

/// Why a metric cannot be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MetricError {
    /// No values.
    Empty,
    /// Truth and prediction differ in length.
    LengthMismatch {
        /// Number of true values.
        n_true: usize,
        /// Number of predictions.
        n_pred: usize,
    },
    /// A value is NaN or infinite.
    NotFinite {
        /// `true` or `predicted`.
        which: &'static str,
        /// Index of the value.
        idx: usize,
        /// The value.
        value: f64,
    },
    /// A confidence interval needs at least two values.
    TooFew {
        /// Number of values.
        n: usize,
    },
}

impl Localize for MetricError {
    fn message(&self) -> Message {
        match self {
            MetricError::Empty => Message::new("error-metrics-empty"),
            MetricError::LengthMismatch { n_true, n_pred } => Message::with(
                "error-metrics-length-mismatch",
                &[
                    ("n_true", args::count(*n_true)),
                    ("n_pred", args::count(*n_pred)),
                ],
            ),
            MetricError::NotFinite { which, idx, value } => Message::with(
                if *which == "true" {
                    "error-metrics-true-not-finite"
                } else {
                    "error-metrics-not-finite"
                },
                &[
                    ("which", args::text(which)),
                    ("idx", args::count(*idx)),
                    ("value", args::float(*value)),
                ],
            ),
            MetricError::TooFew { n } => {
                Message::with("error-metrics-too-few", &[("n", args::count(*n))])
            }
        }
    }
}

handscope_locale::english_display!(MetricError);

/// R² and RMSE of one target.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Scores {
    /// Coefficient of determination: 1 is perfect, 0 is the mean's score. For a constant truth,
    /// scikit-learn's convention ([`scores`]), which averages but means nothing on its own.
    pub r2: f64,
    /// Root mean squared error, in the target's unit.
    pub rmse: f64,
    /// Whether the true values vary. When they do not, R² is not defined (its denominator, the
    /// truth's variance, is zero): a segment of one compliance label is one.
    #[serde(default = "varies")]
    pub truth_varies: bool,
}

/// Scores kept before `truth_varies` was recorded read as scores of a varying truth.
fn varies() -> bool {
    true
}

impl Scores {
    /// R² to three decimals the locale's way, or, for a truth that does not vary, words that say
    /// it is not defined (in place of scikit-learn's 0 or 1).
    pub fn r2_text(&self, locale: Locale) -> String {
        if self.truth_varies {
            locale.number(self.r2, 3)
        } else {
            locale.t("chart-r2-not-defined")
        }
    }
}

/// R² and RMSE of `y_pred` against `y_true`.
///
/// Like scikit-learn, R² of a constant truth is 1 for a perfect prediction and 0 otherwise.
/// Errors on empty input, unequal lengths or a non-finite value.
pub fn scores(y_true: &[f64], y_pred: &[f64]) -> Result<Scores, MetricError> {
    check(y_true, y_pred)?;
    let n = y_true.len() as f64;
    let mean = y_true.iter().sum::<f64>() / n;
    let ss_res: f64 = y_true
        .iter()
        .zip(y_pred)
        .map(|(t, p)| (t - p).powi(2))
        .sum();
    let ss_tot: f64 = y_true.iter().map(|t| (t - mean).powi(2)).sum();
    let r2 = match (ss_res == 0.0, ss_tot == 0.0) {
        (true, _) => 1.0,
        (false, true) => 0.0,
        (false, false) => 1.0 - ss_res / ss_tot,
    };
    Ok(Scores {
        r2,
        rmse: (ss_res / n).sqrt(),
        truth_varies: ss_tot != 0.0,
    })
}

/// A mean over users and its confidence interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeanInterval {
    /// The mean.
    pub mean: f64,
    /// Lower end of the interval.
    pub low: f64,
    /// Upper end of the interval.
    pub high: f64,
    /// Number of values.
    pub n: usize,
}

/// The mean of `values` with its two-sided Student-t interval at `level` (the paper uses 0.8):
/// `mean ± t((1 + level) / 2, n - 1) · s / √n`, as SciPy's `t.interval` with the standard error.
pub fn mean_interval(values: &[f64], level: f64) -> Result<MeanInterval, MetricError> {
    if let Some((idx, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(MetricError::NotFinite {
            which: "true",
            idx,
            value,
        });
    }
    let n = values.len();
    if n < 2 {
        return Err(MetricError::TooFew { n });
    }
    let mean = values.iter().sum::<f64>() / n as f64;
    let variance = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    let sem = (variance / n as f64).sqrt();
    // n ≥ 2, so the degrees of freedom are positive and the distribution exists.
    let t = StudentsT::new(0.0, 1.0, (n - 1) as f64)
        .map_or(f64::NAN, |dist| dist.inverse_cdf((1.0 + level) / 2.0));
    Ok(MeanInterval {
        mean,
        low: mean - t * sem,
        high: mean + t * sem,
        n,
    })
}

fn check(y_true: &[f64], y_pred: &[f64]) -> Result<(), MetricError> {
    if y_true.len() != y_pred.len() {
        return Err(MetricError::LengthMismatch {
            n_true: y_true.len(),
            n_pred: y_pred.len(),
        });
    }
    if y_true.is_empty() {
        return Err(MetricError::Empty);
    }
    for (which, values) in [("true", y_true), ("predicted", y_pred)] {
        if let Some((idx, &value)) = values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(MetricError::NotFinite { which, idx, value });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_constant_truth_keeps_scikit_learns_r2_and_says_it_is_not_defined() {
        let perfect = scores(&[1.0, 1.0, 1.0], &[1.0, 1.0, 1.0]).unwrap();
        let off = scores(&[1.0, 1.0, 1.0], &[1.0, 0.5, 1.0]).unwrap();
        assert_eq!((perfect.r2, perfect.truth_varies), (1.0, false));
        assert_eq!((off.r2, off.truth_varies), (0.0, false));
        assert_eq!(
            off.r2_text(Locale::En),
            "not defined (the truth does not vary)"
        );
        let varying = scores(&[0.0, 1.0, 2.0], &[0.0, 1.0, 1.0]).unwrap();
        assert!(varying.truth_varies);
        assert_eq!(varying.r2_text(Locale::En), "0.500");
        assert_eq!(varying.r2_text(Locale::It), "0,500");
        let old: Scores = serde_json::from_str(r#"{"r2":0.25,"rmse":0.1}"#).unwrap();
        assert!(
            old.truth_varies,
            "scores stored before the field read as varying"
        );
    }

    #[test]
    fn refuses_what_it_cannot_score() {
        assert_eq!(scores(&[], &[]), Err(MetricError::Empty));
        assert_eq!(
            scores(&[1.0], &[1.0, 2.0]),
            Err(MetricError::LengthMismatch {
                n_true: 1,
                n_pred: 2
            })
        );
        assert_eq!(
            scores(&[1.0, 2.0], &[1.0, f64::NAN])
                .unwrap_err()
                .to_string(),
            "predicted value 1 is NaN, not a finite number"
        );
        assert_eq!(
            mean_interval(&[0.7], 0.8),
            Err(MetricError::TooFew { n: 1 })
        );
    }
}
