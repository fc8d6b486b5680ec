//! Training the LSTM: truncated back-propagation through time over lanes of windows, Adam, and
//! early stopping on the end of each training sequence.
//!
//! - **Validation:** the last `validation_fraction` (20 %) of every training sequence. The model
//!   trains on the frames before; the validation loss runs each whole sequence from zero state and
//!   scores only its last part, so the state entering the validation frames is warmed up as it is
//!   when the model runs over a recording. Holding out the end of each sequence rather than a
//!   whole sequence keeps all three modalities in both parts.
//! - **Lanes and windows:** the training parts are cut into `batch_size` contiguous lanes
//!   (shared among the sequences by length); step `k` of an epoch takes window `k` (`window`
//!   frames) of every lane as one mini-batch. Each lane's state is carried from one window to the
//!   next, but gradients stop at the window's start. Lanes that run out are padded and masked.
//!   Because the state carries over, the windows' order is fixed; the seed draws the initial
//!   weights.
//! - **Loss:** the mean squared error over both targets of the frames that have them (a masked
//!   mean), the same for training and validation. Missing features enter as 0, the training mean.
//! - **Stopping:** at most `max_epochs`; stop after `patience` epochs without a lower validation
//!   loss, and keep the weights of the best epoch.

use super::Lstm;
use super::backward::backward;
use super::cell::{self, Shape, State, Trace};
use crate::TrainError;
use crate::adam::{Adam, AdamConfig};
use crate::dataset::{Sequence, common_width};

/// How the LSTM is built and trained; the default is the paper's network.
#[derive(Clone, Debug, PartialEq)]
pub struct LstmConfig {
    /// Hidden units per layer. The paper: 32.
    pub hidden: usize,
    /// Stacked layers. The paper: 2.
    pub n_layers: usize,
    /// Frames per window of truncated back-propagation (100 frames = 2 s at 50 Hz).
    pub window: usize,
    /// Lanes, i.e. windows per mini-batch.
    pub batch_size: usize,
    /// The optimiser (PyTorch's Adam, lr 1e-3).
    pub adam: AdamConfig,
    /// Most epochs.
    pub max_epochs: usize,
    /// Epochs without a better validation loss before stopping.
    pub patience: usize,
    /// Share of each training sequence, at its end, held out for validation.
    pub validation_fraction: f64,
}

impl Default for LstmConfig {
    fn default() -> LstmConfig {
        LstmConfig {
            hidden: 32,
            n_layers: 2,
            window: 100,
            batch_size: 16,
            adam: AdamConfig::default(),
            max_epochs: 100,
            patience: 10,
            validation_fraction: 0.2,
        }
    }
}

/// How training went.
#[derive(Clone, Debug, PartialEq)]
pub struct LstmReport {
    /// Mean training loss of each epoch (mean over its mini-batches).
    pub train_loss: Vec<f64>,
    /// Validation loss after each epoch.
    pub val_loss: Vec<f64>,
    /// The epoch whose weights were kept, counting from 0.
    pub best_epoch: usize,
}

impl LstmReport {
    /// The validation loss of the kept weights.
    pub fn best_val_loss(&self) -> f64 {
        self.val_loss
            .get(self.best_epoch)
            .copied()
            .unwrap_or(f64::NAN)
    }
}

/// A mini-batch: `n_steps` frames of `n_lanes` lanes, time-major.
#[derive(Clone, Debug, PartialEq)]
pub struct Batch {
    /// Lanes.
    pub n_lanes: usize,
    /// Features per frame.
    pub n_features: usize,
    /// Inputs, `n_steps × n_lanes × n_features`; 0 for missing values and padding.
    pub x: Vec<f32>,
    /// Targets, `n_steps × n_lanes`; NaN where missing, masked, or padding.
    pub y: Vec<[f32; 2]>,
}

impl Batch {
    /// Whole sequences as lanes, padded to the longest.
    pub fn from_sequences(sequences: &[Sequence]) -> Batch {
        let spans: Vec<(usize, usize, usize)> = sequences
            .iter()
            .enumerate()
            .map(|(idx, s)| (idx, 0, s.n_frames()))
            .collect();
        let n_steps = spans.iter().map(|s| s.2).max().unwrap_or(0);
        Batch::gather(sequences, &spans, 0, n_steps)
    }

