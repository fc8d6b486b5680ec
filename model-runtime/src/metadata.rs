//! The model file's metadata: feature order, normalisation, frame rate and targets.

use std::collections::BTreeMap;

use handscope_locale::{Locale, Localize, Message};

use handscope_locale::args;

/// The `metadata_props` keys of a hand-state model file.
pub mod keys {
    /// Comma-separated feature names, in the order of the model's input vector.
    pub const FEATURES: &str = "handscope.features";
    /// Comma-separated mean of each feature, subtracted before the model sees it.
    pub const FEATURE_MEAN: &str = "handscope.feature_mean";
    /// Comma-separated standard deviation of each feature, divided after the mean is subtracted.
    pub const FEATURE_STD: &str = "handscope.feature_std";
    /// The frame rate the model was trained at, in Hz.
    pub const FRAME_RATE_HZ: &str = "handscope.frame_rate_hz";
    /// Comma-separated target names, in the order of the model's output vector.
    pub const TARGETS: &str = "handscope.targets";
    /// Optional: the rate of each input stream in the training recordings, comma-separated
    /// `stream=hertz` pairs (`emg=50,exo=20`), so that a recording whose streams come at other
    /// rates is refused rather than misread.
    pub const STREAM_RATES_HZ: &str = "handscope.stream_rates_hz";
}

/// What a model file says about its inputs and outputs.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelMetadata {
    /// Feature names in input order.
    pub features: Vec<String>,
    /// Per-feature mean of the training data.
    pub feature_mean: Vec<f64>,
    /// Per-feature standard deviation of the training data, all finite and positive.
    pub feature_std: Vec<f64>,
    /// Frame rate in Hz, finite and positive.
    pub frame_rate_hz: f64,
    /// Target names in output order.
    pub targets: Vec<String>,
    /// The rate of each input stream the model was trained on, by stream name (`emg`, `exo`);
    /// empty when the file does not say.
    pub stream_rates_hz: Vec<(String, f64)>,
}

/// Why a model file's metadata cannot be used.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum MetadataError {
    /// A required key is absent.
    MissingKey {
        /// The absent key.
        key: &'static str,
    },
    /// A value does not parse.
    BadValue {
        /// The key whose value is wrong.
        key: &'static str,
        /// What the value should be.
        expected: &'static str,
        /// The value as found.
        found: String,
    },
    /// The normalisation lists do not match the feature list.
    LengthMismatch {
        /// The list whose length is wrong.
        key: &'static str,
        /// Number of features.
        n_features: usize,
        /// Number of values in the list.
        n_values: usize,
    },
}

impl Localize for MetadataError {
    fn message(&self) -> Message {
        match self {
            MetadataError::MissingKey { key } => {
                Message::with("error-metadata-missing-key", &[("key", args::debug(key))])
            }
            MetadataError::BadValue {
                key,
                expected,
                found,
            } => {
                let expected = match *expected {
                    "a positive number of hertz" => Message::new("error-metadata-expected-rate"),
                    "stream=hertz pairs such as emg=50,exo=20" => {
                        Message::new("error-metadata-expected-stream-rates")
                    }
                    "a comma-separated list of finite numbers (std > 0)" => {
                        Message::new("error-metadata-expected-numbers")
                    }
                    other => Message::plain(other),
                };
                Message::with(
                    "error-metadata-bad-value",
                    &[
                        ("key", args::debug(key)),
                        ("found", args::debug(found)),
                        ("expected", expected.into()),
                    ],
                )
            }
            MetadataError::LengthMismatch {
                key,
                n_features,
                n_values,
            } => Message::with(
                "error-metadata-length-mismatch",
                &[
                    ("n_features", args::count(*n_features)),
                    ("n_values", args::count(*n_values)),
                    ("key", args::debug(key)),
                ],
            ),
        }
    }
}

impl std::fmt::Display for MetadataError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.localize(Locale::En))
    }
}

