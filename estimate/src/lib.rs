//! Running a model file over a recording: frames at the model's rate, its features by name,
//! estimates per frame, and R² and RMSE where the recording has ground truth.
//!
//! Everything the model needs to know comes from its metadata: the frame rate, the feature names
//! (each a channel of one stream) and their normalisation. A frame with a gap (a NaN feature) gets
//! no estimate; a streaming model skips it with its state kept, as it would live, and a stateless
//! one runs in batch over the other frames.
//!
//! A streaming model runs each stretch of complete frames in chunks of [`CHUNK_FRAMES`] through
//! the batch plan, carrying the LSTM state from chunk to chunk: the same recurrence as one frame at
//! a time, with one model call per chunk instead of per frame (three times faster in the browser,
//! README "Benchmarks"), and a natural point to report progress.
//!
//! Scoring lives here too, so that `handscope predict` and the app's Review page compute R² and
//! RMSE, whole and per modality segment, with one function ([`Estimates::segment_scores`]).
//!
//! A crate of its own, apart from the trainer, so that the app's model worker links inference
//! and no training code.
#![warn(missing_docs)]

use std::io::{self, Write};

use handscope_domain::features::targets;
use handscope_domain::format::args;
use handscope_domain::live::LIVE_INPUTS;
use handscope_domain::metrics::{Scores, scores};
use handscope_domain::recording::{Recording, Segment};
use handscope_domain::stream::{Stream, StreamKind};
use handscope_domain::sync::{SyncConfig, synchronise};
use handscope_locale::{Arg, Locale, Localize, Message};
use handscope_model_runtime::{HandStateModel, ModelError, State};

/// Why a model could not run over a recording.
#[derive(Debug, thiserror::Error)]
pub enum EstimateError {
    /// The model's metadata names a feature that is no stream's channel.
    #[error("{}", self.localize(Locale::En))]
    UnknownFeature {
        /// The feature's name.
        feature: String,
        /// Every feature the model expects, in input order.
        expected: Vec<String>,
    },
    /// The recording lacks the stream a feature comes from.
    #[error("{}", self.localize(Locale::En))]
    MissingStream {
        /// The feature's name.
        feature: String,
        /// The absent stream.
        kind: StreamKind,
        /// The streams the recording has.
        has: Vec<StreamKind>,
    },
    /// A stream comes at another rate than the one the model was trained on.
    #[error("{}", self.localize(Locale::En))]
    StreamRate {
        /// The stream.
        kind: StreamKind,
        /// Its rate in the model's training recordings.
        model_hz: f64,
        /// Its rate in this recording.
        recording_hz: f64,
    },
    /// A feature comes from a stream a live session does not have.
    #[error("{}", self.localize(Locale::En))]
    NotLive {
        /// The feature's name.
        feature: String,
        /// Its stream.
        kind: StreamKind,
    },
    /// The recording's input streams do not overlap.
    #[error("{}", self.localize(Locale::En))]
    NoFrames,
    /// The model failed.
    #[error(transparent)]
    Model(#[from] ModelError),
}

/// A model's estimates over one recording.
#[derive(Clone, Debug, PartialEq)]
pub struct Estimates {
    /// Feature names, in input order.
    pub features: Vec<String>,
    /// Target names, in output order.
    pub targets: Vec<String>,
    /// Time of each frame, in seconds.
    pub times: Vec<f64>,
    /// The model's inputs as fed, normalised, row-major; NaN in gaps.
    pub inputs: Vec<f32>,
    /// The estimate of each frame; NaN for frames with a gap.
    pub estimates: Vec<[f32; 2]>,
    /// The ground truth of each frame (NaN where absent), if the recording has any.
    pub truth: Option<Vec<[f32; 2]>>,
}

/// Frames per model call when a streaming model runs over a recording.
pub const CHUNK_FRAMES: usize = 4096;

/// R² and RMSE of both targets over one modality segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentScores {
    /// The segment.
    pub segment: Segment,
    /// Frames inside the segment (estimated or not).
    pub n_frames: usize,
    /// Per target, as [`Estimates::scores`], over the segment's frames only.
    pub scores: [Option<Scores>; 2],
}

