//! Synchronisation: multi-rate streams become frames on one clock.
//!
//! The rules (docs/design.md, Streams): frames are built causally, from what had arrived by the
//! frame's time, so that a live session builds the very frames that a replay of its recording
//! does. When frames fall is [`clock`]'s: at the model's rate, each at the arrival of a sample of
//! the stream that arrives at that rate (EMG for a 50 Hz model). A frame takes each input stream's (EMG, exoskeleton) latest sample at or before its time
//! ([`held_sample`]); a sample older than the stream's limit in [`SyncConfig`] is not held, and
//! the frame holds NaN for that stream. The tracker's ground truth, never a model input, is
//! averaged over each frame; compliance is the label of the modality segment a frame falls in.
//! Every stretch without samples longer than the limit is reported as a gap.

mod clock;

use std::collections::BTreeMap;

pub use clock::{FrameClock, pacing_stream};

use crate::recording::Recording;
use crate::stream::{Stream, StreamKind, Timestamp};

/// How frames are built.
#[derive(Clone, Debug, PartialEq)]
pub struct SyncConfig {
    /// Frames per second; models carry their own rate, the paper's data runs at 50 Hz.
    pub rate_hz: f64,
    /// The oldest sample a frame still holds, and the longest stretch without samples that is
    /// not reported as a gap, per stream, in seconds.
    /// Defaults: EMG 0.1 s (4 lost packets at 50 Hz), exoskeleton 0.25 s (4 lost lines at 20 Hz),
    /// tracker 0.1 s (8 lost frames at 90 Hz: a blink of tracking loss, not a hand out of view).
    pub max_gap_secs: BTreeMap<StreamKind, f64>,
}

impl Default for SyncConfig {
    fn default() -> SyncConfig {
        SyncConfig {
            rate_hz: 50.0,
            max_gap_secs: [
                (StreamKind::Emg, 0.1),
                (StreamKind::Exo, 0.25),
                (StreamKind::Tracker, 0.1),
            ]
            .into(),
        }
    }
}

/// A stretch of one stream without samples, longer than the limit interpolation bridges.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gap {
    /// The stream.
    pub kind: StreamKind,
    /// Time of the last sample before the gap.
    pub start: Timestamp,
    /// Time of the first sample after it.
    pub end: Timestamp,
}

/// Frames on one clock ([`FrameClock`]): `rate_hz` a second, each at its time in `times`.
#[derive(Clone, Debug, PartialEq)]
pub struct Frames {
    /// Time of the first frame.
    pub start: Timestamp,
    /// Frames per second.
    pub rate_hz: f64,
    /// Number of frames.
    pub n_frames: usize,
    /// Each frame's time, in order.
    pub times: Vec<Timestamp>,
    /// Per stream the frame values, row-major (`n_frames × n_channels`), NaN inside gaps and
    /// outside the stream's span. The tracker's values are the ground truth opening y_o.
    pub streams: BTreeMap<StreamKind, Vec<f32>>,
    /// Compliance label y_c per frame, NaN where no modality segment covers the frame.
    pub compliance: Vec<f32>,
    /// Every gap that was not bridged, in stream then time order.
    pub gaps: Vec<Gap>,
}

impl Frames {
    /// Time of frame `frame_idx`.
    pub fn time(&self, frame_idx: usize) -> Timestamp {
        self.times[frame_idx]
    }

    /// The frame values of `kind`, if the recording has that stream.
    pub fn stream(&self, kind: StreamKind) -> Option<&[f32]> {
        self.streams.get(&kind).map(Vec::as_slice)
    }

    /// The ground-truth opening y_o per frame, if the recording has a tracker stream.
    pub fn opening(&self) -> Option<&[f32]> {
        self.stream(StreamKind::Tracker)
    }
}

