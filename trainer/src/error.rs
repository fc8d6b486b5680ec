//! The one error type at the trainer's boundary: why a model could not be trained or run.

use handscope_domain::format::args;
use handscope_locale::{Localize, Message};

/// Why a model could not be trained, or a sequence not be used.
#[derive(Clone, Debug, thiserror::Error, PartialEq)]
pub enum TrainError {
    /// There were no training frames (or no sequences).
    Empty,
    /// A target value was NaN or infinite where every target must be a number.
    NotFinite {
        /// Index of the frame.
        frame_idx: usize,
        /// Index of the target (0 opening, 1 compliance).
        target: usize,
        /// The value found.
        value: f64,
    },
    /// A feature or target was infinite; NaN marks a missing value, infinity is a bug upstream.
    Infinite {
        /// `feature` or `target`.
        what: &'static str,
        /// Index of the feature or target.
        column: usize,
        /// Index of the frame.
        frame_idx: usize,
        /// The value found.
        value: f32,
    },
    /// A sequence's feature values do not fill whole rows, or its targets do not match its rows.
    Shape {
        /// Number of feature values.
        n_values: usize,
        /// Features per frame.
        n_features: usize,
        /// Number of target rows.
        n_targets: usize,
    },
    /// A sequence has another number of features than the model or the first sequence.
    FeatureWidth {
        /// Index of the sequence (0 when predicting).
        sequence_idx: usize,
        /// Features per frame the model takes.
        expected: usize,
        /// Features per frame the sequence has.
        found: usize,
    },
    /// Too few labelled frames to fit the model.
    TooFewFrames {
        /// The model kind.
        model: &'static str,
        /// Frames needed.
        needed: usize,
        /// Labelled frames found.
        found: usize,
    },
    /// A feature is constant, or a combination of the others, over the training frames.
    Collinear {
        /// Index of the feature.
        feature_idx: usize,
    },
    /// The SVR library failed.
    Svr {
        /// Index of the target (0 opening, 1 compliance).
        target: usize,
        /// The library's message.
        message: String,
    },
}

impl Localize for TrainError {
    fn message(&self) -> Message {
        match self {
            TrainError::Empty => Message::new("error-train-empty"),
            TrainError::NotFinite {
                frame_idx,
                target,
                value,
            } => Message::with(
                "error-train-not-finite",
                &[
                    ("target", args::count(*target)),
                    ("frame_idx", args::count(*frame_idx)),
                    ("value", args::float(*value)),
                ],
            ),
            TrainError::Infinite {
                what,
                column,
                frame_idx,
                value,
            } => {
                let id = match *what {
                    "feature" => "error-train-infinite-feature",
                    "target" => "error-train-infinite-target",
                    _ => "error-train-infinite",
                };
                // An f32 as `{}` wrote it: inf or -inf.
                Message::with(
                    id,
                    &[
                        ("what", args::text(what)),
                        ("column", args::count(*column)),
                        ("frame_idx", args::count(*frame_idx)),
                        ("value", args::text(value)),
                    ],
                )
            }
            TrainError::Shape {
                n_values,
                n_features,
                n_targets,
            } => Message::with(
                "error-train-shape",
                &[
                    ("n_values", args::count(*n_values)),
                    ("n_features", args::count(*n_features)),
                    ("n_targets", args::count(*n_targets)),
                ],
            ),
            TrainError::FeatureWidth {
                sequence_idx,
                expected,
                found,
            } => Message::with(
                "error-train-feature-width",
                &[
                    ("sequence_idx", args::count(*sequence_idx)),
                    ("found", args::count(*found)),
                    ("expected", args::count(*expected)),
                ],
            ),
            TrainError::TooFewFrames {
                model,
                needed,
                found,
            } => {
                let model = match *model {
                    "linear regression" => Message::new("error-train-linear-regression"),
                    other => Message::plain(other),
                };
                Message::with(
                    "error-train-too-few-frames",
                    &[
                        ("model", model.into()),
                        ("needed", args::count(*needed)),
                        ("found", args::count(*found)),
                    ],
                )
            }
            TrainError::Collinear { feature_idx } => Message::with(
                "error-train-collinear",
                &[("feature_idx", args::count(*feature_idx))],
            ),
            TrainError::Svr { target, message } => Message::with(
                "error-train-svr",
                &[
                    ("target", args::count(*target)),
                    ("message", args::text(message)),
                ],
            ),
        }
    }
}

handscope_locale::english_display!(TrainError);