/// Runs `model` over `recording` at the model's frame rate.
///
/// Errors when a feature of the model is no stream's channel or comes from a stream the recording
/// lacks, when the streams do not overlap, or when the model fails.
pub fn estimate(model: &HandStateModel, recording: &Recording) -> Result<Estimates, EstimateError> {
    estimate_with_progress(model, recording, &mut |_, _| {})
}

/// [`estimate`], calling `progress(frames_done, n_frames)` after each model call.
///
/// Errors as [`estimate`] does.
pub fn estimate_with_progress(
    model: &HandStateModel,
    recording: &Recording,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Estimates, EstimateError> {
    let metadata = model.metadata();
    let columns = metadata
        .features
        .iter()
        .map(|feature| column(model, feature, recording))
        .collect::<Result<Vec<_>, _>>()?;
    check_stream_rates(model, recording, &columns)?;
    let config = SyncConfig {
        rate_hz: metadata.frame_rate_hz,
        ..SyncConfig::default()
    };
    let frames = synchronise(recording, &config).ok_or(EstimateError::NoFrames)?;
    let mut raw = Vec::with_capacity(frames.n_frames * columns.len());
    for frame_idx in 0..frames.n_frames {
        for &(kind, channel) in &columns {
            let value = frames
                .stream(kind)
                .and_then(|values| values.get(frame_idx * kind.n_channels() + channel))
                .copied()
                .unwrap_or(f32::NAN);
            raw.push(value);
        }
    }
    let estimates = run(model, &raw, progress)?;
    let mut inputs = raw;
    for row in inputs.chunks_exact_mut(model.width()) {
        model.normalise(row);
    }
    Ok(Estimates {
        features: metadata.features.clone(),
        targets: metadata.targets.clone(),
        times: frames.times.clone(),
        inputs,
        estimates,
        truth: has_any_truth(recording).then(|| targets(&frames)),
    })
}

impl Estimates {
    /// Number of frames.
    pub fn n_frames(&self) -> usize {
        self.times.len()
    }

    /// Frames that have an estimate.
    pub fn n_estimated(&self) -> usize {
        self.estimates
            .iter()
            .filter(|y| y.iter().all(|v| v.is_finite()))
            .count()
    }

    /// R² and RMSE of each target over the frames with both an estimate and ground truth; `None`
    /// for a target without such frames.
    pub fn scores(&self) -> [Option<Scores>; 2] {
        self.scores_over(0..self.n_frames())
    }

    /// [`Estimates::scores`] over the frames inside each of `segments` (start inclusive, end
    /// exclusive), in the order given.
    pub fn segment_scores(&self, segments: &[Segment]) -> Vec<SegmentScores> {
        segments
            .iter()
            .map(|segment| {
                let first = self.times.partition_point(|&t| t < segment.start);
                let last = self.times.partition_point(|&t| t < segment.end);
                let frames = first..last.max(first);
                SegmentScores {
                    segment: *segment,
                    n_frames: frames.len(),
                    scores: self.scores_over(frames),
                }
            })
            .collect()
    }

    fn scores_over(&self, frames: std::ops::Range<usize>) -> [Option<Scores>; 2] {
        let Some(truth) = &self.truth else {
            return [None, None];
        };
        let (Some(truth), Some(estimates)) = (
            truth.get(frames.clone()),
            self.estimates.get(frames.clone()),
        ) else {
            return [None, None];
        };
        [0, 1].map(|target| {
            let (y_true, y_pred): (Vec<f64>, Vec<f64>) = truth
                .iter()
                .zip(estimates)
                .map(|(t, p)| (f64::from(t[target]), f64::from(p[target])))
                .filter(|(t, p)| t.is_finite() && p.is_finite())
                .unzip();
            scores(&y_true, &y_pred).ok()
        })
    }

    /// Writes R² and RMSE per target at full precision, for the whole recording (`scope`
    /// `recording`) then for each of `segments` (`scope` `segment`), one row per target:
    /// `scope,start_s,end_s,modality,target,n_frames,r2,rmse`; a target without ground truth has
    /// empty scores.
    pub fn write_scores_csv(&self, segments: &[Segment], mut writer: impl Write) -> io::Result<()> {
        writeln!(
            writer,
            "scope,start_s,end_s,modality,target,n_frames,r2,rmse"
        )?;
        let (start, end) = (
            self.times.first().copied().unwrap_or(0.0),
            self.times.last().copied().unwrap_or(0.0),
        );
        let whole = ("recording", start, end, "", self.n_frames(), self.scores());
        let per_segment = self.segment_scores(segments);
        let rows = segment_rows(&per_segment);
        for (scope, start, end, modality, n_frames, scores) in std::iter::once(whole).chain(rows) {
            for (target, scores) in self.targets.iter().zip(scores) {
                let (r2, rmse) = scores.map_or((String::new(), String::new()), |s| {
                    (s.r2.to_string(), s.rmse.to_string())
                });
                writeln!(
                    writer,
                    "{scope},{start},{end},{modality},{target},{n_frames},{r2},{rmse}"
                )?;
            }
        }
        writer.flush()
    }

    /// Writes one CSV row per frame: `time_s`, the inputs under the features' names, the
    /// estimates as `<target>_hat` and, with ground truth, the targets; missing values are empty.
    pub fn write_csv(&self, mut writer: impl Write) -> io::Result<()> {
        let mut header: Vec<String> = vec!["time_s".to_owned()];
        header.extend(self.features.iter().cloned());
        header.extend(self.targets.iter().map(|name| format!("{name}_hat")));
        if self.truth.is_some() {
            header.extend(self.targets.iter().cloned());
        }
        writeln!(writer, "{}", header.join(","))?;
        let width = self.features.len().max(1);
        for (frame_idx, (time, inputs)) in self
            .times
            .iter()
            .zip(self.inputs.chunks_exact(width))
            .enumerate()
        {
            let mut cells = vec![format!("{time:.6}")];
            cells.extend(inputs.iter().map(|&x| cell(x)));
            cells.extend(self.estimates[frame_idx].iter().map(|&y| cell(y)));
            if let Some(truth) = &self.truth {
                cells.extend(truth[frame_idx].iter().map(|&y| cell(y)));
            }
            writeln!(writer, "{}", cells.join(","))?;
        }
        writer.flush()
    }
}

type ScoreRow = (
    &'static str,
    f64,
    f64,
    &'static str,
    usize,
    [Option<Scores>; 2],
);

fn segment_rows(scores: &[SegmentScores]) -> impl Iterator<Item = ScoreRow> + '_ {
    scores.iter().map(|s| {
        (
            "segment",
            s.segment.start,
            s.segment.end,
            s.segment.modality.name(),
            s.n_frames,
            s.scores,
        )
    })
}

