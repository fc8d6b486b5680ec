//! Features and targets from frames: f_exo, f_emg and their union f, with a normalisation that is
//! fitted on training data only and stored in the model file.

use crate::format::args;
use handscope_locale::{Localize, Message};
use std::fmt;

use crate::stream::StreamKind;
use crate::sync::Frames;

/// The paper's feature sets (in messages by their paper's names).
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
pub enum FeatureSet {
    /// The exoskeleton's motor position and current.
    #[serde(rename = "f_exo")]
    Exo,
    /// The armband's 8 EMG envelopes.
    #[serde(rename = "f_emg")]
    Emg,
    /// Both: f = (f_exo, f_emg).
    #[serde(rename = "f")]
    All,
}

impl FeatureSet {
    /// Every feature set, in the paper's order.
    pub const ALL: [FeatureSet; 3] = [FeatureSet::Exo, FeatureSet::Emg, FeatureSet::All];

    /// The paper's name: `f_exo`, `f_emg` or `f`.
    pub fn name(self) -> &'static str {
        match self {
            FeatureSet::Exo => "f_exo",
            FeatureSet::Emg => "f_emg",
            FeatureSet::All => "f",
        }
    }

    /// The set a name such as `f_exo` stands for.
    pub fn from_name(name: &str) -> Option<FeatureSet> {
        FeatureSet::ALL.into_iter().find(|set| set.name() == name)
    }

    /// The streams the set draws on, in feature order.
    pub fn streams(self) -> &'static [StreamKind] {
        match self {
            FeatureSet::Exo => &[StreamKind::Exo],
            FeatureSet::Emg => &[StreamKind::Emg],
            FeatureSet::All => &[StreamKind::Exo, StreamKind::Emg],
        }
    }

    /// Feature names in input order: the streams' channel names.
    pub fn feature_names(self) -> Vec<&'static str> {
        self.streams()
            .iter()
            .flat_map(|kind| kind.channels().iter().copied())
            .collect()
    }
}

impl fmt::Display for FeatureSet {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Why features or targets cannot be taken from frames.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FeatureError {
    /// A stream the feature set needs is absent.
    MissingStream {
        /// The feature set.
        set: FeatureSet,
        /// The absent stream.
        kind: StreamKind,
    },
    /// A feature has the same value in every training frame, so it cannot be normalised.
    Constant {
        /// The feature's name.
        name: &'static str,
        /// Its only value.
        value: f64,
    },
    /// There is no training frame with every feature present.
    NoFrames {
        /// The feature set.
        set: FeatureSet,
    },
}

impl Localize for FeatureError {
    fn message(&self) -> Message {
        match self {
            FeatureError::MissingStream { set, kind } => Message::with(
                "error-features-missing-stream",
                &[("set", args::text(set)), ("kind", args::text(kind))],
            ),
            FeatureError::Constant { name, value } => Message::with(
                "error-features-constant",
                &[("name", args::text(name)), ("value", args::float(*value))],
            ),
            FeatureError::NoFrames { set } => {
                Message::with("error-features-no-frames", &[("set", args::text(set))])
            }
        }
    }
}

handscope_locale::english_display!(FeatureError);

/// Feature rows, one per frame, NaN where a stream had a gap.
#[derive(Clone, Debug, PartialEq)]
pub struct FeatureMatrix {
    /// The set the columns come from.
    pub set: FeatureSet,
    /// Row-major values, `n_frames × n_features`.
    pub values: Vec<f32>,
}

impl FeatureMatrix {
    /// Takes the columns of `set` from `frames`.
    pub fn from_frames(frames: &Frames, set: FeatureSet) -> Result<FeatureMatrix, FeatureError> {
        let columns: Vec<(&[f32], usize)> = set
            .streams()
            .iter()
            .map(|&kind| {
                let values = frames
                    .stream(kind)
                    .ok_or(FeatureError::MissingStream { set, kind })?;
                Ok((values, kind.n_channels()))
            })
            .collect::<Result<_, _>>()?;
        let n_features = set.feature_names().len();
        let mut values = Vec::with_capacity(frames.n_frames * n_features);
        for frame_idx in 0..frames.n_frames {
            for &(stream, n_channels) in &columns {
                values.extend_from_slice(
                    &stream[frame_idx * n_channels..(frame_idx + 1) * n_channels],
                );
            }
        }
        Ok(FeatureMatrix { set, values })
    }

    /// Features per row.
    pub fn n_features(&self) -> usize {
        self.set.feature_names().len()
    }

    /// Number of rows.
    pub fn n_frames(&self) -> usize {
        self.values.len() / self.n_features()
    }

    /// The features of frame `frame_idx`.
    pub fn row(&self, frame_idx: usize) -> &[f32] {
        let n = self.n_features();
        &self.values[frame_idx * n..(frame_idx + 1) * n]
    }

