//! A trained [`Model`] as the bytes of an ONNX model file, written by model-runtime.
//!
//! The models hand over their weights in model-runtime's export types ([`Dense`],
//! [`LstmLayer`]), so this module only names the architecture; the file format itself has one
//! owner, model-runtime ([`export_onnx`]). The SVR has no ONNX form the app could run (its kernel
//! expansion over thousands of support vectors is not one of the runtime's architectures).

use handscope_model_runtime::{Architecture, ExportError, ExportInfo, ModelMetadata, export_onnx};
#[cfg(doc)]
use handscope_model_runtime::{Dense, LstmLayer};

use handscope_locale::{Locale, Localize, Message};

use crate::{Model, Trained};

/// Why a trained model could not be written as ONNX.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum OnnxError {
    /// The model is an SVR, which the runtime cannot run.
    #[error("{}", self.localize(Locale::En))]
    Svr,
    /// model-runtime refused the weights or the metadata.
    #[error(transparent)]
    Export(#[from] ExportError),
}

impl Localize for OnnxError {
    fn message(&self) -> Message {
        match self {
            OnnxError::Svr => Message::new("error-onnx-svr"),
            OnnxError::Export(error) => error.message(),
        }
    }
}

/// Writes `model` as an ONNX model file with `metadata` (feature order, normalisation, frame rate,
/// targets) and `summary`, a line on what it was trained on, in its `metadata_props`.
///
/// Errors for an SVR, and when model-runtime refuses the file: a weight that is not finite
/// (training diverged), or metadata that does not match the model (see [`export_onnx`]).
pub fn to_onnx(
    model: &Model,
    metadata: &ModelMetadata,
    summary: &str,
) -> Result<Vec<u8>, OnnxError> {
    let info = ExportInfo {
        kind: kind_name(model).to_owned(),
        training_summary: summary.to_owned(),
    };
    Ok(export_onnx(&architecture(model)?, metadata, &info)?)
}

/// The model's weights as model-runtime's architecture.
///
/// Errors for an SVR.
pub fn architecture(model: &Model) -> Result<Architecture, OnnxError> {
    Ok(match model.trained() {
        Trained::Dummy(dummy) => Architecture::Constant(dummy.predict().map(|v| v as f32)),
        Trained::Linear(linear) => Architecture::Linear(linear.to_onnx_layout()),
        Trained::Mlp(mlp) => Architecture::Mlp(mlp.to_onnx_layout()),
        Trained::Lstm(lstm) => {
            let (layers, head) = lstm.to_onnx_layout();
            Architecture::Lstm { layers, head }
        }
        Trained::Svr(_) => return Err(OnnxError::Svr),
    })
}

fn kind_name(model: &Model) -> &'static str {
    match model.trained() {
        Trained::Dummy(_) => "dummy",
        Trained::Linear(_) => "linear",
        Trained::Mlp(_) => "mlp",
        Trained::Svr(_) => "svr",
        Trained::Lstm(_) => "lstm",
    }
}