/// The stream and channel index a feature of `model` comes from.
fn column(
    model: &HandStateModel,
    feature: &str,
    recording: &Recording,
) -> Result<(StreamKind, usize), EstimateError> {
    let (kind, channel) = feature_channel(feature).ok_or_else(|| unknown(model, feature))?;
    if recording.stream(kind).is_none() {
        return Err(EstimateError::MissingStream {
            feature: feature.to_owned(),
            kind,
            has: recording.streams.keys().copied().collect(),
        });
    }
    Ok((kind, channel))
}

/// How far a stream's rate may be from the one the model was trained on: a factor of 2 either
/// way, beyond a device's drift and a recording's gaps, short of another device or a resampling.
const MAX_RATE_RATIO: f64 = 2.0;

/// Errs when a stream the model's `columns` come from flows at another rate than the model file
/// says its training recordings' did (files that do not say are not checked).
fn check_stream_rates(
    model: &HandStateModel,
    recording: &Recording,
    columns: &[(StreamKind, usize)],
) -> Result<(), EstimateError> {
    for (name, model_hz) in &model.metadata().stream_rates_hz {
        let model_hz = *model_hz;
        let Some(kind) = StreamKind::from_name(name) else {
            continue;
        };
        if !columns.iter().any(|&(used, _)| used == kind) {
            continue;
        }
        let Some(recording_hz) = recording.stream(kind).and_then(Stream::rate_hz) else {
            continue;
        };
        let ratio = recording_hz / model_hz;
        if !(1.0 / MAX_RATE_RATIO..=MAX_RATE_RATIO).contains(&ratio) {
            return Err(EstimateError::StreamRate {
                kind,
                model_hz,
                recording_hz,
            });
        }
    }
    Ok(())
}

