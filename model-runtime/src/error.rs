//! What can go wrong with a model file or a run, each with the facts needed to fix it.

use handscope_locale::{Locale, Localize, Message, args};

use crate::metadata::MetadataError;

/// Why a model cannot be loaded or run.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    /// The file is larger than any hand-state model.
    #[error("{}", self.localize(Locale::En))]
    TooLarge {
        /// Size of the file.
        n_bytes: usize,
        /// The limit.
        max_bytes: usize,
    },
    /// The bytes are not an ONNX model (or are cut short).
    #[error("{}", self.localize(Locale::En))]
    NotOnnx {
        /// What the protobuf decoder said.
        reason: String,
    },
    /// The model uses operators tract does not implement.
    #[error("{}", self.localize(Locale::En))]
    Unsupported {
        /// The unsupported operator types, sorted.
        op_types: Vec<String>,
    },
    /// The graph's inputs or outputs are not those of a hand-state model.
    #[error("{}", self.localize(Locale::En))]
    Layout {
        /// What is wrong with the graph's signature.
        problem: String,
    },
    /// The graph is not that of a hand-state model, or the model did not return what one
    /// returns: its inputs, outputs or states, or a tensor no model file could hold.
    #[error("{}", self.localize(Locale::En))]
    Graph {
        /// What is wrong.
        problem: GraphProblem,
    },
    /// The model's metadata is absent or unusable.
    #[error(transparent)]
    Metadata(#[from] MetadataError),
    /// The input width does not match the feature list.
    #[error("{}", self.localize(Locale::En))]
    WidthMismatch {
        /// The width of the model's input.
        model_width: usize,
        /// Features in the metadata or the caller's spec.
        n_features: usize,
    },
    /// A frame handed to the model has the wrong number of features.
    #[error("{}", self.localize(Locale::En))]
    FrameWidth {
        /// Index of the frame.
        frame_idx: usize,
        /// Features the model takes.
        expected: usize,
        /// Features the frame has.
        found: usize,
    },
    /// A frame has a NaN or infinite feature; nothing was run and the state is as before.
    #[error("{}", self.localize(Locale::En))]
    NonFiniteInput {
        /// Index of the frame.
        frame_idx: usize,
        /// The feature's name.
        feature: String,
        /// The value.
        value: f32,
    },
    /// Streaming needs the LSTM state as graph inputs and outputs, which this model lacks.
    #[error("{}", self.localize(Locale::En))]
    Stateless,
    /// The model keeps its weights in separate files, and not all of them were given.
    #[error("{}", self.localize(Locale::En))]
    MissingWeights {
        /// Each missing file as the model names it, with how many tensors it holds.
        files: Vec<(String, usize)>,
    },
    /// The graph was traced at a fixed number of frames and fixes it where it cannot be lifted.
    #[error("{}", self.localize(Locale::En))]
    TracedLength {
        /// The frame count the graph was traced with.
        frames: usize,
        /// What failed when planning another length.
        reason: Message,
    },
    /// tract failed.
    #[error(transparent)]
    Tract(#[from] tract_onnx::prelude::TractError),
    /// tract panicked on the file (a damaged file it does not check); natively the panic is caught
    /// and reported, in wasm32 it ends the worker that loads the model.
    #[error("{}", self.localize(Locale::En))]
    Damaged {
        /// tract's panic message.
        reason: String,
    },
}

impl Localize for ModelError {
    /// The text in `locale`; for [`ModelError::Tract`] the whole chain of tract's causes, as
    /// `{:#}` writes it (`Display` without `#` gives only the first, as before).
    fn message(&self) -> Message {
        match self {
            ModelError::TooLarge { n_bytes, max_bytes } => Message::with(
                "error-model-too-large",
                &[
                    ("n_bytes", args::count(*n_bytes)),
                    ("max_bytes", args::count(*max_bytes)),
                ],
            ),
            // The decoder's, the graph's or tract's own words stay as they are (English).
            ModelError::NotOnnx { reason } => {
                Message::with("error-model-not-onnx", &[("reason", args::text(reason))])
            }
            ModelError::Unsupported { op_types } => Message::with(
                "error-model-unsupported",
                &[("op_types", args::debug(op_types))],
            ),
            ModelError::Layout { problem } => {
                Message::with("error-model-layout", &[("problem", args::text(problem))])
            }
            ModelError::Graph { problem } => {
                Message::with("error-model-layout", &[("problem", args::message(problem))])
            }
            ModelError::Metadata(error) => error.message(),
            ModelError::WidthMismatch {
                model_width,
                n_features,
            } => Message::with(
                "error-model-width-mismatch",
                &[
                    ("model_width", args::count(*model_width)),
                    ("n_features", args::count(*n_features)),
                ],
            ),
            ModelError::FrameWidth {
                frame_idx,
                expected,
                found,
            } => Message::with(
                "error-model-frame-width",
                &[
                    ("frame_idx", args::count(*frame_idx)),
                    ("expected", args::count(*expected)),
                    ("found", args::count(*found)),
                ],
            ),
            ModelError::NonFiniteInput {
                frame_idx,
                feature,
                value,
            } => Message::with(
                "error-model-non-finite-input",
                &[
                    ("frame_idx", args::count(*frame_idx)),
                    ("feature", args::debug(feature)),
                    ("value", args::float32(*value)),
                ],
            ),
            ModelError::Stateless => Message::new("error-model-stateless"),
            ModelError::MissingWeights { files } => {
                let named = files.iter().map(|(name, n_tensors)| {
                    Message::with(
                        "error-model-missing-file",
                        &[
                            ("name", args::debug(name)),
                            ("n_tensors", args::count(*n_tensors)),
                        ],
                    )
                    .into()
                });
                Message::with(
                    "error-model-missing-weights",
                    &[("files", args::joined_by_word(named, "error-list-and"))],
                )
            }
            ModelError::TracedLength { frames, reason } => {
                let advice = if *frames == 1 {
                    Message::new("error-model-traced-advice-one-frame")
                } else {
                    Message::new("error-model-traced-advice")
                };
                Message::with(
                    "error-model-traced-length",
                    &[
                        ("frames", args::count(*frames)),
                        ("reason", reason.clone().into()),
                        ("advice", advice.into()),
                    ],
                )
            }
            ModelError::Tract(error) => tract_chain(error),
            ModelError::Damaged { reason } => {
                Message::with("error-model-damaged", &[("reason", args::text(reason))])
            }
        }
    }
}

/// What is wrong with a model's graph or its output ([`ModelError::Graph`]). Names, shapes and
/// dimensions are the file's own.
#[derive(Clone, Debug, PartialEq)]
pub enum GraphProblem {
    /// The graph has no inputs.
    NoInputs,
    /// The data input is not `[batch, frames, features]` with a fixed feature count.
    DataInput {
        /// The input's name.
        name: String,
        /// Its shape, as `[?, ?, 10]`.
        shape: String,
    },
    /// The graph has no outputs.
    NoOutputs,
    /// The first output is not `[batch, frames, 2]`.
    Output {
        /// The output's name.
        name: String,
        /// Its shape.
        shape: String,
    },
    /// The state inputs and outputs do not pair up.
    StateOutputs {
        /// State inputs.
        n_inputs: usize,
        /// State outputs.
        n_outputs: usize,
    },
    /// A state input has no fixed shape.
    StateShape {
        /// The input's name.
        name: String,
    },
    /// A state input and its output differ in shape.
    StateMismatch {
        /// The input's name.
        name: String,
        /// Its shape.
        shape: String,
        /// The output's name.
        output: String,
        /// The output's shape.
        output_shape: String,
    },
    /// An output that nothing produces.
    DanglingOutput {
        /// The output's name.
        name: String,
    },
    /// An input or output declares a dimension larger than any hand-state model's.
    LargeDimension {
        /// The input's or output's name.
        name: String,
        /// The dimension.
        n: i64,
        /// The most a hand-state model declares.
        max: i64,
    },
    /// A tensor declares more values than a model file can hold.
    LargeTensor {
        /// The tensor's name.
        name: String,
        /// Its dimensions.
        dims: Vec<i64>,
        /// The largest model file, in bytes.
        max_bytes: usize,
    },
    /// The graph uses values nothing defines.
    Undefined {
        /// Their names.
        names: Vec<String>,
    },
    /// Not as many state values as state inputs.
    StateValues {
        /// Values given.
        given: usize,
        /// State inputs.
        expected: usize,
    },
    /// The model returned another number of values than 2 per frame.
    Returned {
        /// Values returned.
        n_values: usize,
        /// Frames run.
        n_frames: usize,
    },
}

impl Localize for GraphProblem {
    fn message(&self) -> Message {
        let count = |n: usize| args::count(n);
        match self {
            GraphProblem::NoInputs => Message::new("error-graph-no-inputs"),
            GraphProblem::DataInput { name, shape } => Message::with(
                "error-graph-data-input",
                &[("name", args::debug(name)), ("shape", args::text(shape))],
            ),
            GraphProblem::NoOutputs => Message::new("error-graph-no-outputs"),
            GraphProblem::Output { name, shape } => Message::with(
                "error-graph-output",
                &[("name", args::debug(name)), ("shape", args::text(shape))],
            ),
            GraphProblem::StateOutputs {
                n_inputs,
                n_outputs,
            } => Message::with(
                "error-graph-state-outputs",
                &[
                    ("n_inputs", count(*n_inputs)),
                    ("n_outputs", count(*n_outputs)),
                ],
            ),
            GraphProblem::StateShape { name } => {
                Message::with("error-graph-state-shape", &[("name", args::debug(name))])
            }
            GraphProblem::StateMismatch {
                name,
                shape,
                output,
                output_shape,
            } => Message::with(
                "error-graph-state-mismatch",
                &[
                    ("name", args::debug(name)),
                    ("shape", args::text(shape)),
                    ("output", args::debug(output)),
                    ("output_shape", args::text(output_shape)),
                ],
            ),
            GraphProblem::DanglingOutput { name } => Message::with(
                "error-graph-dangling-output",
                &[("name", args::debug(name))],
            ),
            GraphProblem::LargeDimension { name, n, max } => Message::with(
                "error-graph-large-dimension",
                &[
                    ("name", args::debug(name)),
                    ("n", args::text(n)),
                    ("max", args::text(max)),
                ],
            ),
            GraphProblem::LargeTensor {
                name,
                dims,
                max_bytes,
            } => Message::with(
                "error-graph-large-tensor",
                &[
                    ("name", args::debug(name)),
                    ("dims", args::debug(dims)),
                    ("max_bytes", count(*max_bytes)),
                ],
            ),
            GraphProblem::Undefined { names } => {
                Message::with("error-graph-undefined", &[("names", args::debug(names))])
            }
            GraphProblem::StateValues { given, expected } => Message::with(
                "error-graph-state-values",
                &[("given", count(*given)), ("expected", count(*expected))],
            ),
            GraphProblem::Returned { n_values, n_frames } => Message::with(
                "error-graph-returned",
                &[
                    ("n_values", count(*n_values)),
                    ("n_frames", count(*n_frames)),
                    ("expected", count(2 * n_frames)),
                ],
            ),
        }
    }
}

/// tract's error and its causes joined by `: ` as anyhow's `{:#}` does: a cause that is one of
/// this crate's errors is worded with the rest, any other (tract's own, English) as it is.
fn tract_chain(error: &tract_onnx::prelude::TractError) -> Message {
    let causes = error.chain().map(|cause| {
        if let Some(ours) = cause.downcast_ref::<ModelError>() {
            args::message(ours)
        } else if let Some(ours) = cause.downcast_ref::<MetadataError>() {
            args::message(ours)
        } else {
            args::text(cause)
        }
    });
    Message::joined(causes, ": ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_english_text_is_as_before_and_each_language_has_its_own() {
        let traced = ModelError::TracedLength {
            frames: 1,
            reason: Message::plain("shape"),
        };
        assert_eq!(
            traced.to_string(),
            "the model was exported for exactly 1 frame(s) (PyTorch's dynamo exporter traces \
             nn.LSTM at the example input's length) and its graph fixes that length where it \
             cannot run any other (shape). Export it again with an example input of several \
             frames (60, say), or with torch.onnx.export(..., dynamo=False, \
             dynamic_axes={\"x\": {1: \"frames\"}})"
        );
        let missing = ModelError::MissingWeights {
            files: vec![("a.data".to_owned(), 3), ("b.data".to_owned(), 12345)],
        };
        assert!(
            missing.to_string().starts_with(
                "the model keeps its weights in a separate file: \"a.data\" (holding 3 of its \
                 tensors) and \"b.data\" (holding 12345 of its tensors) was not given. Put it"
            ),
            "{missing}"
        );
        assert!(
            missing
                .localize(Locale::De)
                .contains("\"b.data\" (mit 12.345 seiner Tensoren)")
        );
        let input = ModelError::NonFiniteInput {
            frame_idx: 12000,
            feature: "emg_1".to_owned(),
            value: f32::NAN,
        };
        assert_eq!(
            input.to_string(),
            "frame 12000: feature \"emg_1\" is NaN, not a finite number"
        );
        for error in [traced, missing, input] {
            assert_eq!(format!("{error:#}"), error.localize(Locale::En));
            for locale in &Locale::ALL[1..] {
                assert_ne!(error.localize(*locale), error.to_string(), "{locale:?}");
            }
        }
    }
}