/// Builds frames at `config.rate_hz` over the span that the model's inputs (EMG and exoskeleton,
/// those present) share, paced by the input at that rate ([`pacing_stream`]); a recording with
/// neither input uses the tracker's span and the plain clock.
///
/// Returns `None` if the recording has no samples or its input streams do not overlap.
pub fn synchronise(recording: &Recording, config: &SyncConfig) -> Option<Frames> {
    let inputs: Vec<&Stream> = [StreamKind::Emg, StreamKind::Exo]
        .into_iter()
        .filter_map(|kind| recording.stream(kind))
        .filter(|stream| !stream.is_empty())
        .collect();
    let kinds: Vec<StreamKind> = inputs.iter().map(|stream| stream.kind()).collect();
    let span_streams: Vec<&Stream> = if inputs.is_empty() {
        recording.stream(StreamKind::Tracker).into_iter().collect()
    } else {
        inputs
    };
    let (start, end) = span_streams
        .iter()
        .filter_map(|stream| stream.time_span())
        .reduce(|(s1, e1), (s2, e2)| (s1.max(s2), e1.min(e2)))?;
    if end < start || !config.rate_hz.is_finite() || config.rate_hz <= 0.0 {
        return None;
    }
    let pacing = pacing_stream(&kinds, config.rate_hz);
    let arrivals = pacing
        .and_then(|kind| recording.stream(kind))
        .map_or(&[][..], Stream::times);
    let mut clock = FrameClock::new(start, config.rate_hz, pacing.is_some());
    let times: Vec<Timestamp> = std::iter::from_fn(|| clock.next(arrivals, f64::INFINITY))
        .take_while(|&time| time <= end)
        .collect();
    let n_frames = times.len();
    let mut frames = Frames {
        start,
        rate_hz: config.rate_hz,
        n_frames,
        times,
        streams: BTreeMap::new(),
        compliance: Vec::with_capacity(n_frames),
        gaps: Vec::new(),
    };
    for (&kind, stream) in &recording.streams {
        let max_gap = config
            .max_gap_secs
            .get(&kind)
            .copied()
            .unwrap_or(f64::INFINITY);
        frames.gaps.extend(find_gaps(stream, max_gap));
        let values = match kind {
            StreamKind::Tracker => average_onto(&frames, stream, max_gap),
            StreamKind::Emg | StreamKind::Exo => hold_onto(&frames, stream, max_gap),
        };
        frames.streams.insert(kind, values);
    }
    frames.compliance = (0..n_frames)
        .map(|idx| {
            recording
                .modality_at(frames.time(idx))
                .map_or(f32::NAN, |m| m.compliance() as f32)
        })
        .collect();
    Some(frames)
}

fn find_gaps(stream: &Stream, max_gap: f64) -> impl Iterator<Item = Gap> + '_ {
    stream
        .times()
        .windows(2)
        .filter(move |pair| pair[1] - pair[0] > max_gap)
        .map(|pair| Gap {
            kind: stream.kind(),
            start: pair[0],
            end: pair[1],
        })
}

/// The latest sample of `stream` at or before `time`, unless it is more than `max_gap` older:
/// the value a frame at `time` takes, live or replayed.
pub fn held_sample(stream: &Stream, time: Timestamp, max_gap: f64) -> Option<&[f32]> {
    let idx = stream
        .times()
        .partition_point(|&t| t <= time)
        .checked_sub(1)?;
    (time - stream.times()[idx] <= max_gap)
        .then(|| stream.sample(idx))
        .flatten()
}

/// [`held_sample`] at every frame time; NaN where there is none.
fn hold_onto(frames: &Frames, stream: &Stream, max_gap: f64) -> Vec<f32> {
    let n_channels = stream.kind().n_channels();
    let mut out = vec![f32::NAN; frames.n_frames * n_channels];
    for (frame_idx, row) in out.chunks_exact_mut(n_channels).enumerate() {
        if let Some(sample) = held_sample(stream, frames.time(frame_idx), max_gap) {
            row.copy_from_slice(sample);
        }
    }
    out
}