fn unknown(model: &HandStateModel, feature: &str) -> EstimateError {
    EstimateError::UnknownFeature {
        feature: feature.to_owned(),
        expected: model.metadata().features.clone(),
    }
}

/// `emg_1 … emg_8 (emg), motor_position_rad, motor_current_a (exo), opening_rad (tracker)`.
fn every_channel() -> String {
    let streams: Vec<String> = StreamKind::ALL
        .iter()
        .map(|kind| format!("{} ({})", kind.channels().join(", "), kind.name()))
        .collect();
    streams.join("; ")
}

/// `the exo and tracker streams`, or `no stream`, in `locale`.
fn names_of(kinds: &[StreamKind]) -> Arg {
    let message = match kinds {
        [] => Message::new("error-estimate-has-no-stream"),
        [one] => Message::with(
            "error-estimate-has-one-stream",
            &[("stream", args::text(one.name()))],
        ),
        many => {
            let names = many.iter().map(|kind| args::text(kind.name()));
            Message::with(
                "error-estimate-has-streams",
                &[("streams", args::joined_by_word(names, "error-list-and"))],
            )
        }
    };
    message.into()
}

impl Localize for EstimateError {
    /// A model's error as `{:#}` writes it (tract's causes too).
    fn message(&self) -> Message {
        match self {
            EstimateError::UnknownFeature { feature, expected } => Message::with(
                "error-estimate-unknown-feature",
                &[
                    ("feature", args::debug(feature)),
                    ("expected", args::text(expected.join(", "))),
                    ("channels", args::text(every_channel())),
                ],
            ),
            EstimateError::MissingStream { feature, kind, has } => Message::with(
                "error-estimate-missing-stream",
                &[
                    ("feature", args::debug(feature)),
                    ("kind", args::text(kind)),
                    ("has", names_of(has)),
                ],
            ),
            EstimateError::StreamRate {
                kind,
                model_hz,
                recording_hz,
            } => Message::with(
                "error-estimate-stream-rate",
                &[
                    ("kind", args::text(kind)),
                    ("model_hz", args::fixed(*model_hz, 1)),
                    ("recording_hz", args::fixed(*recording_hz, 1)),
                ],
            ),
            EstimateError::NotLive { feature, kind } => Message::with(
                "error-estimate-not-live",
                &[
                    ("feature", args::debug(feature)),
                    ("kind", args::text(kind)),
                ],
            ),
            EstimateError::NoFrames => Message::new("error-estimate-no-frames"),
            EstimateError::Model(error) => error.message(),
        }
    }
}

/// The stream and channel a feature's name denotes.
fn feature_channel(feature: &str) -> Option<(StreamKind, usize)> {
    StreamKind::ALL.into_iter().find_map(|kind| {
        let channel = kind.channels().iter().position(|name| *name == feature)?;
        Some((kind, channel))
    })
}

