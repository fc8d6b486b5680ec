//! What can go wrong with a model file or a run, each with the facts needed to fix it.

use crate::metadata::MetadataError;

/// Why a model cannot be loaded or run.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    /// The file is larger than any hand-state model.
    #[error(
        "the model file has {n_bytes} bytes, more than the {max_bytes} a hand-state model may have"
    )]
    TooLarge {
        /// Size of the file.
        n_bytes: usize,
        /// The limit.
        max_bytes: usize,
    },
    /// The bytes are not an ONNX model (or are cut short).
    #[error("not an ONNX model (or a truncated one): {reason}")]
    NotOnnx {
        /// What the protobuf decoder said.
        reason: String,
    },
    /// The model uses operators tract does not implement.
    #[error("the model uses operators this runtime does not support: {op_types:?}")]
    Unsupported {
        /// The unsupported operator types, sorted.
        op_types: Vec<String>,
    },
    /// The graph's inputs or outputs are not those of a hand-state model.
    #[error("not a hand-state model: {problem}")]
    Layout {
        /// What is wrong with the graph's signature.
        problem: String,
    },
    /// The model's metadata is absent or unusable.
    #[error(transparent)]
    Metadata(#[from] MetadataError),
    /// The input width does not match the feature list.
    #[error(
        "the model's input has width {model_width}, but its feature list names {n_features} features"
    )]
    WidthMismatch {
        /// The width of the model's input.
        model_width: usize,
        /// Features in the metadata or the caller's spec.
        n_features: usize,
    },
    /// A frame handed to the model has the wrong number of features.
    #[error("frame {frame_idx} has {found} features, the model takes {expected}")]
    FrameWidth {
        /// Index of the frame.
        frame_idx: usize,
        /// Features the model takes.
        expected: usize,
        /// Features the frame has.
        found: usize,
    },
    /// A frame has a NaN or infinite feature; nothing was run and the state is as before.
    #[error("frame {frame_idx}: feature {feature:?} is {value}, not a finite number")]
    NonFiniteInput {
        /// Index of the frame.
        frame_idx: usize,
        /// The feature's name.
        feature: String,
        /// The value.
        value: f32,
    },
    /// Streaming needs the LSTM state as graph inputs and outputs, which this model lacks.
    #[error(
        "the model has no state inputs, so it cannot stream one frame at a time: run it in batch"
    )]
    Stateless,
    /// The model keeps its weights in separate files, and not all of them were given.
    #[error(
        "the model keeps its weights in a separate file: {} was not given. Put it beside the \
         model (the command line reads it from the model's folder; on the page, pick or drop both \
         files together), or export with torch.onnx.export(..., external_data=False) to keep the \
         weights inside the .onnx file",
        missing_files(.files)
    )]
    MissingWeights {
        /// Each missing file as the model names it, with how many tensors it holds.
        files: Vec<(String, usize)>,
    },
    /// The graph was traced at a fixed number of frames and fixes it where it cannot be lifted.
    #[error(
        "the model was exported for exactly {frames} frame(s) (PyTorch's dynamo exporter traces \
         nn.LSTM at the example input's length) and its graph fixes that length where it cannot \
         run any other ({reason}). {}",
        traced_advice(*.frames)
    )]
    TracedLength {
        /// The frame count the graph was traced with.
        frames: usize,
        /// What failed when planning another length.
        reason: String,
    },
    /// tract failed.
    #[error(transparent)]
    Tract(#[from] tract_onnx::prelude::TractError),
    /// tract panicked on the file (a damaged file it does not check); natively the panic is caught
    /// and reported, in wasm32 it ends the worker that loads the model.
    #[error("the runtime could not read this model file (it is probably damaged): {reason}")]
    Damaged {
        /// tract's panic message.
        reason: String,
    },
}

fn missing_files(files: &[(String, usize)]) -> String {
    let named: Vec<String> = files
        .iter()
        .map(|(name, n_tensors)| format!("{name:?} (holding {n_tensors} of its tensors)"))
        .collect();
    named.join(" and ")
}

fn traced_advice(frames: usize) -> &'static str {
    if frames == 1 {
        "Export it again with an example input of several frames (60, say), or with \
         torch.onnx.export(..., dynamo=False, dynamic_axes={\"x\": {1: \"frames\"}})"
    } else {
        "Export it with torch.onnx.export(..., dynamo=False, dynamic_axes={\"x\": {1: \
         \"frames\"}})"
    }
}
