//! Hand-state models as ONNX files, loaded, validated and run with tract, natively and in wasm32.
//!
//! A model file carries what the code must never hard-wire: the feature names in input order, their
//! normalisation, the frame rate and the targets, as `metadata_props` (see [`keys`]). Loading checks
//! the file before anything runs: that it is ONNX at all, that tract implements its operators, that
//! its input width matches the feature list, that every LSTM state input has its updated output,
//! and that it returns two targets. A model then runs over a whole recording at once, or streams
//! one frame at a time with the state carried between calls; both give the same numbers.
//! [`export_onnx`] writes such a file from the trainer's weights, so one crate owns the format.
//!
//! ```
//! use handscope_model_runtime::{HandStateModel, ModelMetadata};
//!
//! let bytes = std::fs::read("tests/data/lstm_states.onnx").unwrap();
//! // This file comes straight from torch.onnx.export, so the caller names its 10 features.
//! let metadata = ModelMetadata::identity(10, 50.0);
//! let model = HandStateModel::from_bytes_with(&bytes, metadata).unwrap();
//! let frames = vec![0.5f32; 3 * 10];
//! let batch = model.run_batch(&frames).unwrap();
//! let mut streamer = model.streamer().unwrap();
//! for (frame, expected) in frames.chunks(10).zip(&batch) {
//!     let estimate = streamer.step(frame).unwrap();
//!     assert!((estimate[0] - expected[0]).abs() < 1e-5);
//! }
//! ```
#![warn(missing_docs)]

mod error;
mod export;
mod lstm;
mod metadata;
mod model;
mod stream;

pub use error::{GraphProblem, ModelError};
pub use export::{Architecture, Dense, ExportError, ExportInfo, LstmLayer, export_onnx};
pub use metadata::{MetadataError, ModelMetadata, keys};
pub use model::{HandStateModel, LstmKernel, MAX_MODEL_BYTES, State};
pub use stream::Streamer;
