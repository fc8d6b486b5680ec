//! Hand-state models and their training: the paper's baselines and its LSTM (issue #5).
//!
//! Every model learns `(y_o, y_c)` from normalised feature rows ([`Sequence`]) and is trained
//! here, in plain Rust, so that training runs natively and in the browser (wasm32: no threads,
//! clocks, files or OS randomness; every random draw comes from a seed). [`train`] runs the
//! whole pipeline from recordings to a model, [`to_onnx`] writes it as a file through
//! model-runtime; `handscope-estimate` runs such a file over a recording.
//!
//! ```
//! use handscope_trainer::Dummy;
//!
//! let model = Dummy::fit(&[[0.0, 1.0], [1.0, -1.0]]).unwrap();
//! assert_eq!(model.predict(), [0.5, 0.0]);
//! ```
#![warn(missing_docs)]

pub mod adam;
pub mod dataset;
mod dummy;
mod error;
pub mod evaluate;
pub mod export;
pub mod linalg;
pub mod linear;
pub mod lstm;
pub mod mlp;
mod model;
pub mod pipeline;
pub mod svr;

pub use dataset::Sequence;
pub use dummy::Dummy;
pub use error::TrainError;
pub use export::{OnnxError, to_onnx};
pub use model::{FitConfig, FitDetail, FitReport, Model, ModelKind, Trained};
pub use pipeline::{
    Framed, NamedRecording, PipelineError, TrainConfig, Training, UnusableEstimates, train,
    train_framed, train_framed_observed,
};
