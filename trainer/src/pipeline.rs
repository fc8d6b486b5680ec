//! From recordings to a trained model and its file: patient selection, frames, features,
//! normalisation and the fit, in one call that the command-line tool and the page share.
//!
//! The normaliser is fitted on the training recordings only and travels in the model file with
//! the feature names and the frame rate, so that whoever runs the model feeds it what it learnt
//! from (ARCHITECTURE.md: rate, feature order and normalisation come from the model file).

use std::collections::{BTreeMap, BTreeSet};

use handscope_domain::features::{FeatureError, FeatureMatrix, FeatureSet, Normaliser, targets};
use handscope_domain::format::args;
use handscope_domain::recording::Recording;
use handscope_domain::stream::StreamKind;
use handscope_domain::sync::{Frames, SyncConfig, synchronise};
use handscope_locale::{Locale, Localize, Message};
use handscope_model_runtime::ModelMetadata;

use crate::export::{OnnxError, to_onnx};
use crate::lstm::LstmReport;
use crate::{FitConfig, FitReport, Model, Sequence, TrainError};

/// A recording and the name it goes by in messages (typically its path).
#[derive(Clone, Debug, PartialEq)]
pub struct NamedRecording {
    /// The name, e.g. the file's path.
    pub name: String,
    /// The recording.
    pub recording: Recording,
}

/// What to train on and how.
#[derive(Clone, Debug, PartialEq)]
pub struct TrainConfig {
    /// The model and its settings.
    pub fit: FitConfig,
    /// The feature set.
    pub features: FeatureSet,
    /// How frames are built, including their rate.
    pub sync: SyncConfig,
    /// Seed of every random draw of the fit.
    pub seed: u64,
    /// The patients' pseudonyms to train on; empty for every patient.
    pub patients: Vec<String>,
}

/// Why a trained model's estimates of a recording are of no use.
#[derive(Debug, PartialEq)]
pub enum UnusableEstimates {
    /// The model could not run over the recording.
    Failed(PipelineError),
    /// An estimate is not a finite number: the fit diverged.
    NotFinite,
}

/// Why training did not happen.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum PipelineError {
    /// There was no recording at all.
    #[error("{}", self.localize(Locale::En))]
    NoRecordings,
    /// A selected patient has no recording.
    #[error("{}", self.localize(Locale::En))]
    UnknownPatient {
        /// The pseudonym asked for.
        patient: String,
        /// The pseudonyms of the recordings, sorted.
        available: Vec<String>,
    },
    /// None of the selected recordings has ground truth.
    #[error("{}", self.localize(Locale::En))]
    NoGroundTruth {
        /// Recordings of the selected patients.
        n_selected: usize,
    },
    /// A recording's input streams do not overlap, so it has no frames.
    #[error("{}", self.localize(Locale::En))]
    NoFrames {
        /// The recording's name.
        name: String,
    },
    /// A recording lacks a stream of the feature set.
    #[error("{}", self.localize(Locale::En))]
    Features {
        /// What is missing.
        error: FeatureError,
        /// The recording's name.
        name: String,
    },
    /// The normaliser could not be fitted.
    #[error("{}", self.localize(Locale::En))]
    Normaliser(FeatureError),
    /// The model could not be fitted.
    #[error(transparent)]
    Train(#[from] TrainError),
}

/// A trained model with everything its file records.
#[derive(Clone, Debug, PartialEq)]
pub struct Training {
    /// The model.
    pub model: Model,
    /// How the fit went.
    pub report: FitReport,
    /// The normalisation fitted on the training recordings.
    pub normaliser: Normaliser,
    /// The feature set.
    pub features: FeatureSet,
    /// Frames per second.
    pub rate_hz: f64,
    /// The seed of the fit.
    pub seed: u64,
    /// The pseudonyms trained on, sorted.
    pub patients: Vec<String>,
    /// Recordings trained on.
    pub n_recordings: usize,
    /// Recordings of the selected patients left out for lack of ground truth.
    pub n_without_ground_truth: usize,
    /// Frames of the recordings trained on.
    pub n_frames: usize,
    /// The median over the training recordings of the rate of each stream the features come
    /// from.
    pub stream_rates_hz: BTreeMap<StreamKind, f64>,
}

/// Whether a recording has ground truth: a tracker stream with samples and modality segments.
pub fn has_ground_truth(recording: &Recording) -> bool {
    recording
        .stream(StreamKind::Tracker)
        .is_some_and(|stream| !stream.is_empty())
        && !recording.segments.is_empty()
}

/// A recording's synchronised frames, with the names that messages and the model file need.
#[derive(Clone, Debug, PartialEq)]
pub struct Framed {
    /// The recording's name, e.g. its path.
    pub name: String,
    /// The patient's pseudonym.
    pub patient: String,
    /// The frames.
    pub frames: Frames,
    /// Each input stream's rate in the recording (`Stream::rate_hz`), for the model file.
    pub stream_rates_hz: BTreeMap<StreamKind, f64>,
}

