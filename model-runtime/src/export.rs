//! Writing a hand-state model as an ONNX file that [`HandStateModel`](crate::HandStateModel)
//! loads.
//!
//! The trainer hands over its weights in the layouts below and gets back the bytes of a file in
//! the one layout the app runs (docs/design.md, The model): ONNX opset 14, a data input `x` of
//! `[1, frames, width]`, an output `y` of `[1, frames, 2]`, and for an LSTM the h and c of each
//! layer as explicit inputs `h0_l`, `c0_l` and outputs `hn_l`, `cn_l`, so that one run per frame
//! streams with the caller carrying the state. The file is built from `tract_onnx::pb` and
//! encoded with prost, so the format has one owner in both directions. The graph takes
//! normalised features: the runtime applies the metadata's mean and std before it, and the file
//! only records them.

mod check;
mod error;
mod graph;

use prost::Message as _;
use tract_onnx::pb;

use crate::metadata::{ModelMetadata, keys};

pub use error::ExportError;

/// A dense layer `y = W x + b`; `weights` row-major `[n_out × n_in]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Dense {
    /// Inputs per frame.
    pub n_in: usize,
    /// Outputs per frame.
    pub n_out: usize,
    /// `W`, row-major `[n_out × n_in]`: row `o` holds the weights of output `o`.
    pub weights: Vec<f32>,
    /// `b`, one value per output.
    pub bias: Vec<f32>,
}

/// One LSTM layer in ONNX's layout: gate order i, o, f, c; `w` `[4·hidden × n_in]`, `r`
/// `[4·hidden × hidden]`, `bias` `[8·hidden]` = Wb (4·hidden) then Rb (4·hidden), as the ONNX
/// LSTM operator defines them.
///
/// PyTorch orders its gates i, f, g (= c), o: reorder the blocks of `weight_ih_l*`, `weight_hh_l*`,
/// `bias_ih_l*` and `bias_hh_l*` before filling these in.
#[derive(Clone, Debug, PartialEq)]
pub struct LstmLayer {
    /// Inputs per frame: the feature count for the first layer, the previous `hidden` after it.
    pub n_in: usize,
    /// Size of the hidden state h and the cell state c.
    pub hidden: usize,
    /// Input weights `W`, row-major `[4·hidden × n_in]`, gate blocks i, o, f, c.
    pub w: Vec<f32>,
    /// Recurrent weights `R`, row-major `[4·hidden × hidden]`, gate blocks i, o, f, c.
    pub r: Vec<f32>,
    /// `Wb` then `Rb`, each `4·hidden` in gate order i, o, f, c; the cell adds the two.
    pub bias: Vec<f32>,
}

/// The models the app may run, with their weights.
#[derive(Clone, Debug, PartialEq)]
pub enum Architecture {
    /// Linear regression: one Dense to 2 outputs.
    Linear(Dense),
    /// MLP: Dense layers with ReLU between them (not after the last).
    Mlp(Vec<Dense>),
    /// Stacked LSTM layers and a Dense head to 2 outputs.
    Lstm {
        /// The layers, first (fed the features) to last (fed to the head).
        layers: Vec<LstmLayer>,
        /// Maps the last layer's h to `(y_o, y_c)`.
        head: Dense,
    },
    /// The dummy model: the same `(y_o, y_c)`, typically the training mean, for every frame.
    Constant([f32; 2]),
}

/// What the file says about the model besides its metadata keys ([`ModelMetadata`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ExportInfo {
    /// The kind of model: `"lstm"`, `"mlp"`, `"linear"` or `"dummy"`.
    pub kind: String,
    /// What the model was trained on and how, in a line or two for people reading the file.
    pub training_summary: String,
}

impl ExportInfo {
    /// The `metadata_props` key of [`ExportInfo::kind`].
    pub const KIND_KEY: &str = "handscope.model_kind";
    /// The `metadata_props` key of [`ExportInfo::training_summary`].
    pub const TRAINING_SUMMARY_KEY: &str = "handscope.training_summary";
}

impl Architecture {
    /// The number of stored values: every weight and bias, counting an LSTM's two biases per gate
    /// as PyTorch does (14,146 for the paper's LSTM).
    pub fn n_parameters(&self) -> usize {
        let dense = |d: &Dense| d.weights.len() + d.bias.len();
        match self {
            Architecture::Linear(layer) => dense(layer),
            Architecture::Mlp(layers) => layers.iter().map(dense).sum(),
            Architecture::Lstm { layers, head } => {
                let lstm = |l: &LstmLayer| l.w.len() + l.r.len() + l.bias.len();
                layers.iter().map(lstm).sum::<usize>() + dense(head)
            }
            Architecture::Constant(values) => values.len(),
        }
    }
}

/// Writes `architecture` as the bytes of an ONNX model file with `metadata` and `info` in its
/// `metadata_props`.
///
/// Nothing is written unless the file would load and run: errors name the layer and tensor whose
/// length does not match its declared shape or that holds a NaN or infinity, a layer whose input
/// count does not match what feeds it (the feature count for the first one), a last layer that
/// does not return 2 values, and metadata that would not read back as it was given (a feature
/// name with a comma, a std that is not positive, other than 2 targets). Load the bytes with
/// [`HandStateModel::from_bytes`](crate::HandStateModel::from_bytes) to run them.
pub fn export_onnx(
    architecture: &Architecture,
    metadata: &ModelMetadata,
    info: &ExportInfo,
) -> Result<Vec<u8>, ExportError> {
    let props = metadata_props(metadata, info);
    check::metadata(metadata, &props)?;
    check::architecture(architecture, metadata.features.len())?;
    let model = pb::ModelProto {
        // IR 8 is ONNX 1.10's, which covers opset 14; onnxruntime has read it since its 1.10.
        ir_version: 8,
        opset_import: vec![pb::OperatorSetIdProto {
            domain: String::new(),
            version: graph::OPSET,
        }],
        producer_name: "handscope".to_owned(),
        producer_version: env!("CARGO_PKG_VERSION").to_owned(),
        graph: Some(graph::graph(architecture, metadata.features.len())),
        metadata_props: props,
        ..pb::ModelProto::default()
    };
    Ok(model.encode_to_vec())
}

/// The metadata as `metadata_props`, numbers written with `{}` so they read back to the same f64.
fn metadata_props(metadata: &ModelMetadata, info: &ExportInfo) -> Vec<pb::StringStringEntryProto> {
    let numbers = |values: &[f64]| {
        let items: Vec<String> = values.iter().map(f64::to_string).collect();
        items.join(",")
    };
    let rates: Vec<String> = metadata
        .stream_rates_hz
        .iter()
        .map(|(stream, hz)| format!("{stream}={hz}"))
        .collect();
    let stream_rates = (!rates.is_empty()).then(|| (keys::STREAM_RATES_HZ, rates.join(",")));
    [
        (keys::FEATURES, metadata.features.join(",")),
        (keys::FEATURE_MEAN, numbers(&metadata.feature_mean)),
        (keys::FEATURE_STD, numbers(&metadata.feature_std)),
        (keys::FRAME_RATE_HZ, metadata.frame_rate_hz.to_string()),
        (keys::TARGETS, metadata.targets.join(",")),
        (ExportInfo::KIND_KEY, info.kind.clone()),
        (
            ExportInfo::TRAINING_SUMMARY_KEY,
            info.training_summary.clone(),
        ),
    ]
    .into_iter()
    .chain(stream_rates)
    .map(|(key, value)| pb::StringStringEntryProto {
        key: key.to_owned(),
        value,
    })
    .collect()
}