/// Linear interpolation of every channel at each frame time, one pass over the samples (for the
/// ground truth's frames without a sample of their own).
fn interpolate_onto(frames: &Frames, stream: &Stream, max_gap: f64) -> Vec<f32> {
    let n_channels = stream.kind().n_channels();
    let times = stream.times();
    let values = stream.values();
    let mut out = vec![f32::NAN; frames.n_frames * n_channels];
    let mut right = 0;
    for (frame_idx, row) in out.chunks_exact_mut(n_channels).enumerate() {
        let t = frames.time(frame_idx);
        while right < times.len() && times[right] < t {
            right += 1;
        }
        if right == times.len() {
            break;
        }
        if times[right] == t {
            row.copy_from_slice(&values[right * n_channels..(right + 1) * n_channels]);
            continue;
        }
        let Some(left) = right.checked_sub(1) else {
            continue;
        };
        let (t0, t1) = (times[left], times[right]);
        if t1 - t0 > max_gap {
            continue;
        }
        let weight = ((t - t0) / (t1 - t0)) as f32;
        for (channel, slot) in row.iter_mut().enumerate() {
            let (v0, v1) = (
                values[left * n_channels + channel],
                values[right * n_channels + channel],
            );
            *slot = v0 + weight * (v1 - v0);
        }
    }
    out
}