impl Framed {
    /// Synchronises `named` into frames.
    ///
    /// Errors when its streams do not overlap, so that it has no frames.
    pub fn new(named: &NamedRecording, sync: &SyncConfig) -> Result<Framed, PipelineError> {
        let frames =
            synchronise(&named.recording, sync).ok_or_else(|| PipelineError::NoFrames {
                name: named.name.clone(),
            })?;
        let stream_rates_hz = named
            .recording
            .streams
            .iter()
            .filter_map(|(&kind, stream)| Some((kind, stream.rate_hz()?)))
            .collect();
        Ok(Framed {
            name: named.name.clone(),
            patient: named.recording.metadata.patient.clone(),
            frames,
            stream_rates_hz,
        })
    }

    /// The features of `set` for every frame, unnormalised.
    ///
    /// Errors, naming the recording, when it lacks a stream the set needs.
    pub fn features(&self, set: FeatureSet) -> Result<FeatureMatrix, PipelineError> {
        FeatureMatrix::from_frames(&self.frames, set).map_err(|error| PipelineError::Features {
            error,
            name: self.name.clone(),
        })
    }
}

/// Trains `config.fit.kind` on the recordings of the selected patients that have ground truth.
///
/// Errors when there is no recording, a selected patient has none (listing those there are), no
/// selected recording has ground truth, a recording has no frames or lacks a stream the feature
/// set needs (naming it), a feature is constant, or the fit fails.
pub fn train(
    recordings: &[NamedRecording],
    config: &TrainConfig,
) -> Result<Training, PipelineError> {
    let selected = select(recordings, &config.patients)?;
    let (labelled, unlabelled): (Vec<&NamedRecording>, Vec<&NamedRecording>) = selected
        .into_iter()
        .partition(|named| has_ground_truth(&named.recording));
    if labelled.is_empty() {
        return Err(PipelineError::NoGroundTruth {
            n_selected: unlabelled.len(),
        });
    }
    let framed = labelled
        .iter()
        .map(|named| Framed::new(named, &config.sync))
        .collect::<Result<Vec<_>, _>>()?;
    let framed: Vec<&Framed> = framed.iter().collect();
    let mut training = train_framed(&framed, config)?;
    training.n_without_ground_truth = unlabelled.len();
    Ok(training)
}

/// Trains `config.fit.kind` on exactly the given framed recordings (`config.patients` and
/// `config.sync` are not consulted: the frames are made already).
///
/// Errors when there is no recording, one lacks a stream the feature set needs, a feature is
/// constant, or the fit fails.
pub fn train_framed(framed: &[&Framed], config: &TrainConfig) -> Result<Training, PipelineError> {
    train_framed_observed(framed, config, &mut |_| {})
}