    /// Rows in order.
    pub fn rows(&self) -> impl Iterator<Item = &[f32]> {
        self.values.chunks_exact(self.n_features())
    }
}

/// Targets per frame: `[y_o, y_c]`, NaN where the ground truth is absent.
pub fn targets(frames: &Frames) -> Vec<[f32; 2]> {
    let opening = frames.opening();
    (0..frames.n_frames)
        .map(|idx| {
            [
                opening.map_or(f32::NAN, |values| values[idx]),
                frames.compliance[idx],
            ]
        })
        .collect()
}

/// Per-feature standardisation, `(x - mean) / std`, fitted on training data only.
#[derive(Clone, Debug, PartialEq)]
pub struct Normaliser {
    /// Mean of each feature over the training rows.
    pub mean: Vec<f64>,
    /// Population standard deviation of each feature, all positive.
    pub std: Vec<f64>,
}

impl Normaliser {
    /// Fits to the rows of `matrices` that have every feature; rows with a NaN are left out.
    ///
    /// Errors when no row is complete or a feature is constant.
    pub fn fit<'a>(
        matrices: impl IntoIterator<Item = &'a FeatureMatrix>,
    ) -> Result<Normaliser, FeatureError> {
        let mut matrices = matrices.into_iter().peekable();
        let Some(set) = matrices.peek().map(|matrix| matrix.set) else {
            return Err(FeatureError::NoFrames {
                set: FeatureSet::All,
            });
        };
        let n_features = set.feature_names().len();
        let (mut count, mut sum, mut sum_sq) =
            (0usize, vec![0f64; n_features], vec![0f64; n_features]);
        for row in matrices
            .flat_map(FeatureMatrix::rows)
            .filter(|row| row.iter().all(|x| x.is_finite()))
        {
            count += 1;
            for (idx, &x) in row.iter().enumerate() {
                sum[idx] += f64::from(x);
                sum_sq[idx] += f64::from(x) * f64::from(x);
            }
        }
        if count == 0 {
            return Err(FeatureError::NoFrames { set });
        }
        let n = count as f64;
        let mean: Vec<f64> = sum.iter().map(|s| s / n).collect();
        let std: Vec<f64> = sum_sq
            .iter()
            .zip(&mean)
            .map(|(sq, m)| (sq / n - m * m).max(0.0).sqrt())
            .collect();
        let names = set.feature_names();
        if let Some(idx) = std
            .iter()
            .zip(&mean)
            .position(|(s, m)| *s <= 1e-9 * m.abs().max(1.0))
        {
            return Err(FeatureError::Constant {
                name: names[idx],
                value: mean[idx],
            });
        }
        Ok(Normaliser { mean, std })
    }

    /// Normalises one row in place.
    pub fn apply(&self, row: &mut [f32]) {
        for ((x, mean), std) in row.iter_mut().zip(&self.mean).zip(&self.std) {
            *x = ((f64::from(*x) - mean) / std) as f32;
        }
    }
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;

    fn frames(exo: Vec<f32>) -> Frames {
        let n_frames = exo.len() / 2;
        Frames {
            start: 0.0,
            rate_hz: 50.0,
            n_frames,
            times: (0..n_frames).map(|idx| idx as f64 / 50.0).collect(),
            streams: BTreeMap::from([(StreamKind::Exo, exo)]),
            compliance: vec![1.0; n_frames],
            gaps: Vec::new(),
        }
    }

    #[test]
    fn takes_columns_in_the_sets_order_and_names_a_missing_stream() {
        let frames = frames(vec![1.0, 2.0, 3.0, 4.0]);
        let matrix = FeatureMatrix::from_frames(&frames, FeatureSet::Exo).unwrap();
        assert_eq!(matrix.row(1), [3.0, 4.0]);
        assert_eq!(
            FeatureMatrix::from_frames(&frames, FeatureSet::All)
                .unwrap_err()
                .to_string(),
            "feature set f needs the emg stream, which the recording lacks"
        );
        assert_eq!(FeatureSet::All.feature_names().len(), 10);
        assert_eq!(targets(&frames)[0][1], 1.0);
        assert!(targets(&frames)[0][0].is_nan());
    }

    #[test]
    fn normalises_with_training_statistics_and_skips_gaps() {
        let train = FeatureMatrix::from_frames(
            &frames(vec![1.0, 10.0, 3.0, 30.0, f32::NAN, 99.0]),
            FeatureSet::Exo,
        )
        .unwrap();
        let normaliser = Normaliser::fit([&train]).unwrap();
        assert_eq!(normaliser.mean, [2.0, 20.0]);
        assert_eq!(normaliser.std, [1.0, 10.0]);
        let mut row = [4.0, 0.0];
        normaliser.apply(&mut row);
        assert_eq!(row, [2.0, -2.0]);
        let constant =
            FeatureMatrix::from_frames(&frames(vec![1.0, 5.0, 2.0, 5.0]), FeatureSet::Exo).unwrap();
        assert_eq!(
            Normaliser::fit([&constant]).unwrap_err().to_string(),
            "feature motor_current_a is constant (5) over the training frames"
        );
    }
}