    /// Frames `[start, start + n_steps)` of each lane `(sequence, first frame, length)`.
    fn gather(
        sequences: &[Sequence],
        lanes: &[(usize, usize, usize)],
        start: usize,
        n_steps: usize,
    ) -> Batch {
        let n_features = sequences.first().map_or(0, Sequence::n_features);
        let mut batch = Batch {
            n_lanes: lanes.len(),
            n_features,
            x: vec![0.0; n_steps * lanes.len() * n_features],
            y: vec![[f32::NAN; 2]; n_steps * lanes.len()],
        };
        for t in 0..n_steps {
            for (lane, &(seq_idx, first, len)) in lanes.iter().enumerate() {
                if start + t >= len {
                    continue;
                }
                let sequence = &sequences[seq_idx];
                let frame = first + start + t;
                let row = t * lanes.len() + lane;
                for (x, &value) in batch.x[row * n_features..(row + 1) * n_features]
                    .iter_mut()
                    .zip(sequence.row(frame))
                {
                    *x = if value.is_nan() { 0.0 } else { value };
                }
                batch.y[row] = sequence.targets()[frame];
            }
        }
        batch
    }
}

/// What one training run iterates over: the mini-batches of an epoch in order, and the
/// validation batch.
#[derive(Clone, Debug, PartialEq)]
pub struct TbpttPlan {
    /// Mini-batches of one epoch, in the order the lanes' states carry through.
    pub batches: Vec<Batch>,
    /// The training sequences whole, targets masked before their validation part.
    pub validation: Batch,
}

impl TbpttPlan {
    /// Cuts `sequences` as `config` says (module docs).
    ///
    /// Errors on no sequences, differing widths, or fewer than 2 labelled frames in either part.
    pub fn new(config: &LstmConfig, sequences: &[Sequence]) -> Result<TbpttPlan, TrainError> {
        common_width(sequences)?;
        let mut train_parts = Vec::new();
        let mut validation = Vec::new();
        for sequence in sequences {
            let split =
                ((1.0 - config.validation_fraction) * sequence.n_frames() as f64).round() as usize;
            let (head, _) = sequence.split_at(split);
            let mut targets = sequence.targets().to_vec();
            targets[..split].fill([f32::NAN; 2]);
            validation.push(Sequence::new(
                sequence.features().to_vec(),
                sequence.n_features(),
                targets,
            )?);
            train_parts.push(head);
        }
        for (part, what) in [(&train_parts, 2), (&validation, 2)] {
            let found: usize = part.iter().map(Sequence::n_labelled).sum();
            if found < what {
                return Err(TrainError::TooFewFrames {
                    model: "LSTM",
                    needed: what,
                    found,
                });
            }
        }
        let lanes = lanes(&train_parts, config.batch_size.max(1));
        let longest = lanes.iter().map(|l| l.2).max().unwrap_or(0);
        let window = config.window.max(1);
        let batches = (0..longest.div_ceil(window))
            .map(|k| {
                let start = k * window;
                Batch::gather(&train_parts, &lanes, start, window.min(longest - start))
            })
            .collect();
        Ok(TbpttPlan {
            batches,
            validation: Batch::from_sequences(&validation),
        })
    }
}

/// Shares `n_lanes` lanes among the sequences in proportion to their lengths (at least one each)
/// and cuts each sequence into its lanes: `(sequence, first frame, length)`.
fn lanes(parts: &[Sequence], n_lanes: usize) -> Vec<(usize, usize, usize)> {
    let total: usize = parts.iter().map(Sequence::n_frames).sum::<usize>().max(1);
    let mut lanes = Vec::new();
    for (seq_idx, part) in parts.iter().enumerate() {
        let len = part.n_frames();
        let n = ((n_lanes * len) as f64 / total as f64).round().max(1.0) as usize;
        let piece = len.div_ceil(n).max(1);
        lanes.extend(
            (0..len)
                .step_by(piece)
                .map(|first| (seq_idx, first, piece.min(len - first))),
        );
    }
    lanes
}