/// [`train_framed`], calling `on_epoch` after every epoch of an LSTM's fit.
///
/// Errors as [`train_framed`].
pub fn train_framed_observed(
    framed: &[&Framed],
    config: &TrainConfig,
    on_epoch: &mut dyn FnMut(&LstmReport),
) -> Result<Training, PipelineError> {
    if framed.is_empty() {
        return Err(PipelineError::NoRecordings);
    }
    let matrices = framed
        .iter()
        .map(|recording| recording.features(config.features))
        .collect::<Result<Vec<_>, _>>()?;
    let normaliser = Normaliser::fit(&matrices).map_err(PipelineError::Normaliser)?;
    let sequences = matrices
        .iter()
        .zip(framed)
        .map(|(matrix, recording)| {
            Sequence::from_matrix(matrix, &normaliser, targets(&recording.frames))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let (model, report) = Model::fit_observed(&config.fit, &sequences, config.seed, on_epoch)?;
    let patients: BTreeSet<&str> = framed
        .iter()
        .map(|recording| recording.patient.as_str())
        .collect();
    let stream_rates_hz = config
        .features
        .streams()
        .iter()
        .filter_map(|&kind| {
            let mut rates: Vec<f64> = framed
                .iter()
                .filter_map(|recording| recording.stream_rates_hz.get(&kind).copied())
                .collect();
            rates.sort_by(f64::total_cmp);
            Some((kind, *rates.get(rates.len() / 2)?))
        })
        .collect();
    Ok(Training {
        model,
        stream_rates_hz,
        n_frames: report.n_frames_total,
        report,
        normaliser,
        features: config.features,
        rate_hz: config.sync.rate_hz,
        seed: config.seed,
        patients: patients.into_iter().map(str::to_owned).collect(),
        n_recordings: framed.len(),
        n_without_ground_truth: 0,
    })
}

impl Training {
    /// The estimate `[y_o, y_c]` for every frame of `framed`, normalised as in training; the LSTM
    /// starts from zero state.
    ///
    /// Errors when the recording lacks a stream of the model's feature set.
    pub fn predict(&self, framed: &Framed) -> Result<Vec<[f32; 2]>, PipelineError> {
        let matrix = framed.features(self.features)?;
        let n_frames = matrix.n_frames();
        let sequence =
            Sequence::from_matrix(&matrix, &self.normaliser, vec![[f32::NAN; 2]; n_frames])?;
        Ok(self.model.predict(&sequence)?)
    }

    /// [`Training::predict`], refused when an estimate is not a finite number (the fit diverged),
    /// so that no score or model is made of it.
    pub fn predict_finite(&self, framed: &Framed) -> Result<Vec<[f32; 2]>, UnusableEstimates> {
        let estimates = self.predict(framed).map_err(UnusableEstimates::Failed)?;
        if estimates.iter().flatten().any(|value| !value.is_finite()) {
            return Err(UnusableEstimates::NotFinite);
        }
        Ok(estimates)
    }

    /// What the model file says about the model's inputs and outputs.
    pub fn metadata(&self) -> ModelMetadata {
        ModelMetadata {
            features: self
                .features
                .feature_names()
                .into_iter()
                .map(str::to_owned)
                .collect(),
            feature_mean: self.normaliser.mean.clone(),
            feature_std: self.normaliser.std.clone(),
            frame_rate_hz: self.rate_hz,
            targets: vec!["y_o".to_owned(), "y_c".to_owned()],
            stream_rates_hz: self
                .stream_rates_hz
                .iter()
                .map(|(kind, &hz)| (kind.name().to_owned(), hz))
                .collect(),
        }
    }

    /// One line on what the model was trained on and how, for people.
    pub fn summary(&self) -> Message {
        Message::with(
            "train-summary",
            &[
                ("kind", args::text(self.report.kind.name())),
                ("seed", args::text(self.seed)),
                ("features", args::text(self.features)),
                ("rate", args::float(self.rate_hz)),
                ("n_recordings", args::count(self.n_recordings)),
                ("n_frames", args::count(self.n_frames)),
                ("patients", args::text(self.patients.join(", "))),
            ],
        )
    }

    /// The model as the bytes of an ONNX file with its metadata and summary. The summary in
    /// the file is English's: the file goes from one clinic's machine to another's, and
    /// `handscope` prints it as it is.
    ///
    /// Errors for an SVR, or when model-runtime refuses the weights (see [`to_onnx`]).
    pub fn to_onnx(&self) -> Result<Vec<u8>, OnnxError> {
        to_onnx(
            &self.model,
            &self.metadata(),
            &self.summary().localize(Locale::En),
        )
    }
}

/// The recordings of `patients` (all of them when it is empty).
fn select<'a>(
    recordings: &'a [NamedRecording],
    patients: &[String],
) -> Result<Vec<&'a NamedRecording>, PipelineError> {
    if recordings.is_empty() {
        return Err(PipelineError::NoRecordings);
    }
    let available: BTreeSet<&str> = recordings
        .iter()
        .map(|named| named.recording.metadata.patient.as_str())
        .collect();
    if let Some(patient) = patients.iter().find(|p| !available.contains(p.as_str())) {
        return Err(PipelineError::UnknownPatient {
            patient: patient.clone(),
            available: available.into_iter().map(str::to_owned).collect(),
        });
    }
    Ok(recordings
        .iter()
        .filter(|named| patients.is_empty() || patients.contains(&named.recording.metadata.patient))
        .collect())
}

fn list(names: &[String]) -> String {
    let quoted: Vec<String> = names.iter().map(|name| format!("{name:?}")).collect();
    quoted.join(", ")
}

impl Localize for PipelineError {
    fn message(&self) -> Message {
        match self {
            PipelineError::NoRecordings => Message::new("error-pipeline-no-recordings"),
            PipelineError::UnknownPatient { patient, available } => Message::with(
                "error-pipeline-unknown-patient",
                &[
                    ("patient", args::debug(patient)),
                    ("available", args::text(list(available))),
                ],
            ),
            PipelineError::NoGroundTruth { n_selected } => Message::with(
                "error-pipeline-no-ground-truth",
                &[("n_selected", args::count(*n_selected))],
            ),
            PipelineError::NoFrames { name } => {
                Message::with("error-pipeline-no-frames", &[("name", args::text(name))])
            }
            PipelineError::Features { error, name } => Message::with(
                "error-pipeline-features",
                &[("error", args::message(error)), ("name", args::text(name))],
            ),
            PipelineError::Normaliser(error) => Message::with(
                "error-pipeline-normaliser",
                &[("error", args::message(error))],
            ),
            PipelineError::Train(error) => error.message(),
        }
    }
}