/// What a live session needs to feed `model`: the streams its features come from, and where
/// each feature sits in a row of [`LIVE_INPUTS`]' channels (`domain::live::frames`).
///
/// Errors when a feature is no channel of a live input (the tracker's ground truth is not one).
pub fn live_columns(
    model: &HandStateModel,
) -> Result<(Vec<StreamKind>, Vec<usize>), EstimateError> {
    let mut needed = Vec::new();
    let mut columns = Vec::new();
    for feature in &model.metadata().features {
        let (kind, channel) = feature_channel(feature).ok_or_else(|| unknown(model, feature))?;
        let Some(position) = LIVE_INPUTS.iter().position(|&input| input == kind) else {
            return Err(EstimateError::NotLive {
                feature: feature.clone(),
                kind,
            });
        };
        let offset: usize = LIVE_INPUTS[..position]
            .iter()
            .map(|input| input.n_channels())
            .sum();
        if !needed.contains(&kind) {
            needed.push(kind);
        }
        columns.push(offset + channel);
    }
    needed.sort_by_key(|kind| LIVE_INPUTS.iter().position(|input| input == kind));
    Ok((needed, columns))
}

/// A streaming model run over frames as they come, its LSTM state carried from call to call:
/// how a live session and a replay ([`estimate`]) run a model, with the same rule for frames
/// with a gap (no estimate, state kept).
#[derive(Debug)]
pub struct StreamingRun {
    state: State,
}

impl StreamingRun {
    /// A run from the model's zero state.
    pub fn new(model: &HandStateModel) -> StreamingRun {
        StreamingRun {
            state: model.zero_state(),
        }
    }

    /// The estimate of each row of `raw` (`model.width()` raw features per frame), in stretches
    /// of complete rows of at most [`CHUNK_FRAMES`]; NaN for a row with a NaN, which leaves the
    /// state as it was. `progress(rows_done)` is called after each model call.
    ///
    /// Errors when the model fails.
    pub fn push(
        &mut self,
        model: &HandStateModel,
        raw: &[f32],
        progress: &mut dyn FnMut(usize),
    ) -> Result<Vec<[f32; 2]>, ModelError> {
        let width = model.width();
        let n_frames = raw.len() / width;
        let mut out = Vec::with_capacity(n_frames);
        let mut frame_idx = 0;
        while frame_idx < n_frames {
            // A stretch of complete rows, at most one chunk long, or one incomplete row.
            let stretch = raw[frame_idx * width..]
                .chunks_exact(width)
                .take(CHUNK_FRAMES)
                .take_while(|row| complete(row))
                .count();
            if stretch == 0 {
                out.push([f32::NAN; 2]);
                frame_idx += 1;
                continue;
            }
            let chunk = &raw[frame_idx * width..(frame_idx + stretch) * width];
            let (estimates, after) = model.run_batch_from(chunk, &self.state)?;
            out.extend(estimates);
            self.state = after;
            frame_idx += stretch;
            progress(frame_idx);
        }
        Ok(out)
    }
}

fn complete(row: &[f32]) -> bool {
    row.iter().all(|x| x.is_finite())
}

