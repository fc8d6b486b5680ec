//! Why a model cannot be written, each with the layer, tensor or metadata key at fault.

use handscope_locale::{Locale, Localize, Message};

use crate::metadata::MetadataError;
use handscope_locale::args;

/// Why [`export_onnx`](crate::export_onnx) refused to write a model.
///
/// Layers are named as in the graph: `"the linear layer"`, `"dense layer 1"`, `"LSTM layer 0"`,
/// `"the head"`.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ExportError {
    /// A weight or bias vector's length does not match the layer's declared shape.
    #[error("{}", self.localize(Locale::En))]
    WeightLength {
        /// The layer.
        layer: String,
        /// The tensor: `"weights"`, `"bias"`, `"w"` or `"r"`.
        tensor: &'static str,
        /// The shape the layer's sizes declare.
        shape: Vec<usize>,
        /// Values the shape needs.
        expected: usize,
        /// Values the vector has.
        found: usize,
    },
    /// A weight is NaN or infinite (training diverged), so the model would return NaN.
    #[error("{}", self.localize(Locale::En))]
    NonFiniteWeight {
        /// The layer.
        layer: String,
        /// The tensor.
        tensor: &'static str,
        /// Index of the value in the tensor's vector.
        idx: usize,
        /// The value.
        value: f32,
    },
    /// A layer declares a size of 0.
    #[error("{}", self.localize(Locale::En))]
    ZeroSize {
        /// The layer.
        layer: String,
        /// The size: `"n_in"`, `"n_out"` or `"hidden"`.
        size: &'static str,
    },
    /// An MLP or LSTM without layers.
    #[error("{}", self.localize(Locale::En))]
    NoLayers {
        /// `"MLP"` or `"LSTM"`.
        architecture: &'static str,
    },
    /// The first layer does not take the features the metadata lists.
    #[error("{}", self.localize(Locale::En))]
    FeatureCount {
        /// The first layer.
        layer: String,
        /// Its input count.
        n_in: usize,
        /// Features in the metadata.
        n_features: usize,
    },
    /// A layer does not take what the layer before it returns.
    #[error("{}", self.localize(Locale::En))]
    LayerInput {
        /// The layer.
        layer: String,
        /// Its input count.
        n_in: usize,
        /// The layer that feeds it.
        previous: String,
        /// That layer's output count (`hidden` for an LSTM layer).
        n_previous: usize,
    },
    /// The last layer does not return the two targets.
    #[error("{}", self.localize(Locale::En))]
    OutputCount {
        /// The last layer.
        layer: String,
        /// Its output count.
        n_out: usize,
    },
    /// The metadata names no features.
    #[error("{}", self.localize(Locale::En))]
    NoFeatures,
    /// The metadata names other than two targets.
    #[error("{}", self.localize(Locale::En))]
    TargetCount {
        /// The target names.
        targets: Vec<String>,
    },
    /// A feature or target name would not survive the comma-separated list it is written in.
    #[error("{}", self.localize(Locale::En))]
    BadName {
        /// The key of the list.
        key: &'static str,
        /// The name.
        name: String,
    },
    /// The metadata would not read back (a mean or std that is not finite, a std that is not
    /// positive, lists whose lengths differ from the feature list, a bad frame rate).
    #[error(transparent)]
    Metadata(#[from] MetadataError),
}

impl Localize for ExportError {
    fn message(&self) -> Message {
        // Layers, tensors and sizes are named as in the graph (English), as the docs name them.
        match self {
            ExportError::WeightLength {
                layer,
                tensor,
                shape,
                expected,
                found,
            } => {
                let dims: Vec<String> = shape.iter().map(usize::to_string).collect();
                Message::with(
                    "error-export-weight-length",
                    &[
                        ("layer", args::text(layer)),
                        ("tensor", args::text(tensor)),
                        ("found", args::count(*found)),
                        ("shape", args::text(format!("[{}]", dims.join(" × ")))),
                        ("expected", args::count(*expected)),
                    ],
                )
            }
            ExportError::NonFiniteWeight {
                layer,
                tensor,
                idx,
                value,
            } => Message::with(
                "error-export-non-finite-weight",
                &[
                    ("layer", args::text(layer)),
                    ("tensor", args::text(tensor)),
                    ("idx", args::count(*idx)),
                    ("value", args::float32(*value)),
                ],
            ),
            ExportError::ZeroSize { layer, size } => Message::with(
                "error-export-zero-size",
                &[("layer", args::text(layer)), ("size", args::text(size))],
            ),
            ExportError::NoLayers { architecture } => Message::with(
                "error-export-no-layers",
                &[("architecture", args::text(architecture))],
            ),
            ExportError::FeatureCount {
                layer,
                n_in,
                n_features,
            } => Message::with(
                "error-export-feature-count",
                &[
                    ("n_features", args::count(*n_features)),
                    ("layer", args::text(layer)),
                    ("n_in", args::count(*n_in)),
                ],
            ),
            ExportError::LayerInput {
                layer,
                n_in,
                previous,
                n_previous,
            } => Message::with(
                "error-export-layer-input",
                &[
                    ("layer", args::text(layer)),
                    ("n_in", args::count(*n_in)),
                    ("previous", args::text(previous)),
                    ("n_previous", args::count(*n_previous)),
                ],
            ),
            ExportError::OutputCount { layer, n_out } => Message::with(
                "error-export-output-count",
                &[("layer", args::text(layer)), ("n_out", args::count(*n_out))],
            ),
            ExportError::NoFeatures => Message::new("error-export-no-features"),
            ExportError::TargetCount { targets } => Message::with(
                "error-export-target-count",
                &[("targets", args::debug(targets))],
            ),
            ExportError::BadName { key, name } => Message::with(
                "error-export-bad-name",
                &[("key", args::debug(key)), ("name", args::debug(name))],
            ),
            ExportError::Metadata(error) => error.message(),
        }
    }
}
