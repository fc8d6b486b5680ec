//! Loading and validating a hand-state model, and running it over a whole recording.

use handscope_locale::Localize as _;
use tract_onnx::prelude::*;

use crate::error::{GraphProblem, ModelError};
use crate::metadata::ModelMetadata;

mod check;
mod external;
mod traced;

use check::{Signature, dangling_output, oversized, unsupported_ops};
use external::ExternalFiles;

/// The largest model file accepted: the paper's LSTM is 60 kB, so 16 MiB leaves room for far
/// larger models while refusing files that are not hand-state models at all.
pub const MAX_MODEL_BYTES: usize = 16 << 20;

type Plan = Arc<TypedRunnableModel>;

/// What runs a model's LSTM nodes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LstmKernel {
    /// This crate's operator over the whole sequence (the default) wherever a run covers more
    /// than one frame: the weights packed once, one call per node instead of one graph run per
    /// frame. Streaming (one frame a run) and nodes it does not cover (two directions,
    /// peepholes, other activations) keep tract's own lowering.
    #[default]
    Fused,
    /// tract's own lowering into a loop over frames: the reference the fused operator is
    /// tested and benchmarked against.
    Tract,
}

/// A loaded, validated hand-state model: frames of features in, `(y_o, y_c)` out.
///
/// The graph takes one input `[1, frames, width]` and returns `[1, frames, 2]` first; any further
/// inputs are LSTM states (h and c of each layer, in any layout) that the model returns updated
/// as its further outputs, in the same order. Such a model streams one frame at a time with the
/// caller carrying the state; one without state inputs runs in batch only.
pub struct HandStateModel {
    metadata: ModelMetadata,
    batch: Plan,
    step: Option<Plan>,
    state_shapes: Vec<Vec<usize>>,
}

impl std::fmt::Debug for HandStateModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HandStateModel")
            .field("metadata", &self.metadata)
            .field("state_shapes", &self.state_shapes)
            .finish_non_exhaustive()
    }
}

impl HandStateModel {
    /// Loads a model from the bytes of an ONNX file whose metadata names its features.
    pub fn from_bytes(bytes: &[u8]) -> Result<HandStateModel, ModelError> {
        HandStateModel::from_bytes_using(bytes, None, LstmKernel::Fused)
    }

    /// Loads a model, taking the feature order and normalisation from `metadata` instead of the
    /// file (for files without Handscope metadata, such as a plain `torch.onnx.export`).
    pub fn from_bytes_with(
        bytes: &[u8],
        metadata: ModelMetadata,
    ) -> Result<HandStateModel, ModelError> {
        HandStateModel::from_bytes_using(bytes, Some(metadata), LstmKernel::Fused)
    }

    /// Loads a model with its LSTM nodes run by `kernel`, and with `metadata` in place of the
    /// file's when given.
    pub fn from_bytes_using(
        bytes: &[u8],
        given: Option<ModelMetadata>,
        kernel: LstmKernel,
    ) -> Result<HandStateModel, ModelError> {
        HandStateModel::from_files_using(bytes, &[], given, kernel)
    }

    /// Loads a model whose weights are (or may be) in separate files, given by name with their
    /// bytes: PyTorch's dynamo exporter writes `model.onnx` and `model.onnx.data` by default.
    /// A file the model needs and `weights` lacks is named in the error.
    pub fn from_files(
        bytes: &[u8],
        weights: &[(&str, &[u8])],
    ) -> Result<HandStateModel, ModelError> {
        HandStateModel::from_files_using(bytes, weights, None, LstmKernel::Fused)
    }

