//! The messages between the Calibrate page and its training worker (`calibrate-worker`).
//!
//! A worker of its own, not the model worker's: training takes seconds to minutes of one core,
//! and in a separate worker the live estimates and the Review page's go on meanwhile; cancelling
//! is ending that worker. On the wire, between `postMessage` calls:
//!
//! - page → worker: `{request: <CalibrationRequest JSON>, names: [file name…], files:
//!   [ArrayBuffer…]}`, the patient's recordings, transferred;
//! - worker → page: any number of progress headers ([`CalibrationReply::Planned`],
//!   [`CalibrationReply::Epoch`], [`CalibrationReply::FitDone`]), then `{reply: <Done JSON>,
//!   model: ArrayBuffer}` with the final model's ONNX file, or a [`CalibrationReply::Failed`].

use serde::{Deserialize, Serialize};

use handscope_locale::Message;

use crate::features::FeatureSet;
use crate::metrics::Scores;

/// What to calibrate: a model for one patient from their recordings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CalibrationRequest {
    /// The patient's pseudonym, as their recordings name it.
    pub patient: String,
    /// The model: `lstm` (the paper's), `mlp`, `linear` (the trainer's names).
    pub model: String,
    /// The feature set.
    pub features: FeatureSet,
    /// Short fits (the LSTM stops after 4 epochs), as `handscope evaluate --quick`.
    pub quick: bool,
    /// The seed every fit's seed derives from, as `handscope evaluate --seed`.
    pub seed: u64,
}

/// What the training worker reports. Its texts are [`Message`]s, which the page words in the
/// language it has when it shows them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum CalibrationReply {
    /// The work ahead: the fits in order (the validation folds, then the final model).
    Planned {
        /// A label per fit, e.g. `fold 1 of 3` and `final model`.
        fits: Vec<Message>,
        /// Most epochs of each fit (early stopping may end one sooner); 1 for a closed form.
        max_epochs: usize,
        /// The calibration sequences the folds come from.
        calibration: Vec<String>,
        /// Recordings of a later day the fold models are scored on too.
        later_day: Vec<String>,
        /// Recordings that take no part, with the reason.
        left_out: Vec<Message>,
        /// Recordings read only in part, with what was lost.
        warnings: Vec<Message>,
    },
    /// An epoch of fit `fit` ended.
    Epoch {
        /// The fit's index in [`CalibrationReply::Planned::fits`].
        fit: usize,
        /// Epochs done in this fit.
        epoch: usize,
        /// Its mean training loss.
        train_loss: f64,
        /// Its validation loss.
        val_loss: f64,
    },
    /// Fit `fit` ended.
    FitDone {
        /// The fit's index.
        fit: usize,
        /// One line on it, e.g. `lstm trained on 8946 of 8946 frames`.
        summary: Message,
    },
    /// Done: the validation, and the final model beside the header as `model`.
    Done(Box<Calibration>),
    /// The calibration cannot run, or failed; the message says why.
    Failed {
        /// What is missing or went wrong, for the page to show.
        message: Message,
    },
}

/// A finished calibration: how good the model is, on the patient's own data.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Calibration {
    /// The scores by the paper's protocol: `cross-validation` (held-out sequences of the first
    /// day) and, when there is one, `later day`.
    pub rows: Vec<ValidationRow>,
    /// The held-out sequences with their estimates, to draw against the ground truth.
    pub held_out: Vec<HeldOut>,
    /// The final model in one line.
    pub summary: Message,
    /// Frames the final model was trained on.
    pub n_frames: usize,
}

/// Scores of one way of validating, per target `[y_o, y_c]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ValidationRow {
    /// `cross-validation` or `later day` (the evaluation's table names).
    pub table: String,
    /// R² and RMSE per target, over the recordings validated on.
    pub scores: [Scores; 2],
}

/// One held-out recording: ground truth and estimate of each target as `(seconds, value)`
/// points (absent where the ground truth has none), the chart's traces.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HeldOut {
    /// The recording's name.
    pub recording: String,
    /// `cross-validation` or `later day`.
    pub table: String,
    /// Opening degree: ground truth, then the fold model's estimate.
    pub opening: [Vec<(f64, f64)>; 2],
    /// Compliance: ground truth, then the estimate.
    pub compliance: [Vec<(f64, f64)>; 2],
}

impl CalibrationRequest {
    /// The JSON header for `postMessage`.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("protocol types always serialise")
    }

    /// Reads a header written by [`Self::to_json`].
    ///
    /// Errors when `json` is not such a header.
    pub fn from_json(json: &str) -> Result<Self, serde_json::Error> {
        serde_json::from_str(json)
    }
}

impl CalibrationReply {
    /// The JSON header for `postMessage`. JSON carries only finite numbers: the worker sends
    /// no other (a fit whose loss is not finite is reported as diverged).
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("protocol types always serialise")
    }

    /// Reads a header written by [`Self::to_json`].
    ///
    /// Errors when `json` is not such a header.
    pub fn from_json(json: &str) -> Result<Self, serde_json::Error> {
        serde_json::from_str(json)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headers_read_back_as_written() {
        let request = CalibrationRequest {
            patient: "p-07".to_owned(),
            model: "lstm".to_owned(),
            features: FeatureSet::All,
            quick: true,
            seed: 3,
        };
        let json = request.to_json();
        assert!(json.contains("\"features\":\"f\""), "{json}");
        assert_eq!(CalibrationRequest::from_json(&json).unwrap(), request);
        let score = Scores {
            r2: 0.9,
            rmse: 0.1,
            truth_varies: true,
        };
        let replies = [
            CalibrationReply::Epoch {
                fit: 1,
                epoch: 4,
                train_loss: 0.25,
                val_loss: 0.5,
            },
            CalibrationReply::Done(Box::new(Calibration {
                rows: vec![ValidationRow {
                    table: "cross-validation".to_owned(),
                    scores: [score, score],
                }],
                held_out: vec![HeldOut {
                    recording: "day1-helping.hsrec".to_owned(),
                    table: "cross-validation".to_owned(),
                    opening: [vec![(0.0, 0.5)], vec![(0.0, 0.25)]],
                    compliance: [vec![], vec![(0.02, -1.0)]],
                }],
                summary: Message::with(
                    "train-fit-summary",
                    &[("kind", "lstm".into()), ("used", 9000_usize.into())],
                ),
                n_frames: 9000,
            })),
            CalibrationReply::Failed {
                message: Message::new("error-calibration-diverged"),
            },
        ];
        for reply in replies {
            assert_eq!(
                CalibrationReply::from_json(&reply.to_json()).unwrap(),
                reply
            );
        }
        assert!(CalibrationReply::from_json("{\"kind\":\"nope\"}").is_err());
    }
}
