//! The multi-layer perceptron, trained as scikit-learn's `MLPRegressor` with its defaults.
//!
//! The paper's MLP has two hidden layers of 100 ReLU units and otherwise scikit-learn's defaults,
//! which we follow one by one: Glorot-uniform initialisation of weights and biases
//! (`_init_coef`: bound √(6 / (fan_in + fan_out))), Adam in scikit-learn's spelling (lr 1e-3),
//! the squared loss `0.5·mean((ŷ - y)²)` plus `0.5·alpha·Σ‖W‖² / n_batch` with alpha 1e-4 (its
//! gradient as scikit-learn's `_backprop` takes it: `(aᵀδ + alpha·W) / n_batch`, δ = ŷ - y),
//! mini-batches of min(200, n) rows in a fresh shuffle every epoch, and at most 200 epochs,
//! stopping once the epoch's loss has not dropped by tol = 1e-4 below the best for more than 10
//! epochs. As in scikit-learn without `early_stopping`, the last weights are kept. f32, not f64.

use rand::Rng as _;
use rand::SeedableRng as _;
use rand::seq::SliceRandom as _;
use rand_chacha::ChaCha8Rng;

use crate::TrainError;
use crate::adam::{Adam, AdamConfig, AdamFlavour};
use crate::dataset::Rows;
use crate::linalg::{dense_backward, dense_forward};
use handscope_model_runtime::Dense;

/// How an MLP is built and trained; the default is the paper's (scikit-learn's defaults).
#[derive(Clone, Debug, PartialEq)]
pub struct MlpConfig {
    /// Units of each hidden layer.
    pub hidden: Vec<usize>,
    /// L2 penalty.
    pub alpha: f64,
    /// Largest mini-batch; a batch is `min(batch_size, n)` rows.
    pub batch_size: usize,
    /// Most epochs.
    pub max_epochs: usize,
    /// Least improvement of the epoch loss that counts.
    pub tol: f64,
    /// Epochs without such improvement tolerated before stopping.
    pub n_iter_no_change: usize,
    /// The optimiser.
    pub adam: AdamConfig,
}

impl Default for MlpConfig {
    fn default() -> MlpConfig {
        MlpConfig {
            hidden: vec![100, 100],
            alpha: 1e-4,
            batch_size: 200,
            max_epochs: 200,
            tol: 1e-4,
            n_iter_no_change: 10,
            adam: AdamConfig {
                flavour: AdamFlavour::Sklearn,
                ..AdamConfig::default()
            },
        }
    }
}

/// A trained MLP.
#[derive(Clone, Debug, PartialEq)]
pub struct Mlp {
    layers: Vec<Dense>,
}

/// How training went.
#[derive(Clone, Debug, PartialEq)]
pub struct MlpReport {
    /// The loss of each epoch, as scikit-learn's `loss_curve_`.
    pub loss_curve: Vec<f64>,
}

impl Mlp {
    /// Trains on the labelled rows with the seeded generator.
    ///
    /// Errors with fewer than 2 rows.
    pub fn fit(config: &MlpConfig, rows: &Rows, seed: u64) -> Result<(Mlp, MlpReport), TrainError> {
        if rows.len() < 2 {
            return Err(TrainError::TooFewFrames {
                model: "MLP",
                needed: 2,
                found: rows.len(),
            });
        }
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut mlp = Mlp::init(rows.n_features, &config.hidden, &mut rng);
        let mut params = mlp.flatten();
        let mut adam = Adam::new(config.adam, params.len());
        let mut grads = vec![0.0; params.len()];
        let batch_size = config.batch_size.clamp(1, rows.len());
        let mut order: Vec<usize> = (0..rows.len()).collect();
        let mut work = Work::default();
        let (mut loss_curve, mut best_loss, mut n_stale) = (Vec::new(), f64::INFINITY, 0);
        for _ in 0..config.max_epochs {
            order.shuffle(&mut rng);
            let mut accumulated = 0.0;
            for batch in order.chunks(batch_size) {
                work.gather(rows, batch);
                let loss = mlp.batch_gradient(&mut work, config.alpha, &mut grads);
                accumulated += loss * batch.len() as f64;
                adam.step(&mut params, &grads);
                mlp.unflatten(&params);
            }
            let loss = accumulated / rows.len() as f64;
            loss_curve.push(loss);
            n_stale = if loss > best_loss - config.tol {
                n_stale + 1
            } else {
                0
            };
            best_loss = best_loss.min(loss);
            if n_stale > config.n_iter_no_change {
                break;
            }
        }
        Ok((mlp, MlpReport { loss_curve }))
    }

