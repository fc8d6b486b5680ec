//! The trainer's public behaviour, one module per concern.
#![expect(clippy::unwrap_used, reason = "tests fail loudly on unexpected errors")]

/// The paper's protocols: roles, folds, pooled scores, skips, determinism.
mod evaluate;
/// Every exportable model written as ONNX and run back through model-runtime.
mod export;
/// Least squares against scikit-learn's `LinearRegression` (fixture `data/linear.json`).
mod linear;
/// Every model kind through `Model`: fitting a simulated user, predicting, determinism.
mod models;
/// Recordings to a model file and its estimates over a held-out recording.
mod pipeline;
/// Shared helpers: a simulated user's sequences, quick fit settings.
mod util;