impl Lstm {
    /// Trains a network of `config`'s shape on `sequences` (module docs), seeded.
    ///
    /// Errors as [`TbpttPlan::new`].
    pub fn fit(
        config: &LstmConfig,
        sequences: &[Sequence],
        seed: u64,
    ) -> Result<(Lstm, LstmReport), TrainError> {
        Lstm::fit_observed(config, sequences, seed, &mut |_| {})
    }

    /// [`Lstm::fit`], calling `on_epoch` with the report so far after every epoch (a progress
    /// bar and live loss curves).
    pub fn fit_observed(
        config: &LstmConfig,
        sequences: &[Sequence],
        seed: u64,
        on_epoch: &mut dyn FnMut(&LstmReport),
    ) -> Result<(Lstm, LstmReport), TrainError> {
        let plan = TbpttPlan::new(config, sequences)?;
        let shape = Shape {
            n_in: common_width(sequences)?,
            hidden: config.hidden,
            n_layers: config.n_layers,
        };
        Ok(Lstm::init(shape, seed).train(config, &plan, on_epoch))
    }

    /// Trains from the current weights over `plan`, calling `on_epoch` with the report so far
    /// after every epoch.
    pub fn train(
        mut self,
        config: &LstmConfig,
        plan: &TbpttPlan,
        on_epoch: &mut dyn FnMut(&LstmReport),
    ) -> (Lstm, LstmReport) {
        let mut adam = Adam::new(config.adam, self.params.len());
        let mut grads = vec![0.0; self.params.len()];
        let (mut trace, mut dy) = (Trace::default(), Vec::new());
        let mut report = LstmReport {
            train_loss: Vec::new(),
            val_loss: Vec::new(),
            best_epoch: 0,
        };
        let mut best = self.params.clone();
        for epoch in 0..config.max_epochs {
            let n_lanes = plan.batches.first().map_or(1, |b| b.n_lanes);
            let mut state = State::zeros(&self.shape, n_lanes);
            let (mut sum, mut n_batches) = (0.0, 0);
            for batch in &plan.batches {
                cell::forward(
                    &self.shape,
                    &self.params,
                    &batch.x,
                    n_lanes,
                    &mut state,
                    &mut trace,
                );
                let Some(loss) = masked_mse(&trace.y, &batch.y, Some(&mut dy)) else {
                    continue;
                };
                grads.fill(0.0);
                backward(&self.shape, &self.params, &batch.x, &trace, &dy, &mut grads);
                adam.step(&mut self.params, &grads);
                sum += loss;
                n_batches += 1;
            }
            report.train_loss.push(sum / f64::from(n_batches.max(1)));
            let val = batch_loss(&self, &plan.validation);
            report.val_loss.push(val);
            let stop = if val < report.best_val_loss() || epoch == 0 {
                report.best_epoch = epoch;
                best.clone_from(&self.params);
                false
            } else {
                epoch - report.best_epoch >= config.patience
            };
            on_epoch(&report);
            if stop {
                break;
            }
        }
        self.params = best;
        (self, report)
    }
}

/// The masked mean squared error of `model` over `batch`, from zero state.
pub(crate) fn batch_loss(model: &Lstm, batch: &Batch) -> f64 {
    let y = cell::outputs(&model.shape, &model.params, &batch.x, batch.n_lanes);
    masked_mse(&y, &batch.y, None).unwrap_or(f64::NAN)
}

/// The mean of `(ŷ - y)²` over the targets that are numbers, and if asked its gradient with
/// respect to `ŷ` (0 where masked); `None` when every target is masked.
pub(crate) fn masked_mse(pred: &[f32], y: &[[f32; 2]], grad: Option<&mut Vec<f32>>) -> Option<f64> {
    let pairs = || pred.iter().zip(y.iter().flatten());
    let n_valid = pairs().filter(|(_, y)| y.is_finite()).count();
    if n_valid == 0 {
        return None;
    }
    let sum: f64 = pairs()
        .filter(|(_, y)| y.is_finite())
        .map(|(p, y)| f64::from(p - y).powi(2))
        .sum();
    if let Some(grad) = grad {
        let scale = 2.0 / n_valid as f32;
        grad.clear();
        grad.extend(pairs().map(|(p, y)| if y.is_finite() { scale * (p - y) } else { 0.0 }));
    }
    Some(sum / n_valid as f64)
}