    /// [`from_files`](Self::from_files) with `metadata` in place of the file's when given, and
    /// the LSTM nodes run by `kernel`.
    pub fn from_files_using(
        bytes: &[u8],
        weights: &[(&str, &[u8])],
        given: Option<ModelMetadata>,
        kernel: LstmKernel,
    ) -> Result<HandStateModel, ModelError> {
        let external = ExternalFiles::new(weights.iter().copied());
        let n_bytes = bytes.len() + external.n_bytes();
        if n_bytes > MAX_MODEL_BYTES {
            return Err(ModelError::TooLarge {
                n_bytes,
                max_bytes: MAX_MODEL_BYTES,
            });
        }
        let onnx = match kernel {
            LstmKernel::Fused => crate::lstm::onnx(),
            LstmKernel::Tract => tract_onnx::onnx(),
        };
        let mut proto = onnx
            .proto_model_for_read(&mut &bytes[..])
            .map_err(|error| ModelError::NotOnnx {
                reason: format!("{error:#}"),
            })?;
        let Some(graph) = &mut proto.graph else {
            return Err(ModelError::NotOnnx {
                reason: "the file has no graph".to_owned(),
            });
        };
        if let Some(problem) = dangling_output(graph).or_else(|| oversized(graph)) {
            return Err(ModelError::Graph { problem });
        }
        let unsupported = unsupported_ops(&onnx, graph);
        if !unsupported.is_empty() {
            return Err(ModelError::Unsupported {
                op_types: unsupported,
            });
        }
        let missing = external.missing(graph);
        if !missing.is_empty() {
            return Err(ModelError::MissingWeights { files: missing });
        }
        let metadata = match given {
            Some(metadata) => metadata,
            None => ModelMetadata::from_props(
                proto
                    .metadata_props
                    .iter()
                    .map(|p| (p.key.as_str(), p.value.as_str())),
            )?,
        };
        let signature = Signature::of(graph)?;
        if signature.width != metadata.features.len() {
            return Err(ModelError::WidthMismatch {
                model_width: signature.width,
                n_features: metadata.features.len(),
            });
        }
        let traced = traced::lift(graph);
        // The declared shapes of a traced graph contradict every other frame count (`traced`).
        let mut onnx = onnx.with_ignore_value_info(true);
        onnx.provider = Arc::new(external);
        // tract indexes some of a file's fields without checking them; a damaged file can make it
        // panic, which must not take the caller down with it.
        let build = std::panic::AssertUnwindSafe(|| -> Result<_, ModelError> {
            let parsed = onnx.parse(&proto, Some("."))?;
            if !parsed.unresolved_inputs.is_empty() {
                return Err(ModelError::Graph {
                    problem: GraphProblem::Undefined {
                        names: parsed.unresolved_inputs,
                    },
                });
            }
            let model = parsed.model;
            let batch = plan(model.clone(), &signature, None);
            let batch = match (batch, &traced) {
                (Ok(batch), _) => batch,
                (Err(error), Some(traced)) => {
                    return Err(ModelError::TracedLength {
                        frames: traced.frames,
                        // Its message, not its text: worded where it is shown (the model
                        // worker words nothing, and links no catalogue).
                        reason: error.message(),
                    });
                }
                (Err(error), None) => return Err(error),
            };
            let step = if signature.state_shapes.is_empty() {
                None
            } else {
                Some(plan(model, &signature, Some(1))?)
            };
            Ok((batch, step))
        });
        let (batch, step) = std::panic::catch_unwind(build).map_err(|panic| {
            let reason = panic
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| panic.downcast_ref::<&str>().map(|s| (*s).to_owned()))
                .unwrap_or_else(|| "tract panicked".to_owned());
            ModelError::Damaged { reason }
        })??;
        Ok(HandStateModel {
            metadata,
            batch,
            step,
            state_shapes: signature.state_shapes,
        })
    }

    /// The names of the files that hold the weights the model file in `bytes` keeps outside
    /// itself (none for a self-contained file), as its tensors name them: what
    /// [`from_files`](Self::from_files) needs beside it.
    ///
    /// Errors when the bytes are not an ONNX model.
    pub fn weights_files(bytes: &[u8]) -> Result<Vec<String>, ModelError> {
        let proto = tract_onnx::onnx()
            .proto_model_for_read(&mut &bytes[..])
            .map_err(|error| ModelError::NotOnnx {
                reason: format!("{error:#}"),
            })?;
        let mut names: Vec<String> = proto
            .graph
            .iter()
            .flat_map(external::external_locations)
            .map(str::to_owned)
            .collect();
        names.sort();
        names.dedup();
        Ok(names)
    }

    /// The model file in `bytes` with the weights it keeps in `weights` moved inside it: one
    /// self-contained file, to store or send where the weights files cannot follow.
    ///
    /// Errors when the bytes are not an ONNX model, or a weights file it needs is missing or too
    /// short.
    pub fn self_contained(bytes: &[u8], weights: &[(&str, &[u8])]) -> Result<Vec<u8>, ModelError> {
        use prost::Message as _;
        let mut proto = tract_onnx::onnx()
            .proto_model_for_read(&mut &bytes[..])
            .map_err(|error| ModelError::NotOnnx {
                reason: format!("{error:#}"),
            })?;
        let files = ExternalFiles::new(weights.iter().copied());
        if let Some(graph) = &mut proto.graph {
            let missing = files.missing(graph);
            if !missing.is_empty() {
                return Err(ModelError::MissingWeights { files: missing });
            }
            external::inline(graph, &files)?;
        }
        Ok(proto.encode_to_vec())
    }

    /// What the model says about its inputs and outputs.
    pub fn metadata(&self) -> &ModelMetadata {
        &self.metadata
    }

    /// Features per frame.
    pub fn width(&self) -> usize {
        self.metadata.features.len()
    }

    /// Whether the model carries its LSTM state through graph inputs and outputs.
    pub fn can_stream(&self) -> bool {
        self.step.is_some()
    }

    /// Normalises one frame of raw features in place with the model's training statistics.
    pub fn normalise(&self, row: &mut [f32]) {
        for ((x, mean), std) in row
            .iter_mut()
            .zip(&self.metadata.feature_mean)
            .zip(&self.metadata.feature_std)
        {
            *x = ((f64::from(*x) - mean) / std) as f32;
        }
    }

    /// Runs the model over all frames at once, from a zero state. `features` holds raw (not yet
    /// normalised) rows, `n_frames × width`; returns `(y_o, y_c)` per frame.
    ///
    /// Errors name the first frame with a wrong width or a NaN or infinite feature.
    pub fn run_batch(&self, features: &[f32]) -> Result<Vec<[f32; 2]>, ModelError> {
        Ok(self.run_batch_from(features, &self.zero_state())?.0)
    }

    /// Runs all frames from `state` and returns the estimates and the state after the last frame.
    pub fn run_batch_from(
        &self,
        features: &[f32],
        state: &State,
    ) -> Result<(Vec<[f32; 2]>, State), ModelError> {
        let width = self.width();
        if !features.len().is_multiple_of(width) {
            let frame_idx = features.len() / width;
            return Err(ModelError::FrameWidth {
                frame_idx,
                expected: width,
                found: features.len() % width,
            });
        }
        let n_frames = features.len() / width;
        let mut input = features.to_vec();
        for (frame_idx, row) in input.chunks_exact_mut(width).enumerate() {
            self.check_finite(frame_idx, row)?;
            self.normalise(row);
        }
        let mut inputs: TVec<TValue> =
            tvec![Tensor::from_shape(&[1, n_frames, width], &input)?.into()];
        inputs.extend(state.tensors.iter().cloned());
        let mut outputs = self.batch.run(inputs)?;
        let estimates = estimates(&outputs[0], n_frames)?;
        Ok((
            estimates,
            State {
                tensors: outputs.drain(1..).collect(),
            },
        ))
    }

    /// The zero state every run starts from unless given another.
    pub fn zero_state(&self) -> State {
        let tensors = self
            .state_shapes
            .iter()
            .map(|shape| Tensor::zero::<f32>(shape).map(TValue::from));
        State {
            tensors: tensors.collect::<Result<_, _>>().unwrap_or_default(),
        }
    }

    /// A state from the values of each state input, in the graph's order (for example PyTorch's
    /// `h0` then `c0`); errors if their number or sizes do not match the model's state inputs.
    pub fn state_from(&self, values: &[Vec<f32>]) -> Result<State, ModelError> {
        if values.len() != self.state_shapes.len() {
            return Err(ModelError::Graph {
                problem: GraphProblem::StateValues {
                    given: values.len(),
                    expected: self.state_shapes.len(),
                },
            });
        }
        let tensors = values
            .iter()
            .zip(&self.state_shapes)
            .map(|(values, shape)| Ok(Tensor::from_shape(shape, values)?.into()))
            .collect::<Result<_, ModelError>>()?;
        Ok(State { tensors })
    }

    pub(crate) fn check_finite(&self, frame_idx: usize, row: &[f32]) -> Result<(), ModelError> {
        match row.iter().position(|x| !x.is_finite()) {
            None => Ok(()),
            Some(idx) => Err(ModelError::NonFiniteInput {
                frame_idx,
                feature: self.metadata.features[idx].clone(),
                value: row[idx],
            }),
        }
    }

    pub(crate) fn step_plan(&self) -> Option<&Plan> {
        self.step.as_ref()
    }
}