    /// The estimate for each row of `x` (row-major, `n_features` per row).
    pub fn predict(&self, x: &[f32]) -> Vec<[f32; 2]> {
        let mut input = x.to_vec();
        for (layer_idx, layer) in self.layers.iter().enumerate() {
            let n_rows = input.len() / layer.n_in;
            let mut out = vec![0.0; n_rows * layer.n_out];
            dense_forward(&input, layer.n_in, &layer.weights, &layer.bias, &mut out);
            if layer_idx + 1 < self.layers.len() {
                out.iter_mut().for_each(|v| *v = v.max(0.0));
            }
            input = out;
        }
        input.chunks_exact(2).map(|y| [y[0], y[1]]).collect()
    }

    /// Features per row the model takes.
    pub fn n_features(&self) -> usize {
        self.layers.first().map_or(0, |layer| layer.n_in)
    }

    /// Number of trainable parameters.
    pub fn n_params(&self) -> usize {
        self.layers
            .iter()
            .map(|l| l.weights.len() + l.bias.len())
            .sum()
    }

    /// The layers, input first; hidden layers are followed by ReLU, the last by nothing.
    pub fn to_onnx_layout(&self) -> Vec<Dense> {
        self.layers.clone()
    }

    fn init(n_features: usize, hidden: &[usize], rng: &mut ChaCha8Rng) -> Mlp {
        let sizes: Vec<usize> = std::iter::once(n_features)
            .chain(hidden.iter().copied())
            .chain([2])
            .collect();
        let layers = sizes
            .windows(2)
            .map(|pair| {
                let (n_in, n_out) = (pair[0], pair[1]);
                let bound = (6.0 / (n_in + n_out) as f32).sqrt();
                let mut draw = |n: usize| -> Vec<f32> {
                    (0..n).map(|_| rng.random_range(-bound..bound)).collect()
                };
                let weights = draw(n_in * n_out);
                let bias = draw(n_out);
                Dense {
                    n_in,
                    n_out,
                    weights,
                    bias,
                }
            })
            .collect();
        Mlp { layers }
    }

    fn flatten(&self) -> Vec<f32> {
        self.layers
            .iter()
            .flat_map(|l| l.weights.iter().chain(&l.bias).copied())
            .collect()
    }

    fn unflatten(&mut self, params: &[f32]) {
        let mut rest = params;
        for layer in &mut self.layers {
            let (w, tail) = rest.split_at(layer.weights.len());
            let (b, tail) = tail.split_at(layer.bias.len());
            layer.weights.copy_from_slice(w);
            layer.bias.copy_from_slice(b);
            rest = tail;
        }
    }

    /// Forward and backward over the gathered batch: sets `grads` (flat, as [`Mlp::flatten`])
    /// and returns scikit-learn's batch loss.
    fn batch_gradient(&self, work: &mut Work, alpha: f64, grads: &mut [f32]) -> f64 {
        let n_batch = work.y.len();
        work.activations.truncate(1);
        for (layer_idx, layer) in self.layers.iter().enumerate() {
            let mut out = vec![0.0; n_batch * layer.n_out];
            dense_forward(
                &work.activations[layer_idx],
                layer.n_in,
                &layer.weights,
                &layer.bias,
                &mut out,
            );
            if layer_idx + 1 < self.layers.len() {
                out.iter_mut().for_each(|v| *v = v.max(0.0));
            }
            work.activations.push(out);
        }
        let mut delta: Vec<f32> = work.activations[self.layers.len()]
            .chunks_exact(2)
            .zip(&work.y)
            .flat_map(|(pred, y)| [pred[0] - y[0], pred[1] - y[1]])
            .collect();
        let squared: f64 = delta.iter().map(|d| f64::from(*d).powi(2)).sum();
        let norm_sq: f64 = self
            .layers
            .iter()
            .flat_map(|l| &l.weights)
            .map(|w| f64::from(*w).powi(2))
            .sum();
        let loss = 0.5 * squared / delta.len() as f64 + 0.5 * alpha * norm_sq / n_batch as f64;
        grads.fill(0.0);
        let offsets = self.offsets();
        for (layer_idx, layer) in self.layers.iter().enumerate().rev() {
            let start = offsets[layer_idx];
            let (gw, rest) = grads[start..].split_at_mut(layer.weights.len());
            let gb = &mut rest[..layer.n_out];
            let input = &work.activations[layer_idx];
            let mut grad_input = (layer_idx > 0).then(|| vec![0.0; input.len()]);
            dense_backward(
                input,
                &layer.weights,
                &delta,
                (&mut *gw, &mut *gb),
                grad_input.as_deref_mut(),
            );
            let scale = 1.0 / n_batch as f32;
            for (g, w) in gw.iter_mut().zip(&layer.weights) {
                *g = (*g + alpha as f32 * w) * scale;
            }
            gb.iter_mut().for_each(|g| *g *= scale);
            if let Some(mut grad_input) = grad_input {
                // ReLU's derivative: no gradient where the unit was off.
                for (g, a) in grad_input.iter_mut().zip(input) {
                    if *a <= 0.0 {
                        *g = 0.0;
                    }
                }
                delta = grad_input;
            }
        }
        loss
    }