/// The model's estimate for every complete row of `raw`, NaN for the others.
fn run(
    model: &HandStateModel,
    raw: &[f32],
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<[f32; 2]>, ModelError> {
    let width = model.width();
    let n_frames = raw.len() / width;
    let rows = raw.chunks_exact(width);
    if model.can_stream() {
        return StreamingRun::new(model).push(model, raw, &mut |done| progress(done, n_frames));
    }
    let valid: Vec<f32> = rows
        .clone()
        .filter(|row| complete(row))
        .flatten()
        .copied()
        .collect();
    if valid.is_empty() {
        progress(n_frames, n_frames);
        return Ok(vec![[f32::NAN; 2]; n_frames]);
    }
    let mut batch = model.run_batch(&valid)?.into_iter();
    progress(n_frames, n_frames);
    Ok(rows
        .map(|row| {
            if complete(row) {
                batch.next().unwrap_or([f32::NAN; 2])
            } else {
                [f32::NAN; 2]
            }
        })
        .collect())
}

/// Whether the recording has any ground truth: tracker samples or modality segments.
fn has_any_truth(recording: &Recording) -> bool {
    recording
        .stream(StreamKind::Tracker)
        .is_some_and(|stream| !stream.is_empty())
        || !recording.segments.is_empty()
}

fn cell(value: f32) -> String {
    if value.is_finite() {
        value.to_string()
    } else {
        String::new()
    }
}

#[cfg(test)]
mod tests {
    use handscope_domain::features::FeatureSet;
    use handscope_domain::recording::Modality;
    use handscope_domain::stream::Stream;
    use handscope_model_runtime::ModelMetadata;

    use super::*;

    #[test]
    fn errors_read_as_before_in_english_and_in_each_language_their_way() {
        let missing = EstimateError::MissingStream {
            feature: "emg_1".to_owned(),
            kind: StreamKind::Emg,
            has: vec![StreamKind::Exo, StreamKind::Tracker],
        };
        assert_eq!(
            missing.to_string(),
            "the model's feature \"emg_1\" comes from the emg stream, which the recording lacks \
             (it has the exo and tracker streams)"
        );
        assert!(
            missing
                .localize(Locale::It)
                .contains("i flussi exo e tracker")
        );
        let rate = EstimateError::StreamRate {
            kind: StreamKind::Emg,
            model_hz: 200.0,
            recording_hz: 12345.25,
        };
        assert!(
            rate.to_string()
                .contains("at 200.0 Hz, but this recording's comes at 12345.2 Hz")
        );
        assert!(rate.localize(Locale::De).contains("mit 12.345,2 Hz"));
        let model = EstimateError::Model(ModelError::Stateless);
        assert_eq!(model.to_string(), ModelError::Stateless.to_string());
        assert_eq!(format!("{model:#}"), model.localize(Locale::En));
    }

    /// PyTorch's LSTM(10, 32, 2) with explicit states, fed the features of f.
    fn lstm() -> HandStateModel {
        let bytes = include_bytes!("../../model-runtime/tests/data/lstm_states.onnx");
        let metadata = ModelMetadata {
            features: FeatureSet::All
                .feature_names()
                .into_iter()
                .map(str::to_owned)
                .collect(),
            ..ModelMetadata::identity(10, 50.0)
        };
        HandStateModel::from_bytes_with(bytes, metadata).unwrap()
    }

    /// `secs` of EMG and exoskeleton signal at 50 Hz, with the exoskeleton silent in `gap`.
    fn recording(secs: f64, gap: std::ops::Range<f64>) -> Recording {
        let mut emg = Stream::new(StreamKind::Emg);
        let mut exo = Stream::new(StreamKind::Exo);
        for idx in 0..(secs * 50.0) as usize {
            let t = idx as f64 / 50.0;
            let x = (t * 0.7).sin() as f32;
            emg.push(t, &[x * 100.0 + 200.0; 8]).unwrap();
            if !gap.contains(&t) {
                exo.push(t, &[x, 0.3 * x]).unwrap();
            }
        }
        Recording {
            streams: [(StreamKind::Emg, emg), (StreamKind::Exo, exo)].into(),
            ..Recording::default()
        }
    }

    #[test]
    fn chunks_through_the_batch_plan_give_the_streamers_numbers_and_report_progress() {
        let model = lstm();
        let recording = recording(200.0, 90.0..91.0);
        let mut calls = Vec::new();
        let estimates = estimate_with_progress(&model, &recording, &mut |done, total| {
            calls.push((done, total))
        })
        .unwrap();
        let n_frames = estimates.n_frames();
        assert_eq!(n_frames, 10_000);
        assert!(
            estimates.n_estimated() < n_frames,
            "the gap has no estimates"
        );
        assert_eq!(calls.last(), Some(&(n_frames, n_frames)));
        assert!(calls.len() >= 4, "{calls:?}");

        let mut streamer = model.streamer().unwrap();
        let width = model.width();
        let mut raw = estimates.inputs.clone();
        for row in raw.chunks_exact_mut(width) {
            for ((x, mean), std) in row
                .iter_mut()
                .zip(&model.metadata().feature_mean)
                .zip(&model.metadata().feature_std)
            {
                *x = (f64::from(*x) * std + mean) as f32;
            }
        }
        for (row, got) in raw.chunks_exact(width).zip(&estimates.estimates) {
            if row.iter().all(|x| x.is_finite()) {
                let expected = streamer.step(row).unwrap();
                for (a, b) in got.iter().zip(expected) {
                    assert!((a - b).abs() < 1e-5, "{a} vs {b}");
                }
            } else {
                assert!(got.iter().all(|y| y.is_nan()));
            }
        }
    }

    #[test]
    fn a_live_run_frame_by_frame_gives_the_replays_estimates() {
        use handscope_domain::live::FrameBuilder;
        use handscope_domain::sync::SyncConfig;

        let model = lstm();
        let recording = recording(30.0, 12.0..13.0);
        let replayed = estimate(&model, &recording).unwrap();

        let (needed, columns) = live_columns(&model).unwrap();
        assert_eq!(
            needed,
            [StreamKind::Emg, StreamKind::Exo],
            "in LIVE_INPUTS order"
        );
        let config = SyncConfig {
            rate_hz: model.metadata().frame_rate_hz,
            ..SyncConfig::default()
        };
        let mut builder = FrameBuilder::new(config, needed);
        let mut run = StreamingRun::new(&model);
        let mut live = Vec::new();
        let streams = recording.streams.iter().map(|(&k, s)| (k, s)).collect();
        // A few frames per call, as a live session's timer delivers them.
        for tick in 1..=3_000 {
            let frames = builder.advance(f64::from(tick) * 0.01, &streams);
            let raw: Vec<f32> = frames
                .values
                .chunks_exact(FrameBuilder::WIDTH)
                .flat_map(|row| columns.iter().map(|&column| row[column]))
                .collect();
            live.extend(run.push(&model, &raw, &mut |_| {}).unwrap());
        }
        assert!(live.len() >= replayed.n_frames());
        for (frame_idx, (a, b)) in live.iter().zip(&replayed.estimates).enumerate() {
            for (a, b) in a.iter().zip(b) {
                assert!(
                    (a - b).abs() < 1e-5 || (a.is_nan() && b.is_nan()),
                    "frame {frame_idx}: {a} vs {b}"
                );
            }
        }
        assert!(replayed.n_estimated() < replayed.n_frames(), "the gap");
    }

    #[test]
    fn segment_scores_take_the_frames_inside_each_segment() {
        let estimates = Estimates {
            features: vec![],
            targets: vec!["y_o".into(), "y_c".into()],
            times: vec![0.0, 1.0, 2.0, 3.0, 4.0],
            inputs: vec![],
            estimates: vec![
                [1.0, 0.0],
                [2.0, 0.0],
                [3.0, 1.0],
                [5.0, f32::NAN],
                [4.0, 1.0],
            ],
            truth: Some(vec![
                [1.0, 0.0],
                [2.0, 0.0],
                [4.0, 1.0],
                [4.0, 1.0],
                [6.0, 1.0],
            ]),
        };
        let segment = |start, end| Segment {
            start,
            end,
            modality: Modality::Helping,
        };
        let scores =
            estimates.segment_scores(&[segment(0.0, 2.0), segment(2.0, 5.0), segment(9.0, 10.0)]);
        let n: Vec<usize> = scores.iter().map(|s| s.n_frames).collect();
        assert_eq!(n, [2, 3, 0]);
        let first = scores[0].scores[0].unwrap();
        assert_eq!((first.r2, first.rmse), (1.0, 0.0));
        // Truth 4, 4, 6 (mean 14/3) against 3, 5, 4: residuals 1 + 1 + 4 = 6, total 8/3.
        let second = scores[1].scores[0].unwrap();
        assert!((second.r2 - (1.0 - 6.0 / (8.0 / 3.0))).abs() < 1e-12);
        assert!((second.rmse - 2.0f64.sqrt()).abs() < 1e-12);
        // Compliance: the NaN estimate is left out, truth constant 1, predictions perfect.
        assert_eq!(scores[1].scores[1].unwrap().r2, 1.0);
        assert_eq!(scores[2].scores, [None, None]);
    }

    #[test]
    fn scores_csv_has_the_whole_recording_then_each_segment_at_full_precision() {
        let estimates = Estimates {
            features: vec![],
            targets: vec!["y_o".into(), "y_c".into()],
            times: vec![0.0, 1.0, 2.0],
            inputs: vec![],
            estimates: vec![[0.1, 1.0], [0.2, 1.0], [0.4, 0.0]],
            truth: Some(vec![[0.1, 1.0], [0.3, 1.0], [0.3, f32::NAN]]),
        };
        let segment = Segment {
            start: 0.0,
            end: 1.5,
            modality: Modality::Helping,
        };
        let mut csv = Vec::new();
        estimates.write_scores_csv(&[segment], &mut csv).unwrap();
        let csv = String::from_utf8(csv).unwrap();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(
            lines[0],
            "scope,start_s,end_s,modality,target,n_frames,r2,rmse"
        );
        assert!(lines[1].starts_with("recording,0,2,,y_o,3,"), "{csv}");
        assert_eq!(lines[2], "recording,0,2,,y_c,3,1,0");
        assert!(
            lines[3].starts_with("segment,0,1.5,helping,y_o,2,"),
            "{csv}"
        );
        let rmse: f64 = lines[3].rsplit(',').next().unwrap().parse().unwrap();
        // Residuals 0 and 0.1 (in f32): the RMSE at full precision, not rounded.
        let expected = ((0.3f32 - 0.2f32) as f64).abs() / 2f64.sqrt();
        assert!((rmse - expected).abs() < 1e-12, "{rmse} vs {expected}");
        assert_eq!(lines.len(), 5);
    }

    /// A PyTorch export loaded with its own names for the features says what it expects and what
    /// recordings have.
    #[test]
    fn a_feature_no_stream_has_is_named_with_what_the_model_expects_and_recordings_have() {
        let bytes = include_bytes!("../../model-runtime/tests/data/lstm_states.onnx");
        let model =
            HandStateModel::from_bytes_with(bytes, ModelMetadata::identity(10, 50.0)).unwrap();
        let error = estimate(&model, &recording(2.0, 0.0..0.0)).unwrap_err();
        assert_eq!(
            error.to_string(),
            "the model's feature \"x0\" is not a channel of any stream: the model expects x0, x1, \
             x2, x3, x4, x5, x6, x7, x8, x9, and recordings have emg_1, emg_2, emg_3, emg_4, emg_5, \
             emg_6, emg_7, emg_8 (emg); motor_position_rad, motor_current_a (exo); opening_rad \
             (tracker)"
        );
    }

    /// A model whose file says it was trained on 50 Hz EMG refuses EMG at 200 Hz (raw EMG, or
    /// another armband) with both rates, and runs on EMG at 50 Hz.
    #[test]
    fn a_stream_at_another_rate_than_the_training_recordings_is_refused_with_both_rates() {
        let trained = lstm();
        let metadata = ModelMetadata {
            stream_rates_hz: vec![("emg".to_owned(), 50.0), ("exo".to_owned(), 50.0)],
            ..trained.metadata().clone()
        };
        let bytes = include_bytes!("../../model-runtime/tests/data/lstm_states.onnx");
        let model = HandStateModel::from_bytes_with(bytes, metadata).unwrap();
        estimate(&model, &recording(4.0, 0.0..0.0)).unwrap();

        let mut fast = recording(4.0, 0.0..0.0);
        let mut emg = Stream::new(StreamKind::Emg);
        for idx in 0..800 {
            emg.push(f64::from(idx) / 200.0, &[300.0; 8]).unwrap();
        }
        fast.streams.insert(StreamKind::Emg, emg);
        let error = estimate(&model, &fast).unwrap_err().to_string();
        assert_eq!(
            error,
            "the model was trained on the emg stream at 50.0 Hz, but this recording's comes at \
             200.0 Hz, so its samples would not mean what the model learned: resample the stream \
             to 50.0 Hz, or calibrate a model on such recordings"
        );
    }
}