/// The LSTM state between two runs: the values of the model's state inputs.
#[derive(Clone, Debug)]
pub struct State {
    pub(crate) tensors: Vec<TValue>,
}

impl State {
    /// The values of each state tensor, in the graph's order.
    pub fn values(&self) -> Vec<Vec<f32>> {
        self.tensors
            .iter()
            .map(|tensor| {
                tensor
                    .to_plain_array_view::<f32>()
                    .map(|view| view.iter().copied().collect())
                    .unwrap_or_default()
            })
            .collect()
    }
}

/// An optimised plan with the data input `[1, frames, width]`: `frames` fixed (streaming) or
/// symbolic (batch), and the state inputs at their fixed shapes.
fn plan(
    mut model: InferenceModel,
    signature: &Signature,
    frames: Option<usize>,
) -> Result<Plan, ModelError> {
    let frames: TDim = match frames {
        Some(n) => n.into(),
        None => model.symbols.sym("frames").into(),
    };
    model.set_input_fact(
        0,
        f32::fact([TDim::from(1), frames, signature.width.into()]).into(),
    )?;
    for (idx, shape) in signature.state_shapes.iter().enumerate() {
        model.set_input_fact(idx + 1, f32::fact(shape).into())?;
    }
    Ok(model.into_optimized()?.into_runnable()?)
}

fn estimates(output: &TValue, n_frames: usize) -> Result<Vec<[f32; 2]>, ModelError> {
    let values: Vec<f32> = output
        .to_plain_array_view::<f32>()?
        .iter()
        .copied()
        .collect();
    if values.len() != 2 * n_frames {
        return Err(ModelError::Graph {
            problem: GraphProblem::Returned {
                n_values: values.len(),
                n_frames,
            },
        });
    }
    Ok(values
        .chunks_exact(2)
        .map(|pair| [pair[0], pair[1]])
        .collect())
}