    fn offsets(&self) -> Vec<usize> {
        self.layers
            .iter()
            .scan(0, |offset, l| {
                let start = *offset;
                *offset += l.weights.len() + l.bias.len();
                Some(start)
            })
            .collect()
    }
}

/// Buffers of one mini-batch: its inputs (activation 0), each layer's outputs, its targets.
#[derive(Default)]
struct Work {
    activations: Vec<Vec<f32>>,
    y: Vec<[f32; 2]>,
}

impl Work {
    fn gather(&mut self, rows: &Rows, batch: &[usize]) {
        let mut x = self.activations.drain(..).next().unwrap_or_default();
        x.clear();
        self.y.clear();
        for &row_idx in batch {
            x.extend_from_slice(rows.row(row_idx));
            self.y.push(rows.y[row_idx]);
        }
        self.activations.push(x);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(n: usize) -> Rows {
        let x: Vec<f32> = (0..n * 2)
            .map(|i| ((i * 37 % 101) as f32 / 50.0) - 1.0)
            .collect();
        let y = x
            .chunks(2)
            .map(|r| [r[0] * r[1], r[0] - 0.5 * r[1]])
            .collect();
        Rows {
            n_features: 2,
            x,
            y,
            n_frames_total: n,
        }
    }

    #[test]
    fn gradient_matches_finite_differences() {
        let rows = rows(7);
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut mlp = Mlp::init(2, &[5, 4], &mut rng);
        let mut work = Work::default();
        work.gather(&rows, &(0..7).collect::<Vec<_>>());
        let (alpha, mut grads) = (0.1, vec![0.0; mlp.n_params()]);
        mlp.batch_gradient(&mut work, alpha, &mut grads);
        let params = mlp.flatten();
        let is_weight: Vec<bool> = mlp
            .layers
            .iter()
            .flat_map(|l| {
                std::iter::repeat_n(true, l.weights.len())
                    .chain(std::iter::repeat_n(false, l.n_out))
            })
            .collect();
        for idx in 0..params.len() {
            let eps = 1e-2;
            let mut loss_at = |delta: f32| {
                let mut shifted = params.clone();
                shifted[idx] += delta;
                mlp.unflatten(&shifted);
                mlp.batch_gradient(&mut work, 0.0, &mut vec![0.0; params.len()])
            };
            // scikit-learn's gradient: twice that of its squared loss (one half per output, it
            // divides by n_outputs in the loss but not in δ), plus that of its penalty.
            let squared = 2.0 * (loss_at(eps) - loss_at(-eps)) / (2.0 * f64::from(eps));
            let penalty = if is_weight[idx] {
                alpha * f64::from(params[idx]) / 7.0
            } else {
                0.0
            };
            let (numeric, analytic) = (squared + penalty, f64::from(grads[idx]));
            assert!(
                (numeric - analytic).abs() < 2e-3 * numeric.abs().max(0.05),
                "{idx}: {numeric} vs {analytic}"
            );
        }
    }

    #[test]
    fn learns_a_smooth_function_and_is_deterministic() {
        let rows = rows(300);
        let config = MlpConfig {
            hidden: vec![16, 16],
            max_epochs: 60,
            ..MlpConfig::default()
        };
        let (mlp, report) = Mlp::fit(&config, &rows, 1).unwrap();
        assert!(report.loss_curve.last().unwrap() < &(report.loss_curve[0] * 0.5));
        assert_eq!(Mlp::fit(&config, &rows, 1).unwrap().0, mlp);
        assert_eq!(mlp.predict(rows.row(0)).len(), 1);
    }
}