/// The mean of the samples inside each frame's window `[t - h/2, t + h/2)`; a window without
/// samples is interpolated from its neighbours when they are closer than `max_gap`.
fn average_onto(frames: &Frames, stream: &Stream, max_gap: f64) -> Vec<f32> {
    let n_channels = stream.kind().n_channels();
    let half = 0.5 / frames.rate_hz;
    let times = stream.times();
    let values = stream.values();
    let interpolated = interpolate_onto(frames, stream, max_gap);
    let mut out = vec![f32::NAN; frames.n_frames * n_channels];
    let mut first = 0;
    let mut sums = vec![0f64; n_channels];
    for (frame_idx, row) in out.chunks_exact_mut(n_channels).enumerate() {
        let t = frames.time(frame_idx);
        while first < times.len() && times[first] < t - half {
            first += 1;
        }
        let mut last = first;
        sums.iter_mut().for_each(|sum| *sum = 0.0);
        while last < times.len() && times[last] < t + half {
            for (channel, sum) in sums.iter_mut().enumerate() {
                *sum += f64::from(values[last * n_channels + channel]);
            }
            last += 1;
        }
        let count = last - first;
        if count == 0 {
            row.copy_from_slice(
                &interpolated[frame_idx * n_channels..(frame_idx + 1) * n_channels],
            );
        } else {
            for (slot, sum) in row.iter_mut().zip(&sums) {
                *slot = (sum / count as f64) as f32;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::recording::{Modality, Segment};

    fn stream(kind: StreamKind, samples: &[(f64, f32)]) -> Stream {
        let mut stream = Stream::new(kind);
        for &(time, value) in samples {
            stream.push(time, &vec![value; kind.n_channels()]).unwrap();
        }
        stream
    }

    fn check(streams: Vec<Stream>, rate_hz: f64) -> Frames {
        let recording = Recording {
            streams: streams
                .into_iter()
                .map(|stream| (stream.kind(), stream))
                .collect(),
            segments: vec![Segment {
                start: 0.0,
                end: 0.25,
                modality: Modality::Opposing,
            }],
            ..Recording::default()
        };
        synchronise(
            &recording,
            &SyncConfig {
                rate_hz,
                ..SyncConfig::default()
            },
        )
        .unwrap()
    }

    /// The first channel of `kind`'s values in each frame.
    fn first_channel(frames: &Frames, kind: StreamKind) -> Vec<f32> {
        let values = frames.stream(kind).unwrap();
        values.iter().step_by(kind.n_channels()).copied().collect()
    }

    #[test]
    fn holds_each_inputs_latest_sample_and_spans_their_overlap() {
        let exo = stream(
            StreamKind::Exo,
            &[(0.0, 0.0), (0.05, 1.0), (0.1, 2.0), (0.15, 3.0)],
        );
        let emg = stream(
            StreamKind::Emg,
            &[(0.02, 10.0), (0.04, 20.0), (0.06, 30.0), (0.2, 40.0)],
        );
        let frames = check(vec![exo, emg], 100.0);
        assert_eq!((frames.start, frames.n_frames), (0.02, 14));
        let position = first_channel(&frames, StreamKind::Exo);
        // Frames at 0.02, 0.03, …: the exoskeleton's sample of 0.0 until 0.05, and so on; never
        // a value from a sample still to come.
        assert_eq!(position[0], 0.0);
        assert_eq!(position[2], 0.0, "0.04 s holds the sample of 0.0 s");
        assert_eq!(position[4], 1.0, "0.06 s holds the sample of 0.05 s");
        assert_eq!(position[9], 2.0, "0.11 s");
        assert_eq!(position[13], 3.0, "0.15 s, after the last");
        let emg = frames.stream(StreamKind::Emg).unwrap();
        assert_eq!(emg[8 * 5], 30.0, "0.07 s holds 0.06 s");
        assert_eq!(emg[8 * 13], 30.0, "0.15 s still holds 0.06 s, 0.09 s old");
        assert_eq!(frames.compliance[0], -1.0);
    }

    #[test]
    fn a_50_hz_model_takes_a_frame_at_each_emg_sample() {
        let exo = stream(StreamKind::Exo, &[(0.0, 0.0), (0.05, 1.0), (0.1, 2.0)]);
        let emg = stream(
            StreamKind::Emg,
            &[
                (0.013, 1.0),
                (0.033, 2.0),
                (0.054, 3.0),
                (0.072, 4.0),
                (0.093, 5.0),
            ],
        );
        let frames = check(vec![exo, emg], 50.0);
        assert_eq!(frames.times, [0.013, 0.033, 0.054, 0.072, 0.093]);
        let emg = first_channel(&frames, StreamKind::Emg);
        assert_eq!(
            emg,
            [1.0, 2.0, 3.0, 4.0, 5.0],
            "each sample once, none waiting"
        );
        let position = first_channel(&frames, StreamKind::Exo);
        assert_eq!(position, [0.0, 0.0, 1.0, 1.0, 1.0]);
    }

    #[test]
    fn a_frame_takes_the_sample_at_its_time_or_the_latest_before_it() {
        let exo = stream(StreamKind::Exo, &[(1.0, 1.0), (1.05, 2.0), (1.5, 3.0)]);
        assert_eq!(
            held_sample(&exo, 0.99, 0.25),
            None,
            "before the first sample"
        );
        assert_eq!(held_sample(&exo, 1.0, 0.25), Some(&[1.0, 1.0][..]));
        assert_eq!(held_sample(&exo, 1.049, 0.25), Some(&[1.0, 1.0][..]));
        assert_eq!(held_sample(&exo, 1.3, 0.25), Some(&[2.0, 2.0][..]));
        assert_eq!(held_sample(&exo, 1.31, 0.25), None, "older than the limit");
        assert_eq!(held_sample(&exo, 9.0, f64::INFINITY), Some(&[3.0, 3.0][..]));
    }

    #[test]
    fn holds_no_sample_older_than_the_limit_and_reports_the_gap() {
        let exo = stream(
            StreamKind::Exo,
            &[(0.0, 0.0), (0.05, 1.0), (0.5, 2.0), (0.55, 3.0)],
        );
        let frames = check(vec![exo], 20.0);
        let position = first_channel(&frames, StreamKind::Exo);
        // Live, the first 0.25 s of a gap cannot be told from a late sample: they hold the last.
        assert_eq!(position[..7], [0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]);
        assert!(
            position[7..10].iter().all(|value| value.is_nan()),
            "{position:?}"
        );
        assert_eq!(position[10..], [2.0, 3.0]);
        assert_eq!(
            frames.gaps,
            [Gap {
                kind: StreamKind::Exo,
                start: 0.05,
                end: 0.5
            }]
        );
        assert!(frames.compliance[6].is_nan(), "no segment covers 0.3 s");
    }

    #[test]
    fn averages_ground_truth_over_each_frame() {
        let exo = stream(StreamKind::Exo, &[(0.0, 0.0), (0.2, 0.0)]);
        let tracker = stream(
            StreamKind::Tracker,
            &[(0.0, 1.0), (0.04, 3.0), (0.06, 5.0), (0.09, 100.0)],
        );
        let frames = check(vec![exo, tracker], 10.0);
        let opening = frames.opening().unwrap();
        // Frame 0 covers [-0.05, 0.05): samples 1 and 3; frame 1 [0.05, 0.15): 5 and 100.
        assert_eq!(opening[..2], [2.0, 52.5]);
        assert!(
            opening[2].is_nan(),
            "after the tracker's last sample: {opening:?}"
        );
    }
}