impl ModelMetadata {
    /// Reads the metadata from `metadata_props` key/value pairs; unknown keys are ignored.
    ///
    /// Returns an error naming the key when one is missing, does not parse, or lists a different
    /// number of values than there are features.
    pub fn from_props<'a>(
        props: impl IntoIterator<Item = (&'a str, &'a str)>,
    ) -> Result<ModelMetadata, MetadataError> {
        let props: BTreeMap<&str, &str> = props.into_iter().collect();
        let get = |key: &'static str| {
            props
                .get(key)
                .copied()
                .ok_or(MetadataError::MissingKey { key })
        };
        let features = names(get(keys::FEATURES)?);
        let feature_mean = numbers(keys::FEATURE_MEAN, get(keys::FEATURE_MEAN)?, |x| {
            x.is_finite()
        })?;
        let feature_std = numbers(keys::FEATURE_STD, get(keys::FEATURE_STD)?, |x| {
            x.is_finite() && x > 0.0
        })?;
        for (key, values) in [
            (keys::FEATURE_MEAN, &feature_mean),
            (keys::FEATURE_STD, &feature_std),
        ] {
            if values.len() != features.len() {
                return Err(MetadataError::LengthMismatch {
                    key,
                    n_features: features.len(),
                    n_values: values.len(),
                });
            }
        }
        let rate = get(keys::FRAME_RATE_HZ)?;
        let frame_rate_hz = match rate.trim().parse::<f64>() {
            Ok(hz) if hz.is_finite() && hz > 0.0 => hz,
            _ => return Err(bad(keys::FRAME_RATE_HZ, "a positive number of hertz", rate)),
        };
        let targets = names(get(keys::TARGETS)?);
        let stream_rates_hz = match props.get(keys::STREAM_RATES_HZ) {
            None => Vec::new(),
            Some(text) => stream_rates(text).ok_or_else(|| {
                bad(
                    keys::STREAM_RATES_HZ,
                    "stream=hertz pairs such as emg=50,exo=20",
                    text,
                )
            })?,
        };
        Ok(ModelMetadata {
            features,
            feature_mean,
            feature_std,
            frame_rate_hz,
            targets,
            stream_rates_hz,
        })
    }
}

impl ModelMetadata {
    /// Metadata for `n_features` unnamed features (`x0`, `x1`, …) fed as they are (mean 0, std
    /// 1), for models that carry no metadata of their own.
    pub fn identity(n_features: usize, frame_rate_hz: f64) -> ModelMetadata {
        ModelMetadata {
            features: (0..n_features).map(|idx| format!("x{idx}")).collect(),
            feature_mean: vec![0.0; n_features],
            feature_std: vec![1.0; n_features],
            frame_rate_hz,
            targets: vec!["y_o".to_owned(), "y_c".to_owned()],
            stream_rates_hz: Vec::new(),
        }
    }
}

/// `emg=50,exo=20` as pairs; `None` when a pair lacks its `=`, a name or a positive rate.
fn stream_rates(text: &str) -> Option<Vec<(String, f64)>> {
    text.split(',')
        .map(|pair| {
            let (name, hz) = pair.split_once('=')?;
            let hz: f64 = hz.trim().parse().ok()?;
            let name = name.trim();
            (!name.is_empty() && hz.is_finite() && hz > 0.0).then(|| (name.to_owned(), hz))
        })
        .collect()
}

fn names(list: &str) -> Vec<String> {
    list.split(',')
        .map(str::trim)
        .filter(|name| !name.is_empty())
        .map(String::from)
        .collect()
}

fn numbers(
    key: &'static str,
    list: &str,
    valid: impl Fn(f64) -> bool,
) -> Result<Vec<f64>, MetadataError> {
    list.split(',')
        .map(|item| match item.trim().parse::<f64>() {
            Ok(x) if valid(x) => Ok(x),
            _ => Err(bad(
                key,
                "a comma-separated list of finite numbers (std > 0)",
                item,
            )),
        })
        .collect()
}

fn bad(key: &'static str, expected: &'static str, found: &str) -> MetadataError {
    MetadataError::BadValue {
        key,
        expected,
        found: found.trim().to_owned(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: [(&str, &str); 5] = [
        (keys::FEATURES, "a, b"),
        (keys::FEATURE_MEAN, "0,1"),
        (keys::FEATURE_STD, "1,2"),
        (keys::FRAME_RATE_HZ, "50"),
        (keys::TARGETS, "y_o,y_c"),
    ];

    fn check(replace: (&'static str, &'static str)) -> Result<ModelMetadata, MetadataError> {
        ModelMetadata::from_props(GOOD.map(|(k, v)| if k == replace.0 { replace } else { (k, v) }))
    }

    #[test]
    fn reads_every_field() {
        let metadata = ModelMetadata::from_props(GOOD).unwrap();
        assert_eq!(metadata.features, ["a", "b"]);
        assert_eq!(metadata.feature_std, [1.0, 2.0]);
        assert_eq!(metadata.targets, ["y_o", "y_c"]);
    }

    #[test]
    fn names_the_key_that_is_wrong() {
        assert_eq!(
            ModelMetadata::from_props(GOOD.into_iter().skip(1)).unwrap_err(),
            MetadataError::MissingKey {
                key: keys::FEATURES
            }
        );
        assert_eq!(
            check((keys::FEATURE_STD, "1,0")).unwrap_err().to_string(),
            "model metadata \"handscope.feature_std\": \"0\" is not a comma-separated list of finite numbers (std > 0)"
        );
        assert_eq!(
            check((keys::FEATURE_MEAN, "0,1,2")).unwrap_err(),
            MetadataError::LengthMismatch {
                key: keys::FEATURE_MEAN,
                n_features: 2,
                n_values: 3
            }
        );
        assert!(matches!(
            check((keys::FRAME_RATE_HZ, "NaN")),
            Err(MetadataError::BadValue { .. })
        ));
    }
}
