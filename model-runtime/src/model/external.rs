//! Weights kept outside the model file, as PyTorch's dynamo exporter writes them by default
//! (`model.onnx` beside `model.onnx.data`).
//!
//! tract reads such weights through a [`ModelDataResolver`], whose stock implementations open
//! files next to the model. The app has no files, only the bytes the user dropped, and the CLI
//! reads its files itself (to name them in every message), so this resolver serves the bytes it
//! was given by the name the model's tensors ask for. Which names the model asks for is read
//! before tract starts, so that a missing file gets a message that names it.

use std::collections::BTreeMap;
use std::path::Path;

use tract_onnx::data_resolver::ModelDataResolver;
use tract_onnx::pb;
use tract_onnx::tract_hir::internal::*;

/// The `data_location` of a tensor whose bytes are in another file.
const EXTERNAL: i32 = pb::tensor_proto::DataLocation::External as i32;

/// The files a model's external tensors are read from, by the name the model gives them.
#[derive(Default)]
pub(super) struct ExternalFiles {
    files: BTreeMap<String, Vec<u8>>,
}

impl ExternalFiles {
    pub(super) fn new<'a>(files: impl IntoIterator<Item = (&'a str, &'a [u8])>) -> ExternalFiles {
        let files = files
            .into_iter()
            .map(|(name, bytes)| (file_name(name).to_owned(), bytes.to_vec()))
            .collect();
        ExternalFiles { files }
    }

    /// The files `graph`'s tensors name that are not here, each with how many tensors it holds.
    pub(super) fn missing(&self, graph: &pb::GraphProto) -> Vec<(String, usize)> {
        let mut missing: BTreeMap<String, usize> = BTreeMap::new();
        for location in external_locations(graph) {
            if !self.files.contains_key(file_name(location)) {
                *missing.entry(location.to_owned()).or_default() += 1;
            }
        }
        missing.into_iter().collect()
    }

    /// Bytes in all.
    pub(super) fn n_bytes(&self) -> usize {
        self.files.values().map(Vec::len).sum()
    }
}

impl ModelDataResolver for ExternalFiles {
    fn read_bytes_from_path(
        &self,
        _buf: &mut Vec<u8>,
        path: &Path,
        _offset: usize,
        _length: Option<usize>,
    ) -> TractResult<()> {
        bail!("weights are read from the files given, not from {path:?}")
    }

    fn read_external(
        &self,
        buf: &mut Vec<u8>,
        _model_dir: &str,
        location: &str,
        offset: usize,
        length: Option<usize>,
    ) -> TractResult<()> {
        let name = file_name(location);
        let bytes = self
            .files
            .get(name)
            .with_context(|| format!("the weights file {name:?} was not given"))?;
        let end = match length {
            Some(length) => offset.checked_add(length),
            None => Some(bytes.len()),
        };
        let Some(range) = end
            .filter(|&end| offset <= end && end <= bytes.len())
            .map(|end| offset..end)
        else {
            bail!(
                "the weights file {name:?} has {} bytes, but a tensor is at {offset}..{} in it \
                 (a file from another export?)",
                bytes.len(),
                end.map_or("?".to_owned(), |end| end.to_string())
            );
        };
        buf.extend_from_slice(&bytes[range]);
        Ok(())
    }
}

/// Moves every external tensor's bytes from `files` into `graph`, so that the model is one file.
pub(super) fn inline(graph: &mut pb::GraphProto, files: &ExternalFiles) -> TractResult<()> {
    for tensor in &mut graph.initializer {
        if tensor.data_location != Some(EXTERNAL) || !tensor.raw_data.is_empty() {
            continue;
        }
        let entry = |key: &str| {
            tensor
                .external_data
                .iter()
                .find(|entry| entry.key == key)
                .map(|entry| entry.value.clone())
        };
        let location = entry("location").context("an external tensor without a location")?;
        let offset = entry("offset").map_or(Ok(0), |offset| offset.parse())?;
        let length = entry("length").map(|length| length.parse()).transpose()?;
        let mut data = Vec::new();
        files.read_external(&mut data, ".", &location, offset, length)?;
        tensor.raw_data = data;
        tensor.external_data.clear();
        tensor.data_location = None;
    }
    Ok(())
}

/// The `location` of every tensor of `graph` stored in another file.
pub(super) fn external_locations(graph: &pb::GraphProto) -> impl Iterator<Item = &str> {
    graph
        .initializer
        .iter()
        .filter(|tensor| tensor.data_location == Some(EXTERNAL) && tensor.raw_data.is_empty())
        .filter_map(|tensor| {
            tensor
                .external_data
                .iter()
                .find(|entry| entry.key == "location")
                .map(|entry| entry.value.as_str())
        })
}

/// The last part of a `/`- or `\`-separated path: a model names its weights file relative to
/// itself, and a dropped file has no folder.
fn file_name(path: &str) -> &str {
    path.rsplit(['/', '\\']).next().unwrap_or(path)
}
